# xml/ (importer): one reader per export XML file (pugixml).
target_sources(hrt_import_objects PRIVATE animation_reader.cpp drawing_animation_reader.cpp left_out_elements.cpp skeleton_reader.cpp
               sprite_crop_reader.cpp sprite_sheet_reader.cpp stage_reader.cpp xml_support.cpp)
