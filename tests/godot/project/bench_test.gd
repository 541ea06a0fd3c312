extends Node
# The frame cost of 100 characters in one scene (godot3-server: the VisualServer's rasterizer is
# the dummy one, so this is the CPU side: hrt's update and draw data, the arrays handed to Godot,
# the canvas calls). All 100 share one export. Prints the mean and the slowest frame.

const HarmonyCharacter = preload("res://addons/hrt/harmony_character.gd")
const COUNT = 100
const WARM_UP = 30
const FRAMES = 300

var t


func run(main, _args):
	t = main
	yield(get_tree(), "idle_frame")
	var clips = ["Hop_Idle", "Hop_Walk", "Hop_Wave"]
	var cs = []
	for i in range(COUNT):
		var c = HarmonyCharacter.new()
		c.export_path = "res://exports/demo.tbg"
		c.set_process(false)
		c.position = Vector2(100 * (i % 10), 120 * (i / 10))
		c.scale = Vector2(0.25, 0.25)
		add_child(c)
		c.play(clips[i % 3])
		# Spread the phases so the characters do not all swap drawings on the same frame.
		c.advance(0.013 * i)
		cs.append(c)
	t.check(cs[0].get_export() == cs[COUNT - 1].get_export(), "%d characters share one export" % COUNT)
	var step = 1.0 / 60.0
	for k in range(WARM_UP):
		for c in cs:
			c.advance(step)
	var total = 0
	var slowest = 0
	for k in range(FRAMES):
		var start = OS.get_ticks_usec()
		for c in cs:
			c.advance(step)
		var us = OS.get_ticks_usec() - start
		total += us
		slowest = max(slowest, us)
		if k % 60 == 0:
			yield(get_tree(), "idle_frame")
	# The parts: hrt's update alone, then the drawing (HrtPlayer.render's draw data and
	# VisualServer calls, the anchors).
	var update_us = 0
	var draw_us = 0
	for k in range(60):
		var start = OS.get_ticks_usec()
		for c in cs:
			c.get_player().update(step)
		var mid = OS.get_ticks_usec()
		for c in cs:
			c._redraw()
		draw_us += OS.get_ticks_usec() - mid
		update_us += mid - start
	print("godot: measured of which hrt update %.2f ms, drawing %.2f ms per frame of %d characters" %
			[update_us / 60000.0, draw_us / 60000.0, COUNT])
	var drawn = 0
	for c in cs:
		if c.get_player().draw().size() > 0 and c._items.size() > 0:
			drawn += 1
	t.check(drawn == COUNT, "all %d characters draw" % COUNT, drawn)
	print("godot: measured %d characters, one scene, headless: %.2f ms per frame (mean of %d), slowest %.2f ms" %
			[COUNT, total / 1000.0 / FRAMES, FRAMES, slowest / 1000.0])
