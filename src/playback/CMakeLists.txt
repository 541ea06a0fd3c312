# playback/ (runtime): Timeline and ClipInstance.
target_sources(hrt_runtime_objects PRIVATE clip_instance.cpp instance_props.cpp instance_queries.cpp timeline.cpp)
