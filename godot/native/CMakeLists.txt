# The native library of the Godot addon (docs/godot.md): libhrt_godot.so, one shared object with
# hrt's static libraries (built PIC in the main tree: the importer, for .tbg exports, over the
# runtime) inside it. Configured by scripts/build-godot.sh:
#   -DGODOT_HEADERS=<scripts/godot-deps.sh's include folder>
#   -DHRT_BUILD_DIR=<a configured and built main tree (libhrt_import.a, libhrt_runtime.a,
#                    include/hrt/hrt.h, include/hrt/hrt_import.h)>
cmake_minimum_required(VERSION 3.20)
project(hrt_godot CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT GODOT_HEADERS OR NOT HRT_BUILD_DIR)
  message(FATAL_ERROR "set GODOT_HEADERS and HRT_BUILD_DIR (scripts/build-godot.sh does)")
endif()
find_package(PkgConfig REQUIRED)
pkg_check_modules(HRT_DEPS REQUIRED IMPORTED_TARGET pugixml libzip polyclipping)
find_package(Threads REQUIRED)

add_library(hrt_godot SHARED canvas_calls.cpp draw_segments.cpp godot_api.cpp library.cpp player_class.cpp
            project_class.cpp project_source.cpp)
# The GDNative headers are the engine's: not held to hrt's warning flags.
target_include_directories(hrt_godot SYSTEM PRIVATE ${GODOT_HEADERS})
# The C API's headers as installed (<hrt/hrt.h>, <hrt/hrt_import.h>), from the build tree.
target_include_directories(hrt_godot PRIVATE ${HRT_BUILD_DIR}/include)
target_compile_options(hrt_godot PRIVATE -Wall -Wextra -Werror)
# Only the GDNative entry points leave the library; hrt's own symbols stay inside it.
set_target_properties(hrt_godot PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_link_libraries(hrt_godot PRIVATE ${HRT_BUILD_DIR}/libhrt_import.a ${HRT_BUILD_DIR}/libhrt_runtime.a
                      PkgConfig::HRT_DEPS Threads::Threads
                      -Wl,--exclude-libs,ALL -Wl,--as-needed)
