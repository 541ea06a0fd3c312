# image/ (runtime): PNG size, decode and encode (stb_image and stb_image_write, hidden inside the
# libraries).
target_sources(hrt_runtime_objects PRIVATE png.cpp png_chunks.cpp stb_impl.cpp)
if(HRT_SANITIZE OR HRT_FUZZ)
  # stb_image calls memcpy(NULL, p, 0) for an empty first IDAT chunk (fuzz/regressions/png/): a
  # harmless zero-length copy in third-party code, so that one check is off for its translation unit.
  set_source_files_properties(stb_impl.cpp TARGET_DIRECTORY hrt_runtime_objects PROPERTIES COMPILE_OPTIONS -fno-sanitize=nonnull-attribute)
endif()
