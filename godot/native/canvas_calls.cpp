#include "canvas_calls.hpp"

#include <cstdint>

namespace hrtgd {

bool CanvasCalls::ready() {
  if (!looked_up_) {
    looked_up_ = true;
    server_ = api->godot_global_get_singleton(const_cast<char*>("VisualServer"));
    clear_ = api->godot_method_bind_get_method("VisualServer", "canvas_item_clear");
    set_material_ = api->godot_method_bind_get_method("VisualServer", "canvas_item_set_material");
    add_triangles_ = api->godot_method_bind_get_method("VisualServer", "canvas_item_add_triangle_array");
    set_param_ = api->godot_method_bind_get_method("VisualServer", "material_set_param");
    api->godot_pool_int_array_new(&no_bones_);
    api->godot_pool_real_array_new(&no_weights_);
    api->godot_rid_new(&no_rid_);
  }
  return server_ && clear_ && set_material_ && add_triangles_ && set_param_;
}

// ptrcall arguments are pointers to values in the engine's own layout: RIDs, pool arrays (which
// the engine copies into its Vectors), int as int64_t, bool as bool, StringName as a String.
void CanvasCalls::clear(const godot_rid& item) {
  const void* args[] = {&item};
  api->godot_method_bind_ptrcall(clear_, server_, args, nullptr);
}

void CanvasCalls::setMaterial(const godot_rid& item, const godot_rid& material) {
  const void* args[] = {&item, &material};
  api->godot_method_bind_ptrcall(set_material_, server_, args, nullptr);
}

void CanvasCalls::addTriangles(const godot_rid& item, const godot_pool_int_array& indices,
                               const godot_pool_vector2_array& points, const godot_pool_color_array& colors,
                               const godot_pool_vector2_array& uvs, const godot_rid& texture) {
  const int64_t count = -1;
  const bool antialiased = false, antialiasingUseIndices = false;
  const void* args[] = {&item, &indices, &points, &colors, &uvs, &no_bones_, &no_weights_,
                        &texture, &count, &no_rid_, &antialiased, &antialiasingUseIndices};
  api->godot_method_bind_ptrcall(add_triangles_, server_, args, nullptr);
}

void CanvasCalls::setParam(const godot_rid& material, const char* name, const godot_variant& value) {
  godot_string s;
  api->godot_string_new(&s);
  api->godot_string_parse_utf8(&s, name);
  const void* args[] = {&material, &s, &value};
  api->godot_method_bind_ptrcall(set_param_, server_, args, nullptr);
  api->godot_string_destroy(&s);
}

CanvasCalls& canvasCalls() {
  static CanvasCalls calls;
  return calls;
}

}  // namespace hrtgd
