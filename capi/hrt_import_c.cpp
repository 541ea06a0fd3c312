// The C API's importer part (hrt_import.h): exports opened and compiled, files of an export read,
// outline polygons (they need polyclipping, which the runtime does not link).
// Projects are made, and failures reported, through the runtime's part (capi_bridge.hpp).
#include "hrt/hrt_import.h"

#include <cstring>
#include <span>
#include <string>

#include "capi_bridge.hpp"
#include "hrt/convert.hpp"
#include "hrt/load.hpp"
#include "hrt/textures.hpp"

namespace {

using hrt::capi::fail;
using hrt::capi::guarded;

// A file's bytes into the caller's buffer: *outSize always, the bytes when they fit.
hrt_status copyOut(const hrt::Result<std::string>& bytes, uint8_t* buffer, size_t capacity, size_t* outSize) {
  if (!bytes) return fail(bytes.error());
  *outSize = bytes->size();
  if (!buffer || capacity < bytes->size()) return fail(HRT_ERROR_BUFFER_TOO_SMALL, "the buffer is smaller than the file");
  std::memcpy(buffer, bytes->data(), bytes->size());
  return HRT_OK;
}

// Sheets of exports: in archives, packed from loose sprites, or PNG files.
hrt::Result<hrt::image::Image> importedSheetImage(const hrt::Project& project, hrt::Index sheet) {
  hrt::Result<hrt::SheetPixels> pixels = hrt::loadSheetPixels(project, sheet);
  if (!pixels) return pixels.error();
  return hrt::image::Image{pixels->width, pixels->height, std::move(pixels->rgba)};
}

// The caller's options with the clips to load, which only the importer reads.
hrt_status importOptionsOf(const hrt_open_options* options, hrt::LoadOptions& out) {
  out = hrt::capi::loadOptionsOf(options);
  if (options == nullptr || options->clip_count == 0) return HRT_OK;
  HRT_REQUIRE(options->clips, "options.clips is null but options.clip_count is not 0");
  for (size_t i = 0; i < options->clip_count; ++i) {
    HRT_REQUIRE(options->clips[i], "options.clips holds a null name");
    out.clips.emplace_back(options->clips[i]);
  }
  return HRT_OK;
}

}  // namespace

extern "C" {

hrt_status hrt_import_open(const char* path, const hrt_open_options* options, hrt_project** out) {
  return guarded([&]() -> hrt_status {
    HRT_REQUIRE(out, "out_project is null");
    *out = nullptr;
    HRT_REQUIRE(path, "path is null");
    hrt::LoadOptions loadOptions;
    if (hrt_status s = importOptionsOf(options, loadOptions)) return s;
    return hrt::capi::adoptOrFail(hrt::loadProject(path, loadOptions), out, importedSheetImage);
  });
}

hrt_status hrt_import_open_memory(const void* data, size_t size, const char* name, const hrt_open_options* options,
                                  hrt_project** out) {
  return guarded([&]() -> hrt_status {
    if (hrt_status s = hrt::capi::checkMemory(data, size, out)) return s;
    hrt::LoadOptions loadOptions;
    if (hrt_status s = importOptionsOf(options, loadOptions)) return s;
    const std::span<const std::byte> bytes(static_cast<const std::byte*>(data), size);
    return hrt::capi::adoptOrFail(hrt::loadProject(bytes, hrt::capi::nameOr(name, "<memory>"), loadOptions), out,
                                  importedSheetImage);
  });
}

hrt_status hrt_import_open_reader(const hrt_reader* reader, const char* name, const hrt_open_options* options,
                                  hrt_project** out) {
  return guarded([&]() -> hrt_status {
    if (hrt_status s = hrt::capi::checkReader(reader, out)) return s;
    hrt::LoadOptions loadOptions;
    if (hrt_status s = importOptionsOf(options, loadOptions)) return s;
    hrt::capi::CallbackReader bytes(*reader);
    return hrt::capi::adoptOrFail(hrt::loadProject(bytes, hrt::capi::nameOr(name, "<reader>"), loadOptions), out,
                                  importedSheetImage);
  });
}

hrt_status hrt_project_read_file(const hrt_project* p, const char* relativePath, uint8_t* buffer, size_t capacity,
                                 size_t* outSize) {
  return guarded([&]() -> hrt_status {
    HRT_REQUIRE(p && relativePath && outSize, "null argument");
    return copyOut(hrt::readExportFile(hrt::capi::modelOf(p), relativePath), buffer, capacity, outSize);
  });
}

hrt_status hrt_import_read_archive_file(const void* data, size_t size, const char* name, const char* relativePath,
                                        uint8_t* buffer, size_t capacity, size_t* outSize) {
  return guarded([&]() -> hrt_status {
    HRT_REQUIRE(relativePath && outSize, "null argument");
    HRT_REQUIRE(data || size == 0, "data is null");
    const std::span<const std::byte> bytes(static_cast<const std::byte*>(data), size);
    return copyOut(hrt::readArchiveFile(bytes, hrt::capi::nameOr(name, "<memory>"), relativePath), buffer, capacity,
                   outSize);
  });
}

hrt_status hrt_instance_outline_polygons(hrt_instance* in, uint32_t* outCount) {
  return guarded([&]() -> hrt_status {
    HRT_REQUIRE(in && outCount, "null argument");
    *outCount = 0;
    if (hrt_status s = hrt::capi::requirePlaying(in)) return s;
    std::vector<std::vector<hrt::Vec2>>& polygons = hrt::capi::polygonsOf(in);
    hrt::capi::clipOf(in).outlinePolygons(polygons);
    *outCount = static_cast<uint32_t>(polygons.size());
    return HRT_OK;
  });
}

hrt_status hrt_instance_outline_polygon(const hrt_instance* in, uint32_t polygon, const hrt_point** outPoints,
                                        size_t* outCount) {
  HRT_REQUIRE(in && outPoints && outCount, "null argument");
  const std::vector<std::vector<hrt::Vec2>>& polygons = hrt::capi::polygonsOf(in);
  if (polygon >= polygons.size()) return fail(HRT_ERROR_NOT_FOUND, "polygon index out of range");
  *outPoints = reinterpret_cast<const hrt_point*>(polygons[polygon].data());
  *outCount = polygons[polygon].size();
  return HRT_OK;
}

}  // extern "C"
