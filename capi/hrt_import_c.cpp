// The C API's importer part (hrt_import.h): exports opened and compiled, files of an export read.
// Projects are made, and failures reported, through the runtime's part (capi_bridge.hpp).
#include "hrt/hrt_import.h"

#include <cstring>
#include <span>
#include <string>

#include "capi_bridge.hpp"
#include "hrt/load.hpp"

namespace {

using hrt::capi::fail;
using hrt::capi::guarded;

// A file's bytes into the caller's buffer: *outSize always, the bytes when they fit.
hrt_status copyOut(const hrt::Result<std::string>& bytes, uint8_t* buffer, size_t capacity, size_t* outSize) {
  if (!bytes) return fail(HRT_ERROR_LOAD, bytes.error());
  *outSize = bytes->size();
  if (!buffer || capacity < bytes->size()) return fail(HRT_ERROR_BUFFER_TOO_SMALL, "the buffer is smaller than the file");
  std::memcpy(buffer, bytes->data(), bytes->size());
  return HRT_OK;
}

}  // namespace

extern "C" {

hrt_status hrt_import_open(const char* path, const hrt_open_options* options, hrt_project** out) {
  return guarded([&]() -> hrt_status {
    HRT_REQUIRE(out, "out_project is null");
    *out = nullptr;
    HRT_REQUIRE(path, "path is null");
    return hrt::capi::adoptOrFail(hrt::loadProject(path, hrt::capi::loadOptionsOf(options)), out);
  });
}

hrt_status hrt_import_open_memory(const void* data, size_t size, const char* name, const hrt_open_options* options,
                                  hrt_project** out) {
  return guarded([&]() -> hrt_status {
    if (hrt_status s = hrt::capi::checkMemory(data, size, out)) return s;
    const std::span<const std::byte> bytes(static_cast<const std::byte*>(data), size);
    return hrt::capi::adoptOrFail(hrt::loadProject(bytes, hrt::capi::nameOr(name, "<memory>"), hrt::capi::loadOptionsOf(options)),
                          out);
  });
}

hrt_status hrt_import_open_reader(const hrt_reader* reader, const char* name, const hrt_open_options* options,
                                  hrt_project** out) {
  return guarded([&]() -> hrt_status {
    if (hrt_status s = hrt::capi::checkReader(reader, out)) return s;
    hrt::capi::CallbackReader bytes(*reader);
    return hrt::capi::adoptOrFail(hrt::loadProject(bytes, hrt::capi::nameOr(name, "<reader>"), hrt::capi::loadOptionsOf(options)),
                          out);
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

}  // extern "C"
