# hrt_gl: the OpenGL 3.3 backend over the runtime (static, installed with include/hrt/gl_renderer.hpp).
add_library(hrt_gl STATIC gl_image_target.cpp gl_renderer.cpp)
target_include_directories(hrt_gl PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(hrt_gl PUBLIC hrt_runtime_static PkgConfig::EPOXY)
target_compile_options(hrt_gl PRIVATE ${HRT_WARNINGS})
