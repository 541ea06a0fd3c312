# tests/binary: the binary layer.
target_sources(hrt_tests PRIVATE file_reader_test.cpp format_version_test.cpp hrt_file_test.cpp open_compiled_test.cpp)
