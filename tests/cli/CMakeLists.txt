# tests/cli: the hrt CLI, run as a process, and its GIF encoder (tools/common/gif.cpp).
target_sources(hrt_tests PRIVATE cli_test.cpp gif_test.cpp partial_write_cli_test.cpp progress_test.cpp render_framing_test.cpp render_options_test.cpp render_streaming_test.cpp)
