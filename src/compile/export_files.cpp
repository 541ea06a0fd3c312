// readExportFile: one file of the export a project came from, through the same ExportSource as
// loading (so folders and archives alike, and paths confined to the export).
#include "hrt/load.hpp"
#include "io/export_source.hpp"
#include "io/zip_source.hpp"

#include <new>

namespace hrt {

Result<std::string> readExportFile(const Project& project, std::string_view relativePath, const LoadLimits& limits) {
  const std::string path(relativePath);
  if (project.origin.empty()) {
    return makeError(ErrorCode::Unsupported, path, 0, "the project has no export to read files from (a .hrt file with embedded textures)");
  }
  try {
    Result<std::unique_ptr<io::ExportSource>> source = io::openExport(project.origin, limits);
    if (!source) return source.error();
    return (*source)->read(path);
  } catch (const std::bad_alloc&) {   // an error like any other, as for loading
    return makeError(ErrorCode::OutOfMemory, path, 0, "out of memory while reading");
  }
}

Result<std::string> readArchiveFile(std::span<const std::byte> archive, std::string_view name,
                                    std::string_view relativePath, const LoadLimits& limits) {
  if (archive.size() > limits.maxTotalBytes) {
    return makeError(ErrorCode::Limit, std::string(name), 0, "the archive is larger than the load limit");
  }
  Result<std::unique_ptr<io::ExportSource>> source = io::openZipMemory(
      std::string(reinterpret_cast<const char*>(archive.data()), archive.size()), std::string(name), limits);
  if (!source) return source.error();
  return (*source)->read(std::string(relativePath));
}

}  // namespace hrt
