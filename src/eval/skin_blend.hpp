// Linear blend skinning of one vertex: the region matrices (also the draw-data builder's skin
// plans') and their blend as skinVertices computes it.
#pragma once

#include "hrt/deform.hpp"

namespace hrt::eval {

// The matrix of one region of a bone.
inline const Affine& regionMatrix(const BoneMatrices& m, BoneRegion r) {
  return r == BoneRegion::Pre ? m.pre : r == BoneRegion::Mid ? m.mid : m.post;
}

// w1·M1 + w2·M2 for a vertex's influences; `matricesOf(bone)` gives that bone's BoneMatrices.
template <class MatricesOf>
Affine blendedMatrix(const VertexWeight& vw, MatricesOf&& matricesOf) {
  Affine m{0, 0, 0, 0, 0, 0};
  for (int k = 0; k < 2; ++k) {
    if (vw.bone[k] == kNoIndex) continue;
    const BoneMatrices& bm = matricesOf(vw.bone[k]);
    const Affine& r = regionMatrix(bm, vw.region[k]);
    const double w = vw.weight[k];
    m.a += w * r.a;
    m.b += w * r.b;
    m.c += w * r.c;
    m.d += w * r.d;
    m.tx += w * r.tx;
    m.ty += w * r.ty;
  }
  return m;
}

}  // namespace hrt::eval
