// hrt's textures and vertex colours are premultiplied: blend (ONE, ONE_MINUS_SRC_ALPHA), as hrt's
// renderers do (docs/rendering.md). Godot's default canvas blending is straight alpha.
shader_type canvas_item;
render_mode blend_premul_alpha;

void fragment() {
	COLOR = texture(TEXTURE, UV) * COLOR;
}
