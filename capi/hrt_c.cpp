// The C API (hrt.h) over hrt's C++ API: the runtime's part, which opens compiled .hrt files
// (hrt_import_c.cpp is the importer's). Every entry point catches every exception, checks its
// arguments and reports failures through a status and a thread-local message.
#include "hrt/hrt.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <exception>
#include <filesystem>
#include <memory>
#include <mutex>
#include <new>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "binary/input_kind.hpp"
#include "capi_bridge.hpp"
#include "hrt/open.hpp"
#include "hrt/playback.hpp"
#include "hrt/render.hpp"
#include "model/resolution_error.hpp"
#include "render/sheet_image.hpp"

// The draw data is handed out in place: the C structs must be the C++ ones, byte for byte.
static_assert(sizeof(hrt_vertex_position) == sizeof(hrt::VertexPosition) && sizeof(hrt_vertex_position) == 8 &&
              offsetof(hrt_vertex_position, y) == offsetof(hrt::VertexPosition, y));
static_assert(sizeof(hrt_vertex_color) == sizeof(hrt::VertexColor) && sizeof(hrt_vertex_color) == 4 &&
              offsetof(hrt_vertex_color, a) == offsetof(hrt::VertexColor, a));
static_assert(sizeof(hrt_vertex_uv) == sizeof(hrt::VertexUv) && sizeof(hrt_vertex_uv) == 8 &&
              offsetof(hrt_vertex_uv, v) == offsetof(hrt::VertexUv, v));
static_assert(sizeof(hrt_matte_coord) == sizeof(hrt::MatteCoord) && offsetof(hrt_matte_coord, mv) == offsetof(hrt::MatteCoord, mv));
static_assert(sizeof(hrt_batch) == sizeof(hrt::RenderBatch) && offsetof(hrt_batch, sheet) == offsetof(hrt::RenderBatch, sheet) &&
              offsetof(hrt_batch, first_index) == offsetof(hrt::RenderBatch, firstIndex) &&
              offsetof(hrt_batch, index_count) == offsetof(hrt::RenderBatch, indexCount) &&
              offsetof(hrt_batch, mask) == offsetof(hrt::RenderBatch, mask) &&
              offsetof(hrt_batch, matte_sheet) == offsetof(hrt::RenderBatch, matteSheet) &&
              offsetof(hrt_batch, matte_rect) == offsetof(hrt::RenderBatch, matteRect) && sizeof(hrt_batch) == 36);
static_assert(sizeof(hrt::MaskMode) == 1 && static_cast<int>(hrt::MaskMode::Cutter) == HRT_MASK_CUTTER &&
              static_cast<int>(hrt::MaskMode::InverseCutter) == HRT_MASK_INVERSE_CUTTER);
static_assert(sizeof(hrt_point) == sizeof(hrt::Vec2) && offsetof(hrt_point, y) == offsetof(hrt::Vec2, y));
static_assert(static_cast<int>(hrt::EventType::ClipStarted) == HRT_EVENT_CLIP_STARTED &&
              static_cast<int>(hrt::EventType::ClipLooped) == HRT_EVENT_CLIP_LOOPED &&
              static_cast<int>(hrt::EventType::ClipEnded) == HRT_EVENT_CLIP_ENDED &&
              static_cast<int>(hrt::EventType::Sound) == HRT_EVENT_SOUND &&
              static_cast<int>(hrt::EventType::Marker) == HRT_EVENT_MARKER);
static_assert(HRT_NO_INDEX == hrt::kNoIndex);

struct hrt_project {
  std::atomic<uint32_t> refs{1};
  std::shared_ptr<const hrt::Project> project;
  std::vector<std::string> warnings;
  // Every string of the model, NUL-terminated: the model's own string table is not.
  std::string arena;
  std::unordered_map<uint64_t, size_t> arenaOffset;   // (offset << 32 | size) in the table → arena
  std::vector<std::string> soundPaths;                // per Project::sounds; "" when not on disk
  std::vector<std::string> sheetPaths;                // per Project::sheets; "" when not on disk
  // Where sheet pixels come from: the importer's for projects it opened (archives, loose
  // sprites), else the runtime's (embedded PNGs, PNG files of a folder).
  hrt::capi::SheetImageSource sheetImage = nullptr;
  // The image a size query (buffer too small) decoded, kept for the call with a buffer that
  // follows, so that asking the size and then filling decodes once. At most one sheet is kept.
  mutable std::mutex keptLock;
  mutable uint32_t keptSheet = hrt::kNoIndex;
  mutable hrt::image::Image keptImage;

  void keep(uint32_t sheet, hrt::image::Image&& image) const {
    const std::lock_guard<std::mutex> lock(keptLock);
    keptSheet = sheet;
    keptImage = std::move(image);
  }
  std::optional<hrt::image::Image> takeKept(uint32_t sheet) const {
    const std::lock_guard<std::mutex> lock(keptLock);
    if (keptSheet != sheet) return std::nullopt;
    keptSheet = hrt::kNoIndex;
    return std::exchange(keptImage, {});
  }

  const char* cstr(hrt::StringRef s) const {
    if (s.size == 0) return "";
    const auto it = arenaOffset.find((uint64_t{s.offset} << 32) | s.size);
    return it == arenaOffset.end() ? "" : arena.data() + it->second;
  }
  // A view into the model's string table (what ClipInstance returns) as a C string.
  const char* cstr(std::string_view v) const {
    const std::string_view table = project->strings;
    if (v.empty() || v.data() < table.data() || v.data() + v.size() > table.data() + table.size()) return "";
    return cstr(hrt::StringRef{static_cast<uint32_t>(v.data() - table.data()), static_cast<uint32_t>(v.size())});
  }
};

struct hrt_instance {
  explicit hrt_instance(hrt_project* p) : owner(p), clip(p->project) {}
  hrt_project* owner;
  hrt::ClipInstance clip;
  std::vector<hrt_event> events;                    // reused: no allocation once grown
  std::vector<hrt::Vec2> hull;
  std::vector<hrt_joint> joints;
  std::vector<hrt_bone> bones;
  std::vector<std::vector<hrt::Vec2>> polygons;
};

namespace {
thread_local char lastError[1024] = "";
}  // namespace

namespace hrt::capi {

hrt_status fail(hrt_status status, std::string_view message) noexcept {
  const size_t n = std::min(message.size(), sizeof lastError - 1);
  std::memcpy(lastError, message.data(), n);
  lastError[n] = '\0';
  return status;
}

hrt_status statusOf(ErrorCode code) noexcept {
  switch (code) {
    case ErrorCode::InvalidArgument: return HRT_ERROR_INVALID_ARGUMENT;
    case ErrorCode::NotFound: return HRT_ERROR_NOT_FOUND;
    case ErrorCode::State: return HRT_ERROR_STATE;
    case ErrorCode::Io: return HRT_ERROR_IO;
    case ErrorCode::Parse: return HRT_ERROR_PARSE;
    case ErrorCode::Inconsistent: return HRT_ERROR_INCONSISTENT;
    case ErrorCode::Corrupt: return HRT_ERROR_CORRUPT;
    case ErrorCode::Unsupported: return HRT_ERROR_UNSUPPORTED;
    case ErrorCode::Limit: return HRT_ERROR_LIMIT;
    case ErrorCode::OutOfMemory: return HRT_ERROR_OUT_OF_MEMORY;
    case ErrorCode::Internal: return HRT_ERROR_INTERNAL;
  }
  return HRT_ERROR_INTERNAL;
}

hrt_status fail(const Error& error) noexcept {
  const hrt_status status = statusOf(error.code);
  try {
    return fail(status, error.toString());
  } catch (...) {
    return fail(status, error.message);
  }
}

}  // namespace hrt::capi

namespace {

using hrt::capi::fail;
using hrt::capi::guarded;

bool isFinite(double v) { return std::isfinite(v); }

void addStrings(hrt_project& p) {
  const hrt::Project& m = *p.project;
  auto add = [&](hrt::StringRef s) {
    if (s.size == 0 || uint64_t{s.offset} + s.size > m.strings.size()) return;
    const uint64_t key = (uint64_t{s.offset} << 32) | s.size;
    if (p.arenaOffset.count(key)) return;
    p.arenaOffset.emplace(key, p.arena.size());
    p.arena.append(m.strings.substr(s.offset, s.size));
    p.arena.push_back('\0');
  };
  for (const hrt::Clip& c : m.clips) add(c.name);
  for (const hrt::Play& x : m.plays) add(x.name);
  for (const hrt::Sound& x : m.sounds) add(x.name), add(x.path);
  for (const hrt::Anchor& x : m.anchors) add(x.node), add(x.play);
  for (const hrt::Meta& x : m.metas) add(x.name), add(x.value), add(x.node), add(x.play);
  for (const hrt::Skin& x : m.skins) add(x.name);
  for (const hrt::Group& x : m.groups) add(x.name);
  for (const hrt::SkeletonNode& x : m.nodes) add(x.name);
  for (const hrt::SheetGroup& x : m.sheetGroups) add(x.name);
  for (const hrt::Sheet& x : m.sheets) add(x.resolution), add(x.filename);
}

void addPaths(hrt_project& p) {
  const hrt::Project& m = *p.project;
  for (hrt::Index s = 0; s < m.sounds.size(); ++s) p.soundPaths.emplace_back(hrt::soundFilePath(m, s));
  std::error_code ec;
  const bool folder = !m.origin.empty() && std::filesystem::is_directory(m.origin, ec);
  for (const hrt::Sheet& sheet : m.sheets) {
    const bool onDisk = folder && sheet.image.count == 0 && !sheet.packed && sheet.filename.size > 0;
    p.sheetPaths.push_back(onDisk ? (std::filesystem::path(m.origin) / std::string(m.str(sheet.filename))).string()
                                  : std::string());
  }
}

bool isExport(hrt::binary::InputKind kind) {
  return kind == hrt::binary::InputKind::Folder || kind == hrt::binary::InputKind::Archive;
}

hrt_status refuseExport(const std::string& name, hrt::binary::InputKind kind) {
  return fail(HRT_ERROR_UNSUPPORTED, name + ": " + hrt::binary::exportRefusal(kind, "hrt_import_open (<hrt/hrt_import.h>, libhrt_import)"));
}

const hrt::Clip* clipAt(const hrt_project* p, uint32_t clip) {
  return clip < p->project->clips.size() ? &p->project->clips[clip] : nullptr;
}

hrt_status toOptions(const hrt_play_options* in, hrt::PlayOptions& out) {
  out = hrt::PlayOptions{};
  if (!in) return HRT_OK;
  HRT_REQUIRE(in->mode >= HRT_PLAY_ONCE && in->mode <= HRT_PLAY_STATIC, "play options: unknown mode");
  HRT_REQUIRE(isFinite(in->first_frame) && isFinite(in->last_frame) && in->first_frame >= 0 && in->last_frame >= 0,
              "play options: frames must be finite and not negative");
  HRT_REQUIRE(isFinite(in->speed), "play options: speed must be finite");
  HRT_REQUIRE(isFinite(in->frame_rate) && in->frame_rate >= 0, "play options: frame rate must be finite and not negative");
  out.mode = static_cast<hrt::PlayMode>(in->mode);
  out.passes = in->passes;
  out.reverse = in->reverse != 0;
  out.firstFrame = in->first_frame;
  out.lastFrame = in->last_frame;
  out.speed = in->speed;
  out.frameRate = in->frame_rate;
  out.wholeFrames = in->whole_frames != 0;
  return HRT_OK;
}

// The clip named `name`: NOT_FOUND when absent.
hrt_status findClip(const hrt_project* p, const char* name, hrt::Index& out) {
  HRT_REQUIRE(name, "clip name is null");
  out = p->project->findClip(name);
  if (out == hrt::kNoIndex) return fail(HRT_ERROR_NOT_FOUND, std::string("no clip named '") + name + "'");
  return HRT_OK;
}

hrt_status requireClip(const hrt_instance* in) {
  if (in->clip.clip() == hrt::kNoIndex) return fail(HRT_ERROR_STATE, "the instance plays no clip yet");
  return HRT_OK;
}

void toBounds(const hrt::Bounds& b, hrt_bounds* out) {
  *out = hrt_bounds{b.x0, b.y0, b.x1, b.y1, b.empty() ? 1 : 0};
}

// play, queue and crossfade: the same checks, then one ClipInstance call.
template <class Start>
hrt_status startClip(hrt_instance* in, const char* clip, const hrt_play_options* options, Start start) {
  return guarded([&]() -> hrt_status {
    HRT_REQUIRE(in, "instance is null");
    hrt::Index index;
    if (hrt_status s = findClip(in->owner, clip, index)) return s;
    hrt::PlayOptions o;
    if (hrt_status s = toOptions(options, o)) return s;
    const hrt::Status started = start(std::string_view(clip), o);
    if (!started) return fail(started.error());
    return HRT_OK;
  });
}

}  // namespace

namespace hrt::capi {

hrt_status adopt(LoadedProject loaded, hrt_project** out, SheetImageSource sheetImage) {
  auto p = std::make_unique<hrt_project>();
  p->sheetImage = sheetImage;
  p->project = std::move(loaded.project);
  for (const Diagnostic& d : loaded.diagnostics) p->warnings.push_back(d.toString());
  addStrings(*p);
  addPaths(*p);
  *out = p.release();
  return HRT_OK;
}

const Project& modelOf(const hrt_project* project) { return *project->project; }

hrt_status requirePlaying(const hrt_instance* instance) { return requireClip(instance); }
ClipInstance& clipOf(hrt_instance* instance) { return instance->clip; }
std::vector<std::vector<Vec2>>& polygonsOf(hrt_instance* instance) { return instance->polygons; }
const std::vector<std::vector<Vec2>>& polygonsOf(const hrt_instance* instance) { return instance->polygons; }

}  // namespace hrt::capi

extern "C" {

// ---- status and errors ------------------------------------------------------------------------

const char* hrt_last_error(void) { return lastError; }

hrt_status hrt_clear_error(void) {
  lastError[0] = '\0';
  return HRT_OK;
}

const char* hrt_status_name(hrt_status status) {
  switch (status) {
    case HRT_OK: return "HRT_OK";
    case HRT_ERROR_INVALID_ARGUMENT: return "HRT_ERROR_INVALID_ARGUMENT";
    case HRT_ERROR_LOAD: return "HRT_ERROR_LOAD";
    case HRT_ERROR_NOT_FOUND: return "HRT_ERROR_NOT_FOUND";
    case HRT_ERROR_STATE: return "HRT_ERROR_STATE";
    case HRT_ERROR_BUFFER_TOO_SMALL: return "HRT_ERROR_BUFFER_TOO_SMALL";
    case HRT_ERROR_OUT_OF_MEMORY: return "HRT_ERROR_OUT_OF_MEMORY";
    case HRT_ERROR_INTERNAL: return "HRT_ERROR_INTERNAL";
    case HRT_ERROR_UNSUPPORTED: return "HRT_ERROR_UNSUPPORTED";
    case HRT_ERROR_IO: return "HRT_ERROR_IO";
    case HRT_ERROR_PARSE: return "HRT_ERROR_PARSE";
    case HRT_ERROR_INCONSISTENT: return "HRT_ERROR_INCONSISTENT";
    case HRT_ERROR_CORRUPT: return "HRT_ERROR_CORRUPT";
    case HRT_ERROR_LIMIT: return "HRT_ERROR_LIMIT";
    default: return "unknown status";
  }
}

hrt_status hrt_version(uint32_t* out) {
  HRT_REQUIRE(out, "out_version is null");
  *out = HRT_VERSION_MAJOR * 10000u + HRT_VERSION_MINOR * 100u + HRT_VERSION_PATCH;
  return HRT_OK;
}

// ---- projects ---------------------------------------------------------------------------------

hrt_status hrt_project_open(const char* path, hrt_project** out) { return hrt_project_open_with(path, nullptr, out); }

hrt_status hrt_project_open_with(const char* path, const hrt_open_options* options, hrt_project** out) {
  return guarded([&]() -> hrt_status {
    HRT_REQUIRE(out, "out_project is null");
    *out = nullptr;
    HRT_REQUIRE(path, "path is null");
    if (const hrt::binary::InputKind kind = hrt::binary::kindOfPath(path); isExport(kind)) return refuseExport(path, kind);
    return hrt::capi::adoptOrFail(hrt::openCompiledProject(path, hrt::capi::loadOptionsOf(options)), out);
  });
}

hrt_status hrt_project_open_memory(const void* data, size_t size, const char* name, const hrt_open_options* options,
                                   hrt_project** out) {
  return guarded([&]() -> hrt_status {
    if (hrt_status s = hrt::capi::checkMemory(data, size, out)) return s;
    const std::string file = hrt::capi::nameOr(name, "<memory>");
    const std::span<const std::byte> bytes(static_cast<const std::byte*>(data), size);
    if (const hrt::binary::InputKind kind = hrt::binary::kindOfBytes(bytes); isExport(kind)) return refuseExport(file, kind);
    return hrt::capi::adoptOrFail(hrt::openCompiledProject(bytes, file, hrt::capi::loadOptionsOf(options)), out);
  });
}

hrt_status hrt_project_open_reader(const hrt_reader* reader, const char* name, const hrt_open_options* options,
                                   hrt_project** out) {
  return guarded([&]() -> hrt_status {
    if (hrt_status s = hrt::capi::checkReader(reader, out)) return s;
    const std::string file = hrt::capi::nameOr(name, "<reader>");
    hrt::capi::CallbackReader bytes(*reader);
    if (const hrt::binary::InputKind kind = hrt::binary::kindOfReader(bytes); isExport(kind)) return refuseExport(file, kind);
    return hrt::capi::adoptOrFail(hrt::openCompiledProject(bytes, file, hrt::capi::loadOptionsOf(options)), out);
  });
}

hrt_status hrt_project_retain(hrt_project* p) {
  HRT_REQUIRE(p, "project is null");
  p->refs.fetch_add(1, std::memory_order_relaxed);
  return HRT_OK;
}

hrt_status hrt_project_release(hrt_project* p) {
  HRT_REQUIRE(p, "project is null");
  if (p->refs.fetch_sub(1, std::memory_order_acq_rel) == 1) delete p;
  return HRT_OK;
}

hrt_status hrt_project_warning_count(const hrt_project* p, uint32_t* out) {
  HRT_REQUIRE(p && out, "null argument");
  *out = static_cast<uint32_t>(p->warnings.size());
  return HRT_OK;
}

hrt_status hrt_project_warning(const hrt_project* p, uint32_t index, const char** out) {
  HRT_REQUIRE(p && out, "null argument");
  if (index >= p->warnings.size()) return fail(HRT_ERROR_NOT_FOUND, "warning index out of range");
  *out = p->warnings[index].c_str();
  return HRT_OK;
}

hrt_status hrt_project_clip_count(const hrt_project* p, uint32_t* out) {
  HRT_REQUIRE(p && out, "null argument");
  *out = static_cast<uint32_t>(p->project->clips.size());
  return HRT_OK;
}

hrt_status hrt_project_clip_info(const hrt_project* p, uint32_t clip, hrt_clip_info* out) {
  HRT_REQUIRE(p && out, "null argument");
  const hrt::Clip* c = clipAt(p, clip);
  if (!c) return fail(HRT_ERROR_NOT_FOUND, "clip index out of range");
  *out = hrt_clip_info{p->cstr(c->name),  c->kind == hrt::ClipKind::Props ? HRT_CLIP_PROPS : HRT_CLIP_STAGE,
                       c->length,         c->framerate,
                       c->plays.count,    c->anchors.count,
                       c->sounds.count,   c->metas.count,
                       c->groups.count,   c->skins.count};
  return HRT_OK;
}

hrt_status hrt_project_find_clip(const hrt_project* p, const char* name, uint32_t* out) {
  HRT_REQUIRE(p && out, "null argument");
  return guarded([&] { return findClip(p, name, *out); });
}

// One element `i` of a clip's range, or NOT_FOUND.
#define HRT_CLIP_ELEMENT(range, what)                                                        \
  const hrt::Clip* c = clipAt(p, clip);                                                      \
  if (!c) return fail(HRT_ERROR_NOT_FOUND, "clip index out of range");                       \
  if (i >= c->range.count) return fail(HRT_ERROR_NOT_FOUND, what " index out of range");     \
  const hrt::Index at = c->range.first + i

hrt_status hrt_project_prop_name(const hrt_project* p, uint32_t clip, uint32_t i, const char** out) {
  HRT_REQUIRE(p && out, "null argument");
  HRT_CLIP_ELEMENT(plays, "prop");
  *out = p->cstr(p->project->plays[at].name);
  return HRT_OK;
}

hrt_status hrt_project_anchor(const hrt_project* p, uint32_t clip, uint32_t i, hrt_anchor_info* out) {
  HRT_REQUIRE(p && out, "null argument");
  HRT_CLIP_ELEMENT(anchors, "anchor");
  const hrt::Anchor& a = p->project->anchors[at];
  *out = hrt_anchor_info{p->cstr(a.node), p->cstr(a.play)};
  return HRT_OK;
}

hrt_status hrt_project_sound(const hrt_project* p, uint32_t clip, uint32_t i, hrt_sound_info* out) {
  HRT_REQUIRE(p && out, "null argument");
  HRT_CLIP_ELEMENT(sounds, "sound");
  const hrt::Sound& s = p->project->sounds[at];
  const std::string& path = p->soundPaths[at];
  *out = hrt_sound_info{p->cstr(s.name), path.empty() ? nullptr : path.c_str(), s.time};
  return HRT_OK;
}

hrt_status hrt_project_meta(const hrt_project* p, uint32_t clip, uint32_t i, hrt_meta_info* out) {
  HRT_REQUIRE(p && out, "null argument");
  HRT_CLIP_ELEMENT(metas, "meta");
  const hrt::Meta& m = p->project->metas[at];
  *out = hrt_meta_info{p->cstr(m.name), p->cstr(m.value), p->cstr(m.node), p->cstr(m.play)};
  return HRT_OK;
}

hrt_status hrt_project_skin_group(const hrt_project* p, uint32_t clip, uint32_t i, const char** out) {
  HRT_REQUIRE(p && out, "null argument");
  HRT_CLIP_ELEMENT(groups, "skin group");
  *out = p->cstr(p->project->groups[at].name);
  return HRT_OK;
}

hrt_status hrt_project_skin(const hrt_project* p, uint32_t clip, uint32_t i, const char** out) {
  HRT_REQUIRE(p && out, "null argument");
  HRT_CLIP_ELEMENT(skins, "skin");
  *out = p->cstr(p->project->skins[at].name);
  return HRT_OK;
}

// ---- textures ---------------------------------------------------------------------------------

hrt_status hrt_project_sheet_count(const hrt_project* p, uint32_t* out) {
  HRT_REQUIRE(p && out, "null argument");
  *out = static_cast<uint32_t>(p->project->sheets.size());
  return HRT_OK;
}

hrt_status hrt_project_sheet_info(const hrt_project* p, uint32_t sheet, hrt_sheet_info* out) {
  HRT_REQUIRE(p && out, "null argument");
  const hrt::Project& m = *p->project;
  if (sheet >= m.sheets.size()) return fail(HRT_ERROR_NOT_FOUND, "sheet index out of range");
  const hrt::Sheet& s = m.sheets[sheet];
  // The group a sheet belongs to names it.
  const char* name = "";
  for (const hrt::SheetGroup& g : m.sheetGroups) {
    if (sheet >= g.sheets.first && sheet < g.sheets.end()) name = p->cstr(g.name);
  }
  const std::string& path = p->sheetPaths[sheet];
  *out = hrt_sheet_info{name,
                        p->cstr(s.resolution),
                        path.empty() ? nullptr : path.c_str(),
                        s.image.count ? m.imageBytes.data() + s.image.first : nullptr,
                        s.image.count,
                        s.width,
                        s.height};
  return HRT_OK;
}

hrt_status hrt_project_sheet_pixels(const hrt_project* p, uint32_t sheet, uint8_t* rgba, size_t capacity,
                                    int32_t* outWidth, int32_t* outHeight) {
  return guarded([&]() -> hrt_status {
    HRT_REQUIRE(p && outWidth && outHeight, "null argument");
    if (sheet >= p->project->sheets.size()) return fail(HRT_ERROR_NOT_FOUND, "sheet index out of range");
    std::optional<hrt::image::Image> kept = p->takeKept(sheet);
    hrt::Result<hrt::image::Image> pixels =
        kept ? std::move(*kept)
        : p->sheetImage ? p->sheetImage(*p->project, sheet)
                        : hrt::render::sheetImage(*p->project, sheet, hrt::LoadLimits{});
    if (!pixels) return fail(pixels.error());
    *outWidth = pixels->width;
    *outHeight = pixels->height;
    if (!rgba || capacity < pixels->rgba.size()) {
      p->keep(sheet, std::move(*pixels));
      return fail(HRT_ERROR_BUFFER_TOO_SMALL, "the buffer is smaller than width * height * 4 bytes");
    }
    std::memcpy(rgba, pixels->rgba.data(), pixels->rgba.size());
    return HRT_OK;
  });
}

hrt_status hrt_project_clip_bounds(const hrt_project* p, uint32_t clip, const char* resolution, hrt_bounds* out) {
  return guarded([&]() -> hrt_status {
    HRT_REQUIRE(p && out, "null argument");
    const hrt::Clip* c = clipAt(p, clip);
    if (!c) return fail(HRT_ERROR_NOT_FOUND, "clip index out of range");
    HRT_REQUIRE(c->kind == hrt::ClipKind::Stage, "clip bounds are for stage clips");
    if (resolution && !p->project->hasResolution(resolution)) {
      return fail(hrt::unknownResolution(*p->project, resolution));
    }
    toBounds(hrt::clipBounds(*p->project, clip, resolution ? resolution : ""), out);
    return HRT_OK;
  });
}

// ---- instances --------------------------------------------------------------------------------

hrt_status hrt_instance_create(hrt_project* p, hrt_instance** out) {
  return guarded([&]() -> hrt_status {
    HRT_REQUIRE(out, "out_instance is null");
    *out = nullptr;
    HRT_REQUIRE(p, "project is null");
    *out = new hrt_instance(p);
    hrt_project_retain(p);
    return HRT_OK;
  });
}

hrt_status hrt_instance_destroy(hrt_instance* in) {
  HRT_REQUIRE(in, "instance is null");
  hrt_project* owner = in->owner;
  delete in;   // before the project it points into
  return hrt_project_release(owner);
}

hrt_status hrt_instance_project(const hrt_instance* in, hrt_project** out) {
  HRT_REQUIRE(in && out, "null argument");
  *out = in->owner;
  return HRT_OK;
}

hrt_status hrt_play_options_default(hrt_play_options* out) {
  HRT_REQUIRE(out, "out_options is null");
  const hrt::PlayOptions d;
  *out = hrt_play_options{static_cast<int32_t>(d.mode), d.passes, d.reverse, d.firstFrame, d.lastFrame,
                          d.speed, d.frameRate, d.wholeFrames};
  return HRT_OK;
}

hrt_status hrt_instance_prepare(hrt_instance* in, const char* clip) {
  return guarded([&]() -> hrt_status {
    HRT_REQUIRE(in, "instance is null");
    hrt::Index index;
    if (hrt_status s = findClip(in->owner, clip, index)) return s;
    const hrt::Status prepared = in->clip.prepare(clip);
    if (!prepared) return fail(prepared.error());
    return HRT_OK;
  });
}

hrt_status hrt_instance_play(hrt_instance* in, const char* clip, const hrt_play_options* options) {
  return startClip(in, clip, options, [&](std::string_view c, const hrt::PlayOptions& o) { return in->clip.play(c, o); });
}

hrt_status hrt_instance_queue(hrt_instance* in, const char* clip, const hrt_play_options* options) {
  return startClip(in, clip, options, [&](std::string_view c, const hrt::PlayOptions& o) { return in->clip.queue(c, o); });
}

hrt_status hrt_instance_clear_queue(hrt_instance* in) {
  HRT_REQUIRE(in, "instance is null");
  in->clip.clearQueue();
  return HRT_OK;
}

hrt_status hrt_instance_crossfade(hrt_instance* in, const char* clip, double seconds, const hrt_play_options* options) {
  HRT_REQUIRE(isFinite(seconds) && seconds >= 0, "crossfade seconds must be finite and not negative");
  return startClip(in, clip, options,
                   [&](std::string_view c, const hrt::PlayOptions& o) { return in->clip.crossfade(c, seconds, o); });
}

hrt_status hrt_instance_seek(hrt_instance* in, double frame) {
  return guarded([&]() -> hrt_status {
    HRT_REQUIRE(in, "instance is null");
    HRT_REQUIRE(isFinite(frame), "frame must be finite");
    if (hrt_status s = requireClip(in)) return s;
    in->clip.seek(frame);
    return HRT_OK;
  });
}

hrt_status hrt_instance_set_speed(hrt_instance* in, double speed) {
  return guarded([&]() -> hrt_status {
    HRT_REQUIRE(in, "instance is null");
    HRT_REQUIRE(isFinite(speed), "speed must be finite");
    in->clip.setSpeed(speed);
    return HRT_OK;
  });
}

hrt_status hrt_instance_set_paused(hrt_instance* in, int32_t paused) {
  HRT_REQUIRE(in, "instance is null");
  in->clip.setPaused(paused != 0);
  return HRT_OK;
}

hrt_status hrt_instance_set_default_frame_rate(hrt_instance* in, double fps) {
  HRT_REQUIRE(in, "instance is null");
  HRT_REQUIRE(isFinite(fps) && fps > 0, "frame rate must be positive and finite");
  in->clip.setDefaultFrameRate(fps);
  return HRT_OK;
}

hrt_status hrt_instance_add_marker(hrt_instance* in, const char* clip, double frame, uint32_t id) {
  return guarded([&]() -> hrt_status {
    HRT_REQUIRE(in, "instance is null");
    HRT_REQUIRE(isFinite(frame), "frame must be finite");
    hrt::Index index;
    if (hrt_status s = findClip(in->owner, clip, index)) return s;
    in->clip.addMarker(index, frame, id);
    return HRT_OK;
  });
}

hrt_status hrt_instance_clear_markers(hrt_instance* in) {
  HRT_REQUIRE(in, "instance is null");
  in->clip.clearMarkers();
  return HRT_OK;
}

hrt_status hrt_instance_update(hrt_instance* in, double seconds, const hrt_event** outEvents, size_t* outCount) {
  return guarded([&]() -> hrt_status {
    HRT_REQUIRE(in && outEvents && outCount, "null argument");
    *outEvents = nullptr;
    *outCount = 0;
    HRT_REQUIRE(isFinite(seconds) && seconds >= 0, "seconds must be finite and not negative");
    const hrt_project& p = *in->owner;
    const std::span<const hrt::PlaybackEvent> events = in->clip.update(seconds);
    in->events.clear();   // keeps its capacity
    for (const hrt::PlaybackEvent& e : events) {
      hrt_event c{};
      c.type = static_cast<int32_t>(e.type);
      c.clip = e.clip;
      c.clip_name = e.clip < p.project->clips.size() ? p.cstr(p.project->clips[e.clip].name) : "";
      c.frame = e.frame;
      c.seconds_ago = e.secondsAgo;
      c.prop = e.prop;
      c.marker = e.marker;
      if (e.sound < p.project->sounds.size()) {
        c.sound_name = p.cstr(p.project->sounds[e.sound].name);
        c.sound_path = p.soundPaths[e.sound].empty() ? nullptr : p.soundPaths[e.sound].c_str();
        c.sound_offset = e.soundOffset;
      }
      in->events.push_back(c);
    }
    *outEvents = in->events.empty() ? nullptr : in->events.data();
    *outCount = in->events.size();
    return HRT_OK;
  });
}

hrt_status hrt_instance_clip(const hrt_instance* in, uint32_t* out) {
  HRT_REQUIRE(in && out, "null argument");
  *out = in->clip.clip();
  return HRT_OK;
}

hrt_status hrt_instance_frame(const hrt_instance* in, double* out) {
  HRT_REQUIRE(in && out, "null argument");
  *out = in->clip.frame();
  return HRT_OK;
}

hrt_status hrt_instance_frame_rate(const hrt_instance* in, double* out) {
  HRT_REQUIRE(in && out, "null argument");
  *out = in->clip.frameRate();
  return HRT_OK;
}

hrt_status hrt_instance_playing(const hrt_instance* in, int32_t* out) {
  HRT_REQUIRE(in && out, "null argument");
  *out = in->clip.playing() ? 1 : 0;
  return HRT_OK;
}

hrt_status hrt_instance_paused(const hrt_instance* in, int32_t* out) {
  HRT_REQUIRE(in && out, "null argument");
  *out = in->clip.paused() ? 1 : 0;
  return HRT_OK;
}

hrt_status hrt_instance_crossfading(const hrt_instance* in, int32_t* out) {
  HRT_REQUIRE(in && out, "null argument");
  *out = in->clip.crossfading() ? 1 : 0;
  return HRT_OK;
}

// ---- looks ------------------------------------------------------------------------------------

hrt_status hrt_instance_set_resolution(hrt_instance* in, const char* resolution) {
  return guarded([&]() -> hrt_status {
    HRT_REQUIRE(in && resolution, "null argument");
    const hrt::Status s = in->clip.setResolution(resolution);
    if (!s) return fail(s.error());
    return HRT_OK;
  });
}

hrt_status hrt_instance_set_skin(hrt_instance* in, const char* group, const char* skin) {
  return guarded([&]() -> hrt_status {
    HRT_REQUIRE(in && group && skin, "null argument");
    const hrt::Status s = in->clip.setSkin(group, skin);
    if (!s) return fail(s.error());
    return HRT_OK;
  });
}

hrt_status hrt_draw_settings_default(hrt_draw_settings* out) {
  HRT_REQUIRE(out, "out_settings is null");
  const hrt::DrawSettings d;
  *out = hrt_draw_settings{d.step, {d.tint.r, d.tint.g, d.tint.b, d.tint.a}};
  return HRT_OK;
}

hrt_status hrt_instance_set_draw_settings(hrt_instance* in, const hrt_draw_settings* settings) {
  return guarded([&]() -> hrt_status {
    HRT_REQUIRE(in && settings, "null argument");
    HRT_REQUIRE(settings->mesh_step >= 1 && settings->mesh_step <= 1000, "mesh_step must be within 1 … 1000");
    for (float t : settings->tint) HRT_REQUIRE(std::isfinite(t) && t >= 0, "tint must be finite and not negative");
    hrt::DrawSettings d;
    d.step = settings->mesh_step;
    d.tint = {settings->tint[0], settings->tint[1], settings->tint[2], settings->tint[3]};
    in->clip.setDrawSettings(d);
    return HRT_OK;
  });
}

// ---- draw data --------------------------------------------------------------------------------

hrt_status hrt_instance_draw_data(hrt_instance* in, hrt_draw_data* out) {
  return guarded([&]() -> hrt_status {
    HRT_REQUIRE(in && out, "null argument");
    *out = hrt_draw_data{};
    if (hrt_status s = requireClip(in)) return s;
    const hrt::DrawData& d = in->clip.drawData();
    // Layout-identical structs (static_asserts above): the buffers are handed out in place.
    out->positions = reinterpret_cast<const hrt_vertex_position*>(d.positions.data());
    out->matte_coords = reinterpret_cast<const hrt_matte_coord*>(d.matteCoords.data());
    out->vertex_count = static_cast<uint32_t>(d.positions.size());
    out->masked_first = d.maskedVertices.first;
    out->masked_end = d.maskedVertices.end;
    out->colors = reinterpret_cast<const hrt_vertex_color*>(d.colors.data());
    out->color_version = d.colorVersion;
    out->uvs = reinterpret_cast<const hrt_vertex_uv*>(d.uvs.data());
    out->indices = d.indices.data();
    out->index_count = static_cast<uint32_t>(d.indices.size());
    out->batches = reinterpret_cast<const hrt_batch*>(d.batches.data());
    out->batch_count = static_cast<uint32_t>(d.batches.size());
    out->static_version = d.staticVersion;
    return HRT_OK;
  });
}

// ---- anchors, locators, metadata --------------------------------------------------------------

hrt_status hrt_instance_locator(const hrt_instance* in, const char* node, hrt_locator* out) {
  return guarded([&]() -> hrt_status {
    HRT_REQUIRE(in && node && out, "null argument");
    if (hrt_status s = requireClip(in)) return s;
    const hrt::Locator l = in->clip.locator(node);
    if (!l.valid) return fail(HRT_ERROR_NOT_FOUND, std::string("no node named '") + node + "' in the current clip");
    *out = hrt_locator{l.x, l.y, l.z, l.rotationDegrees, l.scaleX, l.scaleY};
    return HRT_OK;
  });
}

hrt_status hrt_instance_anchor_count(const hrt_instance* in, uint32_t* out) {
  HRT_REQUIRE(in && out, "null argument");
  if (hrt_status s = requireClip(in)) return s;
  *out = static_cast<uint32_t>(in->clip.anchors().size());
  return HRT_OK;
}

hrt_status hrt_instance_anchor(const hrt_instance* in, uint32_t anchor, hrt_anchor_info* out) {
  HRT_REQUIRE(in && out, "null argument");
  if (hrt_status s = requireClip(in)) return s;
  const std::span<const hrt::Anchor> anchors = in->clip.anchors();
  if (anchor >= anchors.size()) return fail(HRT_ERROR_NOT_FOUND, "anchor index out of range");
  *out = hrt_anchor_info{in->owner->cstr(anchors[anchor].node), in->owner->cstr(anchors[anchor].play)};
  return HRT_OK;
}

hrt_status hrt_instance_meta_value(const hrt_instance* in, const char* name, const char* node, const char** out) {
  return guarded([&]() -> hrt_status {
    HRT_REQUIRE(in && name && out, "null argument");
    if (hrt_status s = requireClip(in)) return s;
    *out = in->owner->cstr(in->clip.metaValue(name, node ? std::string_view(node) : std::string_view()));
    return HRT_OK;
  });
}

// ---- props ------------------------------------------------------------------------------------

hrt_status hrt_instance_attach_prop(hrt_instance* in, const char* propsClip, const char* prop, const char* anchorNode,
                                    const char* parentPlay, uint32_t* out) {
  return guarded([&]() -> hrt_status {
    HRT_REQUIRE(in && prop && anchorNode && out, "null argument");
    *out = HRT_NO_INDEX;
    hrt::Index clip;
    if (hrt_status s = findClip(in->owner, propsClip, clip)) return s;
    if (in->owner->project->clips[clip].kind != hrt::ClipKind::Props) {
      return fail(HRT_ERROR_INVALID_ARGUMENT, std::string("'") + propsClip + "' is not a props clip");
    }
    const hrt::Result<hrt::PropId> id =
        in->clip.attachProp(propsClip, prop, anchorNode, parentPlay ? std::string_view(parentPlay) : std::string_view());
    if (!id) return fail(id.error());
    *out = *id;
    return HRT_OK;
  });
}

hrt_status hrt_instance_play_prop(hrt_instance* in, uint32_t prop, const hrt_play_options* options) {
  return guarded([&]() -> hrt_status {
    HRT_REQUIRE(in, "instance is null");
    hrt::PlayOptions o;
    if (hrt_status s = toOptions(options, o)) return s;
    const hrt::Status s = in->clip.playProp(prop, o);
    if (!s) return fail(s.error());
    return HRT_OK;
  });
}

hrt_status hrt_instance_detach_prop(hrt_instance* in, uint32_t prop) {
  return guarded([&]() -> hrt_status {
    HRT_REQUIRE(in, "instance is null");
    const hrt::Status s = in->clip.detachProp(prop);
    if (!s) return fail(s.error());
    return HRT_OK;
  });
}

hrt_status hrt_instance_prop_shown(const hrt_instance* in, uint32_t prop, int32_t* out) {
  HRT_REQUIRE(in && out, "null argument");
  *out = in->clip.propPose(prop) ? 1 : 0;
  return HRT_OK;
}

// ---- queries ----------------------------------------------------------------------------------

hrt_status hrt_instance_bounds(hrt_instance* in, hrt_bounds* out) {
  return guarded([&]() -> hrt_status {
    HRT_REQUIRE(in && out, "null argument");
    if (hrt_status s = requireClip(in)) return s;
    toBounds(in->clip.bounds(), out);
    return HRT_OK;
  });
}

hrt_status hrt_instance_convex_hull(hrt_instance* in, const hrt_point** outPoints, size_t* outCount) {
  return guarded([&]() -> hrt_status {
    HRT_REQUIRE(in && outPoints && outCount, "null argument");
    *outPoints = nullptr;
    *outCount = 0;
    if (hrt_status s = requireClip(in)) return s;
    in->clip.convexHull(in->hull);
    *outPoints = reinterpret_cast<const hrt_point*>(in->hull.data());
    *outCount = in->hull.size();
    return HRT_OK;
  });
}

hrt_status hrt_instance_skeleton(hrt_instance* in, const hrt_joint** outJoints, size_t* outCount) {
  return guarded([&]() -> hrt_status {
    HRT_REQUIRE(in && outJoints && outCount, "null argument");
    *outJoints = nullptr;
    *outCount = 0;
    if (hrt_status s = requireClip(in)) return s;
    const hrt::ClipPose& pose = in->clip.pose();
    const hrt::Project& m = pose.project();
    in->joints.resize(pose.nodes().size());
    for (size_t k = 0; k < in->joints.size(); ++k) {
      const hrt::Index poseIndex = static_cast<hrt::Index>(k);
      const hrt::Index node = pose.skeletonNodeOf(poseIndex);
      const hrt::SkeletonNode& n = m.nodes[node];
      // Parents are skeleton nodes of the same play, whose nodes sit together in skeleton order.
      const hrt::Index parent = n.parent == hrt::kNoIndex ? hrt::kNoIndex : poseIndex - (node - n.parent);
      const hrt::Locator pivot = pose.locatorOf(poseIndex);
      in->joints[k] = hrt_joint{pivot.x, pivot.y, in->owner->cstr(n.name), parent, n.inMatte ? 1 : 0};
    }
    *outJoints = in->joints.data();
    *outCount = in->joints.size();
    return HRT_OK;
  });
}

hrt_status hrt_instance_bones(hrt_instance* in, const hrt_bone** outBones, size_t* outCount) {
  return guarded([&]() -> hrt_status {
    HRT_REQUIRE(in && outBones && outCount, "null argument");
    *outBones = nullptr;
    *outCount = 0;
    if (hrt_status s = requireClip(in)) return s;
    const hrt::ClipPose& pose = in->clip.pose();
    const hrt::Project& m = pose.project();
    const std::span<const hrt::BonePose> bones = pose.bones();
    in->bones.resize(bones.size());
    for (size_t k = 0; k < bones.size(); ++k) {
      const hrt::BonePose& b = bones[k];
      const hrt::Index skeleton = m.bindings[m.plays[m.clips[pose.clip()].plays.first + b.play].binding].skeleton;
      const hrt::Index joint = pose.playNodeOffset(b.play) + (b.node - m.skeletons[skeleton].nodes.first);
      in->bones[k] = hrt_bone{{b.restStart.tx, b.restStart.ty}, {b.restEnd.tx, b.restEnd.ty},
                              {b.deformStart.tx, b.deformStart.ty}, {b.deformEnd.tx, b.deformEnd.ty},
                              joint, b.parentBone};
    }
    *outBones = in->bones.data();
    *outCount = in->bones.size();
    return HRT_OK;
  });
}

hrt_status hrt_instance_node_at(hrt_instance* in, double x, double y, hrt_node_hit* out) {
  return guarded([&]() -> hrt_status {
    HRT_REQUIRE(in && out, "null argument");
    HRT_REQUIRE(isFinite(x) && isFinite(y), "the point must be finite");
    *out = hrt_node_hit{nullptr, HRT_NO_INDEX, HRT_NO_INDEX, HRT_NO_INDEX};
    if (hrt_status s = requireClip(in)) return s;
    hrt::DrawingHit hit;
    if (!in->clip.drawingAt(x, y, hit)) return HRT_OK;
    const hrt::Project& m = *in->owner->project;
    out->node_name = hit.node < m.nodes.size() ? in->owner->cstr(m.nodes[hit.node].name) : "";
    out->node = hit.node;
    out->pose_index = hit.poseIndex;
    out->prop = hit.prop;
    return HRT_OK;
  });
}

}  // extern "C"
