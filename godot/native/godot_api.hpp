// The Godot 3 GDNative API as the addon uses it: the API tables handed over at load, and small RAII
// wrappers for the Variant, String, Dictionary, Array and pool-array values the bindings build.
// Everything engine-facing goes through this file and the two class files, so a port to another
// engine interface (Godot 4's GDExtension) replaces these and keeps draw_segments and the C API.
#pragma once

#include <gdnative_api_struct.gen.h>

#include <cstdint>
#include <string>
#include <vector>
#include <string_view>

namespace hrtgd {

// The layouts player_class.cpp writes pool arrays with (Godot 3 with real_t = float).
static_assert(sizeof(godot_vector2) == 2 * sizeof(float), "Vector2 is two floats");
static_assert(sizeof(godot_color) == 4 * sizeof(float), "Color is four floats");

extern const godot_gdnative_core_api_struct* api;
extern const godot_gdnative_ext_nativescript_api_struct* nativescript;

// One Variant owned by the holder; release() hands it to Godot (a method's return value).
class Var {
 public:
  Var() { api->godot_variant_new_nil(&v_); }
  explicit Var(bool b) { api->godot_variant_new_bool(&v_, b); }
  explicit Var(int64_t i) { api->godot_variant_new_int(&v_, i); }
  explicit Var(int i) : Var(static_cast<int64_t>(i)) {}
  explicit Var(uint32_t i) : Var(static_cast<int64_t>(i)) {}
  explicit Var(double d) { api->godot_variant_new_real(&v_, d); }
  explicit Var(std::string_view utf8);
  explicit Var(const char* utf8) : Var(std::string_view(utf8 ? utf8 : "")) {}
  // The constructors below take the value and destroy their argument (Variant keeps its own copy).
  explicit Var(godot_dictionary&& d) { api->godot_variant_new_dictionary(&v_, &d); api->godot_dictionary_destroy(&d); }
  explicit Var(godot_array&& a) { api->godot_variant_new_array(&v_, &a); api->godot_array_destroy(&a); }
  explicit Var(godot_pool_byte_array&& a) { api->godot_variant_new_pool_byte_array(&v_, &a); api->godot_pool_byte_array_destroy(&a); }
  explicit Var(godot_pool_int_array&& a) { api->godot_variant_new_pool_int_array(&v_, &a); api->godot_pool_int_array_destroy(&a); }
  explicit Var(godot_pool_vector2_array&& a) { api->godot_variant_new_pool_vector2_array(&v_, &a); api->godot_pool_vector2_array_destroy(&a); }
  explicit Var(godot_pool_color_array&& a) { api->godot_variant_new_pool_color_array(&v_, &a); api->godot_pool_color_array_destroy(&a); }
  explicit Var(godot_pool_string_array&& a) { api->godot_variant_new_pool_string_array(&v_, &a); api->godot_pool_string_array_destroy(&a); }
  explicit Var(const godot_rect2& r) { api->godot_variant_new_rect2(&v_, &r); }
  explicit Var(const godot_transform2d& t) { api->godot_variant_new_transform2d(&v_, &t); }
  explicit Var(const godot_vector2& t) { api->godot_variant_new_vector2(&v_, &t); }
  explicit Var(const godot_vector3& t) { api->godot_variant_new_vector3(&v_, &t); }
  explicit Var(const godot_rid& r) { api->godot_variant_new_rid(&v_, &r); }
  Var(Var&& o) noexcept : v_(o.v_), owned_(o.owned_) { o.owned_ = false; }
  Var(const Var&) = delete;
  Var& operator=(const Var&) = delete;
  Var& operator=(Var&&) = delete;
  ~Var() { if (owned_) api->godot_variant_destroy(&v_); }
  const godot_variant* get() const { return &v_; }
  godot_variant release() { owned_ = false; return v_; }

 private:
  godot_variant v_;
  bool owned_ = true;
};

// A Dictionary being filled with string keys; take() moves it into a Var.
class Dict {
 public:
  Dict() { api->godot_dictionary_new(&d_); }
  Dict(const Dict&) = delete;
  Dict& operator=(const Dict&) = delete;
  ~Dict() { if (owned_) api->godot_dictionary_destroy(&d_); }
  template <class T>
  Dict& set(const char* key, T&& value) {
    Var k(key);
    Var v(std::forward<T>(value));
    api->godot_dictionary_set(&d_, k.get(), v.get());
    return *this;
  }
  Var take() { owned_ = false; return Var(std::move(d_)); }

 private:
  godot_dictionary d_;
  bool owned_ = true;
};

class List {
 public:
  List() { api->godot_array_new(&a_); }
  List(const List&) = delete;
  List& operator=(const List&) = delete;
  ~List() { if (owned_) api->godot_array_destroy(&a_); }
  void append(Var&& v) { api->godot_array_append(&a_, v.get()); }
  Var take() { owned_ = false; return Var(std::move(a_)); }

 private:
  godot_array a_;
  bool owned_ = true;
};

// Reading arguments. Each returns `fallback` for a Variant of another type (NIL included).
std::string toUtf8(const godot_variant* v);
// The strings of an Array or PoolStringArray (entries that are not strings as Godot prints them);
// empty for any other type.
std::vector<std::string> toStrings(const godot_variant* v);
double toNumber(const godot_variant* v, double fallback);
// dictionary[key] when the argument is a Dictionary holding it, else fallback.
double dictNumber(const godot_variant* dict, const char* key, double fallback);
// The bytes of a PoolByteArray argument, copied (empty for another type).
std::string toBytes(const godot_variant* v);

godot_rect2 rect(double x, double y, double w, double h);
godot_vector2 vec2(double x, double y);

}  // namespace hrtgd
