# libFuzzer targets (fuzz/README.md, scripts/fuzz.sh); clang only, in a tree of their own
# (build-fuzz/), where the libraries' objects are compiled instrumented for coverage and with
# ASan + UBSan (../CMakeLists.txt). Each target links what it fuzzes: the PNG and .hrt readers the
# runtime alone, the XML readers, the loader and the archive reader the importer.
set(HRT_FUZZ_FLAGS ${HRT_FUZZ_SANITIZERS} -fsanitize=fuzzer-no-link -g)

# What every target shares (limits, exercising a project); the runtime is enough for it.
add_library(hrt_fuzz_support STATIC fuzz_support.cpp)
target_include_directories(hrt_fuzz_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(hrt_fuzz_support PUBLIC hrt_runtime_static)
target_compile_options(hrt_fuzz_support PRIVATE ${HRT_WARNINGS} PUBLIC ${HRT_FUZZ_FLAGS})
target_link_options(hrt_fuzz_support PUBLIC -fsanitize=address,undefined)

add_custom_target(hrt_fuzz)
# hrt_fuzz_target(NAME LIBRARY [SOURCES...]): fuzz/fuzz_NAME.cpp linked with LIBRARY.
function(hrt_fuzz_target name library)
  add_executable(fuzz_${name} fuzz_${name}.cpp ${ARGN})
  # build-fuzz/fuzz_NAME, where scripts/fuzz.sh, fuzz-afl.sh and fuzz/README.md look for it
  set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
  target_link_libraries(fuzz_${name} PRIVATE hrt_fuzz_support ${library})
  target_compile_options(fuzz_${name} PRIVATE ${HRT_WARNINGS} -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(hrt_fuzz fuzz_${name})
endfunction()

hrt_fuzz_target(png hrt_runtime_static)
hrt_fuzz_target(hrt_file hrt_runtime_static)
foreach(name IN ITEMS stage_xml skeleton_xml animation_xml drawing_animation_xml sprite_sheets_xml sprite_crop tbg_zip)
  hrt_fuzz_target(${name} hrt_import_static)
endforeach()
hrt_fuzz_target(project_xml hrt_import_static xml_mutator.cpp)
