# The tools: the hrt CLI, hrt-viewer, and what they share. In hrt's tree they link the libraries
# statically (hrt_core) and see only the public headers (include/): src/ is not on their include
# path. Configured on its own (cmake -S tools -DCMAKE_PREFIX_PATH=<installed hrt>), this folder
# builds the CLI against an installed package's shared libraries, which export hrt's API alone:
# tests/install does so to prove the tools need nothing else.
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.22)
  project(hrt_tools LANGUAGES C CXX)
  set(CMAKE_CXX_STANDARD 20)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  find_package(hrt REQUIRED)
  find_package(nlohmann_json 3 REQUIRED)
  find_path(CLI11_INCLUDE_DIR CLI/CLI.hpp REQUIRED)
  add_library(hrt_core INTERFACE)
  target_link_libraries(hrt_core INTERFACE hrt::hrt_import nlohmann_json::nlohmann_json)
  set(HRT_WARNINGS -Wall -Wextra -Werror)
  set(HRT_BUILD_VIEWER OFF)
  set(HRT_TOOLS_OUTPUT_DIR ${CMAKE_BINARY_DIR}/bin)   # not beside the generated hrt/ folder
else()
  set(HRT_TOOLS_OUTPUT_DIR ${PROJECT_BINARY_DIR})
endif()

# tools/report: JSON (the conformance schema) and text summaries of poses, for `hrt pose`,
# `hrt render` and the conformance tests.
add_library(hrt_report STATIC report/pose_report.cpp)
target_include_directories(hrt_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hrt_report PUBLIC hrt_core)
target_compile_options(hrt_report PRIVATE ${HRT_WARNINGS})

include(sources.cmake)   # HRT_TOOLS_COMMON_SOURCES, HRT_CLI_SOURCES

# `hrt --version` names the git revision the tree was configured from, when it is a git tree.
find_package(Git QUIET)
set(HRT_GIT_DESCRIBE "")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty --tags WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE HRT_GIT_DESCRIBE OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
endif()
configure_file(hrt/build_info.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/hrt/build_info.hpp @ONLY)

add_executable(hrt ${HRT_CLI_SOURCES})
target_include_directories(hrt PRIVATE common ${CMAKE_CURRENT_BINARY_DIR}/hrt)
target_include_directories(hrt SYSTEM PRIVATE ${CLI11_INCLUDE_DIR})
target_link_libraries(hrt PRIVATE hrt_report hrt_core)
target_compile_options(hrt PRIVATE ${HRT_WARNINGS})
# build/hrt, as scripts and docs name it (and not build/tools/hrt, which is a folder here).
set_target_properties(hrt PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${HRT_TOOLS_OUTPUT_DIR})

if(TARGET hrt_gl AND SDL2_FOUND AND IMGUI_FOUND)
  add_executable(hrt-viewer viewer/main.cpp viewer/export_watcher.cpp viewer/gl_window.cpp viewer/inspector.cpp
                 viewer/overlays.cpp viewer/screenshot.cpp viewer/sheet_textures.cpp viewer/sound_player.cpp
                 viewer/stage.cpp viewer/ui_script.cpp viewer/viewer_app.cpp viewer/viewer_panels.cpp
                 ${HRT_TOOLS_COMMON_SOURCES})
  target_include_directories(hrt-viewer PRIVATE common)
  # Third-party headers as SYSTEM includes: their warnings are not ours.
  target_include_directories(hrt-viewer SYSTEM PRIVATE ${CLI11_INCLUDE_DIR} ${SDL2_INCLUDE_DIRS} ${IMGUI_INCLUDE_DIRS})
  target_link_libraries(hrt-viewer PRIVATE hrt_gl hrt_core ${IMGUI_LINK_LIBRARIES} ${SDL2_LINK_LIBRARIES} ${CMAKE_DL_LIBS})
  target_compile_options(hrt-viewer PRIVATE ${HRT_WARNINGS} ${SDL2_CFLAGS_OTHER})
  set_target_properties(hrt-viewer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${HRT_TOOLS_OUTPUT_DIR})
elseif(HRT_BUILD_VIEWER)
  message(STATUS "hrt: SDL2 or Dear ImGui not found: no hrt-viewer")
endif()
