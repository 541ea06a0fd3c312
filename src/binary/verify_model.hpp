// Checks every index, range, enum and count of a Project viewed from an untrusted image, so that
// nothing that reads it afterwards (eval, report, CLI) can index out of bounds or loop without end.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "hrt/error.hpp"
#include "hrt/limits.hpp"
#include "hrt/project.hpp"

namespace hrt::binary {

// `sectionOffset(id)` gives the byte offset of a section, for error locations.
Status verifyModel(const Project& project, const std::string& file,
                   const std::function<uint64_t(uint32_t)>& sectionOffset, const LoadLimits& limits);

}  // namespace hrt::binary
