# tests/binary: the binary layer.
target_sources(hrt_tests PRIVATE hrt_file_test.cpp open_compiled_test.cpp)
