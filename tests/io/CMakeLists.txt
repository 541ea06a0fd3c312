# tests/io: the io layer.
target_sources(hrt_tests PRIVATE atomic_write_test.cpp directory_source_test.cpp partial_write_test.cpp zip_source_test.cpp)
