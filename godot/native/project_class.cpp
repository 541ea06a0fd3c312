// HrtProject: one loaded export, opened from bytes the script read through Godot's File API (so
// res:// inside a .pck works), shared by the characters that play it.
#include <cstring>
#include <exception>
#include <new>
#include <string>
#include <vector>

#include "classes.hpp"
#include "project_source.hpp"

namespace hrtgd {
namespace {

constexpr const char* kClass = "HrtProject";

ProjectData* self(void* user) { return static_cast<ProjectData*>(user); }

void* create(godot_object*, void*) { return new (std::nothrow) ProjectData; }
void destroy(godot_object*, void*, void* user) {
  ProjectData* p = self(user);
  if (p && p->project) hrt_project_release(p->project);
  delete p;
}

// Records the C API's message for last_error() and returns it as the method's result.
godot_variant fail(ProjectData* p, const std::string& what) {
  p->error = what;
  return Var(what).release();
}

bool hasProject(ProjectData* p) {
  if (p->project) return true;
  p->error = "HrtProject: no export is open (call open first)";
  return false;
}

// open(bytes: PoolByteArray, name: String, max_texture_side: int, clips: PoolStringArray) -> String
// ("" on success). `clips`: the clips to load from a .tbg (empty: all).
godot_variant open(godot_object*, void*, void* user, int argc, godot_variant** argv) {
  ProjectData* p = self(user);
  if (argc < 2) return fail(p, "HrtProject.open(bytes, name, max_texture_side = 0, clips = []): too few arguments");
  const std::string bytes = toBytes(argv[0]);
  const std::string name = toUtf8(argv[1]);
  const double side = argc > 2 ? toNumber(argv[2], 0) : 0;
  if (!(side >= 0 && side <= 1 << 16)) return fail(p, "HrtProject.open: max_texture_side must be 0 … 65536");
  hrt_project* project = nullptr;
  std::string error;
  const std::vector<std::string> clips = argc > 3 ? toStrings(argv[3]) : std::vector<std::string>();
  if (!openProjectBytes(bytes, name, static_cast<uint32_t>(side), clips, &project, &error)) return fail(p, error);
  if (p->project) hrt_project_release(p->project);
  p->project = project;
  p->name = name;
  const bool compiled = name.size() >= 4 && name.compare(name.size() - 4, 4, ".hrt") == 0;
  p->archive = compiled ? std::string() : bytes;
  p->error.clear();
  return Var("").release();
}

godot_variant lastError(godot_object*, void*, void* user, int, godot_variant**) {
  return Var(self(user)->error).release();
}

godot_variant isOpen(godot_object*, void*, void* user, int, godot_variant**) {
  return Var(self(user)->project != nullptr).release();
}

// clips() -> Array of {name, kind ("stage"/"props"), length, frame_rate, props, anchors, sounds,
// skin_groups, skins}
godot_variant clips(godot_object*, void*, void* user, int, godot_variant**) {
  ProjectData* p = self(user);
  List out;
  if (!hasProject(p)) return out.take().release();
  uint32_t n = 0;
  hrt_project_clip_count(p->project, &n);
  for (uint32_t c = 0; c < n; ++c) {
    hrt_clip_info info{};
    if (hrt_project_clip_info(p->project, c, &info) != HRT_OK) continue;
    List props, anchors, sounds, groups, skins;
    for (uint32_t i = 0; info.kind == HRT_CLIP_PROPS && i < info.play_count; ++i) {
      const char* name = "";
      hrt_project_prop_name(p->project, c, i, &name);
      props.append(Var(name));
    }
    for (uint32_t i = 0; i < info.anchor_count; ++i) {
      hrt_anchor_info a{};
      hrt_project_anchor(p->project, c, i, &a);
      Dict d;
      d.set("node", a.node).set("play", a.play);
      anchors.append(d.take());
    }
    for (uint32_t i = 0; i < info.sound_count; ++i) {
      hrt_sound_info s{};
      hrt_project_sound(p->project, c, i, &s);
      Dict d;
      d.set("name", s.name).set("time", static_cast<double>(s.time));
      sounds.append(d.take());
    }
    for (uint32_t i = 0; i < info.skin_group_count; ++i) {
      const char* name = "";
      hrt_project_skin_group(p->project, c, i, &name);
      groups.append(Var(name));
    }
    for (uint32_t i = 0; i < info.skin_count; ++i) {
      const char* name = "";
      hrt_project_skin(p->project, c, i, &name);
      skins.append(Var(name));
    }
    Dict d;
    d.set("name", info.name)
        .set("kind", info.kind == HRT_CLIP_PROPS ? "props" : "stage")
        .set("length", static_cast<double>(info.length))
        .set("frame_rate", static_cast<double>(info.frame_rate))
        .set("props", props.take())
        .set("anchors", anchors.take())
        .set("sounds", sounds.take())
        .set("skin_groups", groups.take())
        .set("skins", skins.take());
    out.append(d.take());
  }
  return out.take().release();
}

// sheets() -> Array of {name, resolution, width, height}; the index is hrt's sheet index.
godot_variant sheets(godot_object*, void*, void* user, int, godot_variant**) {
  ProjectData* p = self(user);
  List out;
  if (!hasProject(p)) return out.take().release();
  uint32_t n = 0;
  hrt_project_sheet_count(p->project, &n);
  for (uint32_t i = 0; i < n; ++i) {
    hrt_sheet_info s{};
    hrt_project_sheet_info(p->project, i, &s);
    Dict d;
    d.set("name", s.name).set("resolution", s.resolution).set("width", s.width).set("height", s.height);
    out.append(d.take());
  }
  return out.take().release();
}

// sheet_pixels(sheet: int) -> PoolByteArray: premultiplied RGBA8, rows top to bottom (empty on error)
godot_variant sheetPixels(godot_object*, void*, void* user, int argc, godot_variant** argv) {
  ProjectData* p = self(user);
  godot_pool_byte_array a;
  api->godot_pool_byte_array_new(&a);
  const double sheet = argc > 0 ? toNumber(argv[0], -1) : -1;
  int32_t w = 0, h = 0;
  if (!hasProject(p) || !(sheet >= 0 && sheet < 4294967295.0)) {
    if (p->project) p->error = "HrtProject.sheet_pixels: no sheet index given";
    return Var(std::move(a)).release();
  }
  const auto index = static_cast<uint32_t>(sheet);
  hrt_status st = hrt_project_sheet_pixels(p->project, index, nullptr, 0, &w, &h);
  if (st == HRT_ERROR_BUFFER_TOO_SMALL && w > 0 && h > 0) {
    api->godot_pool_byte_array_resize(&a, w * h * 4);
    godot_pool_byte_array_write_access* wa = api->godot_pool_byte_array_write(&a);
    st = hrt_project_sheet_pixels(p->project, index, api->godot_pool_byte_array_write_access_ptr(wa),
                                  static_cast<size_t>(w) * h * 4, &w, &h);
    api->godot_pool_byte_array_write_access_destroy(wa);
  }
  if (st != HRT_OK) {
    p->error = hrt_last_error();
    api->godot_pool_byte_array_resize(&a, 0);
  }
  return Var(std::move(a)).release();
}

// read_file(relative_path: String) -> PoolByteArray: a file of the export, e.g. "audio/hop.wav".
// A .tbg's files come from its bytes (the project, opened from memory, has no export beside it);
// a .hrt holds no files besides its own: empty, with last_error() saying why.
godot_variant readFile(godot_object*, void*, void* user, int argc, godot_variant** argv) {
  ProjectData* p = self(user);
  godot_pool_byte_array a;
  api->godot_pool_byte_array_new(&a);
  const std::string rel = argc > 0 ? toUtf8(argv[0]) : std::string();
  if (!hasProject(p)) return Var(std::move(a)).release();
  if (p->archive.empty()) {
    p->error = p->name + ": a compiled .hrt holds no export files (" + rel + "); ship the .tbg for its sounds";
    return Var(std::move(a)).release();
  }
  std::string bytes;
  if (!readArchiveFile(p->archive, p->name, rel, &bytes, &p->error) || bytes.size() >= (size_t{1} << 31))
    return Var(std::move(a)).release();
  api->godot_pool_byte_array_resize(&a, static_cast<godot_int>(bytes.size()));
  godot_pool_byte_array_write_access* wa = api->godot_pool_byte_array_write(&a);
  std::memcpy(api->godot_pool_byte_array_write_access_ptr(wa), bytes.data(), bytes.size());
  api->godot_pool_byte_array_write_access_destroy(wa);
  return Var(std::move(a)).release();
}

// clip_bounds(clip: String, resolution: String) -> Rect2 in engine coordinates (y down); an empty
// Rect2 when the clip draws nothing or is unknown (last_error says which).
godot_variant clipBounds(godot_object*, void*, void* user, int argc, godot_variant** argv) {
  ProjectData* p = self(user);
  if (!hasProject(p) || argc < 1) return Var(rect(0, 0, 0, 0)).release();
  const std::string clip = toUtf8(argv[0]);
  const std::string res = argc > 1 ? toUtf8(argv[1]) : std::string();
  uint32_t index = 0;
  hrt_bounds b{};
  if (hrt_project_find_clip(p->project, clip.c_str(), &index) != HRT_OK ||
      hrt_project_clip_bounds(p->project, index, res.c_str(), &b) != HRT_OK) {
    p->error = hrt_last_error();
    return Var(rect(0, 0, 0, 0)).release();
  }
  if (b.empty) return Var(rect(0, 0, 0, 0)).release();
  return Var(rect(b.x0, -b.y1, b.x1 - b.x0, b.y1 - b.y0)).release();
}

godot_variant warnings(godot_object*, void*, void* user, int, godot_variant**) {
  ProjectData* p = self(user);
  List out;
  uint32_t n = 0;
  if (p->project) hrt_project_warning_count(p->project, &n);
  for (uint32_t i = 0; i < n; ++i) {
    const char* w = "";
    hrt_project_warning(p->project, i, &w);
    out.append(Var(w));
  }
  return out.take().release();
}

}  // namespace

hrt_project* projectOf(const godot_variant* v) {
  if (!v || api->godot_variant_get_type(v) != GODOT_VARIANT_TYPE_OBJECT) return nullptr;
  godot_object* o = api->godot_variant_as_object(v);
  if (!o) return nullptr;
  auto* p = static_cast<ProjectData*>(nativescript->godot_nativescript_get_userdata(o));
  return p && p->tag == ProjectData::kTag ? p->project : nullptr;
}

void registerProjectClass(void* handle) {
  godot_instance_create_func c{};
  c.create_func = create;
  godot_instance_destroy_func d{};
  d.destroy_func = destroy;
  nativescript->godot_nativescript_register_class(handle, kClass, "Reference", c, d);
  registerMethod(handle, kClass, "open", open);
  registerMethod(handle, kClass, "is_open", isOpen);
  registerMethod(handle, kClass, "last_error", lastError);
  registerMethod(handle, kClass, "clips", clips);
  registerMethod(handle, kClass, "sheets", sheets);
  registerMethod(handle, kClass, "sheet_pixels", sheetPixels);
  registerMethod(handle, kClass, "read_file", readFile);
  registerMethod(handle, kClass, "clip_bounds", clipBounds);
  registerMethod(handle, kClass, "warnings", warnings);
}

}  // namespace hrtgd
