# compile/ (importer): exports compiled into the model, loose-sprite packing (stb_rect_pack),
# texture pages, convert.
target_sources(hrt_import_objects PRIVATE channel_binder.cpp clip_selection.cpp convert_export.cpp curve_compiler.cpp curve_sharing.cpp export_checks.cpp
               export_files.cpp load_project.cpp loose_sprites.cpp project_compiler.cpp rect_pack.cpp skeleton_builder.cpp
               texture_pages.cpp)
