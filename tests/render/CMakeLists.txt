# tests/render: the render layer.
target_sources(hrt_tests PRIVATE crowd_thread_test.cpp draw_data_test.cpp golden_test.cpp static_streams_test.cpp raster_png_test.cpp reference_render_test.cpp shared_project_thread_test.cpp sheet_image_test.cpp skin_slot_limit_test.cpp software_rasterizer_test.cpp)
