#include "project_source.hpp"

#include <hrt/hrt_import.h>

namespace hrtgd {

bool openProjectBytes(const std::string& bytes, const std::string& name, uint32_t maxTextureSide,
                      const std::vector<std::string>& clips, hrt_project** out, std::string* error) {
  hrt_open_options options{};
  options.max_texture_side = maxTextureSide;
  std::vector<const char*> names;
  for (const std::string& c : clips) names.push_back(c.c_str());
  options.clips = names.data();
  options.clip_count = names.size();
  const bool compiled = name.size() >= 4 && name.compare(name.size() - 4, 4, ".hrt") == 0;
  const hrt_status st = compiled ? hrt_project_open_memory(bytes.data(), bytes.size(), name.c_str(), &options, out)
                                 : hrt_import_open_memory(bytes.data(), bytes.size(), name.c_str(), &options, out);
  if (st != HRT_OK) {
    *error = hrt_last_error();
    return false;
  }
  return true;
}

bool readArchiveFile(const std::string& bytes, const std::string& name, const std::string& relativePath,
                     std::string* out, std::string* error) {
  size_t size = 0;
  hrt_status st = hrt_import_read_archive_file(bytes.data(), bytes.size(), name.c_str(), relativePath.c_str(), nullptr,
                                               0, &size);
  if (st == HRT_ERROR_BUFFER_TOO_SMALL) {
    out->resize(size);
    st = hrt_import_read_archive_file(bytes.data(), bytes.size(), name.c_str(), relativePath.c_str(),
                                      reinterpret_cast<uint8_t*>(out->data()), out->size(), &size);
  }
  if (st != HRT_OK) {
    *error = hrt_last_error();
    out->clear();
    return false;
  }
  return true;
}

}  // namespace hrtgd
