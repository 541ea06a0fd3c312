# Out of memory is an error: loadProject of the demo (folder, .tbg, .hrt), and decoding its sheets
# (PNG; the loose-sprite demo's packed sheets), with the k-th allocation failing, for every k. A
# program of its own, because it replaces operator new and pugixml's allocator (hrt_tests keeps the
# counting operator new of the allocation tests); it runs in the ASan tree too, where a leak or a
# crash on the way out fails it.
add_executable(oom_test oom_test.cpp)
target_include_directories(oom_test PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(oom_test PRIVATE hrt_core PkgConfig::PUGIXML)
target_compile_options(oom_test PRIVATE ${HRT_WARNINGS})
add_dependencies(oom_test capi_test_data)   # demo.tbg and demo.hrt, made for the C API test
set(HRT_OOM_INPUTS ${PROJECT_SOURCE_DIR}/examples/demo ${CMAKE_BINARY_DIR}/tests/capi/demo.tbg
    ${CMAKE_BINARY_DIR}/tests/capi/demo.hrt ${PROJECT_SOURCE_DIR}/examples/demo_loose.tbg)
foreach(kind IN ITEMS folder tbg hrt capi)
  add_test(NAME oom.load_${kind} COMMAND oom_test ${kind} ${HRT_OOM_INPUTS})
  set_tests_properties(oom.load_${kind} PROPERTIES TIMEOUT 900)
endforeach()
foreach(kind IN ITEMS pixels loose)
  add_test(NAME oom.decode_${kind} COMMAND oom_test ${kind} ${HRT_OOM_INPUTS})
  set_tests_properties(oom.decode_${kind} PROPERTIES TIMEOUT 900)
endforeach()
