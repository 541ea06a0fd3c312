# A minimal C program using the installed hrt package: the runtime alone (hrt.h, libhrt_runtime).
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<hrt install prefix> && cmake --build build
cmake_minimum_required(VERSION 3.20)
project(hrt_c_minimal LANGUAGES C)

find_package(hrt 0.1 REQUIRED)
add_executable(c_minimal main.c)
set_target_properties(c_minimal PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
target_link_libraries(c_minimal PRIVATE hrt::hrt_runtime)
