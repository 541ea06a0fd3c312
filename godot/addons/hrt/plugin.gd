tool
extends EditorPlugin
# Registers the importer of .tbg and .hrt exports and the HarmonyCharacter node type.

var _importer = null


func _enter_tree():
	_importer = preload("res://addons/hrt/harmony_import_plugin.gd").new()
	add_import_plugin(_importer)
	add_custom_type("HarmonyCharacter", "Node2D", preload("res://addons/hrt/harmony_character.gd"), null)


func _exit_tree():
	remove_custom_type("HarmonyCharacter")
	remove_import_plugin(_importer)
	_importer = null
