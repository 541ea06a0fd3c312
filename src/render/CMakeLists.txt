# render/ (runtime): draw data, the software rasteriser, crowds, bounds, hulls, sheet images.
# render/outline/ (outline polygons, which need polyclipping) is the importer's; render/gl/ is
# hrt_gl, built when libepoxy is found (../../CMakeLists.txt).
target_sources(hrt_runtime_objects PRIVATE bounds.cpp clip_bounds.cpp collider_shapes.cpp crowd.cpp draw_data.cpp
               mesh_append.cpp raster_png.cpp sheet_image.cpp skin_kernels.cpp skin_plans.cpp software_rasterizer.cpp
               thread_pool.cpp view_transform.cpp)
target_sources(hrt_import_objects PRIVATE outline/outline_polygons.cpp)
