# tests/capi_import: the C API's importer part (hrt_import.h) on bytes in memory.
target_sources(hrt_tests PRIVATE read_archive_file_test.cpp)
