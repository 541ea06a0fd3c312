// Opening an export from bytes (what the script read through Godot's File API: res:// files,
// also inside .pck archives), and reading the files of a .tbg from the same bytes.
#pragma once

#include <hrt/hrt.h>

#include <cstdint>
#include <string>
#include <vector>

namespace hrtgd {

// true and *out set on success; false and *error (the name and hrt's message) otherwise. A .hrt
// is opened by the runtime (hrt_project_open_memory), anything else by the importer
// (hrt_import_open_memory), which tells a .tbg from a .hrt by its first bytes. `clips` names the
// clips to load from a .tbg (hrt_open_options.clips; empty: all; a .hrt opens whole).
bool openProjectBytes(const std::string& bytes, const std::string& name, uint32_t maxTextureSide,
                      const std::vector<std::string>& clips, hrt_project** out, std::string* error);

// A file of the .tbg archive `bytes` ("audio/hop.wav"): a project opened from memory has no export
// beside it to read sounds from. false and *error when it is not there (or `bytes` is a .hrt).
bool readArchiveFile(const std::string& bytes, const std::string& name, const std::string& relativePath,
                     std::string* out, std::string* error);

}  // namespace hrtgd
