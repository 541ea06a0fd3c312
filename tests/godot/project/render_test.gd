extends Node
# Frames drawn by Godot (GLES2 under Xvfb, Mesa's llvmpipe) against the software rasteriser's
# golden frames (tests/golden/, made by `hrt render --size 256x320 --view=-200,-230,200,270
# --background '#f4f1ea'`), for the sheet demo (.tbg and .hrt) and the loose-sprite demo .tbg.
#
# A GPU need not draw bit-exactly what hrt's rasteriser does (it may quantise bilinear weights and
# snap vertices to its own subpixel grid). Tolerance: no channel more than WORST_TOLERANCE apart
# (out of 255) and a mean channel difference of at most MEAN_TOLERANCE. Measured with llvmpipe:
# largest 2, mean about 0.03 (docs/godot.md). A misplaced drawing, a missing or inverted matte,
# straight-alpha blending or a y flip breaks both by far. The Hop_Props golden frame is not
# compared: a props clip is not played as a character (it is attached to an anchor).

const HarmonyCharacter = preload("res://addons/hrt/harmony_character.gd")
const W = 256
const H = 320
const WORST_TOLERANCE = 8
const MEAN_TOLERANCE = 0.25
const FRAMES = [
	["Hop_Idle", 1.0, "demo_idle_1.png"],
	["Hop_Walk", 5.0, "demo_walk_5.png"],
	["Hop_Wave", 5.5, "demo_wave_5.5.png"],
]

var t


func run(main, args):
	t = main
	yield(get_tree(), "idle_frame")
	var golden_dir = args.get("golden", "")
	var out_dir = args.get("out", "")
	var vp = Viewport.new()
	vp.size = Vector2(W, H)
	vp.usage = Viewport.USAGE_2D
	vp.render_target_update_mode = Viewport.UPDATE_ALWAYS
	vp.transparent_bg = false
	add_child(vp)
	for file in ["demo.tbg", "demo.hrt", "demo_loose.tbg"]:
		for g in FRAMES:
			var c = _character(vp, file)
			t.check(c.play(g[0]) and c.seek(g[1]), "%s: %s frame %s" % [file, g[0], g[1]], c.last_error)
			# Two frames: the one that draws the canvas, the one after it whose texture is read.
			yield(VisualServer, "frame_post_draw")
			yield(VisualServer, "frame_post_draw")
			_compare_golden(vp, golden_dir, out_dir, "%s_%s" % [file.replace(".", "_"), g[2]], g[2],
					"%s: %s frame %s against %s" % [file, g[0], g[1], g[2]])
			c.free()
		yield(_one_character(vp, file, golden_dir, out_dir), "completed")


# One character draws the golden frames in turn, so that the native player's kept arrays are
# reused. A step's last field says what it tests:
# - "points": from frame 4.5 to frame 5.5 of Hop_Wave the static draw data (UVs, indices) and the
#   colours stay, and only positions and matte maps are rewritten;
# - "colors": from frame 1 to 3 to 5 of Hop_Walk the static draw data stays and the colours change
#   (the shadow fades), so the colours are rewritten without the UVs and indices.
# The clip changes rebuild everything.
func _one_character(vp, file, golden_dir, out_dir):
	yield(get_tree(), "idle_frame")
	var c = _character(vp, file)
	var steps = [
		["Hop_Wave", 4.5, "", ""],
		["", 5.5, "demo_wave_5.5.png", "points"],
		["Hop_Idle", 1.0, "demo_idle_1.png", ""],
		["Hop_Walk", 5.0, "demo_walk_5.png", ""],
		["Hop_Wave", 5.5, "demo_wave_5.5.png", ""],
		["Hop_Walk", 1.0, "", ""],
		["", 3.0, "", "colors"],
		["", 5.0, "demo_walk_5.png", "colors"],
	]
	var version = -1
	var colors = -1
	var bounds = Rect2()
	for g in steps:
		var what = "%s, one character: %s frame %s" % [file, c.current_clip() if g[0] == "" else g[0], g[1]]
		if g[0] != "":
			t.check(c.play(g[0]), what + ": plays", c.last_error)
		t.check(c.seek(g[1]), what + ": seeks", c.last_error)
		yield(VisualServer, "frame_post_draw")
		yield(VisualServer, "frame_post_draw")
		var now = c.get_player().draw_version()
		var now_colors = c.get_player().color_version()
		if g[3] == "points":
			t.check(now == version and c.get_bounds() != bounds,
					what + ": the static draw data was kept, the positions changed (this step tests the reuse)",
					"draw_version %d, was %d; bounds %s, were %s" % [now, version, c.get_bounds(), bounds])
		elif g[3] == "colors":
			t.check(now == version and now_colors != colors,
					what + ": the static draw data was kept, the colours changed (this step tests their rewrite)",
					"draw_version %d, was %d; color_version %d, was %d" % [now, version, now_colors, colors])
		version = now
		colors = now_colors
		bounds = c.get_bounds()
		if g[2] != "":
			_compare_golden(vp, golden_dir, out_dir, "%s_one_%s" % [file.replace(".", "_"), g[2]], g[2],
					what + " against " + g[2])
	c.free()


# A paused character of `file` in the viewport, framed as the golden frames are: world (-200, 270)
# at pixel (0, 0), 0.64 pixels per unit.
func _character(vp, file):
	var c = HarmonyCharacter.new()
	c.export_path = "res://exports/" + file
	c.playing = false
	c.set_process(false)
	c.scale = Vector2(W / 400.0, H / 500.0)
	c.position = Vector2(200 * W / 400.0, 270 * H / 500.0)
	vp.add_child(c)
	return c


# The viewport's picture (saved as `saved` when out_dir is set) against golden image `golden`.
func _compare_golden(vp, golden_dir, out_dir, saved, golden, what):
	var img = vp.get_texture().get_data()
	img.flip_y()
	img.convert(Image.FORMAT_RGBA8)
	if out_dir != "":
		img.save_png(out_dir.plus_file(saved))
	var want = Image.new()
	if not t.check(want.load(golden_dir.plus_file(golden)) == OK, "load golden " + golden):
		return
	want.convert(Image.FORMAT_RGBA8)
	_compare(img, want, what)


func _compare(img, want, what):
	if not t.check(img.get_width() == want.get_width() and img.get_height() == want.get_height(),
			what + ": size", "%s vs %s" % [img.get_size(), want.get_size()]):
		return
	var a = img.get_data()
	var b = want.get_data()
	var total = 0
	var worst = 0
	var differing = 0
	var n = a.size()
	for i in range(n):
		if i % 4 == 3:
			continue   # the frame is opaque: alpha is 255 on both sides
		var d = abs(a[i] - b[i])
		total += d
		worst = max(worst, d)
		if d > 0:
			differing += 1
	var mean = float(total) / (n / 4 * 3)
	print("godot: image %s: largest channel difference %d, mean %.3f, %d channels differ" %
			[what, worst, mean, differing])
	t.check(worst <= WORST_TOLERANCE and mean <= MEAN_TOLERANCE, what,
			"largest %d (<= %d), mean %.3f (<= %.2f)" % [worst, WORST_TOLERANCE, mean, MEAN_TOLERANCE])
