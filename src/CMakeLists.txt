# The libraries' layers, one folder each (docs/architecture.md). Each folder lists its sources;
# the runtime's go to hrt_runtime_objects, the importer's to hrt_import_objects (../CMakeLists.txt).
add_subdirectory(model)
add_subdirectory(binary)
add_subdirectory(image)
add_subdirectory(eval)
add_subdirectory(render)
add_subdirectory(playback)
add_subdirectory(io)
add_subdirectory(xml)
add_subdirectory(compile)
