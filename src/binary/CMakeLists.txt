# binary/ (runtime): the .hrt image, opened from a path, bytes or a reader, and verified.
target_sources(hrt_runtime_objects PRIVATE file_reader.cpp input_kind.cpp open_compiled.cpp project_file.cpp project_image.cpp verify_model.cpp)
