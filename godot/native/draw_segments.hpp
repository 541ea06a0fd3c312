// Engine-agnostic preparation of hrt draw data for a 2D engine canvas (no Godot types here).
//
// A canvas draw call takes one texture, one vertex list and its indices, and one material; hrt's
// draw data is one vertex list (its streams: positions, colours, UVs, matte coordinates) shared
// by batches. splitBatches() finds each batch's compact vertex range (its indices are rebased to
// it when copied out) and, for a masked batch, the affine map from engine coordinates (y down:
// (x, −y)) to the matte's texture coordinates. The vertices are not copied here: the engine layer
// writes them once, straight into its own arrays.
//
// The ranges depend only on the static part of the draw data (indices, batches), so they are kept
// while hrt_draw_data.static_version stays the same (versions are unique in the process, so a
// new instance's never matches an old one's). The matte maps depend on positions and matte
// coordinates (dynamic) and are fitted on every call.
//
// Godot 3's canvas triangle arrays carry one UV set only, so the matte UVs cannot travel per
// vertex; the matte of a drawing is an affine image of it (its sprite's transform), so a shader
// uniform holds the map and the vertex shader applies it. The map is a least-squares fit over the
// batch's vertices, with its largest error kept so that a non-affine matte (a bone-deformed
// cutter) is seen, not hidden.
#pragma once

#include <hrt/hrt.h>

#include <cstdint>
#include <vector>

namespace hrtgd {

struct Segment {
  uint32_t sheet = 0;
  uint8_t mask = HRT_MASK_NONE;
  uint32_t matteSheet = 0;
  float matteRect[4] = {0, 0, 0, 0};
  // matte (u, v) = (m[0]·x + m[1]·y + m[2], m[3]·x + m[4]·y + m[5]) for engine (x, y).
  double matteMap[6] = {0, 0, 0, 0, 0, 0};
  double matteFitError = 0;   // largest |fitted − given| matte UV over the batch's vertices
  uint32_t firstVertex = 0, vertexCount = 0;   // the range of the vertex streams it uses
  uint32_t firstIndex = 0, indexCount = 0;     // its hrt_draw_data.indices (minus firstVertex when copied)
};

// Reused from frame to frame: after the first frames no call allocates.
struct Segments {
  std::vector<Segment> segments;
  uint64_t staticVersion = 0;   // the static_version the ranges were built from (0: none yet)
};

// Fills `out` from `data`. Batches whose indices point outside the vertex list are left out. The
// ranges are rebuilt only when static_version differs from the one they were built from, or is 0
// (draw data that was never built); the matte maps are fitted on every call.
void splitBatches(const hrt_draw_data& data, Segments& out);

}  // namespace hrtgd
