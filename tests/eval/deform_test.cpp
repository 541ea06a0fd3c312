// The public deformation helpers (hrt/deform.hpp) on spans, grids and draws that do not fit:
// they write within what they are given and never read past the pose's bones.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "hrt/deform.hpp"
#include "hrt/load.hpp"

namespace hrt {
namespace {

struct DeformedDraw {
  std::shared_ptr<const Project> project;
  std::unique_ptr<ClipPose> pose;
  DrawItem draw{};
  MeshGrid grid{};
};

// The demo's antenna (a deformed drawing) at a frame of Hop_Idle.
DeformedDraw demoAntenna() {
  DeformedDraw r;
  auto loaded = loadProject(std::string(HRT_SOURCE_DIR) + "/examples/demo");
  EXPECT_TRUE(loaded) << loaded.error().toString();
  if (!loaded) return r;
  r.project = loaded->project;
  r.pose = std::make_unique<ClipPose>(*r.project, r.project->findClip("Hop_Idle"));
  r.pose->evaluate(5);
  for (const DrawItem& d : r.pose->draws()) {
    if (d.bones.count > 0) r.draw = d;
  }
  EXPECT_GT(r.draw.bones.count, 0u) << "the demo's antenna is deformed";
  const Sprite& s = r.project->sprites[r.draw.sprite];
  r.grid = meshGrid(s.w, s.h, 4);
  return r;
}

constexpr Vec2 kUntouched{-12345, 678};

TEST(EvalDeform, ShortSpansGetTheFirstVerticesAndNothingPastThem) {
  DeformedDraw a = demoAntenna();
  ASSERT_TRUE(a.pose);
  const size_t count = size_t(a.grid.cols) * size_t(a.grid.rows);
  const Sprite& s = a.project->sprites[a.draw.sprite];
  std::vector<Vec2> full(count), part(count / 2 + 1, kUntouched);
  gridVertices(a.draw, s, a.grid, full);
  gridVertices(a.draw, s, a.grid, std::span(part).first(count / 2));
  for (size_t i = 0; i < count / 2; ++i) {
    EXPECT_EQ(part[i].x, full[i].x);
    EXPECT_EQ(part[i].y, full[i].y);
  }
  EXPECT_EQ(part.back().x, kUntouched.x) << "written past the span";

  std::vector<VertexWeight> weights(count), few(3);
  computeWeights(*a.pose, a.draw, a.grid, weights);
  computeWeights(*a.pose, a.draw, a.grid, few);
  for (size_t i = 0; i < few.size(); ++i) EXPECT_EQ(few[i].bone[0], weights[i].bone[0]);
  std::vector<Vec2> skinned(count), shortOut(5, kUntouched);
  skinVertices(*a.pose, a.draw, a.grid, weights, skinned);
  skinVertices(*a.pose, a.draw, a.grid, weights, std::span(shortOut).first(4));
  for (size_t i = 0; i < 4; ++i) EXPECT_EQ(shortOut[i].x, skinned[i].x);
  EXPECT_EQ(shortOut[4].x, kUntouched.x);
  // Fewer weights than vertices: the others stay at rest.
  skinVertices(*a.pose, a.draw, a.grid, std::span(weights).first(2), skinned);
  EXPECT_EQ(skinned[count - 1].x, full[count - 1].x);
  EXPECT_EQ(skinned[count - 1].y, full[count - 1].y);
}

TEST(EvalDeform, EmptyAndNegativeGridsWriteNothing) {
  DeformedDraw a = demoAntenna();
  ASSERT_TRUE(a.pose);
  const Sprite& s = a.project->sprites[a.draw.sprite];
  for (MeshGrid g : {MeshGrid{0, 0}, MeshGrid{-3, 5}, MeshGrid{5, -3}, MeshGrid{0, 7}}) {
    std::vector<Vec2> out(8, kUntouched);
    std::vector<VertexWeight> w(8);
    w[0].bone[0] = 0;
    gridVertices(a.draw, s, g, out);
    computeWeights(*a.pose, a.draw, g, w);
    skinVertices(*a.pose, a.draw, g, w, out);
    EXPECT_EQ(out[0].x, kUntouched.x) << g.cols << "×" << g.rows;
    EXPECT_EQ(w[0].bone[0], 0u) << g.cols << "×" << g.rows;
  }
  // meshGrid on hostile sizes and steps stays at least 2×2 and finite.
  for (int32_t v : {0, -1, std::numeric_limits<int32_t>::min(), std::numeric_limits<int32_t>::max()}) {
    const MeshGrid g = meshGrid(v, 10, v);
    EXPECT_GE(g.cols, 2);
    EXPECT_GE(g.rows, 2);
  }
}

TEST(EvalDeform, DrawsAndWeightsThatAreNotThePosesAreLeftAlone) {
  DeformedDraw a = demoAntenna();
  ASSERT_TRUE(a.pose);
  const size_t count = size_t(a.grid.cols) * size_t(a.grid.rows);
  // A sprite index the project does not have: skinVertices writes nothing, computeWeights gives
  // no influences.
  DrawItem bad = a.draw;
  bad.sprite = kNoIndex;
  std::vector<Vec2> out(count, kUntouched);
  std::vector<VertexWeight> w(count);
  w[0].bone[0] = 0;
  skinVertices(*a.pose, bad, a.grid, w, out);
  EXPECT_EQ(out[0].x, kUntouched.x);
  computeWeights(*a.pose, bad, a.grid, w);
  EXPECT_EQ(w[0].bone[0], kNoIndex);
  // A bone range outside the pose's bone list.
  bad = a.draw;
  bad.bones.first = std::numeric_limits<uint32_t>::max() - 1;
  bad.bones.count = 5;
  w[0].bone[0] = 0;
  computeWeights(*a.pose, bad, a.grid, w);
  EXPECT_EQ(w[0].bone[0], kNoIndex);
  // Weights naming bones the pose does not have, and NaN weights: those vertices stay at rest.
  std::vector<Vec2> rest(count);
  gridVertices(a.draw, a.project->sprites[a.draw.sprite], a.grid, rest);
  for (VertexWeight& vw : w) {
    vw.bone[0] = static_cast<Index>(a.pose->bones().size());
    vw.weight[0] = 1;
  }
  w[1].bone[0] = 0;
  w[1].bone[1] = 1u << 30;
  skinVertices(*a.pose, a.draw, a.grid, w, out);
  for (size_t i = 0; i < count; ++i) {
    EXPECT_EQ(out[i].x, rest[i].x) << i;
    EXPECT_EQ(out[i].y, rest[i].y) << i;
  }
  w[2].bone[0] = 0;
  w[2].bone[1] = kNoIndex;
  w[2].weight[0] = std::numeric_limits<float>::quiet_NaN();
  skinVertices(*a.pose, a.draw, a.grid, w, out);   // a NaN weight gives a NaN vertex, nothing worse
  EXPECT_TRUE(std::isnan(out[2].x));
}

}  // namespace
}  // namespace hrt
