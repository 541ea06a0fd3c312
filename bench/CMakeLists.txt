# Google Benchmark programs (docs/performance.md), when the library is found.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(hrt_bench main.cpp eval_bench.cpp load_bench.cpp loader_scaling_bench.cpp loose_sprites_bench.cpp
                 new_instance_bench.cpp render_bench.cpp)
  target_include_directories(hrt_bench PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(hrt_bench PRIVATE hrt_core benchmark::benchmark)
  target_compile_definitions(hrt_bench PRIVATE HRT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(hrt_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})   # build/hrt_bench
endif()
