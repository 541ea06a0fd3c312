// What an instance keeps between frames after a crossfade: rest values and pivots have a slot per
// instance only where they are animated until the pose is first evaluated blended (then every
// one does), and locators read constant pivots from the plan. A plain frame after a crossfade
// must give exactly what a fresh pose gives.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "hrt/evaluate.hpp"
#include "hrt/load.hpp"

namespace hrt {
namespace {

std::string sample(const char* name) { return std::string(HRT_SOURCE_DIR) + "/../shared/samples/" + name; }

void expectSameLocators(const ClipPose& a, const ClipPose& b) {
  ASSERT_EQ(a.nodes().size(), b.nodes().size());
  for (Index i = 0; i < a.nodes().size(); ++i) {
    const Locator x = a.locatorOf(i), y = b.locatorOf(i);
    EXPECT_TRUE(x.x == y.x && x.y == y.y && x.z == y.z && x.rotationDegrees == y.rotationDegrees &&
                x.scaleX == y.scaleX && x.scaleY == y.scaleY)
        << "node " << i;
    const Affine& m = a.nodes()[i].world;
    const Affine& n = b.nodes()[i].world;
    EXPECT_TRUE(m.a == n.a && m.b == n.b && m.c == n.c && m.d == n.d && m.tx == n.tx && m.ty == n.ty) << "node " << i;
  }
  ASSERT_EQ(a.bones().size(), b.bones().size());
  for (size_t k = 0; k < a.bones().size(); ++k) {
    EXPECT_EQ(a.bones()[k].deformEnd.tx, b.bones()[k].deformEnd.tx) << "bone " << k;
    EXPECT_EQ(a.bones()[k].restEnd.ty, b.bones()[k].restEnd.ty) << "bone " << k;
  }
}

TEST(EvalBlendState, PlainFrameAfterACrossfadeMatchesAFreshPose) {
  if (!std::filesystem::exists(sample("wishling"))) GTEST_SKIP() << "../shared/samples not found";
  auto loaded = loadProject(sample("wishling"));
  ASSERT_TRUE(loaded) << loaded.error().toString();
  const Project& p = *loaded->project;
  const Index idle = p.findClip("Wishling_Idle");
  ASSERT_NE(idle, kNoIndex);
  ClipPose fresh(p, idle), faded(p, idle);
  // Any other clip of the same rig to fade from.
  for (Index c = 0; c < p.clips.size(); ++c) {
    if (c == idle || p.clips[c].kind != ClipKind::Stage) continue;
    ClipPose from(p, c);
    if (!faded.canBlendWith(from)) continue;
    from.evaluate(3);
    faded.evaluateBlended(5, from, 3, 0.4);
    // Mid-fade, locators are the blended pose's: finite and valid where the fresh pose's are.
    fresh.evaluate(5);
    for (Index i = 0; i < fresh.nodes().size(); ++i) {
      if (fresh.locatorOf(i).valid) {
        EXPECT_TRUE(std::isfinite(faded.locatorOf(i).x)) << i;
      }
    }
    for (double f : {5.0, 7.5, 12.0}) {
      fresh.evaluate(f);
      faded.evaluate(f);
      expectSameLocators(fresh, faded);
    }
    return;
  }
  GTEST_SKIP() << "no clip to blend Wishling_Idle with";
}

}  // namespace
}  // namespace hrt
