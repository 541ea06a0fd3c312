# Source lists of the tools, for tools/CMakeLists.txt and for the WebAssembly build's CLI under
# node (web/CMakeLists.txt): one list each, so that a file added here is built in both.
#   HRT_TOOLS_COMMON_SOURCES  tools/common: option parsing and view framing shared by the CLI and
#                             hrt-viewer (the counting operator new, allocation_counter.cpp, is
#                             linked only into what reports allocations: hrt bench, the tests)
#   HRT_CLI_SOURCES           the hrt CLI, common sources included
set(HRT_TOOLS_COMMON_SOURCES common/model_names.cpp common/png_output.cpp common/render_framing.cpp
    common/text_label.cpp)
list(TRANSFORM HRT_TOOLS_COMMON_SOURCES PREPEND ${CMAKE_CURRENT_LIST_DIR}/)
set(HRT_CLI_SOURCES hrt/main.cpp hrt/commands.cpp hrt/bench_command.cpp hrt/convert_command.cpp hrt/info_command.cpp
    hrt/output_name.cpp hrt/play_command.cpp hrt/pose_command.cpp hrt/progress.cpp hrt/render_command.cpp
    hrt/validate_command.cpp hrt/version.cpp common/gif.cpp common/allocation_counter.cpp)
list(TRANSFORM HRT_CLI_SOURCES PREPEND ${CMAKE_CURRENT_LIST_DIR}/)
list(APPEND HRT_CLI_SOURCES ${HRT_TOOLS_COMMON_SOURCES})
