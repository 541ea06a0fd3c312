extends Node
# The frame cost of 100 characters in one scene (godot3-server: the VisualServer is the dummy one,
# so this is the CPU side: hrt's update and draw data, the arrays handed to Godot, the canvas calls
# of the GDScript node). All 100 share one export. Prints the mean and the slowest frame.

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
	# The parts: hrt's update alone, then with the draw arrays built (no canvas calls).
	var players = []
	for c in cs:
		players.append(c.get_player())
	var update_us = 0
	var arrays_us = 0
	for k in range(60):
		var start = OS.get_ticks_usec()
		for p in players:
			p.update(step)
		var mid = OS.get_ticks_usec()
		for p in players:
			p.draw()
		arrays_us += OS.get_ticks_usec() - mid
		update_us += mid - start
	print("godot: measured of which hrt update %.2f ms, draw arrays %.2f ms per frame of %d characters" %
			[update_us / 60000.0, arrays_us / 60000.0, COUNT])
	var drawn = 0
	for c in cs:
		if c.get_player().draw().size() > 0:
			drawn += 1
	t.check(drawn == COUNT, "all %d characters draw" % COUNT, drawn)
	print("godot: measured %d characters, one scene, headless: %.2f ms per frame (mean of %d), slowest %.2f ms" %
			[COUNT, total / 1000.0 / FRAMES, FRAMES, slowest / 1000.0])
