# tests/eval: the eval layer.
target_sources(hrt_tests PRIVATE allocation_test.cpp bezier_solve_test.cpp catmull_distances_test.cpp blend_state_test.cpp channel_defaults_test.cpp clip_pose_test.cpp curve_rules_test.cpp curves_test.cpp deform_test.cpp)
