extends Node
# Runs one suite of the addon's tests, picked by a user argument after "--":
#   logic   (godot3-server) signals, transforms, crossfades, shared projects, bad input
#   render  (godot3 under Xvfb, GLES2) frames compared with tests/golden/
#   bench   (godot3-server) the frame cost of 100 characters
# Prints "godot: PASS|FAIL <check>" lines and "godot: <suite>: N passed, N failed", and quits
# with status 1 when a check failed.

var passed = 0
var failed = 0


func _ready():
	var suite = ""
	var args = {}
	for a in OS.get_cmdline_args():
		if a.begins_with("--hrt-"):
			var kv = a.substr(6).split("=", true, 1)
			args[kv[0]] = kv[1] if kv.size() > 1 else ""
	suite = args.get("suite", "")
	var script = load("res://%s_test.gd" % suite) if suite != "" else null
	if script == null:
		printerr("godot: no such suite '%s' (use -- --hrt-suite=logic|render|bench)" % suite)
		get_tree().quit(2)
		return
	var t = script.new()
	t.name = suite
	add_child(t)
	yield(t.run(self, args), "completed")
	print("godot: %s: %d passed, %d failed" % [suite, passed, failed])
	get_tree().quit(1 if failed > 0 else 0)


func check(ok, what, detail = ""):
	if ok:
		passed += 1
		print("godot: PASS " + what)
	else:
		failed += 1
		print("godot: FAIL " + what + ("" if detail == "" else ": " + str(detail)))
	return ok


func read_json(path):
	var f = File.new()
	if f.open(path, File.READ) != OK:
		check(false, "read " + path)
		return null
	var r = JSON.parse(f.get_as_text())
	f.close()
	if r.error != OK:
		check(false, "parse " + path, r.error_string)
		return null
	return r.result
