# The tests: one GoogleTest program (hrt_tests) made of every layer's folder (each lists its
# files), plus programs of their own (tests/capi, tests/oom) and the install test. Tests whose
# suite or test name has "Thread" carry the CTest label `thread`: test.sh runs them under
# ThreadSanitizer with `ctest -L thread`.
find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(hrt_tests)
set(HRT_TEST_FOLDERS binary cli compile conformance errors eval image io playback render viewer xml capi_threads capi_import)
if(HRT_SANITIZE_THREAD)
  # The ThreadSanitizer tree builds only the files holding the multi-threaded tests.
  target_sources(hrt_tests PRIVATE capi_threads/capi_thread_test.cpp playback/clip_instance_test.cpp
                 playback/new_instance_test.cpp render/crowd_thread_test.cpp render/shared_project_thread_test.cpp)
else()
  foreach(folder IN LISTS HRT_TEST_FOLDERS)
    add_subdirectory(${folder})
  endforeach()
endif()
# fuzz_support: the fuzzers' in-memory export and input container, to replay their regressions.
# allocation_counter: the counting operator new the allocation tests read (as hrt bench does).
target_sources(hrt_tests PRIVATE ${PROJECT_SOURCE_DIR}/fuzz/fuzz_support.cpp
               ${PROJECT_SOURCE_DIR}/tools/common/allocation_counter.cpp ${PROJECT_SOURCE_DIR}/tools/common/gif.cpp)
target_include_directories(hrt_tests PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR}
                           ${PROJECT_SOURCE_DIR}/fuzz ${PROJECT_SOURCE_DIR}/tools/common)
target_include_directories(hrt_tests SYSTEM PRIVATE ${STB_INCLUDE_DIR})
target_link_libraries(hrt_tests PRIVATE hrt_report hrt_core GTest::gtest GTest::gtest_main PkgConfig::LIBZIP
                      PkgConfig::PUGIXML)
target_compile_options(hrt_tests PRIVATE ${HRT_WARNINGS})
set_target_properties(hrt_tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})   # build/hrt_tests
target_compile_definitions(hrt_tests PRIVATE HRT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" HRT_CLI_PATH="$<TARGET_FILE:hrt>")
add_dependencies(hrt_tests hrt)
if(TARGET hrt-viewer)
  # tests/viewer run the viewer under Xvfb; without it they report themselves as skipped.
  target_compile_definitions(hrt_tests PRIVATE HRT_VIEWER_PATH="$<TARGET_FILE:hrt-viewer>")
  add_dependencies(hrt_tests hrt-viewer)
endif()
gtest_discover_tests(hrt_tests TEST_FILTER "*Thread*" DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900 LABELS thread)
if(NOT HRT_SANITIZE_THREAD)
  gtest_discover_tests(hrt_tests TEST_FILTER "-*Thread*" DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
  add_subdirectory(capi)
  add_subdirectory(oom)
  add_subdirectory(install)
  add_subdirectory(headers)
endif()
