#include "version.hpp"

#include "build_info.hpp"
#include "hrt/hrt.h"
#include "hrt/open.hpp"

namespace hrt::cli {

std::string versionText() {
  const FormatVersion format = compiledFormatVersion();
  std::string text = "hrt " + std::to_string(HRT_VERSION_MAJOR) + "." + std::to_string(HRT_VERSION_MINOR) + "." +
                     std::to_string(HRT_VERSION_PATCH) + "\n.hrt format " + std::to_string(format.major) + "." +
                     std::to_string(format.minor) + "\n";
  const std::string describe = HRT_GIT_DESCRIBE;
  if (!describe.empty()) text += "git " + describe + "\n";
  return text;
}

}  // namespace hrt::cli
