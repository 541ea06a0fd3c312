#include "model/relative_path.hpp"

namespace hrt::model {

std::optional<std::string> normalizeRelativePath(std::string_view path) {
  if (path.find('\0') != std::string_view::npos) return std::nullopt;
  if (!path.empty() && (path.front() == '/' || path.front() == '\\')) return std::nullopt;
  if (path.size() >= 2 && path[1] == ':') return std::nullopt;  // "C:..." on Windows
  std::string out;
  size_t start = 0;
  while (start <= path.size()) {
    size_t end = path.find_first_of("/\\", start);
    if (end == std::string_view::npos) end = path.size();
    std::string_view part = path.substr(start, end - start);
    if (part == "..") return std::nullopt;
    if (!part.empty() && part != ".") {
      if (!out.empty()) out += '/';
      out += part;
    }
    start = end + 1;
  }
  return out;
}

std::string joinPath(const std::string& folder, const std::string& name) {
  return folder.empty() ? name : folder + '/' + name;
}

}  // namespace hrt::model
