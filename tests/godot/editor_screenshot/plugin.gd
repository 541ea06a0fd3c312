tool
extends EditorPlugin
# Used by tests/godot/screenshot.sh only, in a throwaway copy of examples/godot: opens the example
# scene, lets the characters play in the 2D view for a moment, saves the editor window to the
# path in the HRT_SCREENSHOT environment variable and quits.

var _time = 0.0
var _opened = false
var _done = false
var _selected = false


func _enter_tree():
	set_process(true)


func _process(delta):
	_time += delta
	if not _opened and _time > 1.0:
		_opened = true
		get_editor_interface().open_scene_from_path("res://main.tscn")
		get_editor_interface().set_main_screen_editor("2D")
	if _opened and not _selected and _time > 2.0:
		_selected = true
		var root = get_editor_interface().get_edited_scene_root()
		if root and root.has_node("Walker"):
			get_editor_interface().get_selection().clear()
			get_editor_interface().get_selection().add_node(root.get_node("Walker"))
			get_editor_interface().inspect_object(root.get_node("Walker"))
	if _opened and not _done and _time > 4.0:
		_done = true
		var img = get_editor_interface().get_base_control().get_viewport().get_texture().get_data()
		img.flip_y()
		img.save_png(OS.get_environment("HRT_SCREENSHOT"))
		get_tree().quit()
