#include "project_source.hpp"

#include <cstdio>
#include <cstdlib>
#include <string>
#include <unistd.h>

namespace hrtgd {

// INTERIM until the C API's hrt_project_open_memory lands (branch split): the bytes go through a
// private temporary file that lives as long as the process (a .tbg is read again for sounds).
bool openProjectBytes(const std::string& bytes, const std::string& name, uint32_t maxTextureSide,
                      hrt_project** out, std::string* error) {
  const auto dot = name.rfind('.');
  const std::string ext = dot == std::string::npos ? std::string() : name.substr(dot);
  if (ext != ".hrt" && ext != ".tbg") {
    *error = name + ": not a .hrt or .tbg export";
    return false;
  }
  const char* tmp = std::getenv("TMPDIR");
  std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/hrt-godot-XXXXXX";
  if (!mkdtemp(pattern.data())) {
    *error = name + ": cannot make a temporary folder";
    return false;
  }
  const std::string path = pattern + "/export" + ext;
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f || std::fwrite(bytes.data(), 1, bytes.size(), f) != bytes.size() || std::fclose(f) != 0) {
    *error = name + ": cannot write a temporary copy";
    return false;
  }
  hrt_open_options options{};
  options.max_texture_side = maxTextureSide;
  if (hrt_project_open_with(path.c_str(), &options, out) != HRT_OK) {
    *error = name + ": " + hrt_last_error();
    return false;
  }
  return true;
}

}  // namespace hrtgd
