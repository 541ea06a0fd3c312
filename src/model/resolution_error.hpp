// The error for a resolution name no sheet has, shared by every call that takes one (ClipPose,
// ClipInstance, the C API, the CLI), so that they all say it the same way.
#pragma once

#include <string_view>

#include "hrt/error.hpp"
#include "hrt/project.hpp"

namespace hrt {

// "no resolution named 'nope' (the export has hd, sd)".
Error unknownResolution(const Project& project, std::string_view resolution);

}  // namespace hrt
