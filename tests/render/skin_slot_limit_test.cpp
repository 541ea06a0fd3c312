// GPU-skinning slots are 16-bit (render.hpp, kMaxSkinSlots): a draw deformed by 21,845 bones
// (1 + 3 · 21,845 = 65,536 matrices) still gets its SkinnedDraw; one more bone and it gets none,
// while its CPU-skinned vertices stay exactly those of a build without GPU data (issue 13).
#include <gtest/gtest.h>

#include <string>

#include "hrt/evaluate.hpp"
#include "hrt/render.hpp"
#include "support/mini_export.hpp"

namespace hrt::testing {
namespace {

// One drawing under a deformation whose root carries `bones` sibling bones, all with the same
// rest and deformed segment, so every one of them deforms the drawing.
MiniExport manyBones(uint32_t bones) {
  MiniExport e;
  std::string nodes = R"(<deform id="1" name="def"/><deformRoot id="2" name="root"/><read id="3" name="a"/>)";
  std::string links = R"(<link in="S" out="1"/><link in="1" out="2"/><link in="1" out="3"/>)";
  std::string attrs;
  for (uint32_t b = 0; b < bones; ++b) {
    const std::string id = std::to_string(10 + b), name = "b" + std::to_string(b);
    nodes += "<bone id=\"" + id + "\" name=\"" + name + "\"/>";
    links += "<link in=\"2\" out=\"" + id + "\"/>";
    for (const char* attr : {"rest.length", "deform.length"}) {
      attrs += "<attrlink attr=\"" + std::string(attr) + "\" node=\"" + name + "\" value=\"12\"/>";
    }
    attrs += "<attrlink attr=\"deform.rotation.z\" node=\"" + name + "\" value=\"0.25\"/>";
  }
  e.skeleton = "<skeletons><skeleton name=\"S\"><nodes>" + nodes + "</nodes><links>" + links +
               "</links></skeleton></skeletons>";
  e.animation = "<animations><animation name=\"A\"><attrlinks>" + attrs +
                "</attrlinks><timedvalues/></animation></animations>";
  e.drawingAnimation = R"(<drawingAnimations><drawingAnimation name="D" spritesheet="sheet">
<drawing node="a"><drw name="s1" frame="1" repeat="2"/></drawing></drawingAnimation></drawingAnimations>)";
  e.spriteSheets = simpleSheet();
  return e;
}

void expectSkinnedDraws(uint32_t bones, size_t expectedSkinned) {
  TempDir dir;
  Result<LoadedProject> loaded = manyBones(bones).load(dir);
  ASSERT_TRUE(loaded) << loaded.error().toString();
  ClipPose pose(*loaded->project, 0);
  pose.evaluate(1);
  ASSERT_EQ(pose.draws().size(), 1u);
  ASSERT_EQ(pose.draws()[0].bones.count, bones);

  DrawDataBuilder gpu(pose, DrawSettings{2, Color{}, true});
  DrawDataBuilder cpu(pose, DrawSettings{2, Color{}, false});
  DrawData withGpu, cpuOnly;
  gpu.build(pose, withGpu);
  cpu.build(pose, cpuOnly);
  ASSERT_EQ(withGpu.skinned.size(), expectedSkinned) << bones << " bones";
  if (expectedSkinned == 1) {
    EXPECT_EQ(withGpu.skinned[0].matrixCount, 1 + 3 * bones);
    EXPECT_EQ(withGpu.boneMatrices.size(), 1 + 3 * size_t{bones});
    for (const VertexInfluence& inf : withGpu.influences) {
      for (int k = 0; k < 2; ++k) EXPECT_LT(inf.slot[k], withGpu.skinned[0].matrixCount);
    }
  } else {
    EXPECT_TRUE(withGpu.boneMatrices.empty() && withGpu.influences.empty());
  }
  // The vertices are skinned on the CPU either way, and do not depend on the GPU data.
  ASSERT_EQ(withGpu.positions.size(), cpuOnly.positions.size());
  ASSERT_GT(cpuOnly.positions.size(), 4u);
  for (size_t i = 0; i < cpuOnly.positions.size(); ++i) {
    EXPECT_EQ(withGpu.positions[i].x, cpuOnly.positions[i].x) << i;
    EXPECT_EQ(withGpu.positions[i].y, cpuOnly.positions[i].y) << i;
  }
}

TEST(SkinSlotLimit, ADrawWith21845BonesKeepsItsGpuData) { expectSkinnedDraws(21845, 1); }

TEST(SkinSlotLimit, ADrawWithOneBoneMoreIsSkinnedOnTheCpuOnly) { expectSkinnedDraws(21846, 0); }

}  // namespace
}  // namespace hrt::testing
