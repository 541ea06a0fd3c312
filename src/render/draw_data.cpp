// Draw data: an evaluated frame as batches of textured triangles (reference §8, §10, §11, §12).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#include <limits>

#include "model/affine.hpp"
#include "eval/skin_blend.hpp"
#include "hrt/render.hpp"
#include "render/draw_data_internal.hpp"
#include "render/skin_plans.hpp"
#include "render/sprite_uv.hpp"

namespace hrt {

namespace render {

void poseBoneMatrices(const ClipPose& pose, std::span<BoneMatrices> out) {
  const auto bones = pose.bones();
  const size_t n = std::min(out.size(), bones.size());
  for (size_t i = 0; i < n; ++i) out[i] = boneMatrices(bones[i]);
}

// skinVertices with each bone's matrices computed once per frame (eval::blendedMatrix keeps the
// arithmetic, and so the results, identical).
void skinGrid(std::span<const BoneMatrices> bones, std::span<const VertexWeight> weights,
              std::span<const Vec2> rest, std::span<Vec2> out) {
  const size_t n = std::min(rest.size(), out.size());
  for (size_t i = 0; i < n; ++i) {
    const Vec2 v = rest[i];
    if (i >= weights.size() || weights[i].bone[0] == kNoIndex) {
      out[i] = v;
      continue;
    }
    const Affine m = eval::blendedMatrix(weights[i], [&](Index b) -> const BoneMatrices& { return bones[b]; });
    model::apply(m, v.x, v.y, out[i].x, out[i].y);
  }
}

}  // namespace render

using render::kRestSlot;
using render::SkinPlan;
using render::SkinRun;
using render::UvRect;
using render::uvRect;
using render::sheetSize;

namespace {

uint8_t toByte(double v) {
  if (!(v > 0)) return 0;
  if (v >= 1) return 255;
  return static_cast<uint8_t>(std::lround(v * 255.0));
}

struct Rgba8 {
  uint8_t r, g, b, a;
};

// Straight tint × opacity, premultiplied, rounded to the nearest byte (reference §12).
Rgba8 vertexColor(const Color& tint, float opacity) {
  const double a = std::clamp(static_cast<double>(tint.a), 0.0, 1.0) * std::clamp(static_cast<double>(opacity), 0.0, 1.0);
  return {toByte(tint.r * a), toByte(tint.g * a), toByte(tint.b * a), toByte(a)};
}

// Where the next vertices and indices go: [0, nv) and [0, ni) of `out` hold the data written so
// far. Elements past them (left from the previous frame by DrawDataBuilder::build) are written
// over before the vectors grow, so growing never zero-fills what is about to be written.
struct Cursor {
  DrawData& out;
  size_t& nv;
  size_t& ni;
  RenderVertex* vertices(size_t n) {
    if (nv + n > out.vertices.size()) out.vertices.resize(nv + n);
    RenderVertex* p = out.vertices.data() + nv;
    nv += n;
    return p;
  }
  uint32_t* indices(size_t n) {
    if (ni + n > out.indices.size()) out.indices.resize(ni + n);
    uint32_t* p = out.indices.data() + ni;
    ni += n;
    return p;
  }
};

// Appends `count` indices to the last batch when it has the same texture and mask, else starts one.
void addIndices(DrawData& out, Index sheet, MaskMode mode, Index matteSheet, const float rect[4], uint32_t first,
                uint32_t count) {
  if (!out.batches.empty()) {
    RenderBatch& last = out.batches.back();
    if (last.sheet == sheet && last.mask == mode && last.matteSheet == matteSheet &&
        last.matteRect[0] == rect[0] && last.matteRect[1] == rect[1] && last.matteRect[2] == rect[2] &&
        last.matteRect[3] == rect[3] && last.firstIndex + last.indexCount == first) {
      last.indexCount += count;
      return;
    }
  }
  out.batches.push_back(RenderBatch{sheet, first, count, mode, matteSheet, {rect[0], rect[1], rect[2], rect[3]}});
}

// The shared part of quads and meshes: a cols × rows grid, row-major from the sprite's top-left.
// `world` are the (skinned) positions drawn, `rest` the positions before skinning (matte UVs,
// winding). `flip`: the grid is mirrored in world space, so the triangles are wound the other way.
void appendGrid(const Project& project, Index sheet, Index sprite, MeshGrid grid, std::span<const Vec2> world,
                std::span<const Vec2> rest, bool flip, float opacity, const Color& tint, const MaskSpec& mask,
                Cursor& cur) {
  DrawData& out = cur.out;
  const Sprite& s = project.sprites[sprite];
  const Index texture = project.textureOf(sheet, sprite);   // the sheet, or its page holding the sprite
  double sheetW, sheetH;
  sheetSize(project.sheets[texture], sheetW, sheetH);
  const UvRect uv = uvRect(s, sheetW, sheetH);

  // Mask (§11): a cutter without a matte drawing cuts nothing; an inverse cutter without one hides
  // everything.
  MaskMode mode = mask.mode;
  const bool hasMatte = mask.matteSprite != kNoIndex && mask.matteSprite < project.sprites.size();
  if (mode != MaskMode::None && !hasMatte) {
    if (mode == MaskMode::InverseCutter) return;
    mode = MaskMode::None;
  }
  float matteRect[4] = {0, 0, 0, 0};
  Index matteSheet = kNoIndex;
  Affine toMatte{0, 0, 0, 0, 0, 0};
  double uc = 0, vc = 0, matteW = 1, matteH = 1;
  if (mode != MaskMode::None) {
    // The matte is in the drawing's sheet (§11), though a split sheet may hold it on another page.
    matteSheet = project.textureOf(sheet, mask.matteSprite);
    sheetSize(project.sheets[matteSheet], matteW, matteH);
    const UvRect m = uvRect(project.sprites[mask.matteSprite], matteW, matteH);
    matteRect[0] = static_cast<float>(m.u0);
    matteRect[1] = static_cast<float>(m.v0);
    matteRect[2] = static_cast<float>(m.u1);
    matteRect[3] = static_cast<float>(m.v1);
    toMatte = model::inverse(mask.matteMatrix);
    uc = (m.u0 + m.u1) * 0.5;
    vc = (m.v0 + m.v1) * 0.5;
  }

  const Rgba8 color = vertexColor(tint, opacity);
  const auto cols = static_cast<uint32_t>(grid.cols), rows = static_cast<uint32_t>(grid.rows);
  const auto base = static_cast<uint32_t>(cur.nv);
  const double du = (uv.u1 - uv.u0) / (cols - 1), dv = (uv.v1 - uv.v0) / (rows - 1);
  RenderVertex* vx = cur.vertices(size_t{cols} * rows);
  for (uint32_t r = 0; r < rows; ++r) {
    const auto v = static_cast<float>(r + 1 == rows ? uv.v1 : uv.v0 + dv * r);
    for (uint32_t c = 0; c < cols; ++c, ++vx) {
      const size_t i = size_t{r} * cols + c;
      vx->x = static_cast<float>(world[i].x);
      vx->y = static_cast<float>(world[i].y);
      vx->u = static_cast<float>(c + 1 == cols ? uv.u1 : uv.u0 + du * c);
      vx->v = v;
      vx->mu = 0;
      vx->mv = 0;
      if (mode != MaskMode::None) {
        double mx, my;
        model::apply(toMatte, rest[i].x, rest[i].y, mx, my);
        vx->mu = static_cast<float>(uc + mx / matteW);
        vx->mv = static_cast<float>(vc - my / matteH);
      }
      vx->r = color.r;
      vx->g = color.g;
      vx->b = color.b;
      vx->a = color.a;
    }
  }

  const auto first = static_cast<uint32_t>(cur.ni);
  const size_t indexCount = 6 * size_t{cols - 1} * (rows - 1);
  uint32_t* idx = cur.indices(indexCount);
  for (uint32_t r = 0; r + 1 < rows; ++r) {
    for (uint32_t c = 0; c + 1 < cols; ++c, idx += 6) {
      const uint32_t tl = base + r * cols + c, tr = tl + 1, bl = tl + cols, br = bl + 1;
      // In sprite space (y up, rows going down) TL → BL → BR and TL → BR → TR are counter-clockwise.
      idx[0] = tl;
      idx[1] = flip ? br : bl;
      idx[2] = flip ? bl : br;
      idx[3] = tl;
      idx[4] = flip ? tr : br;
      idx[5] = flip ? br : tr;
    }
  }
  addIndices(out, texture, mode, matteSheet, matteRect, first, static_cast<uint32_t>(indexCount));
}

bool validSprite(const Project& project, Index sheet, Index sprite) {
  return sheet < project.sheets.size() && sprite < project.sprites.size();
}

bool fitsIndices(const Cursor& cur, size_t vertexCount) {
  return cur.nv + vertexCount <= std::numeric_limits<uint32_t>::max();
}

void recordItem(const DrawItem& d, uint32_t firstIndex, Cursor& cur) {
  const auto count = static_cast<uint32_t>(cur.ni) - firstIndex;
  if (count > 0) cur.out.items.push_back({d.poseIndex, d.node, firstIndex, count, kNoIndex});
}

void appendQuad(const Project& project, Index sheet, Index sprite, const Affine& matrix, float opacity,
                const Color& tint, const MaskSpec& mask, Cursor& cur) {
  if (!validSprite(project, sheet, sprite) || !fitsIndices(cur, 4)) return;
  const Sprite& s = project.sprites[sprite];
  const double hw = s.w * 0.5, hh = s.h * 0.5;   // the fx renderer's half-sizes (§8)
  Vec2 corners[4];
  model::apply(matrix, -hw, hh, corners[0].x, corners[0].y);    // top-left
  model::apply(matrix, hw, hh, corners[1].x, corners[1].y);     // top-right
  model::apply(matrix, -hw, -hh, corners[2].x, corners[2].y);   // bottom-left
  model::apply(matrix, hw, -hh, corners[3].x, corners[3].y);    // bottom-right
  const bool flip = matrix.a * matrix.d - matrix.b * matrix.c < 0;
  appendGrid(project, sheet, sprite, MeshGrid{2, 2}, corners, corners, flip, opacity, tint, mask, cur);
}

void appendMesh(const Project& project, Index sheet, Index sprite, MeshGrid grid, std::span<const Vec2> skinnedVertices,
                std::span<const Vec2> unskinnedVertices, float opacity, const Color& tint, const MaskSpec& mask,
                Cursor& cur) {
  if (!validSprite(project, sheet, sprite) || grid.cols < 2 || grid.rows < 2) return;
  const size_t count = size_t(grid.cols) * size_t(grid.rows);
  if (skinnedVertices.size() < count || !fitsIndices(cur, count)) return;
  // Without rest positions the drawn ones stand in for them (an unskinned mesh).
  const std::span<const Vec2> rest = unskinnedVertices.size() >= count ? unskinnedVertices : skinnedVertices;
  // Orientation of the unskinned grid: in sprite space (TR − TL) × (BL − TL) is negative.
  const Vec2 tl = rest[0], tr = rest[size_t(grid.cols) - 1], bl = rest[count - size_t(grid.cols)];
  const bool flip = (tr.x - tl.x) * (bl.y - tl.y) - (tr.y - tl.y) * (bl.x - tl.x) > 0;
  appendGrid(project, sheet, sprite, grid, skinnedVertices, rest, flip, opacity, tint, mask, cur);
}

// The inner loops of appendPlanned, also compiled for AVX2 and chosen at run time (no FMA: the
// results are the same bit for bit on every x86-64). Not under ThreadSanitizer: the clones' ifunc
// resolver runs during relocation, before the TSan runtime exists, and crashes there.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && defined(__linux__) && \
    !defined(__SANITIZE_THREAD__)
#define HRT_VECTOR_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define HRT_VECTOR_CLONES
#endif

static_assert(offsetof(RenderVertex, a) == offsetof(RenderVertex, r) + 3 && sizeof(Rgba8) == 4,
              "the colour is stored as one 32-bit word");

// Indices of `rows` rows of cells: the first row's (`row`, `perRow` of them) moved down by `cols`
// vertices per row, from vertex `base`.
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

}  // namespace

struct DrawDataBuilder::Impl {
  Impl(const ClipPose& configured, const DrawSettings& s)
      : settings(s), skin(render::sharedDrawPlans(configured, std::clamp(s.step, kMinMeshStep, kMaxMeshStep))) {}

  void appendPlanned(const SkinPlan& plan, const DrawItem& d, DrawData& out);
  // Draw data that has never held a frame of this clip gets room for its largest at once.
  void reserve(DrawData& out) const {
    if (vertexEnd != 0 || out.vertices.capacity() >= skin->vertexBound) return;
    out.vertices.reserve(skin->vertexBound);
    out.indices.reserve(skin->indexBound);
    out.batches.reserve(skin->drawBound);
    out.items.reserve(skin->drawBound);
  }
  void appendDraws(const ClipPose& pose, size_t firstDraw, size_t drawCount, DrawData& out);

  DrawSettings settings;
  std::shared_ptr<const render::DrawPlans> skin;   // the clip's, for these looks and step
  std::vector<VertexWeight> scratchWeights;
  std::vector<Vec2> scratchVertices;
  std::vector<BoneMatrices> scratchBones;          // per bone of the pose, computed once per frame
  std::vector<uint32_t> scratchSlots;              // per bone of the pose: its place in a draw's bone list
  std::vector<Affine> scratchSlotMatrices;         // per frame and draw: region matrix · draw matrix
  // While building: how many vertices and indices of `out` hold this frame's data. build() writes
  // over the previous frame's elements instead of clearing them (growing after a clear would
  // zero-fill every element first) and trims the rest at the end.
  size_t vertexEnd = 0, indexEnd = 0;
};

DrawDataBuilder::DrawDataBuilder(const DrawDataBuilder& other) : impl_(std::make_unique<Impl>(*other.impl_)) {}

DrawDataBuilder& DrawDataBuilder::operator=(const DrawDataBuilder& other) {
  if (this != &other) impl_ = std::make_unique<Impl>(*other.impl_);
  return *this;
}

DrawDataBuilder::DrawDataBuilder(DrawDataBuilder&&) noexcept = default;
DrawDataBuilder& DrawDataBuilder::operator=(DrawDataBuilder&&) noexcept = default;
DrawDataBuilder::~DrawDataBuilder() = default;

const DrawSettings& DrawDataBuilder::settings() const { return impl_->settings; }

size_t DrawDataBuilder::scratchBytes() const {
  auto bytes = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  const Impl& m = *impl_;
  return sizeof(*this) + sizeof(Impl) + bytes(m.scratchWeights) + bytes(m.scratchVertices) + bytes(m.scratchBones) +
         bytes(m.scratchSlots) + bytes(m.scratchSlotMatrices);
}

// A deformed drawing without a mask from its plan: the cached vertices, indices and runs, with
// only the positions computed. Position = Σ wₖ · (Mₖ · D) · (gx, gy), the linear blend of
// appendSpriteMesh(skinGrid(gridVertices)) regrouped (double precision, within rounding of it).
void DrawDataBuilder::Impl::appendPlanned(const SkinPlan& plan, const DrawItem& d, DrawData& out) {
  Cursor cur{out, vertexEnd, indexEnd};
  const uint32_t cols = plan.cols, rows = plan.rows;
  const size_t count = size_t{cols} * rows;
  if (!fitsIndices(cur, count)) return;   // nothing drawn, as appendSpriteMesh
  const Affine& D = d.matrix;
  // Orientation of the unskinned grid, as appendSpriteMesh computes it.
  Vec2 tl, tr, bl;
  model::apply(D, plan.gx[0], plan.gy[0], tl.x, tl.y);
  model::apply(D, plan.gx[cols - 1], plan.gy[0], tr.x, tr.y);
  model::apply(D, plan.gx[0], plan.gy[rows - 1], bl.x, bl.y);
  const bool flip = (tr.x - tl.x) * (bl.y - tl.y) - (tr.y - tl.y) * (bl.x - tl.x) > 0;
  const Rgba8 color = vertexColor(settings.tint, d.opacity);
  uint32_t rgba;
  std::memcpy(&rgba, &color, sizeof rgba);

  const size_t nSlots = plan.slots.size();
  Affine* n = scratchSlotMatrices.data();
  for (size_t k = 0; k < nSlots; ++k) {
    const uint32_t g = plan.slots[k];
    if (g == kRestSlot) {
      n[k] = D;
    } else {
      n[k] = model::multiply(eval::regionMatrix(scratchBones[g / 3], static_cast<BoneRegion>(g % 3)), D);
    }
  }

  const auto base = static_cast<uint32_t>(cur.nv);
  RenderVertex* vx = cur.vertices(count);
  skinRuns(plan.runs.data(), plan.runs.size(), n, plan.gx.data(), plan.gy.data(), plan.u.data(), plan.v.data(),
           plan.w0.data(), plan.w1.data(), cols, rgba, vx);

  // Triangles: the first row's, moved down one row of vertices at a time.
  const auto first = static_cast<uint32_t>(cur.ni);
  const std::vector<uint32_t>& row = plan.rowIndices[flip ? 1 : 0];
  const size_t perRow = row.size();
  uint32_t* idx = cur.indices(perRow * (rows - 1));
  offsetRows(row.data(), perRow, rows - 1, base, cols, idx);
  const float noRect[4] = {0, 0, 0, 0};
  addIndices(out, plan.texture, MaskMode::None, kNoIndex, noRect, first, static_cast<uint32_t>(perRow * (rows - 1)));
}

void DrawData::clear() {
  vertices.clear();
  indices.clear();
  batches.clear();
  skinned.clear();
  boneMatrices.clear();
  influences.clear();
  items.clear();
}

void appendSpriteQuad(const Project& project, Index sheet, Index sprite, const Affine& matrix, float opacity,
                      const Color& tint, const MaskSpec& mask, DrawData& out) {
  size_t nv = out.vertices.size(), ni = out.indices.size();
  Cursor cur{out, nv, ni};
  appendQuad(project, sheet, sprite, matrix, opacity, tint, mask, cur);
}

void appendSpriteMesh(const Project& project, Index sheet, Index sprite, MeshGrid grid,
                      std::span<const Vec2> skinnedVertices, std::span<const Vec2> unskinnedVertices,
                      float opacity, const Color& tint, const MaskSpec& mask, DrawData& out) {
  size_t nv = out.vertices.size(), ni = out.indices.size();
  Cursor cur{out, nv, ni};
  appendMesh(project, sheet, sprite, grid, skinnedVertices, unskinnedVertices, opacity, tint, mask, cur);
}

DrawDataBuilder::DrawDataBuilder(const ClipPose& configured, const DrawSettings& settings)
    : impl_(std::make_unique<Impl>(configured, settings)) {}

void DrawDataBuilder::build(const ClipPose& pose, DrawData& out) {
  // Vertices and indices are not cleared: the previous frame's are written over (Cursor).
  out.batches.clear();
  out.skinned.clear();
  out.boneMatrices.clear();
  out.influences.clear();
  out.items.clear();
  impl_->vertexEnd = 0;
  impl_->indexEnd = 0;
  impl_->reserve(out);
  impl_->appendDraws(pose, 0, pose.draws().size(), out);
}

void DrawDataBuilder::append(const ClipPose& pose, size_t firstDraw, size_t drawCount, DrawData& out) {
  impl_->vertexEnd = out.vertices.size();
  impl_->indexEnd = out.indices.size();
  impl_->reserve(out);
  impl_->appendDraws(pose, firstDraw, drawCount, out);
}

void DrawDataBuilder::Impl::appendDraws(const ClipPose& pose, size_t firstDraw, size_t drawCount, DrawData& out) {
  struct Trim {   // whatever happens, out ends with exactly the elements written
    DrawData& out;
    const size_t& nv;
    const size_t& ni;
    ~Trim() {
      out.vertices.resize(nv);
      out.indices.resize(ni);
    }
  } trim{out, vertexEnd, indexEnd};
  Cursor cur{out, vertexEnd, indexEnd};
  const Project& pr = pose.project();
  const auto draws = pose.draws();
  const size_t boneCount = pose.bones().size();
  bool bonesReady = false;
  const size_t endDraw = std::min(draws.size(), firstDraw + drawCount);
  for (size_t di = firstDraw; di < endDraw; ++di) {
    const DrawItem& d = draws[di];
    if (!validSprite(pr, d.sheet, d.sprite)) continue;
    const MaskSpec mask{d.mask, d.matteSprite, d.matteMatrix};
    const auto firstIndex = static_cast<uint32_t>(cur.ni);
    if (d.bones.count == 0) {
      appendQuad(pr, d.sheet, d.sprite, d.matrix, d.opacity, settings.tint, mask, cur);
      recordItem(d, firstIndex, cur);
      continue;
    }

    // A deformed drawing (§10): the tessellated quad, skinned with the bones' matrices of this frame.
    if (!bonesReady) {
      if (scratchBones.size() < boneCount) scratchBones.resize(boneCount);
      render::poseBoneMatrices(pose, std::span(scratchBones).first(boneCount));
      bonesReady = true;
    }
    const Sprite& s = pr.sprites[d.sprite];
    const eval::WeightTable& table = *skin->weights;
    const MeshGrid grid = meshGrid(s.w, s.h, table.step);
    const size_t count = size_t(grid.cols) * size_t(grid.rows);
    const Index entry = table.find(pose, d);
    std::span<const VertexWeight> weights = entry == kNoIndex ? std::span<const VertexWeight>() : table.weightsOf(entry);
    const SkinPlan* plan = nullptr;
    if (weights.size() != count) {   // not met at its weight frame (another skin): weigh it now
      if (scratchWeights.size() < count) scratchWeights.resize(count);
      const std::span<VertexWeight> w = std::span(scratchWeights).first(count);
      computeWeights(pose, d, grid, w);
      weights = w;
    } else if (mask.mode == MaskMode::None) {
      const SkinPlan& p = skin->skin[entry];
      if (p.cols > 0 && p.sprite == d.sprite && p.sheet == d.sheet) plan = &p;
    }
    const size_t firstVertex = cur.nv;
    if (scratchVertices.size() < 2 * count) scratchVertices.resize(2 * std::max(count, skin->gridBound));
    const std::span<Vec2> rest = std::span(scratchVertices).first(count);
    if (plan) {
      if (scratchSlotMatrices.size() < plan->slots.size()) scratchSlotMatrices.resize(skin->maxSlots);
      appendPlanned(*plan, d, out);
      recordItem(d, firstIndex, cur);
      if (!settings.gpuSkinning || cur.nv == firstVertex) continue;
      gridVertices(d, s, grid, rest);
    } else {
      const std::span<Vec2> skinned = std::span(scratchVertices).subspan(count, count);
      gridVertices(d, s, grid, rest);
      render::skinGrid(std::span(scratchBones).first(boneCount), weights, rest, skinned);
      appendMesh(pr, d.sheet, d.sprite, grid, skinned, rest, d.opacity, settings.tint, mask, cur);
      recordItem(d, firstIndex, cur);
      if (!settings.gpuSkinning || cur.nv == firstVertex) continue;
    }

    // What a GPU needs to skin the same vertices: slot 0 identity, bone k of the draw's list at
    // 1 + 3k + region (pre, mid, post), two influences and the rest position per vertex.
    const auto list = pose.boneIndices().subspan(d.bones.first, d.bones.count);
    // VertexInfluence slots are 16-bit: a draw whose 1 + 3 × bones matrices do not fit has no
    // SkinnedDraw (its vertices above are skinned already), rather than slots that wrap around.
    if (1 + 3 * list.size() > kMaxSkinSlots) continue;
    if (scratchSlots.size() < boneCount) scratchSlots.resize(boneCount);
    SkinnedDraw sd{};
    sd.draw = static_cast<Index>(di);
    sd.firstVertex = static_cast<uint32_t>(firstVertex);
    sd.vertexCount = static_cast<uint32_t>(count);
    sd.firstMatrix = static_cast<uint32_t>(out.boneMatrices.size());
    sd.matrixCount = static_cast<uint32_t>(1 + 3 * list.size());
    sd.firstInfluence = static_cast<uint32_t>(out.influences.size());
    out.skinned.push_back(sd);
    out.boneMatrices.push_back(Affine{});
    for (size_t k = 0; k < list.size(); ++k) {
      const BoneMatrices& m = scratchBones[list[k]];
      out.boneMatrices.push_back(m.pre);
      out.boneMatrices.push_back(m.mid);
      out.boneMatrices.push_back(m.post);
      scratchSlots[list[k]] = static_cast<uint32_t>(1 + 3 * k);
    }
    for (size_t i = 0; i < count; ++i) {
      const VertexWeight& vw = weights[i];
      VertexInfluence inf{};
      inf.slot[0] = inf.slot[1] = 0;
      inf.weight[0] = inf.weight[1] = 0;
      if (vw.bone[0] == kNoIndex) {
        inf.weight[0] = 1;   // kept at its rest position: the identity
      } else {
        for (int k = 0; k < 2; ++k) {
          if (vw.bone[k] == kNoIndex || vw.bone[k] >= boneCount) continue;
          inf.slot[k] = static_cast<uint16_t>(scratchSlots[vw.bone[k]] + static_cast<uint32_t>(vw.region[k]));
          inf.weight[k] = vw.weight[k];
        }
      }
      inf.restX = static_cast<float>(rest[i].x);
      inf.restY = static_cast<float>(rest[i].y);
      out.influences.push_back(inf);
    }
  }
}

}  // namespace hrt
