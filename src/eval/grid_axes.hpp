// Where the vertices of a sprite's grid are in sprite space (reference §10): column c of xs steps,
// row r of ys steps, from the top-left corner (−w/2, +h/2). The one formula gridVertices and the
// skin plans use, so that a plan's grid times the draw's matrix is gridVertices bit for bit.
#pragma once

namespace hrt::eval {

inline double gridX(double w, int c, int xs) { return -w / 2 + w * c / xs; }
inline double gridY(double h, int r, int ys) { return h / 2 - h * r / ys; }

}  // namespace hrt::eval
