# tests/compile: the compile layer.
target_sources(hrt_tests PRIVATE bad_input_test.cpp curve_sharing_test.cpp export_files_test.cpp export_paths_test.cpp fuzz_regressions_test.cpp load_clips_test.cpp load_memory_test.cpp loose_sprites_test.cpp skeleton_builder_test.cpp texture_pages_test.cpp weight_frames_test.cpp)
