#include "version.hpp"

#include "binary/format.hpp"
#include "build_info.hpp"
#include "hrt/hrt.h"

namespace hrt::cli {

std::string versionText() {
  std::string text = "hrt " + std::to_string(HRT_VERSION_MAJOR) + "." + std::to_string(HRT_VERSION_MINOR) + "." +
                     std::to_string(HRT_VERSION_PATCH) + "\n.hrt format " + std::to_string(binary::kMajorVersion) +
                     "." + std::to_string(binary::kMinorVersion) + "\n";
  const std::string describe = HRT_GIT_DESCRIBE;
  if (!describe.empty()) text += "git " + describe + "\n";
  return text;
}

}  // namespace hrt::cli
