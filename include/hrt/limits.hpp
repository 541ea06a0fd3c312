// Caps that turn hostile or broken inputs into errors instead of unbounded work or memory.
// The defaults are far above anything Harmony exports; an embedding game may lower them through
// LoadOptions::limits (or ConvertOptions::limits). Every cap is enforced with an error naming the
// file, the line or byte offset, and the limit: docs/limits.md lists them with example messages.
#pragma once

#include <cstdint>

namespace hrt {

struct LoadLimits {
  // One file of an export folder, one .tbg entry (counted as it inflates, whatever size the
  // archive declares), one PNG.
  uint64_t maxFileBytes = 256ull << 20;
  // Everything read from one export (decompressed bytes, for archives); the size of a .hrt file.
  uint64_t maxTotalBytes = 1ull << 30;
  uint32_t maxArchiveEntries = 100000;         // entries in a .tbg archive, checked before reading any
  uint32_t maxNodesPerSkeleton = 100000;       // declared nodes and nodes implied by links
  uint32_t maxTreeDepth = 1000;                // nesting of a skeleton's node tree
  uint32_t maxPointsPerCurve = 1000000;        // points of one timed value
  uint32_t maxCurves = 1000000;                // timed values in one animation.xml
  uint32_t maxExposuresPerDrawing = 1000000;   // <drw> of one <drawing> (loading is O(n log n) in them)
  uint32_t maxStringLength = 4096;             // element names, attribute names and values
  uint32_t maxImageSide = 16384;               // sheet and sprite sides in pixels (stated, PNG header, packed)
  double maxFrame = 1.0e6;                     // frame numbers, repeat counts, times, exposure ends
};

}  // namespace hrt
