// A cutter or inverse-cutter batch (docs/godot.md): the drawing times
// factor = matte_add + matte_mult × matte alpha, with the matte sampled at the matte UV clamped to
// the matte sprite's rect (texel centres, computed by the script). Godot 3 canvas triangle arrays
// carry one UV set, so the matte UV is an affine map of the vertex position (rows matte_u,
// matte_v; fitted by the native library) applied here.
shader_type canvas_item;
render_mode blend_premul_alpha;

uniform sampler2D matte;
uniform vec4 matte_clamp;   // u0, v0, u1, v1
uniform vec3 matte_u;
uniform vec3 matte_v;
uniform float matte_add = 1.0;
uniform float matte_mult = -1.0;
varying vec2 matte_uv;

void vertex() {
	matte_uv = vec2(dot(matte_u, vec3(VERTEX, 1.0)), dot(matte_v, vec3(VERTEX, 1.0)));
}

void fragment() {
	float a = texture(matte, clamp(matte_uv, matte_clamp.xy, matte_clamp.zw)).a;
	COLOR = texture(TEXTURE, UV) * COLOR * (matte_add + matte_mult * a);
}
