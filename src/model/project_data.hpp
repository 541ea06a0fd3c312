// The model while it is being built (compile/ fills it): the same arrays as Project, as vectors.
// binary/ packs it into the one buffer a Project views.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "hrt/project.hpp"

namespace hrt {

struct ProjectData {
  std::string strings;
#define HRT_DECLARE_VECTOR(T, name, id) std::vector<T> name;
  HRT_PROJECT_ARRAYS(HRT_DECLARE_VECTOR)
#undef HRT_DECLARE_VECTOR
  std::string textureRoot;   // stored in compiled files: export location relative to the file

  std::string_view str(StringRef s) const { return std::string_view(strings).substr(s.offset, s.size); }
};

}  // namespace hrt
