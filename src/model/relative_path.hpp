// Export-relative paths, as every ExportSource accepts them and as archive entries are named.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "hrt/export.hpp"

namespace hrt::model {

// Normalises a path inside an export: '/' and '\' both separate components (Windows-made archives
// use '\'), empty and "." components are dropped, so "./a//b" becomes "a/b" and "" or "." the root
// (""). Returns nullopt for paths that could point outside the export: absolute paths, drive
// letters ("C:"), ".." components, and NUL characters.
HRT_INTERNAL_API std::optional<std::string> normalizeRelativePath(std::string_view path);

// "a/b" + "c" → "a/b/c"; an empty folder is the root.
HRT_INTERNAL_API std::string joinPath(const std::string& folder, const std::string& name);

}  // namespace hrt::model
