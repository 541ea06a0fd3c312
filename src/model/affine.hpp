// 2D affine algebra on the model's Affine (column vectors), post-multiplying like the reference's
// matrix helpers. Shared by compile (sprite matrices), eval and render.
#pragma once

#include <cmath>

#include "hrt/project.hpp"

namespace hrt::model {

inline constexpr double kPi = 3.14159265358979323846;

inline Affine multiply(const Affine& m, const Affine& n) {   // m · n (n applied first)
  return {m.a * n.a + m.c * n.b,         m.b * n.a + m.d * n.b,
          m.a * n.c + m.c * n.d,         m.b * n.c + m.d * n.d,
          m.a * n.tx + m.c * n.ty + m.tx, m.b * n.tx + m.d * n.ty + m.ty};
}

inline void translate(Affine& m, double x, double y) {   // m := m · T(x, y)
  m.tx += m.a * x + m.c * y;
  m.ty += m.b * x + m.d * y;
}

// m := m · R(θ) with c = cos θ and s = sin θ computed already (the same result as rotate(m, θ)).
inline void rotateCosSin(Affine& m, double c, double s) {
  const double a = m.a * c + m.c * s, b = m.b * c + m.d * s;
  const double cc = -m.a * s + m.c * c, d = -m.b * s + m.d * c;
  m.a = a;
  m.b = b;
  m.c = cc;
  m.d = d;
}

inline void rotate(Affine& m, double radians) {   // m := m · R(θ)
  rotateCosSin(m, std::cos(radians), std::sin(radians));
}

inline void scale(Affine& m, double sx, double sy) {   // m := m · S(sx, sy)
  m.a *= sx;
  m.b *= sx;
  m.c *= sy;
  m.d *= sy;
}

// m := m · K(s) with s = sin and c = cos of the skew in radians computed already.
inline void skewSinCos(Affine& m, double s, double c) {
  const double cc = m.a * s + m.c * c, d = m.b * s + m.d * c;
  m.c = cc;
  m.d = d;
}

// m := m · K(s), the SDK skew [[1, sin s], [0, cos s]] with s in degrees (reference §4).
inline void skew(Affine& m, double degrees) {
  const double r = degrees * kPi / 180.0;
  skewSinCos(m, std::sin(r), std::cos(r));
}

inline Affine inverse(const Affine& m) {
  const double det = m.a * m.d - m.b * m.c;
  if (det == 0) return Affine{0, 0, 0, 0, 0, 0};
  const double inv = 1.0 / det;
  Affine r{m.d * inv, -m.b * inv, -m.c * inv, m.a * inv, 0, 0};
  r.tx = -(r.a * m.tx + r.c * m.ty);
  r.ty = -(r.b * m.tx + r.d * m.ty);
  return r;
}

inline void apply(const Affine& m, double x, double y, double& ox, double& oy) {
  ox = m.a * x + m.c * y + m.tx;
  oy = m.b * x + m.d * y + m.ty;
}

// SpriteLocal = R(−angle°) · S(scaleX, scaleY) · T(offsetX, offsetY) (reference §8).
inline Affine spriteLocal(double offsetX, double offsetY, double scaleX, double scaleY, double angleDegrees) {
  Affine m;
  rotate(m, -angleDegrees * kPi / 180.0);
  scale(m, scaleX, scaleY);
  translate(m, offsetX, offsetY);
  return m;
}

}  // namespace hrt::model
