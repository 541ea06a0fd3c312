// Writing output files so that a crash or a full disk never leaves a half-written file behind.
#pragma once

#include <string>
#include <string_view>

#include "hrt/error.hpp"

namespace hrt::io {

// Writes `bytes` to a new temporary file in the same folder as `path`, flushes it to disk, then
// renames it over `path` (atomic on POSIX file systems). On any failure the temporary file is
// removed, `path` keeps its previous contents, and the Error names `path` and the system's reason.
// A new file gets the usual permissions (0666 minus the umask).
Status writeFileAtomically(const std::string& path, std::string_view bytes);

}  // namespace hrt::io
