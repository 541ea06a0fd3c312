# The C API in two parts, as the libraries: hrt.h (runtime: .hrt files, playback, draw data) and
# hrt_import.h (exports, their files, outline polygons). capi_bridge.hpp is what they share.
target_sources(hrt_runtime_objects PRIVATE hrt_c.cpp)
target_sources(hrt_import_objects PRIVATE hrt_import_c.cpp)
