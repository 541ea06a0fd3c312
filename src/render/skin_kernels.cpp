// Skinning kernels (skin_kernels.hpp).
#include "render/skin_kernels.hpp"

#include <cstring>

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

static_assert(offsetof(RenderVertex, a) == offsetof(RenderVertex, r) + 3 && sizeof(Rgba8) == 4,
              "the colour is stored as one 32-bit word");

HRT_VECTOR_CLONES
void offsetRows(const uint32_t* __restrict row, size_t perRow, uint32_t rows, uint32_t base, uint32_t cols,
                uint32_t* __restrict out) {
  for (uint32_t r = 0; r < rows; ++r, out += perRow) {
    const uint32_t offset = base + r * cols;
    for (size_t k = 0; k < perRow; ++k) out[k] = row[k] + offset;
  }
}

#if defined(__SSE2__)
// One vertex as three stores: (x, y, u, v), the zero matte UVs, the colour.
inline void storeVertex(RenderVertex* q, __m128d xy, __m128 uv, uint32_t rgba) {
  auto* bytes = reinterpret_cast<unsigned char*>(q);
  _mm_storeu_ps(reinterpret_cast<float*>(bytes + offsetof(RenderVertex, x)), _mm_movelh_ps(_mm_cvtpd_ps(xy), uv));
  _mm_storel_epi64(reinterpret_cast<__m128i*>(bytes + offsetof(RenderVertex, mu)), _mm_setzero_si128());
  std::memcpy(bytes + offsetof(RenderVertex, r), &rgba, sizeof rgba);
}
#endif

// The positions of a planned grid, run by run: (a·x + c·y + tx, b·x + d·y + ty) with one region
// matrix (already multiplied by the draw's) or the blend of two; every other field from the plan.
// x and y are computed together in one SSE2 register: the same IEEE operations as the scalar
// code, so the same bits.
void skinRuns(const SkinRun* runs, size_t runCount, const Affine* n, const double* __restrict gx,
              const double* __restrict gy, const float* __restrict u, const float* __restrict v,
              const double* __restrict w0, const double* __restrict w1, uint32_t cols, uint32_t rgba,
              RenderVertex* __restrict vx) {
  for (size_t ri = 0; ri < runCount; ++ri) {
    const SkinRun& run = runs[ri];
    const double y = gy[run.row];
    const float vr = v[run.row];
    const uint32_t c0 = run.first - run.row * cols;
    const double* x = gx + c0;
    const float* uc = u + c0;
    RenderVertex* o = vx + run.first;
    const Affine& m0 = n[run.slot0];
    const double a0 = m0.a, b0 = m0.b, rx0 = m0.c * y + m0.tx, ry0 = m0.d * y + m0.ty;
    const uint32_t count = run.count;
    const double* p0 = w0 + run.first;
    const double* p1 = w1 + run.first;
    const Affine& m1 = n[run.slot1];
    const double a1 = m1.a, b1 = m1.b, rx1 = m1.c * y + m1.tx, ry1 = m1.d * y + m1.ty;
#if defined(__SSE2__)
    const __m128d ab0 = _mm_set_pd(b0, a0), r0 = _mm_set_pd(ry0, rx0);
    const __m128d ab1 = _mm_set_pd(b1, a1), r1 = _mm_set_pd(ry1, rx1);
    const __m128 vv = _mm_set1_ps(vr);
    if (!run.blend) {
      for (uint32_t k = 0; k < count; ++k) {
        const __m128d xy = _mm_add_pd(_mm_mul_pd(ab0, _mm_set1_pd(x[k])), r0);
        storeVertex(o + k, xy, _mm_unpacklo_ps(_mm_set_ss(uc[k]), vv), rgba);
      }
    } else {
      for (uint32_t k = 0; k < count; ++k) {
        const __m128d xk = _mm_set1_pd(x[k]);
        const __m128d xy0 = _mm_add_pd(_mm_mul_pd(ab0, xk), r0);
        const __m128d xy1 = _mm_add_pd(_mm_mul_pd(ab1, xk), r1);
        const __m128d xy = _mm_add_pd(_mm_mul_pd(_mm_set1_pd(p0[k]), xy0), _mm_mul_pd(_mm_set1_pd(p1[k]), xy1));
        storeVertex(o + k, xy, _mm_unpacklo_ps(_mm_set_ss(uc[k]), vv), rgba);
      }
    }
#else
    for (uint32_t k = 0; k < count; ++k) {
      RenderVertex& q = o[k];
      if (!run.blend) {
        q.x = static_cast<float>(a0 * x[k] + rx0);
        q.y = static_cast<float>(b0 * x[k] + ry0);
      } else {
        q.x = static_cast<float>(p0[k] * (a0 * x[k] + rx0) + p1[k] * (a1 * x[k] + rx1));
        q.y = static_cast<float>(p0[k] * (b0 * x[k] + ry0) + p1[k] * (b1 * x[k] + ry1));
      }
      q.u = uc[k];
      q.v = vr;
      q.mu = 0;
      q.mv = 0;
      std::memcpy(reinterpret_cast<unsigned char*>(&q) + offsetof(RenderVertex, r), &rgba, sizeof rgba);
    }
#endif
  }
}


}  // namespace hrt::render
