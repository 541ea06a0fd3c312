// Caps that turn hostile or broken inputs into errors instead of unbounded work or memory.
// The defaults are far above anything Harmony exports; an embedding game may lower them.
#pragma once

#include <cstdint>

namespace hrt {

struct LoadLimits {
  uint64_t maxFileBytes = 256ull << 20;        // one XML file, one PNG, one archive entry
  uint64_t maxTotalBytes = 1ull << 30;         // everything read from one export
  uint32_t maxArchiveEntries = 100000;         // entries in a .tbg archive
  uint32_t maxNodesPerSkeleton = 100000;
  uint32_t maxTreeDepth = 1000;
  uint32_t maxPointsPerCurve = 1000000;
  uint32_t maxCurves = 1000000;
  uint32_t maxStringLength = 4096;             // names and attribute values
  uint32_t maxImageSide = 16384;               // sheet and sprite sides in pixels
  double maxFrame = 1.0e6;                     // frame numbers, repeat counts
};

}  // namespace hrt
