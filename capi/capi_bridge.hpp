// What the C API's two parts share (not installed): the runtime part (hrt_c.cpp, libhrt_runtime)
// owns hrt_project and this thread's message; the importer part (hrt_import_c.cpp, libhrt_import)
// makes projects through these calls, so that hrt_last_error reports its failures too. The
// functions are exported from libhrt_runtime for libhrt_import only: not part of the API.
#pragma once

#include <cstddef>
#include <exception>
#include <new>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "hrt/hrt.h"
#include "image/png.hpp"
#include "hrt/open.hpp"
#include "hrt/playback.hpp"

namespace hrt::capi {

// Stores `message` as this thread's last error and returns `status`.
HRT_API hrt_status fail(hrt_status status, std::string_view message) noexcept;
// Stores `error` (with its location) as this thread's last error and returns the status of its
// code: one hrt_status per ErrorCode (statusOf).
HRT_API hrt_status fail(const Error& error) noexcept;
HRT_API hrt_status statusOf(ErrorCode code) noexcept;

// Decodes a sheet of a project (hrt_project_sheet_pixels).
using SheetImageSource = Result<image::Image> (*)(const Project& project, Index sheet);

// A handle with one reference over a loaded project (its warnings kept as strings); its sheets'
// pixels come from `sheetImage`, or from the runtime's reader when null.
HRT_API hrt_status adopt(LoadedProject loaded, hrt_project** out, SheetImageSource sheetImage = nullptr);
// An instance's parts, for the importer's outline polygons: HRT_ERROR_STATE before any play.
HRT_API hrt_status requirePlaying(const hrt_instance* instance);
HRT_API ClipInstance& clipOf(hrt_instance* instance);
HRT_API std::vector<std::vector<Vec2>>& polygonsOf(hrt_instance* instance);
HRT_API const std::vector<std::vector<Vec2>>& polygonsOf(const hrt_instance* instance);

// The loaded project as a handle, or the status of its error's code.
inline hrt_status adoptOrFail(Result<LoadedProject> loaded, hrt_project** out, SheetImageSource sheetImage = nullptr) {
  if (!loaded) return fail(loaded.error());
  return adopt(std::move(loaded.value()), out, sheetImage);
}
HRT_API const Project& modelOf(const hrt_project* project);

// Runs `body`, turning exceptions into statuses: nothing thrown crosses into C.
template <class F>
hrt_status guarded(F&& body) noexcept {
  try {
    return body();
  } catch (const std::bad_alloc&) {
    return fail(HRT_ERROR_OUT_OF_MEMORY, "out of memory");
  } catch (const std::exception& e) {
    return fail(HRT_ERROR_INTERNAL, e.what());
  } catch (...) {
    return fail(HRT_ERROR_INTERNAL, "unknown exception");
  }
}

#define HRT_REQUIRE(cond, what) \
  if (!(cond)) return ::hrt::capi::fail(HRT_ERROR_INVALID_ARGUMENT, what)

inline LoadOptions loadOptionsOf(const hrt_open_options* options) {
  LoadOptions o;
  if (options) o.maxTextureSide = options->max_texture_side;
  return o;
}

// A caller's hrt_reader as a ByteReader.
class CallbackReader final : public ByteReader {
 public:
  explicit CallbackReader(const hrt_reader& reader) : reader_(reader) {}
  uint64_t size() const override { return reader_.size; }
  Status read(uint64_t offset, std::span<std::byte> out) override {
    if (offset > reader_.size || out.size() > reader_.size - offset) {
      return Error{ErrorCode::Io, Location{{}, 0, static_cast<int64_t>(offset)}, "read past the reader's size"};
    }
    const hrt_status status = reader_.read(reader_.user, offset, out.data(), out.size());
    if (status != HRT_OK) return Error{ErrorCode::Io, Location{}, std::string("the reader failed with ") + hrt_status_name(status)};
    return {};
  }

 private:
  hrt_reader reader_;
};

// The checks every open_memory / open_reader makes before reading; `name` defaults to what it
// stands for.
inline hrt_status checkMemory(const void* data, size_t size, hrt_project** out) {
  HRT_REQUIRE(out, "out_project is null");
  *out = nullptr;
  HRT_REQUIRE(data || size == 0, "data is null but size is " + std::to_string(size));
  return HRT_OK;
}
inline hrt_status checkReader(const hrt_reader* reader, hrt_project** out) {
  HRT_REQUIRE(out, "out_project is null");
  *out = nullptr;
  HRT_REQUIRE(reader, "reader is null");
  HRT_REQUIRE(reader->read, "reader->read is null");
  return HRT_OK;
}
inline std::string nameOr(const char* name, const char* otherwise) { return name ? name : otherwise; }

}  // namespace hrt::capi
