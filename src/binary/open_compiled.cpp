// openCompiledProject: the runtime's loading of .hrt files, from a path, bytes or a reader.
#include <new>

#include "binary/input_kind.hpp"
#include "binary/project_file.hpp"
#include "hrt/open.hpp"

namespace hrt {

namespace {

constexpr std::string_view kImporter = "hrt::loadProject (<hrt/load.hpp>, libhrt_import)";

// A compiled file keeps the pages it was converted with: textures beyond the side asked for are
// an error, not a silent oversize texture.
Status checkTextureSides(const Project& project, const std::string& name, uint32_t maxSide) {
  if (maxSide == 0) return {};
  for (const Sheet& sheet : project.sheets) {
    if (static_cast<uint32_t>(sheet.width) > maxSide || static_cast<uint32_t>(sheet.height) > maxSide) {
      return makeError(ErrorCode::Limit, name, 0, "a texture of this compiled file is " + std::to_string(sheet.width) + "x" +
                                    std::to_string(sheet.height) + ", larger than the largest side " +
                                    std::to_string(maxSide) + " asked for; convert the export with that side");
    }
  }
  return {};
}

Result<LoadedProject> finish(Result<Project> compiled, const std::string& name, const LoadOptions& options) {
  if (!compiled) return compiled.error();
  if (Status s = checkTextureSides(*compiled, name, options.maxTextureSide); !s) return s.error();
  return LoadedProject{std::make_shared<const Project>(std::move(compiled.value())), {}};
}

// Running out of memory is an error like any other: nothing built so far outlives the unwinding.
template <class F>
Result<LoadedProject> orOutOfMemory(const std::string& name, F&& open) {
  try {
    return open();
  } catch (const std::bad_alloc&) {
    return makeError(ErrorCode::OutOfMemory, name, 0, "out of memory while loading");
  }
}

}  // namespace

Result<LoadedProject> openCompiledProject(const std::string& path, const LoadOptions& options) {
  return orOutOfMemory(path, [&]() -> Result<LoadedProject> {
    const binary::InputKind kind = binary::kindOfPath(path);
    if (kind == binary::InputKind::Folder || kind == binary::InputKind::Archive) {
      return makeError(ErrorCode::Unsupported, path, 0, binary::exportRefusal(kind, kImporter));
    }
    return finish(binary::readProjectFile(path, options.limits), path, options);
  });
}

Result<LoadedProject> openCompiledProject(std::span<const std::byte> bytes, std::string_view name,
                                          const LoadOptions& options) {
  MemoryReader reader(bytes);
  return openCompiledProject(reader, name, options);
}

Result<LoadedProject> openCompiledProject(ByteReader& reader, std::string_view name, const LoadOptions& options) {
  const std::string file(name);
  return orOutOfMemory(file, [&]() -> Result<LoadedProject> {
    if (const binary::InputKind kind = binary::kindOfReader(reader); kind == binary::InputKind::Archive) {
      return makeError(ErrorCode::Unsupported, file, 0, binary::exportRefusal(kind, kImporter));
    }
    return finish(binary::readProject(reader, file, options.limits), file, options);
  });
}

}  // namespace hrt
