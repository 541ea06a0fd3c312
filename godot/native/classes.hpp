// The two NativeScript classes of the addon (both extend Reference; addons/hrt/*.gdns):
//   HrtProject  one loaded export (project_class.cpp), shared by every character that plays it;
//   HrtPlayer   one playing character over an HrtProject (player_class.cpp).
// The Node2D the user sees, HarmonyCharacter, is GDScript (addons/hrt/harmony_character.gd) over
// these: the native side evaluates and prepares arrays, the script talks to the VisualServer.
#pragma once

#include <hrt/hrt.h>

#include <cstdint>
#include <string>

#include "godot_api.hpp"

namespace hrtgd {

// User data of an HrtProject. `tag` first: an object of another NativeScript class has other
// user data, and projectOf() must tell them apart.
struct ProjectData {
  static constexpr uint32_t kTag = 0x48725072;   // "HrPr"
  uint32_t tag = kTag;
  hrt_project* project = nullptr;
  std::string name;      // the export's file name, for messages
  std::string archive;   // a .tbg's bytes, for its sounds (read_file); empty for a .hrt
  std::string error;     // of the last failing call (last_error())
};

void registerProjectClass(void* handle);
void registerPlayerClass(void* handle);

// The project of an HrtProject instance passed as a method argument, or null (not one, or empty).
hrt_project* projectOf(const godot_variant* v);

// Registers method `name` of class `cls` (a static function with the NativeScript signature).
using Method = godot_variant (*)(godot_object*, void*, void*, int, godot_variant**);
void registerMethod(void* handle, const char* cls, const char* name, Method m);

}  // namespace hrtgd
