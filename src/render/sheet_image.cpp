#include "render/sheet_image.hpp"

#include <filesystem>
#include <fstream>
#include <string>

#include "model/relative_path.hpp"

namespace hrt::render {

namespace {

// The file's bytes, or an error; at most limits.maxFileBytes.
Result<std::string> readSheetFile(const std::filesystem::path& path, const std::string& name, const LoadLimits& limits) {
  std::error_code ec;
  const uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) return makeError(ErrorCode::Io, name, 0, "cannot read the sheet's image " + path.string() + ": " + ec.message());
  if (size > limits.maxFileBytes) {
    return makeError(ErrorCode::Limit, name, 0, "file of " + std::to_string(size) + " bytes exceeds the limit of " +
                                  std::to_string(limits.maxFileBytes));
  }
  std::ifstream in(path, std::ios::binary);
  std::string bytes(static_cast<size_t>(size), '\0');
  if (!in.read(bytes.data(), static_cast<std::streamsize>(size))) {
    return makeError(ErrorCode::Io, name, 0, "cannot read the sheet's image " + path.string());
  }
  return bytes;
}

}  // namespace

Result<image::Image> sheetImage(const Project& project, Index sheet, const LoadLimits& limits) {
  const Sheet& s = project.sheets[sheet];
  const std::string name(project.str(s.filename));
  if (s.image.count) {
    const std::string_view png(reinterpret_cast<const char*>(project.imageBytes.data() + s.image.first), s.image.count);
    return image::decodePng(png, name, limits);
  }
  std::error_code ec;
  const bool folder = !project.origin.empty() && std::filesystem::is_directory(project.origin, ec);
  const std::optional<std::string> relative = model::normalizeRelativePath(name);
  if (s.packed || !folder || !relative || relative->empty()) {
    return makeError(ErrorCode::Unsupported, name, 0, std::string(s.packed ? "a sheet packed from loose sprites" : "a sheet inside an archive") +
                                  " has no image the runtime can read: open the project with the importer "
                                  "(hrt::loadSheetPixels, libhrt_import) or convert it with --embed-textures");
  }
  Result<std::string> bytes = readSheetFile(std::filesystem::path(project.origin) / *relative, name, limits);
  if (!bytes) return bytes.error();
  return image::decodePng(*bytes, name, limits);
}

}  // namespace hrt::render
