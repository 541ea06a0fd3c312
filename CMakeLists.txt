cmake_minimum_required(VERSION 3.22)   # 3.22: gtest_discover_tests(TEST_FILTER), which labels the thread tests
project(hrt VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

option(HRT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HRT_SANITIZE_THREAD "Build with ThreadSanitizer (test.sh runs the Thread tests with it)" OFF)
option(HRT_BUILD_TESTS "Build the test suite" ON)
option(HRT_BUILD_BENCH "Build the benchmarks" ON)
option(HRT_WERROR "Treat warnings as errors" OFF)

set(HRT_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC 12 reports std::string members of brace-initialised aggregates as maybe-uninitialized and std::string appends as -Wrestrict at -O2+
  # (a known false positive); clang builds keep the check.
  list(APPEND HRT_WARNINGS -Wno-maybe-uninitialized -Wno-restrict)
endif()
if(HRT_WERROR)
  list(APPEND HRT_WARNINGS -Werror)
endif()
if(HRT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

if(HRT_SANITIZE_THREAD)
  if(HRT_SANITIZE)
    message(FATAL_ERROR "HRT_SANITIZE_THREAD and HRT_SANITIZE cannot be combined (TSan and ASan exclude each other)")
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

option(HRT_FUZZ "Build the libFuzzer targets in fuzz/ (needs clang; the libraries are instrumented)" OFF)
if(HRT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang" OR NOT CMAKE_C_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "HRT_FUZZ needs clang: -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
  endif()
  set(HRT_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(PUGIXML REQUIRED IMPORTED_TARGET pugixml)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)
pkg_check_modules(POLYCLIPPING REQUIRED IMPORTED_TARGET polyclipping)
find_package(nlohmann_json 3 REQUIRED)
find_path(STB_INCLUDE_DIR stb_image.h PATH_SUFFIXES stb REQUIRED)
find_path(CLI11_INCLUDE_DIR CLI/CLI.hpp REQUIRED)

include(GNUInstallDirs)

# Two libraries (docs/architecture.md, docs/packaging.md):
#   hrt_runtime  model, binary (.hrt), image (PNG), eval, render, playback and the C API's runtime
#                part (hrt.h). No XML, no archives: it needs no pugixml, libzip or polyclipping.
#   hrt_import   io, xml, compile (loading exports, convert, loose-sprite packing), outline
#                polygons and the C API's importer part (hrt_import.h); built over hrt_runtime.
# Each is compiled once, position-independent and with hidden visibility (only HRT_API
# declarations are exported, include/hrt/export.hpp), into an OBJECT library, then made into a
# shared and a static library. src/<layer>/CMakeLists.txt and capi/CMakeLists.txt list the sources.
# Consumers write #include <hrt/hrt.h> (its installed place); the build tree gets the same path.
configure_file(capi/hrt.h ${CMAKE_CURRENT_BINARY_DIR}/include/hrt/hrt.h COPYONLY)
configure_file(capi/hrt_import.h ${CMAKE_CURRENT_BINARY_DIR}/include/hrt/hrt_import.h COPYONLY)
set(HRT_PUBLIC_INCLUDES $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
add_library(hrt_runtime_objects OBJECT)
add_library(hrt_import_objects OBJECT)
foreach(objects IN ITEMS hrt_runtime_objects hrt_import_objects)
  target_include_directories(${objects} PUBLIC ${HRT_PUBLIC_INCLUDES} PRIVATE src)
  target_include_directories(${objects} SYSTEM PRIVATE ${STB_INCLUDE_DIR})
  target_compile_options(${objects} PRIVATE ${HRT_WARNINGS})
  set_target_properties(${objects} PROPERTIES POSITION_INDEPENDENT_CODE ON C_VISIBILITY_PRESET hidden
                        CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
endforeach()
target_link_libraries(hrt_runtime_objects PRIVATE Threads::Threads)
target_link_libraries(hrt_import_objects PRIVATE PkgConfig::PUGIXML PkgConfig::LIBZIP PkgConfig::POLYCLIPPING)
if(HRT_FUZZ)
  # The fuzz tree instruments the libraries themselves (and nothing else uses them there).
  foreach(objects IN ITEMS hrt_runtime_objects hrt_import_objects)
    target_compile_options(${objects} PRIVATE ${HRT_FUZZ_SANITIZERS} -fsanitize=fuzzer-no-link -g)
  endforeach()
endif()
add_subdirectory(src)
add_subdirectory(capi)

# Shared libraries: SONAME libhrt_runtime.so.0 / libhrt_import.so.0 while hrt is 0.x (the ABI
# policy is in docs/packaging.md). Static ones: libhrt_runtime.a, libhrt_import.a.
add_library(hrt_runtime SHARED $<TARGET_OBJECTS:hrt_runtime_objects>)
add_library(hrt_runtime_static STATIC $<TARGET_OBJECTS:hrt_runtime_objects>)
add_library(hrt_import SHARED $<TARGET_OBJECTS:hrt_import_objects>)
add_library(hrt_import_static STATIC $<TARGET_OBJECTS:hrt_import_objects>)
foreach(lib IN ITEMS hrt_runtime hrt_runtime_static hrt_import hrt_import_static)
  string(REGEX REPLACE "_static$" "" name ${lib})
  set_target_properties(${lib} PROPERTIES OUTPUT_NAME ${name} EXPORT_NAME ${lib})
  target_include_directories(${lib} PUBLIC ${HRT_PUBLIC_INCLUDES})
  target_compile_features(${lib} PUBLIC cxx_std_20)
endforeach()
set_target_properties(hrt_runtime hrt_import PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
# The shared libraries link their dependencies themselves and refuse undefined symbols (what one
# leaves to the other must be exported by it).
target_link_options(hrt_runtime PRIVATE -Wl,--no-undefined)
target_link_options(hrt_import PRIVATE -Wl,--no-undefined)
target_link_libraries(hrt_runtime PRIVATE Threads::Threads)
target_link_libraries(hrt_import PUBLIC hrt_runtime PRIVATE PkgConfig::PUGIXML PkgConfig::LIBZIP PkgConfig::POLYCLIPPING)
# Static: what they need becomes part of their link interface (hrtConfig.cmake finds it).
target_link_libraries(hrt_runtime_static PUBLIC Threads::Threads)
target_link_libraries(hrt_import_static PUBLIC hrt_runtime_static PkgConfig::PUGIXML PkgConfig::LIBZIP PkgConfig::POLYCLIPPING)
foreach(lib IN ITEMS hrt_runtime hrt_runtime_static hrt_import hrt_import_static)
  add_library(hrt::${lib} ALIAS ${lib})
endforeach()
# Everything, static: what the CLI, the tests and the benchmarks link. The test oracles use
# nlohmann-json through it; installed consumers do not need it.
add_library(hrt_core INTERFACE)
target_link_libraries(hrt_core INTERFACE hrt_import_static $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)

# The OpenGL 3.3 backend (hrt_gl), hrt-viewer and the SDL2 example: built when libepoxy (GL
# loader), SDL2 and Dear ImGui are found (scripts/install-deps.sh installs them).
option(HRT_BUILD_VIEWER "Build the GL backend, hrt-viewer and examples/sdl2 when their libraries are found" ON)
if(HRT_BUILD_VIEWER)
  pkg_check_modules(EPOXY IMPORTED_TARGET epoxy)
  pkg_check_modules(SDL2 IMPORTED_TARGET sdl2)
  pkg_check_modules(IMGUI IMPORTED_TARGET imgui)
endif()
if(HRT_BUILD_VIEWER AND EPOXY_FOUND)
  add_subdirectory(src/render/gl)
else()
  message(STATUS "hrt: libepoxy not found: no OpenGL backend, viewer or SDL2 example")
endif()
# The CLI (tools/hrt), hrt-viewer (tools/viewer), what they share (tools/common, tools/report).
add_subdirectory(tools)
if(SDL2_FOUND)
  add_executable(hrt_example_sdl2 examples/sdl2/main.cpp)
  target_include_directories(hrt_example_sdl2 SYSTEM PRIVATE ${SDL2_INCLUDE_DIRS})
  target_link_libraries(hrt_example_sdl2 PRIVATE hrt_core ${SDL2_LINK_LIBRARIES})
  target_compile_options(hrt_example_sdl2 PRIVATE ${HRT_WARNINGS} ${SDL2_CFLAGS_OTHER})
endif()

# Installation: headers, the libraries (shared and static), hrt_gl with its header, the CLI, a
# CMake package (find_package(hrt): hrt::hrt_runtime, hrt::hrt_import, their _static variants,
# hrt::hrt_gl; hrt::hrt and hrt::hrt_static as before) and hrt.pc / hrt_runtime.pc. Both kinds of
# file are relocatable: they find the prefix from where they are. docs/packaging.md.
install(DIRECTORY include/hrt DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT development FILES_MATCHING PATTERN "*.hpp"
        PATTERN "gl_renderer.hpp" EXCLUDE)
install(FILES capi/hrt.h capi/hrt_import.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hrt COMPONENT development)
install(TARGETS hrt_runtime hrt_import EXPORT hrtTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT runtime
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS hrt_runtime_static EXPORT hrtRuntimeStaticTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS hrt_import_static EXPORT hrtStaticTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
if(TARGET hrt_gl)
  install(FILES include/hrt/gl_renderer.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hrt COMPONENT development)
  install(TARGETS hrt_gl EXPORT hrtGlTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development
          INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endif()
install(TARGETS hrt RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT tools)
if(TARGET hrt-viewer)
  install(TARGETS hrt-viewer RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT tools)
endif()
set(HRT_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/hrt)
install(EXPORT hrtTargets NAMESPACE hrt:: DESTINATION ${HRT_CMAKE_DIR} COMPONENT development)
install(EXPORT hrtRuntimeStaticTargets NAMESPACE hrt:: DESTINATION ${HRT_CMAKE_DIR} COMPONENT development)
install(EXPORT hrtStaticTargets NAMESPACE hrt:: DESTINATION ${HRT_CMAKE_DIR} COMPONENT development)
if(TARGET hrt_gl)
  install(EXPORT hrtGlTargets NAMESPACE hrt:: DESTINATION ${HRT_CMAKE_DIR} COMPONENT development)
endif()
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/hrtConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/hrtConfig.cmake
                              INSTALL_DESTINATION ${HRT_CMAKE_DIR})
# 0.x: a new minor version may break the API.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/hrtConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/hrtConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/hrtConfigVersion.cmake
        DESTINATION ${HRT_CMAKE_DIR} COMPONENT development)
file(RELATIVE_PATH HRT_PC_PREFIX_FROM_PCDIR /${CMAKE_INSTALL_LIBDIR}/pkgconfig /)
string(REGEX REPLACE "/$" "" HRT_PC_PREFIX_FROM_PCDIR "${HRT_PC_PREFIX_FROM_PCDIR}")
foreach(pc IN ITEMS hrt hrt_runtime)
  configure_file(cmake/${pc}.pc.in ${CMAKE_CURRENT_BINARY_DIR}/${pc}.pc @ONLY)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/${pc}.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig COMPONENT development)
endforeach()
include(cmake/packaging.cmake)

# libFuzzer targets (fuzz/CMakeLists.txt, fuzz/README.md, scripts/fuzz.sh): build-fuzz/ only.
if(HRT_FUZZ)
  add_subdirectory(fuzz)
endif()

if(HRT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(HRT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
