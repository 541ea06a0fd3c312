// GLSL 3.30 sources of the GL backend: the vertex stage maps world positions to clip space (and
// skins deformed vertices from their rest position when asked); the fragment stage is the
// software rasteriser's shading: colour × texel × (add + mult × matte α), matte UV clamped.
#pragma once

namespace hrt::gl {

inline constexpr const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec2 aPosition;   // world, skinned on the CPU
layout(location = 1) in vec2 aUv;
layout(location = 2) in vec2 aMatteUv;
layout(location = 3) in vec4 aColour;     // premultiplied, normalised bytes
layout(location = 4) in ivec2 aSlot;      // absolute bone-matrix indices; x < 0: not skinned
layout(location = 5) in vec2 aWeight;
layout(location = 6) in vec2 aRest;       // unskinned world position

uniform vec3 uToNdcX;                     // world -> normalised device coordinates, row by row
uniform vec3 uToNdcY;
uniform bool uSkin;
uniform samplerBuffer uBones;             // two texels per 2x3 matrix: (a, b, c, d), (tx, ty, -, -)

out vec2 vUv;
out vec2 vMatteUv;
out vec4 vColour;

vec2 transformed(int m, vec2 p) {
  vec4 l = texelFetch(uBones, 2 * m);
  vec4 t = texelFetch(uBones, 2 * m + 1);
  return vec2(l.x * p.x + l.z * p.y + t.x, l.y * p.x + l.w * p.y + t.y);
}

void main() {
  vec2 p = aPosition;
  if (uSkin && aSlot.x >= 0) {
    p = aWeight.x * transformed(aSlot.x, aRest) + aWeight.y * transformed(aSlot.y, aRest);
  }
  vec3 h = vec3(p, 1.0);
  gl_Position = vec4(dot(uToNdcX, h), dot(uToNdcY, h), 0.0, 1.0);
  vUv = aUv;
  vMatteUv = aMatteUv;
  vColour = aColour;
}
)";

inline constexpr const char* kFragmentShader = R"(#version 330 core
in vec2 vUv;
in vec2 vMatteUv;
in vec4 vColour;

uniform sampler2D uTexture;
uniform sampler2D uMatte;
uniform float uAdd;                       // factor = add + mult * matte alpha
uniform float uMult;                      // 0 for unmasked batches
uniform bool uHasMatte;                   // false: matte alpha is 0
uniform vec4 uMatteClamp;                 // u0, v0, u1, v1: texel centres of the matte rect

out vec4 outColour;

void main() {
  float factor = uAdd;
  if (uMult != 0.0 && uHasMatte) {
    vec2 m = clamp(vMatteUv, uMatteClamp.xy, uMatteClamp.zw);
    factor = uAdd + uMult * texture(uMatte, m).a;
  }
  outColour = vColour * texture(uTexture, vUv) * factor;
}
)";

}  // namespace hrt::gl
