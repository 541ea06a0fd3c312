# io/ (importer): export folders and .tbg archives (libzip), atomic writes, GIF encoding.
target_sources(hrt_import_objects PRIVATE atomic_write.cpp directory_source.cpp open_export.cpp zip_layout.cpp zip_source.cpp)
