// `hrt pose`: a clip evaluated at a list of frames, as one JSON object in the schema of the
// reference conformance files (../shared/conformance/README.md: same keys, units, conventions).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "hrt/error.hpp"
#include "hrt/project.hpp"

namespace hrt::report {

struct PoseReportOptions {
  std::string exportName;                 // "export" field
  std::string resolution;                 // empty: the first listed for the clip's sheet
  std::vector<double> frames;             // empty: defaultFrames(length)
  int meshStep = 4;
  std::vector<std::pair<std::string, std::string>> skins;   // group name → skin name
};

// The reference's sample frames: 0; 1 … ⌊length⌋; f+0.25 and f+0.5 for f = 1 … min(⌊length⌋, 12);
// then length+1 and length+5.
std::vector<double> defaultFrames(double length);

// Parses "1,2.5,4..8" (floats and integer ranges a..b) into frames.
Result<std::vector<double>> parseFrameList(const std::string& list);

Result<std::string> poseReport(const Project& project, Index clip, const PoseReportOptions& options);

}  // namespace hrt::report
