# tests/capi_threads: the C API from several threads.
target_sources(hrt_tests PRIVATE capi_thread_test.cpp)
