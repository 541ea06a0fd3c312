tool
extends Resource
class_name HarmonyExport
# A Toon Boom Harmony export (.hrt or .tbg) as a Godot resource: its bytes, and, once asked for,
# the loaded hrt project, the sheet textures and the sounds. Every HarmonyCharacter that plays the
# same path shares one HarmonyExport (Godot's resource cache is keyed by path), so the export is
# parsed, and its textures uploaded, once however many characters play it.
#
# Made by the import plugin (harmony_import_plugin.gd) for files in the project, or by
# HarmonyExport.load_path() for a res:// file that was not imported.

const HrtProject = preload("res://addons/hrt/hrt_project.gdns")
const WavStream = preload("res://addons/hrt/wav_stream.gd")

# The export file's bytes and its file name (the extension says .hrt or .tbg).
export(PoolByteArray) var data = PoolByteArray()
export(String) var source_name = ""
# Sheets wider or taller than this are repacked into pages (0: any size).
export(int) var max_texture_side = 0
# The clips to load from a .tbg, by name (empty: all): only what they play is read. A .hrt opens
# whole (hrt convert --clip makes one with fewer clips).
export(PoolStringArray) var clips_to_load = PoolStringArray()

var _project = null
var _error = ""
var _clips = null
var _sheets = null
var _textures = {}
var _sounds = {}


# The HarmonyExport of `path`: from the resource cache when any character loaded it already, else
# the imported resource, else the file's bytes read through Godot's File API (res:// inside a
# .pck works when the export filter includes *.hrt / *.tbg). Null when the file cannot be read.
static func load_path(path):
	if ResourceLoader.has_cached(path) or ResourceLoader.exists(path):
		var res = ResourceLoader.load(path)
		if res is Resource and res.has_method("project"):
			return res
	var f = File.new()
	if f.open(path, File.READ) != OK:
		return null
	var bytes = f.get_buffer(f.get_len())
	f.close()
	var script = load("res://addons/hrt/harmony_export.gd")
	var res = script.new()
	res.data = bytes
	res.source_name = path.get_file()
	# Enters the resource cache under `path`: later characters of the same path get this one.
	res.take_over_path(path)
	return res


# The loaded native project (HrtProject), or null with error() saying why.
func project():
	if _project == null and _error == "":
		var p = HrtProject.new()
		var err = p.open(data, source_name, max_texture_side, clips_to_load)
		if err != "":
			_error = err
			push_error("HarmonyExport: " + err)
		else:
			_project = p
	return _project


func error():
	return _error


func clips():
	if _clips == null:
		_clips = project().clips() if project() else []
	return _clips


func clip_names(kind = "stage"):
	var out = []
	for c in clips():
		if c.kind == kind:
			out.append(c.name)
	return out


func clip(name):
	for c in clips():
		if c.name == name:
			return c
	return null


func sheets():
	if _sheets == null:
		_sheets = project().sheets() if project() else []
	return _sheets


# The texture of sheet `index` (hrt's premultiplied RGBA, bilinear filtering, no mipmaps or repeat:
# what hrt's renderers sample), made on first use.
func texture(index):
	if _textures.has(index):
		return _textures[index]
	var tex = null
	var s = sheets()
	if index >= 0 and index < s.size():
		var pixels = project().sheet_pixels(index)
		if pixels.size() == s[index].width * s[index].height * 4 and pixels.size() > 0:
			var img = Image.new()
			img.create_from_data(s[index].width, s[index].height, false, Image.FORMAT_RGBA8, pixels)
			tex = ImageTexture.new()
			tex.create_from_image(img, Texture.FLAG_FILTER)
		else:
			push_error("HarmonyExport: sheet %d: %s" % [index, project().last_error()])
	_textures[index] = tex
	return tex


# The bytes of sound `name` ("hop.wav") from the export, empty when it holds none (a .hrt keeps
# no sound files).
func sound_bytes(name):
	return _sound(name)[0]


# An AudioStream of sound `name` (.wav: AudioStreamSample; .ogg: AudioStreamOGGVorbis), or null.
func sound_stream(name):
	return _sound(name)[1]


func _sound(name):
	if not _sounds.has(name):
		var bytes = project().read_file("audio/" + name) if project() else PoolByteArray()
		var stream = null
		if bytes.size() > 0:
			match name.get_extension().to_lower():
				"wav":
					stream = WavStream.from_bytes(bytes)
				"ogg":
					if ClassDB.class_exists("AudioStreamOGGVorbis"):
						stream = ClassDB.instance("AudioStreamOGGVorbis")
						stream.data = bytes
		_sounds[name] = [bytes, stream]
	return _sounds[name]
