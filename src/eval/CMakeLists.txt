# eval/ (runtime): clip poses, curves, bone weights.
target_sources(hrt_runtime_objects PRIVATE bezier_solve.cpp clip_plan.cpp clip_pose.cpp curves.cpp deform.cpp node_channels.cpp)
