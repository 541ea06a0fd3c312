tool
extends EditorImportPlugin
# Imports a Toon Boom Harmony export (.tbg archive or compiled .hrt) dropped into the project as a
# HarmonyExport resource: the file's bytes, checked by loading them with hrt at import time (a
# broken export fails the import with hrt's message instead of failing in the game). A
# HarmonyCharacter takes the file's path (or the resource) and previews it in the editor.

const HarmonyExportScript = preload("res://addons/hrt/harmony_export.gd")


func get_importer_name():
	return "hrt.harmony_export"


func get_visible_name():
	return "Harmony export (hrt)"


func get_recognized_extensions():
	return ["tbg", "hrt"]


func get_save_extension():
	return "res"


func get_resource_type():
	return "Resource"


func get_preset_count():
	return 1


func get_preset_name(_preset):
	return "Default"


func get_import_options(_preset):
	# Sheets larger than this are repacked into pages at load (0: any size).
	# The clips to load from a .tbg, comma-separated (empty: all).
	return [{"name": "max_texture_side", "default_value": 0, "property_hint": PROPERTY_HINT_RANGE,
			"hint_string": "0,65536"},
			{"name": "clips", "default_value": ""}]


func get_option_visibility(_option, _options):
	return true


func import(source_file, save_path, options, _platform_variants, _gen_files):
	var f = File.new()
	var err = f.open(source_file, File.READ)
	if err != OK:
		push_error("hrt import: cannot read %s" % source_file)
		return err
	var res = HarmonyExportScript.new()
	res.data = f.get_buffer(f.get_len())
	f.close()
	res.source_name = source_file.get_file()
	res.max_texture_side = int(options.get("max_texture_side", 0))
	var names = PoolStringArray()
	for name in str(options.get("clips", "")).split(",", false):
		if name.strip_edges() != "":
			names.append(name.strip_edges())
	res.clips_to_load = names
	if res.project() == null:
		push_error("hrt import: %s" % res.error())
		return ERR_PARSE_ERROR
	return ResourceSaver.save("%s.%s" % [save_path, get_save_extension()], res)
