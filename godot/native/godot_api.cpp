#include "godot_api.hpp"

#include <cstring>

namespace hrtgd {

const godot_gdnative_core_api_struct* api = nullptr;
const godot_gdnative_ext_nativescript_api_struct* nativescript = nullptr;

Var::Var(std::string_view utf8) {
  godot_string s;
  api->godot_string_new(&s);
  // parse_utf8_with_len: names need not be NUL-terminated here.
  api->godot_string_parse_utf8_with_len(&s, utf8.data(), static_cast<godot_int>(utf8.size()));
  api->godot_variant_new_string(&v_, &s);
  api->godot_string_destroy(&s);
}

std::string toUtf8(const godot_variant* v) {
  if (!v || api->godot_variant_get_type(v) != GODOT_VARIANT_TYPE_STRING) return {};
  godot_string s = api->godot_variant_as_string(v);
  godot_char_string cs = api->godot_string_utf8(&s);
  std::string out(api->godot_char_string_get_data(&cs), static_cast<size_t>(api->godot_char_string_length(&cs)));
  api->godot_char_string_destroy(&cs);
  api->godot_string_destroy(&s);
  return out;
}

std::vector<std::string> toStrings(const godot_variant* v) {
  std::vector<std::string> out;
  if (!v) return out;
  const godot_variant_type type = api->godot_variant_get_type(v);
  if (type != GODOT_VARIANT_TYPE_ARRAY && type != GODOT_VARIANT_TYPE_POOL_STRING_ARRAY) return out;
  godot_pool_string_array a = api->godot_variant_as_pool_string_array(v);
  const godot_int n = api->godot_pool_string_array_size(&a);
  for (godot_int i = 0; i < n; ++i) {
    godot_string s = api->godot_pool_string_array_get(&a, i);
    godot_char_string cs = api->godot_string_utf8(&s);
    out.emplace_back(api->godot_char_string_get_data(&cs), static_cast<size_t>(api->godot_char_string_length(&cs)));
    api->godot_char_string_destroy(&cs);
    api->godot_string_destroy(&s);
  }
  api->godot_pool_string_array_destroy(&a);
  return out;
}

double toNumber(const godot_variant* v, double fallback) {
  if (!v) return fallback;
  switch (api->godot_variant_get_type(v)) {
    case GODOT_VARIANT_TYPE_INT:
    case GODOT_VARIANT_TYPE_REAL:
    case GODOT_VARIANT_TYPE_BOOL:
      return api->godot_variant_as_real(v);
    default:
      return fallback;
  }
}

double dictNumber(const godot_variant* dict, const char* key, double fallback) {
  if (!dict || api->godot_variant_get_type(dict) != GODOT_VARIANT_TYPE_DICTIONARY) return fallback;
  godot_dictionary d = api->godot_variant_as_dictionary(dict);
  Var k(key);
  double out = fallback;
  if (api->godot_dictionary_has(&d, k.get())) {
    godot_variant value = api->godot_dictionary_get(&d, k.get());
    out = toNumber(&value, fallback);
    api->godot_variant_destroy(&value);
  }
  api->godot_dictionary_destroy(&d);
  return out;
}

std::string toBytes(const godot_variant* v) {
  if (!v || api->godot_variant_get_type(v) != GODOT_VARIANT_TYPE_POOL_BYTE_ARRAY) return {};
  godot_pool_byte_array a = api->godot_variant_as_pool_byte_array(v);
  const godot_int n = api->godot_pool_byte_array_size(&a);
  std::string out;
  if (n > 0) {
    godot_pool_byte_array_read_access* r = api->godot_pool_byte_array_read(&a);
    out.assign(reinterpret_cast<const char*>(api->godot_pool_byte_array_read_access_ptr(r)), static_cast<size_t>(n));
    api->godot_pool_byte_array_read_access_destroy(r);
  }
  api->godot_pool_byte_array_destroy(&a);
  return out;
}

godot_rect2 rect(double x, double y, double w, double h) {
  godot_rect2 r;
  api->godot_rect2_new(&r, static_cast<godot_real>(x), static_cast<godot_real>(y), static_cast<godot_real>(w),
                       static_cast<godot_real>(h));
  return r;
}

godot_vector2 vec2(double x, double y) {
  godot_vector2 v;
  api->godot_vector2_new(&v, static_cast<godot_real>(x), static_cast<godot_real>(y));
  return v;
}

}  // namespace hrtgd
