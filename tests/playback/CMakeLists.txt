# tests/playback: the playback layer.
target_sources(hrt_tests PRIVATE clip_instance_test.cpp hostile_values_test.cpp new_instance_test.cpp timeline_test.cpp)
