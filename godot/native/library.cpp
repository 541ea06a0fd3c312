// The GDNative entry points Godot looks up by name when it loads the library (hrt.gdnlib).
#include "classes.hpp"

extern "C" {

__attribute__((visibility("default"))) void godot_gdnative_init(godot_gdnative_init_options* options) {
  hrtgd::api = options->api_struct;
  for (unsigned i = 0; i < hrtgd::api->num_extensions; ++i) {
    if (hrtgd::api->extensions[i]->type == GDNATIVE_EXT_NATIVESCRIPT)
      hrtgd::nativescript = reinterpret_cast<const godot_gdnative_ext_nativescript_api_struct*>(hrtgd::api->extensions[i]);
  }
}

__attribute__((visibility("default"))) void godot_gdnative_terminate(godot_gdnative_terminate_options*) {
  hrtgd::api = nullptr;
  hrtgd::nativescript = nullptr;
}

__attribute__((visibility("default"))) void godot_nativescript_init(void* handle) {
  if (!hrtgd::nativescript) return;   // an engine without NativeScript: register nothing
  hrtgd::registerProjectClass(handle);
  hrtgd::registerPlayerClass(handle);
}

}  // extern "C"

namespace hrtgd {

void registerMethod(void* handle, const char* cls, const char* name, Method m) {
  godot_instance_method method{};
  method.method = m;
  godot_method_attributes attributes{};
  attributes.rpc_type = GODOT_METHOD_RPC_MODE_DISABLED;
  nativescript->godot_nativescript_register_method(handle, cls, name, attributes, method);
}

}  // namespace hrtgd
