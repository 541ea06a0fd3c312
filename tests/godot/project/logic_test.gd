extends Node
# The addon against hrt's own evaluation (godot3-server, no display): signals of a played and
# queued clip against `hrt play --json`, anchor transforms and locators against `hrt pose`, for the
# sheet demo as .tbg and .hrt and the loose-sprite demo .tbg; crossfades; one export shared by
# many characters; bad input. The oracle files are written by tests/godot/run.sh into res://oracle/.

const HarmonyCharacter = preload("res://addons/hrt/harmony_character.gd")
const EXPORTS = ["demo.tbg", "demo.hrt", "demo_loose.tbg"]
const STEP = 1.0 / 60.0
const STEPS = 150
const EPS = 1e-4

var t
var _log = []
var _step = 0


func run(main, args):
	t = main
	yield(get_tree(), "idle_frame")
	if args.has("imported"):
		_check_imported()
	for e in EXPORTS:
		_check_events(e)
		_check_transforms(e)
	_check_pck()
	_check_properties()
	_check_crossfade()
	_check_shared()
	_check_bad_input()
	_check_native_hostile()


# After the editor's import (tests/godot/run.sh runs it first): the exports load as HarmonyExport
# resources, and a character plays one given as a resource.
func _check_imported():
	for file in EXPORTS:
		var path = "res://exports/" + file
		var res = ResourceLoader.load(path) if ResourceLoader.exists(path) else null
		t.check(res != null and res.get_script() == preload("res://addons/hrt/harmony_export.gd") and
				res.data.size() > 1000 and res.source_name == file, "%s imported as a HarmonyExport" % file)
		if res == null:
			continue
		var c = HarmonyCharacter.new()
		c.export_resource = res
		c.set_process(false)
		add_child(c)
		t.check(c.play("Hop_Wave") and c.get_player().draw().size() > 0, "%s: the imported resource plays" % file,
				c.last_error)
		c.queue_free()


func _character(file):
	var c = HarmonyCharacter.new()
	c.export_path = file if file.find("://") >= 0 else "res://exports/" + file
	c.set_process(false)
	add_child(c)
	return c


func _record(c):
	_log = []
	c.connect("clip_started", self, "_on_clip", ["started"])
	c.connect("clip_looped", self, "_on_clip", ["looped"])
	c.connect("clip_ended", self, "_on_clip", ["ended"])
	c.connect("sound", self, "_on_sound")
	c.connect("marker", self, "_on_marker")


func _on_clip(clip, prop, kind):
	_log.append({"event": kind, "clip": clip, "prop": prop, "step": _step})


func _on_sound(sound_name, stream, bytes, offset, clip):
	_log.append({"event": "sound", "clip": clip, "name": sound_name, "stream": stream, "bytes": bytes.size(),
			"offset": offset, "step": _step})


func _on_marker(id, clip, at_frame):
	_log.append({"event": "marker", "clip": clip, "id": id, "frame": at_frame, "step": _step})


# Hop_Walk twice, then the queued Hop_Wave, a marker at frame 3, 150 updates of 1/60 s: the same
# run as `hrt play --clip Hop_Walk --passes 2 --then Hop_Wave --marker 3 --seconds 2.5 --rate 60`.
func _check_events(file):
	var want = t.read_json("res://oracle/play_%s.json" % file)
	if want == null:
		return
	var c = _character(file)
	_record(c)
	t.check(c.play("Hop_Walk", {"passes": 2}), file + ": play Hop_Walk", c.last_error)
	t.check(c.queue("Hop_Wave"), file + ": queue Hop_Wave", c.last_error)
	t.check(c.add_marker("Hop_Walk", 3, 3), file + ": marker", c.last_error)
	for k in range(1, STEPS + 1):
		_step = k
		c.advance(STEP)
	var events = want.events
	t.check(_log.size() == events.size(), "%s: %d signals, as hrt play's %d events" % [file, _log.size(), events.size()],
			str(_log))
	for i in range(min(_log.size(), events.size())):
		var got = _log[i]
		var w = events[i]
		var what = "%s: signal %d (%s %s at %.4f s)" % [file, i, w.event, w.clip, w.time]
		var ok = got.event == w.event and got.clip == w.clip
		# Emitted in the update whose interval holds the event's time.
		ok = ok and w.time >= (got.step - 1) * STEP - 1e-9 and w.time <= got.step * STEP + 1e-9
		if w.event == "marker":
			ok = ok and w.detail == "marker %d" % got.id and abs(got.frame - w.frame) < 1e-9
		if w.event == "sound":
			ok = ok and w.detail.get_file() == got.name and got.offset == 0.0
			# A .tbg holds the sound file: its bytes and an AudioStreamSample come with the signal.
			if file.ends_with(".tbg"):
				ok = ok and got.bytes > 0 and got.stream is AudioStreamSample
		t.check(ok, what, str(got))
	t.check(c.current_clip() == want.final_clip and abs(c.frame - want.final_frame) < 1e-6,
			"%s: ends on %s frame %f" % [file, want.final_clip, want.final_frame], "%s %f" % [c.current_clip(), c.frame])
	c.queue_free()


func _expected(l):
	var a = deg2rad(l.rotationDeg)
	var sx = l.scale[0]
	var sy = l.scale[1]
	return Transform2D(Vector2(cos(a) * sx, -sin(a) * sx), Vector2(sin(a) * sy, cos(a) * sy),
			Vector2(l.position[0], -l.position[1]))


func _near(a, b):
	return (a.x - b.x).length() < EPS and (a.y - b.y).length() < EPS and (a.origin - b.origin).length() < EPS


func _check_transforms(file):
	var want = t.read_json("res://oracle/pose_%s.json" % file)
	if want == null:
		return
	var c = _character(file)
	c.position = Vector2(300, 200)
	c.rotation_degrees = 30
	c.scale = Vector2(0.5, 0.5)
	c.play("Hop_Walk")
	for f in want.frames:
		t.check(c.seek(f.frame), "%s: seek %s" % [file, f.frame], c.last_error)
		var bad = []
		for node_name in f.locators:
			var got = c.locator(node_name)
			if got == null or not _near(got, _expected(f.locators[node_name])):
				bad.append(node_name)
		t.check(bad.empty() and f.locators.size() > 10, "%s: frame %s: %d locators as hrt pose" % [file, f.frame,
				f.locators.size()], str(bad))
		# The skeleton overlay's data: every node at its locator's origin (the first of each name, as
		# locators find it); the antenna's three bones in one chain.
		var joints = c.skeleton()
		var seen = {}
		var off = []
		for j in joints:
			if seen.has(j.name) or not f.locators.has(j.name):
				continue
			seen[j.name] = true
			if (j.position - _expected(f.locators[j.name]).origin).length() > EPS:
				off.append(j.name)
		t.check(off.empty() and seen.size() > 10, "%s: frame %s: %d skeleton pivots at their locators" % [file, f.frame,
				seen.size()], str(off))
		var bones = c.bones()
		t.check(bones.size() == 3 and bones[0].parent == -1 and bones[1].parent == 0 and bones[2].parent == 1
				and joints[bones[0].joint].name == "Hop_Antenna_Bone" and bones[1].start.distance_to(bones[0].end) < EPS,
				"%s: frame %s: the antenna's bone chain" % [file, f.frame], str(bones))
		var hand = c.get_node_or_null("Hop_Hand_R")
		var want_hand = _expected(f.locators["Hop_Hand_R"])
		t.check(hand != null and _near(hand.transform, want_hand) and _near(hand.global_transform, c.global_transform * want_hand),
				"%s: frame %s: anchor child Hop_Hand_R follows its locator" % [file, f.frame],
				str(hand.transform if hand else null))
		# The demo's mouth cutter and belly inverse cutter: two masked batches whose matte map is affine.
		var masked = 0
		var fit = 0.0
		for s in c.get_player().draw():
			if s[HarmonyCharacter.BATCH_MASK] != 0:
				masked += 1
				fit = max(fit, s[HarmonyCharacter.BATCH_MATTE_FIT_ERROR])
		t.check(masked == 2 and fit < 1e-5, "%s: frame %s: 2 masked batches, matte map error %s" % [file, f.frame, str(fit)])
		var b = c.get_bounds()
		t.check(b.size.x > 100 and b.size.y > 100, "%s: frame %s: bounds %s" % [file, f.frame, b])
	c.queue_free()


# An export inside a .pck (as an exported game has them): packed with PCKPacker under a path that
# exists nowhere else, mounted, and read through Godot's File API.
func _check_pck():
	var packer = PCKPacker.new()
	packer.pck_start("user://hrt_test.pck")
	for file in ["demo.tbg", "demo.hrt"]:
		packer.add_file("res://packed_only/" + file, ProjectSettings.globalize_path("res://exports/" + file))
	packer.flush(false)
	t.check(ProjectSettings.load_resource_pack("user://hrt_test.pck"), "mount a .pck")
	for file in ["demo.tbg", "demo.hrt"]:
		var c = _character("res://packed_only/" + file)
		t.check(c.play("Hop_Walk") and c.get_player().draw().size() > 0, "%s from inside a .pck plays" % file,
				c.last_error)
		if file.ends_with(".tbg"):
			t.check(c.get_export().sound_bytes("hop.wav").size() > 1000, "and its sound is read from the .pck's bytes")
		c.queue_free()


# The node's properties: speed, playing, loop mode, frame, resolution, skins; metadata.
func _check_properties():
	var c = _character("demo.tbg")
	c.play("Hop_Walk")
	c.advance(0.1)
	var f1 = c.frame
	c.speed = 2.0
	c.advance(0.1)
	t.check(abs((c.frame - f1) - 2.0 * (f1 - 1.0)) < 1e-6, "speed 2 plays twice as fast", "%f then %f" % [f1, c.frame])
	c.playing = false
	var f2 = c.frame
	c.advance(0.5)
	t.check(c.frame == f2, "playing = false holds the frame")
	c.playing = true
	c.speed = 1.0
	c.frame = 7.0
	t.check(abs(c.frame - 7.0) < 1e-9, "setting frame seeks", c.frame)
	_record(c)
	c.loop_mode = HarmonyCharacter.LoopMode.ONCE
	c.clip = "Hop_Wave"
	for k in range(120):
		_step = k + 1
		c.advance(STEP)
	var kinds = []
	for e in _log:
		kinds.append(e.event + " " + e.clip)
	t.check(kinds == ["started Hop_Wave", "ended Hop_Wave"] and not c.is_clip_playing(),
			"loop mode ONCE: started and ended once each, then stopped", str(kinds))
	t.check(c.meta("greeting", "Hop_Hand_L") == "Hi!" and c.meta("loop") == "false", "clip metadata")
	var sheets = c.get_export().sheets()
	c.resolution = "sd"
	var uses_sd = true
	for s in c.get_player().draw():
		uses_sd = uses_sd and sheets[s[HarmonyCharacter.BATCH_SHEET]].resolution == "sd"
	t.check(uses_sd and c.last_error == "", "resolution sd draws from the sd sheet", c.last_error)
	c.skins = {"No_Such_Group": "x"}
	t.check(c.last_error.find("No_Such_Group") >= 0, "an unknown skin group: an error naming it", c.last_error)
	c.queue_free()


func _check_crossfade():
	var c = _character("demo.tbg")
	_record(c)
	c.play("Hop_Idle")
	for k in range(12):
		_step = k + 1
		c.advance(STEP)
	t.check(c.crossfade("Hop_Walk", 0.5), "crossfade Hop_Idle -> Hop_Walk", c.last_error)
	_step = 13
	c.advance(STEP)
	t.check(c.is_crossfading() and c.current_clip() == "Hop_Walk", "crossfading after one update")
	for k in range(40):
		_step = 14 + k
		c.advance(STEP)
	t.check(not c.is_crossfading() and c.current_clip() == "Hop_Walk", "crossfade over after 0.5 s")
	var started = []
	for e in _log:
		if e.event == "started":
			started.append("%s@%d" % [e.clip, e.step])
	t.check(started == ["Hop_Idle@1", "Hop_Walk@13"], "clip_started once per clip, in order", str(started))
	c.queue_free()


func _check_shared():
	var cs = []
	for i in range(3):
		cs.append(_character("demo.tbg"))
	cs[0].play("Hop_Walk")
	cs[1].play("Hop_Wave")
	for c in cs:
		c.advance(0.1)
	t.check(cs[0].get_export() == cs[1].get_export() and cs[1].get_export() == cs[2].get_export() and
			cs[0].get_export().project() == cs[2].get_export().project(), "three characters share one loaded export")
	t.check(cs[0].get_export().texture(0) == cs[2].get_export().texture(0), "and its textures")
	t.check(cs[0].current_clip() == "Hop_Walk" and cs[1].current_clip() == "Hop_Wave", "each plays its own clip")
	for c in cs:
		c.queue_free()


func _check_bad_input():
	var c = _character("no_such_file.tbg")
	t.check(not c.play("Hop_Walk") and c.last_error.find("no_such_file.tbg") >= 0, "a missing export: an error naming it",
			c.last_error)
	c.queue_free()
	var f = File.new()
	f.open("user://garbage.tbg", File.WRITE)
	f.store_string("not a zip archive")
	f.close()
	c = HarmonyCharacter.new()
	c.export_path = "user://garbage.tbg"
	c.set_process(false)
	add_child(c)
	t.check(not c.play("Hop_Walk") and c.last_error.find("garbage.tbg") >= 0, "a corrupt .tbg: an error naming it",
			c.last_error)
	c.queue_free()
	c = _character("demo.hrt")
	t.check(not c.play("No_Such_Clip") and c.last_error.find("No_Such_Clip") >= 0, "an unknown clip: an error naming it",
			c.last_error)
	t.check(c.play("Hop_Walk"), "then a good clip plays", c.last_error)
	t.check(not c.crossfade("Hop_Wave", NAN), "crossfade over NaN seconds is refused", c.last_error)
	for bad in [{"mode": NAN}, {"mode": 7}, {"mode": 1.5}, {"passes": -1}, {"passes": INF}, {"speed": NAN},
			{"speed": INF}, {"first_frame": NAN}, {"frame_rate": -INF}]:
		t.check(not c.play("Hop_Walk", bad) and c.last_error != "", "play options %s are refused" % str(bad),
				c.last_error)
	t.check(c.play("Hop_Walk"), "and good ones play again", c.last_error)
	t.check(not c.seek(INF), "seek to +inf is refused", c.last_error)
	c.resolution = "no_such_resolution"
	t.check(c.last_error.find("no_such_resolution") >= 0, "an unknown resolution: an error naming it", c.last_error)
	t.check(c.locator("No_Such_Node") == null, "an unknown locator is null")
	t.check(c.attach_prop("Hop_Props", "No_Such_Prop", "Hop_Hand_R") == -1, "an unknown prop: -1")
	c.advance(0)
	var vertices = _vertex_count(c)
	var bounds = c.get_bounds()
	var id = c.attach_prop("Hop_Props", "Hop_Balloon", "Hop_Hand_R")
	t.check(id >= 0, "a prop attaches to the anchor", c.last_error)
	c.advance(0)
	t.check(_vertex_count(c) > vertices and c.get_bounds().size.y > bounds.size.y,
			"the prop is drawn with the character (more vertices, larger bounds)",
			"%d -> %d vertices, %s -> %s" % [vertices, _vertex_count(c), bounds, c.get_bounds()])
	c.queue_free()


func _vertex_count(c):
	var n = 0
	for s in c.get_player().draw():
		n += s[HarmonyCharacter.BATCH_POINTS].size()
	return n


# The native classes take hostile arguments without crashing: wrong types, NaN, ±inf, huge and
# negative indices, calls before setup, paths leaving the export.
func _check_native_hostile():
	var P = load("res://addons/hrt/hrt_project.gdns")
	var Q = load("res://addons/hrt/hrt_player.gdns")
	var p = P.new()
	t.check(p.open("not bytes", 3, NAN) != "", "HrtProject.open with wrong types: an error")
	t.check(p.open(PoolByteArray(), "x.tbg", -1) != "", "HrtProject.open with a negative side: an error")
	t.check(p.open(PoolByteArray(), "empty.hrt", 0).find("empty.hrt") >= 0, "HrtProject.open of no bytes names them")
	t.check(p.clips() == [] and p.sheets() == [] and p.sheet_pixels(0).size() == 0 and not p.is_open(),
			"an unopened HrtProject gives nothing")
	var f = File.new()
	f.open("res://exports/demo.tbg", File.READ)
	var bytes = f.get_buffer(f.get_len())
	f.close()
	t.check(p.open(bytes, "demo.tbg", 0, ["Hop_Walk"]) == "" and p.clips().size() == 1 and
			p.clips()[0].name == "Hop_Walk", "HrtProject.open of one clip of the demo", p.last_error())
	for bad in [["Hop_%s"], [""], [7]]:
		var err = p.open(bytes, "demo.tbg", 0, bad)
		t.check(err.find("no clip named") >= 0 and err.find("'Hop_Idle'") >= 0, "open naming %s: an error listing the clips" % str(bad), err)
	t.check(p.open(bytes, "demo.tbg", 0, "not a list") == "" and p.clips().size() == 4, "clips of the wrong type: every clip")
	var one = load("res://addons/hrt/harmony_export.gd").new()
	one.data = bytes
	one.source_name = "demo.tbg"
	one.clips_to_load = PoolStringArray(["Hop_Wave", "Hop_Props"])
	t.check(one.clip_names() == ["Hop_Wave"] and one.clip_names("props") == ["Hop_Props"],
			"a HarmonyExport naming its clips loads those", str(one.clips()))
	t.check(p.open(bytes, "demo.tbg", 0) == "", "HrtProject.open of the demo", p.last_error())
	for i in [-1, 2, 1e20, NAN, INF, "0", null]:
		t.check(p.sheet_pixels(i).size() == 0, "sheet_pixels(%s) is empty" % str(i))
	for rel in ["../stage.xml", "/etc/passwd", "", "audio/none.wav", 7]:
		t.check(p.read_file(rel).size() == 0 and p.last_error() != "", "read_file(%s) is refused" % str(rel))
	t.check(p.clip_bounds("No_Such_Clip", "").size == Vector2(), "clip_bounds of an unknown clip is empty")
	var q = Q.new()
	t.check(q.play("Hop_Walk", {}) != "" and q.update(0.1)[0].type == "error" and q.draw() == [] and q.locator("x") == null,
			"an HrtPlayer before setup refuses")
	t.check(q.setup(q) != "" and q.setup(null) != "" and q.setup(Node) != "", "setup with what is no HrtProject: an error")
	t.check(q.setup(p) == "" and q.play("Hop_Walk", {}) == "", "setup and play", q.last_error())
	for x in [NAN, INF, -INF, -1.0]:
		var ev = q.update(x)
		t.check(ev.size() == 1 and ev[0].type == "error", "update(%s) is an error event" % str(x), str(ev))
	# A huge finite step is time like any other (hrt wraps the looping clip).
	var huge = q.update(1e300)
	t.check(huge.size() >= 1 and huge[0].type != "error" and q.frame() >= 1.0 and q.frame() <= 17.0,
			"update(1e300) plays on", str(q.frame()))
	t.check(q.add_marker("Hop_Walk", 3, -5) != "" and q.add_marker("Hop_Walk", NAN, 1) != "" and
			q.add_marker("Nope", 3, 1) != "", "bad markers are refused")
	t.check(q.play_prop(1e20, {}) != "" and q.detach_prop(-3) != "" and q.attach_prop(1, 2, 3, 4) == -1,
			"bad prop calls are refused")
	t.check(q.set_speed(NAN) != "" and q.seek(-INF) != "" and q.set_default_frame_rate(0) != "",
			"bad speed, seek and frame rate are refused")
	t.check(q.update(0.1).size() >= 0 and q.draw().size() > 0, "and the player still plays")
