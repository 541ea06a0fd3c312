// What `hrt --version` prints: the library's version, the .hrt format version this build reads
// and writes, and `git describe` of the tree it was built from (when it was built from a git tree).
#pragma once

#include <string>

namespace hrt::cli {

std::string versionText();

}  // namespace hrt::cli
