extends Node2D
# The example scene: a walking character with a label on its hand anchor, an idle one holding the
# balloon prop, the characters' signals shown on screen and their sounds played.

onready var walker = $Walker
onready var idler = $Idler


func _ready():
	for c in [walker, idler]:
		c.connect("clip_started", self, "_on_clip", [c, "started"])
		c.connect("clip_looped", self, "_on_clip", [c, "looped"])
		c.connect("clip_ended", self, "_on_clip", [c, "ended"])
		c.connect("sound", self, "_on_sound")
	idler.attach_prop("Hop_Props", "Hop_Balloon", "Hop_Hand_R")


func _unhandled_input(event):
	if event is InputEventMouseButton and event.pressed:
		walker.crossfade("Hop_Wave", 0.25, {"mode": HarmonyCharacter.LoopMode.ONCE})
		walker.queue("Hop_Walk")


func _on_clip(clip, _prop, character, what):
	$Events.text = "%s: %s %s" % [character.name, clip, what]


func _on_sound(_name, stream, _bytes, offset, _clip):
	if stream:
		$Sound.stream = stream
		$Sound.play(offset)
