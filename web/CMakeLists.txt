# The WebAssembly build of hrt (docs/web.md). Configured by scripts/build-web.sh with emcmake and
# HRT_WEB_DEPS, the prefix scripts/web-deps.sh built (zlib, libzip, pugixml, polyclipping,
# GoogleTest for wasm, header-only stb/CLI11/nlohmann). Its own project rather than a branch of the
# top-level CMakeLists.txt: the native build's pkg-config lookups, install rules, viewer and
# sanitizer options have no meaning here.
#
# Targets:
#   hrt_web          dist/hrt.mjs + hrt.wasm: runtime and importer (folders, .tbg, .hrt)
#   hrt_web_runtime  dist/hrt-runtime.mjs + .wasm: the runtime alone, reading compiled .hrt files
#   hrt_cli_node     hrt-cli.js: the hrt CLI under node (NODERAWFS), for the pose comparison test
#   hrt_tests        hrt_tests.js: the unit tests under node (tests/web/run.sh)
cmake_minimum_required(VERSION 3.20)
project(hrt_web LANGUAGES C CXX)

if(NOT EMSCRIPTEN)
  message(FATAL_ERROR "web/CMakeLists.txt is for emscripten: scripts/build-web.sh configures it with emcmake")
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()
set(HRT_WEB_DEPS "" CACHE PATH "prefix built by scripts/web-deps.sh")
if(NOT EXISTS "${HRT_WEB_DEPS}/.complete")
  message(FATAL_ERROR "HRT_WEB_DEPS (${HRT_WEB_DEPS}) is not a prefix made by scripts/web-deps.sh")
endif()
get_filename_component(HRT_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/.. ABSOLUTE)

# Exceptions as WebAssembly exceptions (smaller and faster than emulating them in JS; Chromium
# and node 18+ run them). The library is optimised for speed (HRT_WEB_OPT, default -O2): at -Os
# emcc also turns inlining off (-fno-inline-functions, whatever -O follows), libc++'s per-element
# vector construction stays out of line, and the draw-data builder ran several times slower
# (docs/performance.md). -sINLINING_LIMIT=0 undoes what the consumers' -Os sets. The test
# programs stay at -Os.
set(HRT_WEB_OPT -O2 -sINLINING_LIMIT=0)
set(HRT_WEB_FLAGS -fwasm-exceptions)
set(HRT_WEB_WARNINGS -Wall -Wextra -Wno-sign-conversion)

add_library(hrt_web_deps INTERFACE)
target_include_directories(hrt_web_deps SYSTEM INTERFACE ${HRT_WEB_DEPS}/include ${HRT_WEB_DEPS}/include/stb)
target_link_libraries(hrt_web_deps INTERFACE ${HRT_WEB_DEPS}/lib/libzip.a ${HRT_WEB_DEPS}/lib/libz.a
                      ${HRT_WEB_DEPS}/lib/libpugixml.a ${HRT_WEB_DEPS}/lib/libpolyclipping.a)

configure_file(${HRT_ROOT}/capi/hrt.h ${CMAKE_CURRENT_BINARY_DIR}/include/hrt/hrt.h COPYONLY)
configure_file(${HRT_ROOT}/capi/hrt_import.h ${CMAKE_CURRENT_BINARY_DIR}/include/hrt/hrt_import.h COPYONLY)

# The library once, from the same per-folder source lists as the native build (../src/*/
# CMakeLists.txt add theirs to these two object libraries); the two modules differ in the C API's
# parts they link: the runtime's (capi/hrt_c.cpp: hrt_project_open* read compiled .hrt files
# only) or both (capi/hrt_import_c.cpp adds hrt_import_open*, folders and .tbg archives), and
# wasm-ld drops whatever the exported functions do not reach.
add_library(hrt_web_usage INTERFACE)   # what every user of the library compiles with
target_include_directories(hrt_web_usage INTERFACE ${HRT_ROOT}/include ${CMAKE_CURRENT_BINARY_DIR}/include)
target_link_libraries(hrt_web_usage INTERFACE hrt_web_deps)
target_compile_options(hrt_web_usage INTERFACE ${HRT_WEB_FLAGS} -Os)
foreach(objects IN ITEMS hrt_runtime_objects hrt_import_objects)
  add_library(${objects} OBJECT)
  target_include_directories(${objects} PRIVATE ${HRT_ROOT}/src)
  target_link_libraries(${objects} PRIVATE hrt_web_usage)
  target_compile_options(${objects} PRIVATE ${HRT_WEB_WARNINGS} ${HRT_WEB_OPT})
endforeach()
add_subdirectory(${HRT_ROOT}/src ${CMAKE_CURRENT_BINARY_DIR}/src)
add_library(hrt_web_core STATIC $<TARGET_OBJECTS:hrt_runtime_objects> $<TARGET_OBJECTS:hrt_import_objects>)
target_link_libraries(hrt_web_core PUBLIC hrt_web_usage)

add_library(hrt_web_capi_runtime STATIC ${HRT_ROOT}/capi/hrt_c.cpp)
target_link_libraries(hrt_web_capi_runtime PUBLIC hrt_web_core)
target_include_directories(hrt_web_capi_runtime PRIVATE ${HRT_ROOT}/src)
target_compile_options(hrt_web_capi_runtime PRIVATE ${HRT_WEB_WARNINGS} ${HRT_WEB_OPT})
add_library(hrt_web_capi STATIC ${HRT_ROOT}/capi/hrt_import_c.cpp)
target_link_libraries(hrt_web_capi PUBLIC hrt_web_capi_runtime)
target_include_directories(hrt_web_capi PRIVATE ${HRT_ROOT}/src)
target_compile_options(hrt_web_capi PRIVATE ${HRT_WEB_WARNINGS} ${HRT_WEB_OPT})

# Every hrt_* function of capi/hrt.h (the runtime module) and of capi/hrt_import.h too (the full
# one), plus malloc/free for the JS side's arguments.
function(hrt_exports_of header out)
  file(STRINGS ${header} lines REGEX "^HRT_API ")
  set(names)
  foreach(line IN LISTS lines)
    if(line MATCHES "(hrt_[a-z0-9_]+)\\(")
      list(APPEND names _${CMAKE_MATCH_1})
    endif()
  endforeach()
  set(${out} ${names} PARENT_SCOPE)
endfunction()
hrt_exports_of(${HRT_ROOT}/capi/hrt.h HRT_RUNTIME_EXPORTS)
hrt_exports_of(${HRT_ROOT}/capi/hrt_import.h HRT_IMPORT_EXPORTS)
list(JOIN HRT_RUNTIME_EXPORTS "," HRT_RUNTIME_EXPORT_LIST)
list(JOIN HRT_IMPORT_EXPORTS "," HRT_IMPORT_EXPORT_LIST)
set(HRT_MODULE_LINK
  -fwasm-exceptions ${HRT_WEB_OPT}
  -sMODULARIZE=1 -sEXPORT_ES6=1 -sEXPORT_NAME=createHrtModule -sENVIRONMENT=web,worker,node
  -sALLOW_MEMORY_GROWTH=1 -sINITIAL_MEMORY=33554432 -sTOTAL_STACK=1048576
  "-sEXPORTED_RUNTIME_METHODS=FS,UTF8ToString,stringToUTF8,lengthBytesUTF8"
  -sFILESYSTEM=1 -sDYNAMIC_EXECUTION=0 -sTEXTDECODER=2 --no-entry)

set(HRT_DIST ${CMAKE_CURRENT_BINARY_DIR}/dist)
file(MAKE_DIRECTORY ${HRT_DIST})
add_executable(hrt_web ${CMAKE_CURRENT_SOURCE_DIR}/src/module_main.cpp)
target_link_libraries(hrt_web PRIVATE -Wl,--whole-archive hrt_web_capi hrt_web_capi_runtime -Wl,--no-whole-archive hrt_web_core)
target_link_options(hrt_web PRIVATE ${HRT_MODULE_LINK} -sEXPORTED_FUNCTIONS=_malloc,_free,${HRT_RUNTIME_EXPORT_LIST},${HRT_IMPORT_EXPORT_LIST})
set_target_properties(hrt_web PROPERTIES OUTPUT_NAME hrt SUFFIX .mjs RUNTIME_OUTPUT_DIRECTORY ${HRT_DIST})

add_executable(hrt_web_runtime ${CMAKE_CURRENT_SOURCE_DIR}/src/module_main.cpp)
target_link_libraries(hrt_web_runtime PRIVATE -Wl,--whole-archive hrt_web_capi_runtime -Wl,--no-whole-archive hrt_web_core)
target_link_options(hrt_web_runtime PRIVATE ${HRT_MODULE_LINK} -sEXPORTED_FUNCTIONS=_malloc,_free,${HRT_RUNTIME_EXPORT_LIST})
set_target_properties(hrt_web_runtime PROPERTIES OUTPUT_NAME hrt-runtime SUFFIX .mjs RUNTIME_OUTPUT_DIRECTORY ${HRT_DIST})

# The CLI under node: NODERAWFS gives it the real file system, so `hrt pose` reads the demo folder
# as the native CLI does. Synchronous instantiation: node 18+ has a global fetch, which
# emscripten 3.1.6 would try on the .wasm file's path.
include(${HRT_ROOT}/tools/sources.cmake)   # HRT_CLI_SOURCES, as the native CLI's
set(HRT_GIT_DESCRIBE "")   # hrt --version under node names no git revision
configure_file(${HRT_ROOT}/tools/hrt/build_info.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/tools/hrt/build_info.hpp @ONLY)
add_executable(hrt_cli_node ${HRT_CLI_SOURCES} ${HRT_ROOT}/tools/report/pose_report.cpp)
target_include_directories(hrt_cli_node PRIVATE ${HRT_ROOT}/src ${HRT_ROOT}/tools ${HRT_ROOT}/tools/common
                           ${CMAKE_CURRENT_BINARY_DIR}/tools/hrt)
target_link_libraries(hrt_cli_node PRIVATE hrt_web_capi hrt_web_core)
target_link_options(hrt_cli_node PRIVATE -fwasm-exceptions -Os -sNODERAWFS=1 -sENVIRONMENT=node -sEXIT_RUNTIME=1 -sWASM_ASYNC_COMPILATION=0
                    -sALLOW_MEMORY_GROWTH=1 -sTOTAL_STACK=4194304)
set_target_properties(hrt_cli_node PROPERTIES OUTPUT_NAME hrt-cli SUFFIX .js)

option(HRT_WEB_TESTS "Build the unit tests for node" ON)
if(HRT_WEB_TESTS)
  # The native test folders' own lists (../tests/*/CMakeLists.txt add to a target named hrt_tests),
  # except the folders whose tests start processes or need what node's file system emulation
  # lacks (docs/web.md, "Tests", lists them and why): cli (but its GIF test, which needs no
  # process), viewer, capi, oom (a program of its own natively: it replaces operator new) and
  # install.
  add_executable(hrt_tests ${HRT_ROOT}/tests/cli/gif_test.cpp ${HRT_ROOT}/tools/common/gif.cpp
                 ${HRT_ROOT}/fuzz/fuzz_support.cpp ${HRT_ROOT}/tools/common/allocation_counter.cpp
                 ${HRT_ROOT}/tools/report/pose_report.cpp)
  foreach(folder IN ITEMS binary compile conformance errors eval image io playback render xml capi_threads capi_import)
    add_subdirectory(${HRT_ROOT}/tests/${folder} ${CMAKE_CURRENT_BINARY_DIR}/tests/${folder})
  endforeach()
  # Listed there but not built here: atomic and partial writes need a real disk's permissions and
  # rename; number_parsing_test itself calls std::from_chars / to_chars for double, which libc++ 13
  # lacks.
  set_source_files_properties(${HRT_ROOT}/tests/io/atomic_write_test.cpp ${HRT_ROOT}/tests/io/partial_write_test.cpp
                              ${HRT_ROOT}/tests/xml/number_parsing_test.cpp
                              TARGET_DIRECTORY hrt_tests PROPERTIES HEADER_FILE_ONLY ON)
  target_include_directories(hrt_tests PRIVATE ${HRT_ROOT}/src ${HRT_ROOT}/tests ${HRT_ROOT}/fuzz ${HRT_ROOT}/tools
                             ${HRT_ROOT}/tools/common)
  target_link_libraries(hrt_tests PRIVATE hrt_web_capi hrt_web_core ${HRT_WEB_DEPS}/lib/libgtest_main.a
                        ${HRT_WEB_DEPS}/lib/libgtest.a)
  target_compile_definitions(hrt_tests PRIVATE HRT_SOURCE_DIR="${HRT_ROOT}" HRT_CLI_PATH="")
  target_link_options(hrt_tests PRIVATE -fwasm-exceptions -Os -sNODERAWFS=1 -sENVIRONMENT=node -sEXIT_RUNTIME=1 -sWASM_ASYNC_COMPILATION=0
                      -sALLOW_MEMORY_GROWTH=1 -sTOTAL_STACK=8388608 -sMAXIMUM_MEMORY=4294967296)
  set_target_properties(hrt_tests PROPERTIES OUTPUT_NAME hrt_tests SUFFIX .js)
endif()
