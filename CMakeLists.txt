cmake_minimum_required(VERSION 3.20)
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
  # stb_image calls memcpy(NULL, p, 0) for an empty first IDAT chunk (fuzz/regressions/png/): a
  # harmless zero-length copy in third-party code, so that one check is off for its translation unit.
  set_source_files_properties(src/io/stb_impl.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=nonnull-attribute)
endif()

if(HRT_SANITIZE_THREAD)
  if(HRT_SANITIZE)
    message(FATAL_ERROR "HRT_SANITIZE_THREAD and HRT_SANITIZE cannot be combined (TSan and ASan exclude each other)")
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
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

# The library: every layer under src/ (one folder per layer, see docs/architecture.md) and the C API
# (capi/). Compiled once, position-independent, into an OBJECT library; hrt_core (static, libhrt.a,
# exported as hrt::hrt_static) and hrt_shared (libhrt.so, exported as hrt::hrt) are both made of
# those objects. The CLI, tests and benchmarks link hrt_core. See docs/packaging.md.
file(GLOB_RECURSE HRT_SOURCES CONFIGURE_DEPENDS src/*.cpp)
# The OpenGL backend is its own optional target (hrt_gl below): the core never depends on GL.
list(FILTER HRT_SOURCES EXCLUDE REGEX "/src/render/gl/")
# Consumers write #include <hrt/hrt.h> (its installed place); the build tree gets the same path.
configure_file(capi/hrt.h ${CMAKE_CURRENT_BINARY_DIR}/include/hrt/hrt.h COPYONLY)
set(HRT_PUBLIC_INCLUDES $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
add_library(hrt_objects OBJECT ${HRT_SOURCES} capi/hrt_c.cpp)
target_include_directories(hrt_objects PUBLIC ${HRT_PUBLIC_INCLUDES} PRIVATE src)
target_include_directories(hrt_objects SYSTEM PRIVATE ${STB_INCLUDE_DIR})
target_link_libraries(hrt_objects PRIVATE PkgConfig::PUGIXML PkgConfig::LIBZIP PkgConfig::POLYCLIPPING Threads::Threads)
target_compile_options(hrt_objects PRIVATE ${HRT_WARNINGS})
set_target_properties(hrt_objects PROPERTIES POSITION_INDEPENDENT_CODE ON)

foreach(lib IN ITEMS hrt_core hrt_shared)
  if(lib STREQUAL hrt_core)
    add_library(${lib} STATIC $<TARGET_OBJECTS:hrt_objects>)
    set_target_properties(${lib} PROPERTIES EXPORT_NAME hrt_static)
  else()
    add_library(${lib} SHARED $<TARGET_OBJECTS:hrt_objects>)
    set_target_properties(${lib} PROPERTIES EXPORT_NAME hrt VERSION ${PROJECT_VERSION}
                          SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
  endif()
  set_target_properties(${lib} PROPERTIES OUTPUT_NAME hrt)
  target_include_directories(${lib} PUBLIC ${HRT_PUBLIC_INCLUDES})
  target_compile_features(${lib} PUBLIC cxx_std_20)
  # Static: pugixml, libzip and polyclipping become part of the link interface (hrtConfig.cmake
  # finds them).
  target_link_libraries(${lib} PRIVATE PkgConfig::PUGIXML PkgConfig::LIBZIP PkgConfig::POLYCLIPPING Threads::Threads)
endforeach()
# The test oracles use nlohmann-json through hrt_core; installed consumers do not need it.
target_link_libraries(hrt_core PUBLIC $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
add_library(hrt::hrt ALIAS hrt_shared)
add_library(hrt::hrt_static ALIAS hrt_core)

# The command-line tool.
# tools/common: option parsing and view framing shared with hrt-viewer.
file(GLOB HRT_TOOLS_COMMON_SOURCES CONFIGURE_DEPENDS tools/common/*.cpp)
# The counting operator new is linked only into what reports allocations (hrt bench, the tests).
list(REMOVE_ITEM HRT_TOOLS_COMMON_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/tools/common/allocation_counter.cpp)
file(GLOB HRT_CLI_SOURCES CONFIGURE_DEPENDS tools/hrt/*.cpp)
add_executable(hrt ${HRT_CLI_SOURCES} ${HRT_TOOLS_COMMON_SOURCES} tools/common/allocation_counter.cpp)
target_include_directories(hrt PRIVATE src tools/common)
target_include_directories(hrt SYSTEM PRIVATE ${CLI11_INCLUDE_DIR})
target_link_libraries(hrt PRIVATE hrt_core)
target_compile_options(hrt PRIVATE ${HRT_WARNINGS})

# The OpenGL 3.3 backend (hrt_gl), hrt-viewer and the SDL2 example: built when libepoxy (GL
# loader), SDL2 and Dear ImGui are found (scripts/install-deps.sh installs them).
option(HRT_BUILD_VIEWER "Build the GL backend, hrt-viewer and examples/sdl2 when their libraries are found" ON)
if(HRT_BUILD_VIEWER)
  pkg_check_modules(EPOXY IMPORTED_TARGET epoxy)
  pkg_check_modules(SDL2 IMPORTED_TARGET sdl2)
  pkg_check_modules(IMGUI IMPORTED_TARGET imgui)
endif()
if(HRT_BUILD_VIEWER AND EPOXY_FOUND)
  file(GLOB HRT_GL_SOURCES CONFIGURE_DEPENDS src/render/gl/*.cpp)
  add_library(hrt_gl STATIC ${HRT_GL_SOURCES})
  target_include_directories(hrt_gl PRIVATE src)
  target_link_libraries(hrt_gl PUBLIC hrt_core PkgConfig::EPOXY)
  target_compile_options(hrt_gl PRIVATE ${HRT_WARNINGS})
else()
  message(STATUS "hrt: libepoxy not found: no OpenGL backend, viewer or SDL2 example")
endif()
if(TARGET hrt_gl AND SDL2_FOUND AND IMGUI_FOUND)
  file(GLOB HRT_VIEWER_SOURCES CONFIGURE_DEPENDS tools/viewer/*.cpp)
  add_executable(hrt-viewer ${HRT_VIEWER_SOURCES} ${HRT_TOOLS_COMMON_SOURCES})
  target_include_directories(hrt-viewer PRIVATE src tools/common)
  # Third-party headers as SYSTEM includes: their warnings are not ours.
  target_include_directories(hrt-viewer SYSTEM PRIVATE ${CLI11_INCLUDE_DIR} ${SDL2_INCLUDE_DIRS} ${IMGUI_INCLUDE_DIRS})
  target_link_libraries(hrt-viewer PRIVATE hrt_gl ${IMGUI_LINK_LIBRARIES} ${SDL2_LINK_LIBRARIES} ${CMAKE_DL_LIBS})
  target_compile_options(hrt-viewer PRIVATE ${HRT_WARNINGS} ${SDL2_CFLAGS_OTHER})
elseif(HRT_BUILD_VIEWER)
  message(STATUS "hrt: SDL2 or Dear ImGui not found: no hrt-viewer")
endif()
if(SDL2_FOUND)
  add_executable(hrt_example_sdl2 examples/sdl2/main.cpp)
  target_include_directories(hrt_example_sdl2 SYSTEM PRIVATE ${SDL2_INCLUDE_DIRS})
  target_link_libraries(hrt_example_sdl2 PRIVATE hrt_core ${SDL2_LINK_LIBRARIES})
  target_compile_options(hrt_example_sdl2 PRIVATE ${HRT_WARNINGS} ${SDL2_CFLAGS_OTHER})
endif()

# Installation: headers, both libraries, the CLI, a CMake package (find_package(hrt): hrt::hrt,
# hrt::hrt_static) and hrt.pc. Both files are relocatable: they find the prefix from where they are.
# gl_renderer.hpp stays out until hrt_gl itself is installed.
install(DIRECTORY include/hrt DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp"
        PATTERN "gl_renderer.hpp" EXCLUDE)
install(FILES capi/hrt.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hrt)
install(TARGETS hrt_shared EXPORT hrtTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS hrt_core EXPORT hrtStaticTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS hrt RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(TARGET hrt-viewer)
  install(TARGETS hrt-viewer RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
set(HRT_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/hrt)
install(EXPORT hrtTargets NAMESPACE hrt:: DESTINATION ${HRT_CMAKE_DIR})
install(EXPORT hrtStaticTargets NAMESPACE hrt:: DESTINATION ${HRT_CMAKE_DIR})
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/hrtConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/hrtConfig.cmake
                              INSTALL_DESTINATION ${HRT_CMAKE_DIR})
# 0.x: a new minor version may break the API.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/hrtConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/hrtConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/hrtConfigVersion.cmake
        DESTINATION ${HRT_CMAKE_DIR})
file(RELATIVE_PATH HRT_PC_PREFIX_FROM_PCDIR /${CMAKE_INSTALL_LIBDIR}/pkgconfig /)
string(REGEX REPLACE "/$" "" HRT_PC_PREFIX_FROM_PCDIR "${HRT_PC_PREFIX_FROM_PCDIR}")
configure_file(cmake/hrt.pc.in ${CMAKE_CURRENT_BINARY_DIR}/hrt.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/hrt.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# libFuzzer targets (fuzz/README.md, scripts/fuzz.sh); clang only. The library is compiled a second
# time, instrumented for coverage and with ASan + UBSan (hrt_fuzz_core), so hrt_core, the CLI and
# the tests of the same tree are unchanged. Build them with the `hrt_fuzz` target.
option(HRT_FUZZ "Build the libFuzzer targets in fuzz/ (needs clang)" OFF)
if(HRT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang" OR NOT CMAKE_C_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "HRT_FUZZ needs clang: -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
  endif()
  set(HRT_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  # stb_image calls memcpy(NULL, p, 0) for an empty first IDAT chunk (UBSan nonnull-attribute,
  # fuzz/regressions/png/): until src/io/stb_impl.cpp avoids it, that one check is off there.
  add_library(hrt_fuzz_stb OBJECT src/io/stb_impl.cpp)
  target_include_directories(hrt_fuzz_stb PRIVATE src)
  target_include_directories(hrt_fuzz_stb SYSTEM PRIVATE ${STB_INCLUDE_DIR})
  target_compile_options(hrt_fuzz_stb PRIVATE ${HRT_WARNINGS} ${HRT_FUZZ_SANITIZERS} -fsanitize=fuzzer-no-link -g
                         -fno-sanitize=nonnull-attribute)
  set(HRT_FUZZ_LIB_SOURCES ${HRT_SOURCES})
  list(FILTER HRT_FUZZ_LIB_SOURCES EXCLUDE REGEX "/src/io/stb_impl\\.cpp$")
  add_library(hrt_fuzz_core STATIC ${HRT_FUZZ_LIB_SOURCES} $<TARGET_OBJECTS:hrt_fuzz_stb>)
  target_include_directories(hrt_fuzz_core PUBLIC include src)
  target_include_directories(hrt_fuzz_core SYSTEM PRIVATE ${STB_INCLUDE_DIR})
  target_link_libraries(hrt_fuzz_core PRIVATE PkgConfig::PUGIXML PkgConfig::LIBZIP PUBLIC nlohmann_json::nlohmann_json)
  target_compile_options(hrt_fuzz_core PRIVATE ${HRT_WARNINGS} PUBLIC ${HRT_FUZZ_SANITIZERS} -fsanitize=fuzzer-no-link -g)
  target_link_options(hrt_fuzz_core PUBLIC -fsanitize=address,undefined)

  add_library(hrt_fuzz_support STATIC fuzz/fuzz_support.cpp fuzz/xml_mutator.cpp)
  target_include_directories(hrt_fuzz_support PUBLIC fuzz)
  target_link_libraries(hrt_fuzz_support PUBLIC hrt_fuzz_core)
  target_compile_options(hrt_fuzz_support PRIVATE ${HRT_WARNINGS})

  set(HRT_FUZZ_TARGETS stage_xml skeleton_xml animation_xml drawing_animation_xml sprite_sheets_xml
      sprite_crop project_xml tbg_zip hrt_file png)
  add_custom_target(hrt_fuzz)
  foreach(name IN LISTS HRT_FUZZ_TARGETS)
    add_executable(fuzz_${name} fuzz/fuzz_${name}.cpp)
    target_link_libraries(fuzz_${name} PRIVATE hrt_fuzz_support)
    target_compile_options(fuzz_${name} PRIVATE ${HRT_WARNINGS} -fsanitize=fuzzer)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    add_dependencies(hrt_fuzz fuzz_${name})
  endforeach()
endif()

if(HRT_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  file(GLOB_RECURSE HRT_TEST_SOURCES CONFIGURE_DEPENDS tests/*.cpp)
  # tests/capi/ and tests/oom/ have programs of their own (their CMakeLists.txt).
  list(FILTER HRT_TEST_SOURCES EXCLUDE REGEX "/tests/(capi|oom)/")
  if(HRT_SANITIZE_THREAD)
    # The ThreadSanitizer tree only runs the multi-threaded tests (test.sh: ctest -R Thread), which
    # by convention have "Thread" in their suite or test name: build just the files declaring one.
    set(HRT_THREAD_TEST_SOURCES)
    foreach(test_source IN LISTS HRT_TEST_SOURCES)
      file(STRINGS ${test_source} thread_tests REGEX "^[ \t]*TEST(_F|_P)?\\([^)]*Thread")
      if(thread_tests)
        list(APPEND HRT_THREAD_TEST_SOURCES ${test_source})
      endif()
    endforeach()
    set(HRT_TEST_SOURCES ${HRT_THREAD_TEST_SOURCES})
  endif()
  # fuzz_support: the fuzzers' in-memory export and input container, to replay their regressions.
  # allocation_counter: the counting operator new the allocation tests read (as hrt bench does).
  add_executable(hrt_tests ${HRT_TEST_SOURCES} fuzz/fuzz_support.cpp tools/common/allocation_counter.cpp)
  target_include_directories(hrt_tests PRIVATE src tests fuzz tools/common)
  target_include_directories(hrt_tests SYSTEM PRIVATE ${STB_INCLUDE_DIR})
  target_link_libraries(hrt_tests PRIVATE hrt_core GTest::gtest GTest::gtest_main PkgConfig::LIBZIP PkgConfig::PUGIXML)
  target_compile_options(hrt_tests PRIVATE ${HRT_WARNINGS})
  target_compile_definitions(hrt_tests PRIVATE
    HRT_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    HRT_CLI_PATH="$<TARGET_FILE:hrt>")
  add_dependencies(hrt_tests hrt)
  if(TARGET hrt-viewer)
    # tests/viewer run the viewer under Xvfb; without it they report themselves as skipped.
    target_compile_definitions(hrt_tests PRIVATE HRT_VIEWER_PATH="$<TARGET_FILE:hrt-viewer>")
    add_dependencies(hrt_tests hrt-viewer)
  endif()
  include(GoogleTest)
  gtest_discover_tests(hrt_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
  add_subdirectory(tests/capi)
  add_subdirectory(tests/oom)
  add_subdirectory(tests/install)
  add_subdirectory(tests/headers)
endif()

if(HRT_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    file(GLOB HRT_BENCH_SOURCES CONFIGURE_DEPENDS bench/*.cpp)
    if(HRT_BENCH_SOURCES)
      add_executable(hrt_bench ${HRT_BENCH_SOURCES})
      target_include_directories(hrt_bench PRIVATE src)
      target_link_libraries(hrt_bench PRIVATE hrt_core benchmark::benchmark)
      target_compile_definitions(hrt_bench PRIVATE HRT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
    endif()
  endif()
endif()
