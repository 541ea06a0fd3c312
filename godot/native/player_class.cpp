// HrtPlayer: one playing character (an hrt_instance) over an HrtProject. Coordinates it hands out
// are the engine's: x right, y down, rotation clockwise (hrt's world is y up, counter-clockwise).
#include <algorithm>
#include <cmath>
#include <vector>
#include <new>
#include <string>

#include "classes.hpp"
#include "canvas_calls.hpp"
#include "draw_segments.hpp"

namespace hrtgd {
namespace {

constexpr const char* kClass = "HrtPlayer";

// One batch's arrays for the VisualServer, kept from frame to frame (the engine copies them).
// The versions are hrt_draw_data's static_version and color_version its indices and UVs, and its
// colours, were last written for (0: never).
struct BatchArrays {
  godot_pool_int_array indices;
  godot_pool_vector2_array points, uvs;
  godot_pool_color_array colors;
  uint64_t staticVersion = 0, colorVersion = 0;
};

// What a matte material was last given, so its constant parameters are set only on change.
struct MatteState {
  int mask = -1;
  uint32_t sheet = HRT_NO_INDEX;
  float rect[4] = {0, 0, 0, 0};
  int64_t texture = -1;
};

struct PlayerData {
  static constexpr uint32_t kTag = 0x48725079;   // "HrPy"; ProjectData has another
  uint32_t tag = kTag;
  hrt_instance* instance = nullptr;
  Segments segments;                // reused by draw() and render()
  std::vector<BatchArrays> arrays;  // render()'s, one per batch slot
  std::vector<MatteState> mattes;   // render()'s, one per matte material
  std::vector<uint32_t> missing;    // render()'s: sheets without a texture yet
};

PlayerData* self(void* user) { return static_cast<PlayerData*>(user); }

void* create(godot_object*, void*) { return new (std::nothrow) PlayerData; }
void destroy(godot_object*, void*, void* user) {
  PlayerData* p = self(user);
  if (!p) return;
  if (p->instance) hrt_instance_destroy(p->instance);
  for (BatchArrays& a : p->arrays) {
    api->godot_pool_int_array_destroy(&a.indices);
    api->godot_pool_vector2_array_destroy(&a.points);
    api->godot_pool_vector2_array_destroy(&a.uvs);
    api->godot_pool_color_array_destroy(&a.colors);
  }
  delete p;
}

// Vector2 is two floats and Color four (Godot 3's real_t is float; static_asserts in
// godot_api.hpp): the arrays are written directly, not through an API call per value.

// The static part of segment `s` of `data`: sizes all four arrays to it, writes the indices
// (rebased to the segment's first vertex) and the UVs.
void writeStatic(const hrt_draw_data& data, const Segment& s, BatchArrays& a) {
  api->godot_pool_int_array_resize(&a.indices, static_cast<godot_int>(s.indexCount));
  api->godot_pool_vector2_array_resize(&a.points, static_cast<godot_int>(s.vertexCount));
  api->godot_pool_vector2_array_resize(&a.uvs, static_cast<godot_int>(s.vertexCount));
  api->godot_pool_color_array_resize(&a.colors, static_cast<godot_int>(s.vertexCount));
  godot_pool_int_array_write_access* wi = api->godot_pool_int_array_write(&a.indices);
  godot_int* ip = api->godot_pool_int_array_write_access_ptr(wi);
  const uint32_t* idx = data.indices + s.firstIndex;
  for (uint32_t i = 0; i < s.indexCount; ++i) ip[i] = static_cast<godot_int>(idx[i] - s.firstVertex);
  api->godot_pool_int_array_write_access_destroy(wi);
  godot_pool_vector2_array_write_access* wu = api->godot_pool_vector2_array_write(&a.uvs);
  auto* up = reinterpret_cast<float*>(api->godot_pool_vector2_array_write_access_ptr(wu));
  const hrt_vertex_uv* us = data.uvs + s.firstVertex;
  for (uint32_t i = 0; i < s.vertexCount; ++i) {
    up[2 * i] = us[i].u;
    up[2 * i + 1] = us[i].v;
  }
  api->godot_pool_vector2_array_write_access_destroy(wu);
}

// The colours of segment `s`, as floats (premultiplied, as hrt gives them), into `colors`, already
// sized by writeStatic.
void writeColors(const hrt_draw_data& data, const Segment& s, BatchArrays& a) {
  godot_pool_color_array_write_access* wc = api->godot_pool_color_array_write(&a.colors);
  auto* cp = reinterpret_cast<float*>(api->godot_pool_color_array_write_access_ptr(wc));
  const hrt_vertex_color* cs = data.colors + s.firstVertex;
  for (uint32_t i = 0; i < s.vertexCount; ++i) {
    cp[4 * i] = cs[i].r / 255.0f;
    cp[4 * i + 1] = cs[i].g / 255.0f;
    cp[4 * i + 2] = cs[i].b / 255.0f;
    cp[4 * i + 3] = cs[i].a / 255.0f;
  }
  api->godot_pool_color_array_write_access_destroy(wc);
}

// The dynamic part of segment `s` (every frame): positions in engine coordinates (x, −y) into
// `points`, already sized by writeStatic.
void writePoints(const hrt_draw_data& data, const Segment& s, BatchArrays& a) {
  godot_pool_vector2_array_write_access* wp = api->godot_pool_vector2_array_write(&a.points);
  auto* pp = reinterpret_cast<float*>(api->godot_pool_vector2_array_write_access_ptr(wp));
  const hrt_vertex_position* ps = data.positions + s.firstVertex;
  for (uint32_t i = 0; i < s.vertexCount; ++i) {
    pp[2 * i] = ps[i].x;
    pp[2 * i + 1] = -ps[i].y;
  }
  api->godot_pool_vector2_array_write_access_destroy(wp);
}

// Brings `a` up to date with segment `s` of `data`: the static part when static_version differs
// from the one `a` was written for (the segments were rebuilt, or this slot was skipped since: its
// texture was missing), the colours when color_version does (or the static part was rewritten),
// the points always. A version of 0 (draw data never built) always rewrites.
void writeSegment(const hrt_draw_data& data, const Segment& s, BatchArrays& a) {
  const bool newStatic = data.static_version == 0 || a.staticVersion != data.static_version;
  if (newStatic) {
    writeStatic(data, s, a);
    a.staticVersion = data.static_version;
  }
  if (newStatic || data.color_version == 0 || a.colorVersion != data.color_version) {
    writeColors(data, s, a);
    a.colorVersion = data.color_version;
  }
  writePoints(data, s, a);
}

void newArrays(BatchArrays& a) {
  api->godot_pool_int_array_new(&a.indices);
  api->godot_pool_vector2_array_new(&a.points);
  api->godot_pool_vector2_array_new(&a.uvs);
  api->godot_pool_color_array_new(&a.colors);
}

godot_variant ok() { return Var("").release(); }
godot_variant err(const char* what) { return Var(std::string(what)).release(); }
godot_variant status(hrt_status st) { return st == HRT_OK ? ok() : err(hrt_last_error()); }
const char* kNoSetup = "HrtPlayer: no project (call setup first)";

std::string arg(int argc, godot_variant** argv, int i) { return i < argc ? toUtf8(argv[i]) : std::string(); }
double num(int argc, godot_variant** argv, int i, double fallback) {
  return i < argc ? toNumber(argv[i], fallback) : fallback;
}

// Play options from a Dictionary {mode, passes, reverse, first_frame, last_frame, speed,
// frame_rate, whole_frames}; absent keys keep hrt's defaults. Integers that do not fit (NaN, ±inf,
// negative passes) are refused here; the C API checks the rest (NaN frames, speeds …).
bool options(const godot_variant* dict, hrt_play_options* o, std::string* error) {
  hrt_play_options_default(o);
  const double mode = dictNumber(dict, "mode", o->mode);
  const double passes = dictNumber(dict, "passes", o->passes);
  if (!(mode >= 0 && mode <= 3 && mode == static_cast<int32_t>(mode))) {
    *error = "play options: mode must be 0 (once), 1 (loop), 2 (ping-pong) or 3 (static)";
    return false;
  }
  if (!(passes >= 0 && passes <= 4294967295.0)) {
    *error = "play options: passes must be 0 (forever) … 4294967295";
    return false;
  }
  o->mode = static_cast<int32_t>(mode);
  o->passes = static_cast<uint32_t>(passes);
  o->reverse = dictNumber(dict, "reverse", 0) != 0;
  o->first_frame = dictNumber(dict, "first_frame", o->first_frame);
  o->last_frame = dictNumber(dict, "last_frame", o->last_frame);
  o->speed = dictNumber(dict, "speed", o->speed);
  o->frame_rate = dictNumber(dict, "frame_rate", o->frame_rate);
  o->whole_frames = dictNumber(dict, "whole_frames", 0) != 0;
  return true;
}

// Reads the options argument `i` into `o`, or returns from the method with the error.
#define READ_OPTIONS(o, i)                                           \
  hrt_play_options o;                                                \
  if (std::string e; !options(argc > (i) ? argv[(i)] : nullptr, &o, &e)) \
  return Var(e).release()

// setup(project: HrtProject) -> String
godot_variant setup(godot_object*, void*, void* user, int argc, godot_variant** argv) {
  PlayerData* p = self(user);
  hrt_project* project = argc > 0 ? projectOf(argv[0]) : nullptr;
  if (!project) return err("HrtPlayer.setup: the argument is not an open HrtProject");
  hrt_instance* instance = nullptr;
  if (hrt_instance_create(project, &instance) != HRT_OK) return err(hrt_last_error());
  if (p->instance) hrt_instance_destroy(p->instance);
  p->instance = instance;
  return ok();
}

#define NEED_INSTANCE(p) \
  if (!(p)->instance) return err(kNoSetup)

godot_variant play(godot_object*, void*, void* user, int argc, godot_variant** argv) {
  PlayerData* p = self(user);
  NEED_INSTANCE(p);
  READ_OPTIONS(o, 1);
  return status(hrt_instance_play(p->instance, arg(argc, argv, 0).c_str(), &o));
}

godot_variant queue(godot_object*, void*, void* user, int argc, godot_variant** argv) {
  PlayerData* p = self(user);
  NEED_INSTANCE(p);
  READ_OPTIONS(o, 1);
  return status(hrt_instance_queue(p->instance, arg(argc, argv, 0).c_str(), &o));
}

godot_variant clearQueue(godot_object*, void*, void* user, int, godot_variant**) {
  PlayerData* p = self(user);
  NEED_INSTANCE(p);
  return status(hrt_instance_clear_queue(p->instance));
}

// crossfade(clip, seconds, options)
godot_variant crossfade(godot_object*, void*, void* user, int argc, godot_variant** argv) {
  PlayerData* p = self(user);
  NEED_INSTANCE(p);
  READ_OPTIONS(o, 2);
  return status(hrt_instance_crossfade(p->instance, arg(argc, argv, 0).c_str(), num(argc, argv, 1, NAN), &o));
}

godot_variant seek(godot_object*, void*, void* user, int argc, godot_variant** argv) {
  PlayerData* p = self(user);
  NEED_INSTANCE(p);
  return status(hrt_instance_seek(p->instance, num(argc, argv, 0, NAN)));
}

godot_variant setSpeed(godot_object*, void*, void* user, int argc, godot_variant** argv) {
  PlayerData* p = self(user);
  NEED_INSTANCE(p);
  return status(hrt_instance_set_speed(p->instance, num(argc, argv, 0, NAN)));
}

godot_variant setPaused(godot_object*, void*, void* user, int argc, godot_variant** argv) {
  PlayerData* p = self(user);
  NEED_INSTANCE(p);
  return status(hrt_instance_set_paused(p->instance, num(argc, argv, 0, 0) != 0));
}

godot_variant setDefaultFrameRate(godot_object*, void*, void* user, int argc, godot_variant** argv) {
  PlayerData* p = self(user);
  NEED_INSTANCE(p);
  return status(hrt_instance_set_default_frame_rate(p->instance, num(argc, argv, 0, NAN)));
}

// add_marker(clip, frame, id)
godot_variant addMarker(godot_object*, void*, void* user, int argc, godot_variant** argv) {
  PlayerData* p = self(user);
  NEED_INSTANCE(p);
  const double id = num(argc, argv, 2, -1);
  if (!(id >= 0 && id < 4294967295.0)) return err("HrtPlayer.add_marker: the id must be 0 … 4294967294");
  return status(hrt_instance_add_marker(p->instance, arg(argc, argv, 0).c_str(), num(argc, argv, 1, NAN),
                                        static_cast<uint32_t>(id)));
}

godot_variant clearMarkers(godot_object*, void*, void* user, int, godot_variant**) {
  PlayerData* p = self(user);
  NEED_INSTANCE(p);
  return status(hrt_instance_clear_markers(p->instance));
}

const char* eventName(int32_t type) {
  switch (type) {
    case HRT_EVENT_CLIP_STARTED: return "started";
    case HRT_EVENT_CLIP_LOOPED: return "looped";
    case HRT_EVENT_CLIP_ENDED: return "ended";
    case HRT_EVENT_SOUND: return "sound";
    case HRT_EVENT_MARKER: return "marker";
    default: return "unknown";
  }
}

// update(seconds) -> Array of {type, clip, frame, seconds_ago, prop, marker, sound, sound_offset}
// in the order they happened; an error gives [{type: "error", message}].
godot_variant update(godot_object*, void*, void* user, int argc, godot_variant** argv) {
  PlayerData* p = self(user);
  List out;
  const hrt_event* events = nullptr;
  size_t n = 0;
  if (!p->instance || hrt_instance_update(p->instance, num(argc, argv, 0, NAN), &events, &n) != HRT_OK) {
    Dict d;
    d.set("type", "error").set("message", p->instance ? hrt_last_error() : kNoSetup);
    out.append(d.take());
    return out.take().release();
  }
  for (size_t i = 0; i < n; ++i) {
    const hrt_event& e = events[i];
    Dict d;
    d.set("type", eventName(e.type))
        .set("clip", e.clip_name)
        .set("frame", e.frame)
        .set("seconds_ago", e.seconds_ago)
        .set("prop", e.prop == HRT_NO_INDEX ? -1 : static_cast<int64_t>(e.prop))
        .set("marker", e.marker)
        .set("sound", e.sound_name ? e.sound_name : "")
        .set("sound_offset", e.sound_offset);
    out.append(d.take());
  }
  return out.take().release();
}

// draw() -> Array of one Array per batch, back to front (an Array, not a Dictionary: this runs for
// every character every frame): [sheet, mask, matte_sheet, matte_rect (Rect2 of UVs), matte_u,
// matte_v (Vector3 rows of the matte map), matte_fit_error, indices, points, uvs, colors]
// (HarmonyCharacter's BATCH_* constants). Empty before play.
godot_variant draw(godot_object*, void*, void* user, int, godot_variant**) {
  PlayerData* p = self(user);
  List out;
  hrt_draw_data data{};
  if (!p->instance || hrt_instance_draw_data(p->instance, &data) != HRT_OK) return out.take().release();
  splitBatches(data, p->segments);
  for (const Segment& s : p->segments.segments) {
    BatchArrays a;
    newArrays(a);
    writeSegment(data, s, a);
    godot_vector3 mu, mv;
    api->godot_vector3_new(&mu, static_cast<godot_real>(s.matteMap[0]), static_cast<godot_real>(s.matteMap[1]),
                           static_cast<godot_real>(s.matteMap[2]));
    api->godot_vector3_new(&mv, static_cast<godot_real>(s.matteMap[3]), static_cast<godot_real>(s.matteMap[4]),
                           static_cast<godot_real>(s.matteMap[5]));
    List b;
    b.append(Var(s.sheet));
    b.append(Var(static_cast<int>(s.mask)));
    b.append(Var(s.matteSheet));
    b.append(Var(rect(s.matteRect[0], s.matteRect[1], s.matteRect[2] - s.matteRect[0], s.matteRect[3] - s.matteRect[1])));
    b.append(Var(mu));
    b.append(Var(mv));
    b.append(Var(s.matteFitError));
    b.append(Var(std::move(a.indices)));
    b.append(Var(std::move(a.points)));
    b.append(Var(std::move(a.uvs)));
    b.append(Var(std::move(a.colors)));
    out.append(b.take());
  }
  return out.take().release();
}

// The RID in element `i` of Array `a`: true and *out for an RID (which may be the empty one),
// false for anything else or past the end.
bool ridAt(const godot_array& a, uint32_t i, godot_rid* out) {
  if (i >= static_cast<uint32_t>(api->godot_array_size(&a))) return false;
  godot_variant v = api->godot_array_get(&a, static_cast<godot_int>(i));
  const bool isRid = api->godot_variant_get_type(&v) == GODOT_VARIANT_TYPE_RID;
  if (isRid) *out = api->godot_variant_as_rid(&v);
  api->godot_variant_destroy(&v);
  return isRid;
}

godot_array arrayArg(int argc, godot_variant** argv, int i) {
  if (i < argc && api->godot_variant_get_type(argv[i]) == GODOT_VARIANT_TYPE_ARRAY) return api->godot_variant_as_array(argv[i]);
  godot_array empty;
  api->godot_array_new(&empty);
  return empty;
}

void setMatteParams(CanvasCalls& vs, const godot_rid& material, const Segment& s, const godot_rid& matte,
                    hrt_project* project, MatteState& last) {
  {
    godot_vector3 mu, mv;
    api->godot_vector3_new(&mu, static_cast<godot_real>(s.matteMap[0]), static_cast<godot_real>(s.matteMap[1]),
                           static_cast<godot_real>(s.matteMap[2]));
    api->godot_vector3_new(&mv, static_cast<godot_real>(s.matteMap[3]), static_cast<godot_real>(s.matteMap[4]),
                           static_cast<godot_real>(s.matteMap[5]));
    Var u(mu), v(mv);
    vs.setParam(material, "matte_u", *u.get());
    vs.setParam(material, "matte_v", *v.get());
  }
  const int64_t texture = api->godot_rid_get_id(&matte);
  if (last.mask == s.mask && last.sheet == s.matteSheet && last.texture == texture &&
      std::equal(s.matteRect, s.matteRect + 4, last.rect))
    return;
  last.mask = s.mask;
  last.sheet = s.matteSheet;
  last.texture = texture;
  std::copy(s.matteRect, s.matteRect + 4, last.rect);
  const bool cutter = s.mask == HRT_MASK_CUTTER;
  hrt_sheet_info info{};
  const bool hasMatte = texture != 0 && hrt_project_sheet_info(project, s.matteSheet, &info) == HRT_OK &&
                        info.width > 0 && info.height > 0;
  // With no matte texture the matte alpha is 0: a cutter cuts nothing, an inverse cutter hides all.
  Var tex(matte), add(cutter ? 1.0 : 0.0), mult(hasMatte ? (cutter ? -1.0 : 1.0) : 0.0);
  vs.setParam(material, "matte", *tex.get());
  vs.setParam(material, "matte_add", *add.get());
  vs.setParam(material, "matte_mult", *mult.get());
  // Clamped to texel centres, so a sample never bleeds in texels outside the rect (a rect
  // narrower than a texel clamps to its middle).
  const double w = hasMatte ? info.width : 1, h = hasMatte ? info.height : 1;
  double u0 = s.matteRect[0] + 0.5 / w, u1 = s.matteRect[2] - 0.5 / w;
  double v0 = s.matteRect[1] + 0.5 / h, v1 = s.matteRect[3] - 0.5 / h;
  if (u0 > u1) u0 = u1 = (s.matteRect[0] + s.matteRect[2]) * 0.5;
  if (v0 > v1) v0 = v1 = (s.matteRect[1] + s.matteRect[3]) * 0.5;
  godot_plane clampRect;
  api->godot_plane_new_with_reals(&clampRect, static_cast<godot_real>(u0), static_cast<godot_real>(v0),
                                  static_cast<godot_real>(u1), static_cast<godot_real>(v1));
  godot_variant c;
  api->godot_variant_new_plane(&c, &clampRect);
  vs.setParam(material, "matte_clamp", c);
  api->godot_variant_destroy(&c);
}

// render(items: Array of RID, textures: Array (sheet index -> RID), plain_material: RID,
// matte_materials: Array of RID) -> PoolIntArray [items needed, matte materials needed,
// sheets whose texture is missing …]. Draws the current frame into the canvas items: consecutive
// unmasked batches share an item, each masked batch has its own with a matte material. When the
// arrays given are too short, or a sheet's texture is not an RID yet, it draws nothing and says
// what it needs: the caller adds it and calls again. An empty RID as a texture skips its batches.
godot_variant render(godot_object*, void*, void* user, int argc, godot_variant** argv) {
  PlayerData* p = self(user);
  godot_pool_int_array result;
  api->godot_pool_int_array_new(&result);
  CanvasCalls& vs = canvasCalls();
  hrt_draw_data data{};
  hrt_project* project = nullptr;
  if (!p->instance || !vs.ready() || hrt_instance_draw_data(p->instance, &data) != HRT_OK ||
      hrt_instance_project(p->instance, &project) != HRT_OK) {
    api->godot_pool_int_array_append(&result, 0);
    api->godot_pool_int_array_append(&result, 0);
    return Var(std::move(result)).release();
  }
  godot_array items = arrayArg(argc, argv, 0), textures = arrayArg(argc, argv, 1), mattes = arrayArg(argc, argv, 3);
  godot_rid plain{};
  const bool hasPlain = argc > 2 && api->godot_variant_get_type(argv[2]) == GODOT_VARIANT_TYPE_RID;
  if (hasPlain) plain = api->godot_variant_as_rid(argv[2]);
  splitBatches(data, p->segments);
  // Plan: how many items and matte materials, and which textures are missing.
  uint32_t itemsNeeded = 0, mattesNeeded = 0;
  bool plainOpen = false;
  std::vector<uint32_t>& missing = p->missing;
  missing.clear();
  godot_rid rid;
  for (const Segment& s : p->segments.segments) {
    if (s.mask == HRT_MASK_NONE) {
      itemsNeeded += plainOpen ? 0 : 1;
      plainOpen = true;
    } else {
      plainOpen = false;
      ++itemsNeeded;
      ++mattesNeeded;
    }
    for (uint32_t sheet : {s.sheet, s.mask != HRT_MASK_NONE ? s.matteSheet : s.sheet}) {
      if (!ridAt(textures, sheet, &rid) && std::find(missing.begin(), missing.end(), sheet) == missing.end())
        missing.push_back(sheet);
    }
  }
  const uint32_t itemCount = static_cast<uint32_t>(api->godot_array_size(&items));
  const uint32_t matteCount = static_cast<uint32_t>(api->godot_array_size(&mattes));
  api->godot_pool_int_array_append(&result, itemsNeeded);
  api->godot_pool_int_array_append(&result, mattesNeeded);
  for (uint32_t sheet : missing) api->godot_pool_int_array_append(&result, static_cast<godot_int>(sheet));
  if (missing.empty() && itemsNeeded <= itemCount && mattesNeeded <= matteCount && hasPlain) {
    while (p->arrays.size() < p->segments.segments.size()) {
      p->arrays.emplace_back();
      newArrays(p->arrays.back());
    }
    if (p->mattes.size() < matteCount) p->mattes.resize(matteCount);
    for (uint32_t i = 0; i < itemCount; ++i) {
      if (ridAt(items, i, &rid)) vs.clear(rid);
    }
    uint32_t item = 0, matte = 0;
    plainOpen = false;
    godot_rid itemRid{}, texture{}, matteTexture{}, material{};
    for (size_t i = 0; i < p->segments.segments.size(); ++i) {
      const Segment& s = p->segments.segments[i];
      if (s.mask == HRT_MASK_NONE) {
        if (!plainOpen) {
          ridAt(items, item++, &itemRid);
          vs.setMaterial(itemRid, plain);
          plainOpen = true;
        }
      } else {
        plainOpen = false;
        ridAt(items, item++, &itemRid);
        ridAt(mattes, matte, &material);
        ridAt(textures, s.matteSheet, &matteTexture);
        setMatteParams(vs, material, s, matteTexture, project, p->mattes[matte++]);
        vs.setMaterial(itemRid, material);
      }
      ridAt(textures, s.sheet, &texture);
      if (api->godot_rid_get_id(&texture) == 0) continue;
      BatchArrays& a = p->arrays[i];
      writeSegment(data, s, a);
      vs.addTriangles(itemRid, a.indices, a.points, a.colors, a.uvs, texture);
    }
  }
  api->godot_array_destroy(&items);
  api->godot_array_destroy(&textures);
  api->godot_array_destroy(&mattes);
  return Var(std::move(result)).release();
}

// draw_version() -> int: hrt_draw_data.static_version of the current frame (-1 before play). It
// changes whenever the batches' UVs, indices or batch list change (and the colours with them).
// color_version() -> int: hrt_draw_data.color_version (-1 before play); it changes whenever the
// colours do. While both stay, render() rewrites only the points and matte maps.
godot_variant versionOf(void* user, bool color) {
  PlayerData* p = self(user);
  hrt_draw_data data{};
  if (!p->instance || hrt_instance_draw_data(p->instance, &data) != HRT_OK) return Var(-1).release();
  const uint64_t v = color ? data.color_version : data.static_version;
  return Var(static_cast<int64_t>(v & 0x7fffffffffffffffu)).release();
}
godot_variant drawVersion(godot_object*, void*, void* user, int, godot_variant**) { return versionOf(user, false); }
godot_variant colorVersion(godot_object*, void*, void* user, int, godot_variant**) { return versionOf(user, true); }

godot_variant frame(godot_object*, void*, void* user, int, godot_variant**) {
  double f = 0;
  if (self(user)->instance) hrt_instance_frame(self(user)->instance, &f);
  return Var(f).release();
}

godot_variant clip(godot_object*, void*, void* user, int, godot_variant**) {
  PlayerData* p = self(user);
  uint32_t c = HRT_NO_INDEX;
  hrt_project* project = nullptr;
  hrt_clip_info info{};
  if (p->instance && hrt_instance_clip(p->instance, &c) == HRT_OK && c != HRT_NO_INDEX &&
      hrt_instance_project(p->instance, &project) == HRT_OK && hrt_project_clip_info(project, c, &info) == HRT_OK)
    return Var(info.name).release();
  return Var("").release();
}

godot_variant playing(godot_object*, void*, void* user, int, godot_variant**) {
  int32_t v = 0;
  if (self(user)->instance) hrt_instance_playing(self(user)->instance, &v);
  return Var(v != 0).release();
}

godot_variant crossfading(godot_object*, void*, void* user, int, godot_variant**) {
  int32_t v = 0;
  if (self(user)->instance) hrt_instance_crossfading(self(user)->instance, &v);
  return Var(v != 0).release();
}

// locator(node) -> Transform2D in engine coordinates, or null when the clip has no such node.
// hrt's y-up matrix R(θ)·S becomes F·R(θ)·S·F = R(−θ)·S with F = diag(1, −1).
godot_variant locator(godot_object*, void*, void* user, int argc, godot_variant** argv) {
  PlayerData* p = self(user);
  hrt_locator l{};
  if (!p->instance || hrt_instance_locator(p->instance, arg(argc, argv, 0).c_str(), &l) != HRT_OK)
    return Var().release();
  const double t = l.rotation_degrees * M_PI / 180.0;
  const godot_vector2 x = vec2(std::cos(t) * l.scale_x, -std::sin(t) * l.scale_x);
  const godot_vector2 y = vec2(std::sin(t) * l.scale_y, std::cos(t) * l.scale_y);
  const godot_vector2 o = vec2(l.x, -l.y);
  godot_transform2d m;
  api->godot_transform2d_new_axis_origin(&m, &x, &y, &o);
  return Var(m).release();
}

godot_variant anchors(godot_object*, void*, void* user, int, godot_variant**) {
  PlayerData* p = self(user);
  List out;
  uint32_t n = 0;
  if (p->instance) hrt_instance_anchor_count(p->instance, &n);
  for (uint32_t i = 0; i < n; ++i) {
    hrt_anchor_info a{};
    if (hrt_instance_anchor(p->instance, i, &a) != HRT_OK) continue;
    Dict d;
    d.set("node", a.node).set("play", a.play);
    out.append(d.take());
  }
  return out.take().release();
}

// skeleton() -> Array of Dictionaries {name, position (Vector2, engine coordinates: the node's
// pivot), parent (index in the same Array, or -1), in_matte}, one per node of the current clip.
godot_variant skeleton(godot_object*, void*, void* user, int, godot_variant**) {
  PlayerData* p = self(user);
  List out;
  const hrt_joint* joints = nullptr;
  size_t n = 0;
  if (p->instance && hrt_instance_skeleton(p->instance, &joints, &n) == HRT_OK) {
    for (size_t i = 0; i < n; ++i) {
      const hrt_joint& j = joints[i];
      Dict d;
      d.set("name", j.name)
          .set("position", vec2(j.x, -j.y))
          .set("parent", j.parent == HRT_NO_INDEX ? int64_t{-1} : int64_t{j.parent})
          .set("in_matte", j.in_matte != 0);
      out.append(d.take());
    }
  }
  return out.take().release();
}

// bones() -> Array of Dictionaries {rest_start, rest_end, start, end (Vector2, engine
// coordinates), joint (index into skeleton()), parent (bone index or -1)}: the deformation bones.
godot_variant bones(godot_object*, void*, void* user, int, godot_variant**) {
  PlayerData* p = self(user);
  List out;
  const hrt_bone* bones = nullptr;
  size_t n = 0;
  if (p->instance && hrt_instance_bones(p->instance, &bones, &n) == HRT_OK) {
    for (size_t i = 0; i < n; ++i) {
      const hrt_bone& b = bones[i];
      Dict d;
      d.set("rest_start", vec2(b.rest_start.x, -b.rest_start.y))
          .set("rest_end", vec2(b.rest_end.x, -b.rest_end.y))
          .set("start", vec2(b.start.x, -b.start.y))
          .set("end", vec2(b.end.x, -b.end.y))
          .set("joint", int64_t{b.joint})
          .set("parent", b.parent == HRT_NO_INDEX ? int64_t{-1} : int64_t{b.parent});
      out.append(d.take());
    }
  }
  return out.take().release();
}

// bounds() -> Rect2 of what the current frame draws (engine coordinates); empty when nothing.
godot_variant bounds(godot_object*, void*, void* user, int, godot_variant**) {
  PlayerData* p = self(user);
  hrt_bounds b{};
  if (!p->instance || hrt_instance_bounds(p->instance, &b) != HRT_OK || b.empty) return Var(rect(0, 0, 0, 0)).release();
  return Var(rect(b.x0, -b.y1, b.x1 - b.x0, b.y1 - b.y0)).release();
}

godot_variant setResolution(godot_object*, void*, void* user, int argc, godot_variant** argv) {
  PlayerData* p = self(user);
  NEED_INSTANCE(p);
  return status(hrt_instance_set_resolution(p->instance, arg(argc, argv, 0).c_str()));
}

// set_skin(group, skin)
godot_variant setSkin(godot_object*, void*, void* user, int argc, godot_variant** argv) {
  PlayerData* p = self(user);
  NEED_INSTANCE(p);
  return status(hrt_instance_set_skin(p->instance, arg(argc, argv, 0).c_str(), arg(argc, argv, 1).c_str()));
}

// attach_prop(props_clip, prop, anchor_node, parent_play = "") -> int prop id, −1 on error
// (last_error() of the HrtPlayer is not kept: the script reads hrt's message from the result of
// the next call; the id alone is what attach needs to give).
godot_variant attachProp(godot_object*, void*, void* user, int argc, godot_variant** argv) {
  PlayerData* p = self(user);
  if (!p->instance) return Var(-1).release();
  const std::string play = arg(argc, argv, 3);
  uint32_t id = 0;
  if (hrt_instance_attach_prop(p->instance, arg(argc, argv, 0).c_str(), arg(argc, argv, 1).c_str(),
                               arg(argc, argv, 2).c_str(), play.empty() ? nullptr : play.c_str(), &id) != HRT_OK)
    return Var(-1).release();
  return Var(id).release();
}

godot_variant playProp(godot_object*, void*, void* user, int argc, godot_variant** argv) {
  PlayerData* p = self(user);
  NEED_INSTANCE(p);
  const double id = num(argc, argv, 0, -1);
  if (!(id >= 0 && id < 4294967295.0)) return err("HrtPlayer.play_prop: no such prop id");
  READ_OPTIONS(o, 1);
  return status(hrt_instance_play_prop(p->instance, static_cast<uint32_t>(id), &o));
}

godot_variant detachProp(godot_object*, void*, void* user, int argc, godot_variant** argv) {
  PlayerData* p = self(user);
  NEED_INSTANCE(p);
  const double id = num(argc, argv, 0, -1);
  if (!(id >= 0 && id < 4294967295.0)) return err("HrtPlayer.detach_prop: no such prop id");
  return status(hrt_instance_detach_prop(p->instance, static_cast<uint32_t>(id)));
}

godot_variant lastError(godot_object*, void*, void*, int, godot_variant**) { return Var(hrt_last_error()).release(); }

// meta(name, node = "") -> String ("" when absent)
godot_variant meta(godot_object*, void*, void* user, int argc, godot_variant** argv) {
  PlayerData* p = self(user);
  const std::string node = arg(argc, argv, 1);
  const char* v = "";
  if (p->instance) hrt_instance_meta_value(p->instance, arg(argc, argv, 0).c_str(), node.empty() ? nullptr : node.c_str(), &v);
  return Var(v ? v : "").release();
}

}  // namespace

void registerPlayerClass(void* handle) {
  godot_instance_create_func c{};
  c.create_func = create;
  godot_instance_destroy_func d{};
  d.destroy_func = destroy;
  nativescript->godot_nativescript_register_class(handle, kClass, "Reference", c, d);
  const struct { const char* name; Method m; } methods[] = {
      {"setup", setup},           {"play", play},
      {"queue", queue},           {"clear_queue", clearQueue},
      {"crossfade", crossfade},   {"seek", seek},
      {"set_speed", setSpeed},    {"set_paused", setPaused},
      {"set_default_frame_rate", setDefaultFrameRate},
      {"add_marker", addMarker},  {"clear_markers", clearMarkers},
      {"update", update},         {"draw", draw},
      {"render", render},         {"draw_version", drawVersion},
      {"color_version", colorVersion},
      {"frame", frame},           {"clip", clip},
      {"playing", playing},       {"crossfading", crossfading},
      {"locator", locator},       {"anchors", anchors},
      {"skeleton", skeleton},     {"bones", bones},
      {"bounds", bounds},         {"set_resolution", setResolution},
      {"set_skin", setSkin},      {"attach_prop", attachProp},
      {"play_prop", playProp},    {"detach_prop", detachProp},
      {"last_error", lastError},  {"meta", meta},
  };
  for (const auto& m : methods) registerMethod(handle, kClass, m.name, m.m);
}

}  // namespace hrtgd
