// The VisualServer calls the character's drawing makes, as direct method-bind calls (ptrcall):
// no Variant marshalling, no script in between. Looked up once, at the first use.
#pragma once

#include "godot_api.hpp"

namespace hrtgd {

class CanvasCalls {
 public:
  // False when the engine lacks one of the methods (then nothing can be drawn).
  bool ready();
  void clear(const godot_rid& item);
  void setMaterial(const godot_rid& item, const godot_rid& material);
  void addTriangles(const godot_rid& item, const godot_pool_int_array& indices, const godot_pool_vector2_array& points,
                    const godot_pool_color_array& colors, const godot_pool_vector2_array& uvs,
                    const godot_rid& texture);
  // material_set_param(material, name, value); `name` is one of the shader's uniforms.
  void setParam(const godot_rid& material, const char* name, const godot_variant& value);

 private:
  bool looked_up_ = false;
  godot_object* server_ = nullptr;
  godot_method_bind* clear_ = nullptr;
  godot_method_bind* set_material_ = nullptr;
  godot_method_bind* add_triangles_ = nullptr;
  godot_method_bind* set_param_ = nullptr;
  godot_pool_int_array no_bones_{};
  godot_pool_real_array no_weights_{};
  godot_rid no_rid_{};
};

// The one instance (the VisualServer is one).
CanvasCalls& canvasCalls();

}  // namespace hrtgd
