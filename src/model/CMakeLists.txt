# model/ (runtime): the compiled project's types and the geometry compile and eval share.
target_sources(hrt_runtime_objects PRIVATE catmull_segment.cpp clip_data_cache.cpp error.cpp project.cpp relative_path.cpp)
