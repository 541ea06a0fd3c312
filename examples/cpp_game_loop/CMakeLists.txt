# A minimal C++ game loop over hrt::ClipInstance, built against the installed hrt package.
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<hrt install prefix> && cmake --build build
cmake_minimum_required(VERSION 3.20)
project(hrt_cpp_game_loop LANGUAGES CXX)

option(HRT_EXAMPLE_STATIC "Link hrt::hrt_static instead of the shared hrt::hrt" OFF)
find_package(hrt 0.1 REQUIRED)
add_executable(cpp_game_loop main.cpp)
if(HRT_EXAMPLE_STATIC)
  target_link_libraries(cpp_game_loop PRIVATE hrt::hrt_static)
else()
  target_link_libraries(cpp_game_loop PRIVATE hrt::hrt)
endif()
