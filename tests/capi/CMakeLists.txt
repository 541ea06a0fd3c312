# The C API test: C99, strict warnings, linked against the shared libraries (what C users load).
add_executable(capi_test capi_test.c)
set_target_properties(capi_test PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(capi_test PRIVATE -Wall -Wextra -Werror -pedantic)
target_link_libraries(capi_test PRIVATE hrt_import m)

# The demo as a .tbg archive and as a compiled .hrt, made at build time.
set(demo ${PROJECT_SOURCE_DIR}/examples/demo)
file(GLOB demo_entries RELATIVE ${demo} CONFIGURE_DEPENDS ${demo}/*)
file(GLOB_RECURSE demo_files CONFIGURE_DEPENDS ${demo}/*)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/demo.tbg
                   COMMAND ${CMAKE_COMMAND} -E tar cf ${CMAKE_CURRENT_BINARY_DIR}/demo.tbg --format=zip ${demo_entries}
                   WORKING_DIRECTORY ${demo} DEPENDS ${demo_files} VERBATIM)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/demo.hrt
                   COMMAND hrt convert ${demo} -o ${CMAKE_CURRENT_BINARY_DIR}/demo.hrt
                   DEPENDS hrt ${demo_files} VERBATIM)
add_custom_target(capi_test_data ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/demo.tbg ${CMAKE_CURRENT_BINARY_DIR}/demo.hrt)
add_dependencies(capi_test capi_test_data)

foreach(case IN ITEMS errors project_folder project_tbg project_hrt events playback draw pages clips props queries skins instances prepare memory reader)
  add_test(NAME capi.${case}
           COMMAND capi_test ${case} ${demo} ${CMAKE_CURRENT_BINARY_DIR}/demo.tbg ${CMAKE_CURRENT_BINARY_DIR}/demo.hrt)
  set_tests_properties(capi.${case} PROPERTIES TIMEOUT 120)
endforeach()

# No allocation per frame beyond ClipInstance's (a C++ program: it counts operator new).
add_executable(capi_allocation_test capi_allocation_test.cpp ${PROJECT_SOURCE_DIR}/tools/common/allocation_counter.cpp)
target_include_directories(capi_allocation_test PRIVATE ${PROJECT_SOURCE_DIR}/tools/common)
target_link_libraries(capi_allocation_test PRIVATE hrt_core)
target_compile_options(capi_allocation_test PRIVATE ${HRT_WARNINGS})
add_test(NAME capi.allocations COMMAND capi_allocation_test ${demo})
set_tests_properties(capi.allocations PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
