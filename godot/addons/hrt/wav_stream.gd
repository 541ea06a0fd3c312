tool
extends Reference
# A RIFF WAVE file's bytes as an AudioStreamSample (8- or 16-bit PCM, mono or stereo): Godot 3
# imports .wav files in the editor only, and an export's sounds arrive as bytes at run time.


# The stream, or null (with an error printed) for a file that is not 8/16-bit PCM WAVE.
static func from_bytes(bytes):
	if bytes.size() < 12 or bytes.subarray(0, 3).get_string_from_ascii() != "RIFF" \
			or bytes.subarray(8, 11).get_string_from_ascii() != "WAVE":
		push_error("wav_stream: not a RIFF WAVE file")
		return null
	var channels = 0
	var rate = 0
	var bits = 0
	var pcm = null
	var at = 12
	while at + 8 <= bytes.size():
		var id = bytes.subarray(at, at + 3).get_string_from_ascii()
		var size = _u32(bytes, at + 4)
		var body = at + 8
		if body + size > bytes.size():
			size = bytes.size() - body
		if id == "fmt " and size >= 16:
			if _u16(bytes, body) != 1:
				push_error("wav_stream: only PCM WAVE files are read (format %d)" % _u16(bytes, body))
				return null
			channels = _u16(bytes, body + 2)
			rate = _u32(bytes, body + 4)
			bits = _u16(bytes, body + 14)
		elif id == "data" and size > 0:
			pcm = bytes.subarray(body, body + size - 1)
		at = body + size + (size & 1)
	if pcm == null or not (channels in [1, 2]) or not (bits in [8, 16]) or rate <= 0:
		push_error("wav_stream: unsupported WAVE (channels %d, bits %d, rate %d)" % [channels, bits, rate])
		return null
	var s = AudioStreamSample.new()
	s.stereo = channels == 2
	s.mix_rate = rate
	if bits == 16:
		s.format = AudioStreamSample.FORMAT_16_BITS
	else:
		s.format = AudioStreamSample.FORMAT_8_BITS
		# WAVE's 8-bit samples are unsigned, Godot's signed.
		for i in range(pcm.size()):
			pcm[i] = (pcm[i] + 128) & 0xFF
	s.data = pcm
	return s


static func _u16(b, at):
	return b[at] | (b[at + 1] << 8)


static func _u32(b, at):
	return b[at] | (b[at + 1] << 8) | (b[at + 2] << 16) | (b[at + 3] << 24)
