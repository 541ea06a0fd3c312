tool
extends Node2D
class_name HarmonyCharacter
# A Toon Boom Harmony character played by hrt (docs/godot.md). Loads a .hrt or .tbg export
# (shared with every other character of the same path), plays its clips with hrt's timing and
# events, and draws each frame through the VisualServer canvas: one triangle array per batch
# with the sheet texture, a canvas shader for cutter and inverse-cutter mattes, vertices skinned by
# hrt (bone deformation). Anchors of the clip are child Node2Ds (named after the anchor node) that
# follow their locators every frame; put props or any other node under them.
#
# Units: one export unit is one pixel; y points down as everywhere in Godot 2D.

signal clip_started(clip, prop)   # prop: -1 for the character's own clips, else the prop id
signal clip_looped(clip, prop)
signal clip_ended(clip, prop)
# A sound of the clip starts: its file name, a Godot AudioStream of it (null when the export
# holds no such file, e.g. a .hrt), its bytes, the seconds into the file to start at.
signal sound(name, stream, bytes, offset, clip)
signal marker(id, clip, frame)

enum LoopMode { ONCE, LOOP, PING_PONG, STATIC }
# The fields of one batch of HrtPlayer.draw().
enum { BATCH_SHEET, BATCH_MASK, BATCH_MATTE_SHEET, BATCH_MATTE_RECT, BATCH_MATTE_U, BATCH_MATTE_V,
		BATCH_MATTE_FIT_ERROR, BATCH_INDICES, BATCH_POINTS, BATCH_UVS, BATCH_COLORS }

const HrtPlayer = preload("res://addons/hrt/hrt_player.gdns")
const HarmonyExportScript = preload("res://addons/hrt/harmony_export.gd")
const PlainShader = preload("res://addons/hrt/harmony_plain.shader")
const MatteShader = preload("res://addons/hrt/harmony_matte.shader")

# The export: a res:// .hrt or .tbg file (imported or not), or an imported HarmonyExport.
export(String, FILE, "*.hrt,*.tbg") var export_path = "" setget set_export_path
export(Resource) var export_resource = null setget set_export_resource
export(String) var clip = "" setget set_clip
export(String) var resolution = "" setget set_resolution
# Skin group name -> skin name ("" shows every skin of the group).
export(Dictionary) var skins = {} setget set_skins
export(bool) var playing = true setget set_playing
export(float) var speed = 1.0 setget set_speed
export(LoopMode) var loop_mode = LoopMode.LOOP setget set_loop_mode
export(int, 0, 1000000) var passes = 0 setget set_passes   # LOOP, PING_PONG: 0 = forever
export(float) var frame = 1.0 setget set_frame, get_frame
export(bool) var whole_frames = false setget set_whole_frames
# Plays in the editor too (the character is previewed as it moves).
export(bool) var preview_in_editor = true

var last_error = ""   # the message of the last failure (also pushed to Godot's error log)

var _export = null    # HarmonyExport
var _player = null    # HrtPlayer
var _items = []       # canvas item RIDs, children of this node's item, in draw order
var _plain_material = RID()   # VisualServer materials (HrtPlayer.render sets their parameters)
var _matte_materials = []
var _anchor_clip = null
var _anchors = []
var _clip_rect = Rect2()
var _textures = []    # the export's textures this node draws with (kept for their RIDs)
var _texture_rids = [] # sheet index -> texture RID, null until a frame needs the sheet
var _load_failed = false   # reported once; tried again when export_path or export_resource changes


func _ready():
	_ensure_loaded()


func _process(delta):
	if Engine.editor_hint and not preview_in_editor:
		return
	advance(delta)


func _notification(what):
	if what == NOTIFICATION_PREDELETE:
		for rid in _items + _matte_materials:
			VisualServer.free_rid(rid)
		if _plain_material.get_id() != 0:
			VisualServer.free_rid(_plain_material)
		_items.clear()
		_matte_materials.clear()


# Advances the character by `seconds` (scaled by `speed` inside hrt), emits the events of the step
# in the order they happened, and redraws. _process calls it; call it yourself after
# set_process(false) to drive the character with your own clock.
func advance(seconds):
	if not _ensure_loaded():
		return
	if playing:
		for e in _player.update(seconds):
			_emit(e)
	_redraw()


# Starts `clip_name` now (the queue is cleared). `options` may hold mode, passes, reverse,
# first_frame, last_frame, speed, frame_rate, whole_frames; absent keys come from the properties.
func play(clip_name = "", options = {}):
	if clip_name != "":
		clip = clip_name
	if not _ensure_loaded():
		return false
	return _check(_player.play(clip, _options(options)))


# Plays `clip_name` once the current clip and everything queued before it have ended.
func queue(clip_name, options = {}):
	return _ensure_loaded() and _check(_player.queue(clip_name, _options(options)))


func clear_queue():
	return _ensure_loaded() and _check(_player.clear_queue())


# Blends from what plays now to `clip_name` over `seconds`.
func crossfade(clip_name, seconds, options = {}):
	if not _ensure_loaded():
		return false
	var ok = _check(_player.crossfade(clip_name, seconds, _options(options)))
	if ok:
		clip = clip_name
	return ok


# Jumps to `to_frame` of the current pass (no events fire) and redraws.
func seek(to_frame):
	if not _ensure_loaded():
		return false
	var ok = _check(_player.seek(to_frame))
	_redraw()
	return ok


# A marker event (signal `marker`) with `id` whenever the playhead reaches `at_frame` of `clip_name`.
func add_marker(clip_name, at_frame, id):
	return _ensure_loaded() and _check(_player.add_marker(clip_name, at_frame, id))


func clear_markers():
	return _ensure_loaded() and _check(_player.clear_markers())


# Attaches prop `prop` of props clip `props_clip` to anchor `anchor_node`; hrt draws it under the
# anchor's drawing. Returns the prop id (for play_prop, detach_prop), -1 on failure.
func attach_prop(props_clip, prop, anchor_node, parent_play = ""):
	if not _ensure_loaded():
		return -1
	var id = _player.attach_prop(props_clip, prop, anchor_node, parent_play)
	if id < 0:
		_fail(_player.last_error())
	return id


func play_prop(id, options = {}):
	return _ensure_loaded() and _check(_player.play_prop(id, _options(options)))


func detach_prop(id):
	return _ensure_loaded() and _check(_player.detach_prop(id))


# The world transform of node `node_name` at the current frame (this node's coordinates), or null.
func locator(node_name):
	return _player.locator(node_name) if _ensure_loaded() else null


# Every node of the current clip: Dictionaries {name, position (its pivot, this node's
# coordinates), parent (index, or -1), in_matte}; for drawing a skeleton over the character.
func skeleton():
	return _player.skeleton() if _ensure_loaded() else []


# The current clip's deformation bones: Dictionaries {rest_start, rest_end, start, end, joint
# (index into skeleton()), parent (bone index, or -1)}.
func bones():
	return _player.bones() if _ensure_loaded() else []


# What the current frame draws, in this node's coordinates.
func get_bounds():
	return _player.bounds() if _ensure_loaded() else Rect2()


# Metadata of the current clip (of `node_name` when given), "" when absent.
func meta(name, node_name = ""):
	return _player.meta(name, node_name) if _ensure_loaded() else ""


func current_clip():
	return _player.clip() if _ensure_loaded() else ""


func is_clip_playing():
	return _player.playing() if _ensure_loaded() else false


func is_crossfading():
	return _player.crossfading() if _ensure_loaded() else false


func get_export():
	_ensure_loaded()
	return _export


# The native player, for what this node does not wrap (HrtPlayer's methods, docs/godot.md).
func get_player():
	_ensure_loaded()
	return _player


# The name of the child Node2D that follows anchor `node_name` (characters Godot forbids in node
# names become "_").
static func anchor_child_name(node_name):
	var out = node_name
	for c in [".", ":", "@", "/", "\"", "%"]:
		out = out.replace(c, "_")
	return out


# ---- properties ----------------------------------------------------------------------------

func set_export_path(value):
	export_path = value
	_reload()


func set_export_resource(value):
	export_resource = value
	_reload()


func set_clip(value):
	clip = value
	if _player:
		_check(_player.play(clip, _options({})))
		_redraw()


func set_resolution(value):
	resolution = value
	if _player:
		_check(_player.set_resolution(resolution))
		_redraw()


func set_skins(value):
	skins = value
	if _player:
		_apply_skins()
		_redraw()


func set_playing(value):
	playing = value


func set_speed(value):
	speed = value
	if _player:
		_check(_player.set_speed(speed))


func set_loop_mode(value):
	loop_mode = value
	if _player:
		set_clip(clip)


func set_passes(value):
	passes = value
	if _player:
		set_clip(clip)


func set_whole_frames(value):
	whole_frames = value
	if _player:
		set_clip(clip)


func set_frame(value):
	frame = value
	if _player:
		seek(value)


func get_frame():
	if _player and not Engine.editor_hint:
		return _player.frame()
	return frame


# ---- inside --------------------------------------------------------------------------------

func _reload():
	_load_failed = false
	_player = null
	_export = null
	_textures = []
	_texture_rids = []
	_anchor_clip = null
	for item in _items:
		VisualServer.canvas_item_clear(item)
	if is_inside_tree():
		_ensure_loaded()


func _ensure_loaded():
	if _player:
		return true
	if _load_failed:
		return false
	var ex = export_resource
	if ex == null and export_path != "":
		ex = HarmonyExportScript.load_path(export_path)
		if ex == null:
			_load_failed = true
			return _fail("cannot read " + export_path)
	if ex == null:
		return false
	if ex.project() == null:
		_load_failed = true
		return _fail(ex.error())
	var p = HrtPlayer.new()
	if not _check(p.setup(ex.project())):
		_load_failed = true
		return false
	_export = ex
	_player = p
	if resolution != "":
		_check(_player.set_resolution(resolution))
	_apply_skins()
	if clip == "":
		var names = _export.clip_names()
		if names.empty():
			return _fail("the export has no stage clip")
		clip = names[0]
	if _check(_player.play(clip, _options({}))) and frame != 1.0:
		_check(_player.seek(frame))
	_redraw()
	return true


func _apply_skins():
	for group in skins:
		_check(_player.set_skin(group, skins[group]))


func _options(extra):
	var o = {"mode": loop_mode, "passes": passes, "speed": speed, "whole_frames": whole_frames}
	for k in extra:
		o[k] = extra[k]
	return o


func _check(err):
	if err == "":
		return true
	return _fail(err)


func _fail(message):
	last_error = message
	push_error("HarmonyCharacter %s: %s" % [name, message])
	return false


func _emit(e):
	match e.type:
		"started":
			emit_signal("clip_started", e.clip, e.prop)
		"looped":
			emit_signal("clip_looped", e.clip, e.prop)
		"ended":
			emit_signal("clip_ended", e.clip, e.prop)
		"sound":
			emit_signal("sound", e.sound, _export.sound_stream(e.sound), _export.sound_bytes(e.sound),
					e.sound_offset, e.clip)
		"marker":
			emit_signal("marker", e.marker, e.clip, e.frame)
		"error":
			_fail(e.message)


func _redraw():
	if _player == null:
		return
	var current = _player.clip()
	if current != _anchor_clip:
		_anchor_clip = current
		_anchors = _player.anchors()
		_clip_rect = _export.project().clip_bounds(current, resolution)
		for item in _items:
			VisualServer.canvas_item_set_custom_rect(item, true, _clip_rect)
	if _plain_material.get_id() == 0:
		_plain_material = VisualServer.material_create()
		VisualServer.material_set_shader(_plain_material, PlainShader.get_rid())
	# The native player draws (VisualServer calls from C++) and says what it lacks: more canvas
	# items or matte materials, or textures of sheets not drawn before. A few rounds at most, on
	# the first frame and when a clip shows new sheets.
	for _round in range(8):
		var need = _player.render(_items, _texture_rids, _plain_material, _matte_materials)
		if need.size() == 2 and need[0] <= _items.size() and need[1] <= _matte_materials.size():
			break
		while _items.size() < need[0]:
			var item = VisualServer.canvas_item_create()
			VisualServer.canvas_item_set_parent(item, get_canvas_item())
			# Below every child node (anchor children, props placed under them): those draw over
			# the character, as children do in Godot.
			VisualServer.canvas_item_set_draw_index(item, -1000000 + _items.size())
			VisualServer.canvas_item_set_custom_rect(item, true, _clip_rect)
			_items.append(item)
		while _matte_materials.size() < need[1]:
			var m = VisualServer.material_create()
			VisualServer.material_set_shader(m, MatteShader.get_rid())
			_matte_materials.append(m)
		for i in range(2, need.size()):
			var sheet = need[i]
			while _texture_rids.size() <= sheet:
				_texture_rids.append(null)
			var tex = _export.texture(sheet)
			_textures.append(tex)   # kept: its RID lives as long as the texture
			_texture_rids[sheet] = tex.get_rid() if tex else RID()
	_update_anchors()


# Anchor children follow their locators: an existing child of the anchor's name is used (props
# placed under it in the scene), else one is made (not saved with the scene).
func _update_anchors():
	for a in _anchors:
		var child_name = anchor_child_name(a.node)
		var n = get_node_or_null(child_name)
		if n == null:
			n = Node2D.new()
			n.name = child_name
			add_child(n)
		var t = _player.locator(a.node)
		if t == null:
			n.visible = false
		else:
			n.visible = true
			n.transform = t
