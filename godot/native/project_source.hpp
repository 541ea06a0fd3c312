// Opening an export from bytes (what the script read through Godot's File API: res:// files,
// also inside .pck archives). The name's extension says what the bytes are (.hrt, .tbg).
#pragma once

#include <hrt/hrt.h>

#include <cstdint>
#include <string>

namespace hrtgd {

// true and *out set on success; false and *error (file name and problem) otherwise.
bool openProjectBytes(const std::string& bytes, const std::string& name, uint32_t maxTextureSide,
                      hrt_project** out, std::string* error);

}  // namespace hrtgd
