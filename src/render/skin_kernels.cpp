// Skinning kernels (skin_kernels.hpp).
#include "render/skin_kernels.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "render/mesh_append.hpp"

namespace hrt::render {

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && defined(__linux__) && \
    !defined(__SANITIZE_THREAD__)
#define HRT_VECTOR_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define HRT_VECTOR_CLONES
#endif

HRT_VECTOR_CLONES
void offsetRows(const uint32_t* __restrict row, size_t perRow, uint32_t rows, uint32_t base, uint32_t cols,
                uint32_t* __restrict out) {
  for (uint32_t r = 0; r < rows; ++r, out += perRow) {
    const uint32_t offset = base + r * cols;
    for (size_t k = 0; k < perRow; ++k) out[k] = row[k] + offset;
  }
}

namespace {

// One run's two region matrices with the row's y folded in: x' = a·x + rx, y' = b·x + ry.
struct RunMatrices {
  double a0, b0, rx0, ry0, a1, b1, rx1, ry1;
};

RunMatrices runMatrices(const Affine& m0, const Affine& m1, double y) {
  return {m0.a, m0.b, m0.c * y + m0.tx, m0.d * y + m0.ty, m1.a, m1.b, m1.c * y + m1.tx, m1.d * y + m1.ty};
}

#if defined(__SSE2__)
// x and y computed together in one SSE2 register: the same IEEE operations as the scalar code, so
// the same bits.
void skinRun(const RunMatrices& m, bool blend, uint32_t count, const double* __restrict x,
             const double* __restrict p0, const double* __restrict p1, VertexPosition* __restrict o) {
  const __m128d ab0 = _mm_set_pd(m.b0, m.a0), r0 = _mm_set_pd(m.ry0, m.rx0);
  const __m128d ab1 = _mm_set_pd(m.b1, m.a1), r1 = _mm_set_pd(m.ry1, m.rx1);
  auto store = [](VertexPosition* q, __m128d xy) { _mm_storel_pi(reinterpret_cast<__m64*>(q), _mm_cvtpd_ps(xy)); };
  if (!blend) {
    for (uint32_t k = 0; k < count; ++k) store(o + k, _mm_add_pd(_mm_mul_pd(ab0, _mm_set1_pd(x[k])), r0));
    return;
  }
  for (uint32_t k = 0; k < count; ++k) {
    const __m128d xk = _mm_set1_pd(x[k]);
    const __m128d xy0 = _mm_add_pd(_mm_mul_pd(ab0, xk), r0);
    const __m128d xy1 = _mm_add_pd(_mm_mul_pd(ab1, xk), r1);
    store(o + k, _mm_add_pd(_mm_mul_pd(_mm_set1_pd(p0[k]), xy0), _mm_mul_pd(_mm_set1_pd(p1[k]), xy1)));
  }
}
#else
void skinRun(const RunMatrices& m, bool blend, uint32_t count, const double* __restrict x,
             const double* __restrict p0, const double* __restrict p1, VertexPosition* __restrict o) {
  for (uint32_t k = 0; k < count; ++k) {
    VertexPosition& q = o[k];
    if (!blend) {
      q.x = static_cast<float>(m.a0 * x[k] + m.rx0);
      q.y = static_cast<float>(m.b0 * x[k] + m.ry0);
    } else {
      q.x = static_cast<float>(p0[k] * (m.a0 * x[k] + m.rx0) + p1[k] * (m.a1 * x[k] + m.rx1));
      q.y = static_cast<float>(p0[k] * (m.b0 * x[k] + m.ry0) + p1[k] * (m.b1 * x[k] + m.ry1));
    }
  }
}
#endif

}  // namespace

// The positions of a planned grid, run by run: (a·x + c·y + tx, b·x + d·y + ty) with one region
// matrix (already multiplied by the draw's) or the blend of two.
void skinRuns(const SkinRun* runs, size_t runCount, const Affine* n, const double* __restrict gx,
              const double* __restrict gy, const double* __restrict w0, const double* __restrict w1, uint32_t cols,
              VertexPosition* __restrict out) {
  for (size_t ri = 0; ri < runCount; ++ri) {
    const SkinRun& run = runs[ri];
    const RunMatrices m = runMatrices(n[run.slot0], n[run.slot1], gy[run.row]);
    skinRun(m, run.blend, run.count, gx + (run.first - run.row * cols), w0 + run.first, w1 + run.first, out + run.first);
  }
}

}  // namespace hrt::render
