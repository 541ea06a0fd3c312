// The inner loops of skinned drawings from their plans: positions of a planned grid run by run,
// and the triangle indices of a grid's rows. SSE2 where there is SSE2, and also compiled for AVX2
// and chosen at run time; the same IEEE operations as the scalar code, so the same bits.
#pragma once

#include <cstddef>
#include <cstdint>

#include "hrt/render.hpp"
#include "render/skin_plans.hpp"

namespace hrt::render {

// Indices of `rows` rows of cells: the first row's (`row`, `perRow` of them) moved down by `cols`
// vertices per row, from vertex `base`.
void offsetRows(const uint32_t* __restrict row, size_t perRow, uint32_t rows, uint32_t base, uint32_t cols,
                uint32_t* __restrict out);

// The positions of a planned grid: (a·x + c·y + tx, b·x + d·y + ty) with one region matrix
// `n[slot]` (already multiplied by the draw's) or the blend of two per run.
void skinRuns(const SkinRun* runs, size_t runCount, const Affine* n, const double* __restrict gx,
              const double* __restrict gy, const double* __restrict w0, const double* __restrict w1, uint32_t cols,
              VertexPosition* __restrict out);

}  // namespace hrt::render
