// A channel a node does not animate reads as the value it has: 1 for scales and opacity, 0 for the
// rest (the viewer's inspector showed 0 for all of them; issue 13, #9).
#include <gtest/gtest.h>

#include "hrt/evaluate.hpp"
#include "support/mini_export.hpp"

namespace hrt::testing {
namespace {

TEST(ChannelDefaults, UnanimatedChannelsReadAsTheirDefaults) {
  MiniExport e;
  e.skeleton = R"(<skeletons><skeleton name="S"><nodes><read id="1" name="a"/></nodes><links><link in="S" out="1"/></links></skeleton></skeletons>)";
  e.drawingAnimation = R"(<drawingAnimations><drawingAnimation name="D" spritesheet="sheet">
<drawing node="a"><drw name="s1" frame="1" repeat="4"/></drawing></drawingAnimation></drawingAnimations>)";
  e.spriteSheets = simpleSheet();
  TempDir dir;
  Result<LoadedProject> loaded = e.load(dir);
  ASSERT_TRUE(loaded) << loaded.error().toString();
  ClipPose pose(*loaded->project, 0);
  pose.evaluate(2);
  const Index a = pose.findNode("a");
  ASSERT_NE(a, kNoIndex);
  for (int c = 0; c < kChannelCount; ++c) {
    const auto channel = static_cast<Channel>(c);
    const bool one = channel == Channel::ScaleX || channel == Channel::ScaleY || channel == Channel::ScaleXY ||
                     channel == Channel::Opacity;
    EXPECT_EQ(pose.channelValue(a, channel), one ? 1.0 : 0.0) << "channel " << c;
  }
}

}  // namespace
}  // namespace hrt::testing
