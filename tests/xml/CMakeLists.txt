# tests/xml: the xml layer.
target_sources(hrt_tests PRIVATE animation_reader_test.cpp drawing_animation_reader_test.cpp left_out_elements_test.cpp number_parsing_test.cpp robustness_test.cpp samples_test.cpp skeleton_reader_test.cpp sprite_reader_test.cpp stage_reader_test.cpp)
