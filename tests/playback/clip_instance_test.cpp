// ClipInstance on the project's demo export: time, queue, events, props, crossfade, skins,
// metadata and queries.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <thread>

#include "eval/node_channels.hpp"
#include "hrt/load.hpp"
#include "hrt/playback.hpp"
#include "support/mini_export.hpp"

namespace hrt {
namespace {

std::string demoExport() { return std::string(HRT_SOURCE_DIR) + "/examples/demo"; }

class ClipInstanceTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    auto loaded = loadProject(demoExport());
    ASSERT_TRUE(loaded) << loaded.error().toString();
    project_ = loaded->project;
  }
  static void TearDownTestSuite() { project_.reset(); }
  const Project& project() const { return *project_; }
  Index clip(std::string_view name) const { return project_->findClip(name); }
  static std::shared_ptr<const Project> project_;
};
std::shared_ptr<const Project> ClipInstanceTest::project_;

void expectSamePoses(const ClipPose& a, const ClipPose& b) {
  ASSERT_EQ(a.nodes().size(), b.nodes().size());
  for (size_t i = 0; i < a.nodes().size(); ++i) {
    const Affine& x = a.nodes()[i].world;
    const Affine& y = b.nodes()[i].world;
    EXPECT_TRUE(x.a == y.a && x.b == y.b && x.c == y.c && x.d == y.d && x.tx == y.tx && x.ty == y.ty) << "node " << i;
    EXPECT_EQ(a.nodes()[i].sprite, b.nodes()[i].sprite) << "node " << i;
    EXPECT_EQ(a.nodes()[i].opacity, b.nodes()[i].opacity) << "node " << i;
  }
  ASSERT_EQ(a.draws().size(), b.draws().size());
  for (size_t k = 0; k < a.draws().size(); ++k) EXPECT_EQ(a.draws()[k].poseIndex, b.draws()[k].poseIndex);
}

std::vector<EventType> types(std::span<const PlaybackEvent> events) {
  std::vector<EventType> t;
  for (const auto& e : events) t.push_back(e.type);
  return t;
}

TEST_F(ClipInstanceTest, PlaysAtTheDefaultRateAndShowsWhatClipPoseComputes) {
  ClipInstance inst(project_);
  ASSERT_TRUE(inst.play("Hop_Walk"));
  EXPECT_EQ(inst.frameRate(), 24);
  inst.update(0.25);
  EXPECT_DOUBLE_EQ(inst.frame(), 7);
  ClipPose direct(project(), clip("Hop_Walk"));
  direct.evaluate(7);
  expectSamePoses(inst.pose(), direct);
  EXPECT_TRUE(inst.playing());
}

TEST_F(ClipInstanceTest, HopWalkSoundFiresAtFrameFiveOfEveryPassWithItsFile) {
  ClipInstance inst(project_);
  ASSERT_TRUE(inst.play("Hop_Walk"));
  std::vector<PlaybackEvent> sounds;
  for (int i = 0; i < 60; ++i) {   // one second at 60 Hz: 24 frames, passes of 16
    for (const auto& e : inst.update(1.0 / 60)) {
      if (e.type == EventType::Sound) sounds.push_back(e);
    }
  }
  ASSERT_EQ(sounds.size(), 2u);
  for (const auto& e : sounds) {
    EXPECT_EQ(e.frame, 5);
    EXPECT_EQ(project().str(project().sounds[e.sound].name), "hop.wav");
    const std::string path(soundFilePath(project(), e.sound));
    EXPECT_TRUE(std::filesystem::exists(path)) << path;
    EXPECT_EQ(std::filesystem::path(path).filename(), "hop.wav");
  }
}

TEST_F(ClipInstanceTest, QueuedClipStartsWithTheTimeLeftOver) {
  ClipInstance inst(project_);
  PlayOptions once;
  once.mode = PlayMode::Once;
  ASSERT_TRUE(inst.play("Hop_Wave", once));   // 20 frames: 5/6 s
  ASSERT_TRUE(inst.queue("Hop_Idle"));
  EXPECT_FALSE(inst.queue("Nope"));
  const auto events = inst.update(1.0);
  EXPECT_EQ(types(events), (std::vector<EventType>{EventType::ClipStarted, EventType::ClipEnded, EventType::ClipStarted}));
  EXPECT_EQ(events[1].clip, clip("Hop_Wave"));
  EXPECT_EQ(events[2].clip, clip("Hop_Idle"));
  EXPECT_NEAR(events[2].secondsAgo, 1.0 / 6, 1e-9);
  EXPECT_EQ(inst.clip(), clip("Hop_Idle"));
  EXPECT_NEAR(inst.frame(), 5, 1e-9);
}

TEST_F(ClipInstanceTest, MarkersFireOncePerPassAndPauseStopsTime) {
  ClipInstance inst(project_);
  inst.addMarker(clip("Hop_Walk"), 10, 42);
  ASSERT_TRUE(inst.play("Hop_Walk"));
  int markers = 0;
  for (int i = 0; i < 120; ++i) {
    for (const auto& e : inst.update(0.01)) markers += e.type == EventType::Marker && e.marker == 42;
  }
  EXPECT_EQ(markers, 2);   // 28.8 frames in 1.2 s, passes of 16: frame 10 of passes 1 and 2
  inst.setPaused(true);
  const double f = inst.frame();
  EXPECT_TRUE(inst.update(1).empty());
  EXPECT_EQ(inst.frame(), f);
}

TEST_F(ClipInstanceTest, ErrorsNameWhatIsWrong) {
  ClipInstance inst(project_);
  Status s = inst.play("Hop_Jump");
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("Hop_Jump"), std::string::npos);
  s = inst.play("Hop_Props");
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("props"), std::string::npos);
  auto noClip = inst.attachProp("Hop_Props", "Hop_Balloon", "Hop_Hand_R");
  EXPECT_FALSE(noClip);
  ASSERT_TRUE(inst.play("Hop_Idle"));
  auto badAnchor = inst.attachProp("Hop_Props", "Hop_Balloon", "Hop_Tail");
  ASSERT_FALSE(badAnchor);
  EXPECT_NE(badAnchor.error().message.find("Hop_Tail"), std::string::npos);
  EXPECT_FALSE(inst.attachProp("Hop_Props", "Hop_Kite", "Hop_Hand_R"));
  EXPECT_FALSE(inst.setSkin("Nope", "Nope"));
  PlayOptions bad;
  bad.firstFrame = 30;
  bad.lastFrame = 2;
  EXPECT_FALSE(inst.play("Hop_Idle", bad));
}

TEST_F(ClipInstanceTest, PropFollowsItsAnchorAndIsDrawnJustUnderIt) {
  ClipInstance inst(project_);
  ASSERT_TRUE(inst.play("Hop_Walk"));
  auto id = inst.attachProp("Hop_Props", "Hop_Balloon", "Hop_Hand_R");
  ASSERT_TRUE(id) << id.error().toString();
  ClipPose alone(project(), clip("Hop_Props"));
  alone.evaluate(1);
  for (int step = 0; step < 16; ++step) {
    inst.update(1.0 / 24);
    const ClipPose& main = inst.pose();
    const Index anchor = main.findNode("Hop_Hand_R", false);
    const ClipPose* prop = inst.propPose(*id);
    ASSERT_NE(prop, nullptr);
    // Every prop node: the anchor's Model times the prop's own matrix (reference §9).
    const Affine& m = main.nodes()[anchor].world;
    for (size_t i = 0; i < prop->nodes().size(); ++i) {
      const Affine& own = alone.nodes()[i].world;
      const Affine& got = prop->nodes()[i].world;
      EXPECT_NEAR(got.tx, m.a * own.tx + m.c * own.ty + m.tx, 1e-9);
      EXPECT_NEAR(got.ty, m.b * own.tx + m.d * own.ty + m.ty, 1e-9);
      EXPECT_NEAR(got.a, m.a * own.a + m.c * own.b, 1e-12);
      EXPECT_NEAR(got.d, m.b * own.c + m.d * own.d, 1e-12);
    }
    // Its locators are the prop's own, carried by the anchor's matrix.
    const Locator own = alone.locatorOf(0);
    const Locator got = prop->locatorOf(0);
    ASSERT_TRUE(got.valid);
    EXPECT_NEAR(got.x, m.a * own.x + m.c * own.y + m.tx, 1e-9);
    EXPECT_NEAR(got.y, m.b * own.x + m.d * own.y + m.ty, 1e-9);
    EXPECT_NEAR(got.rotationDegrees, own.rotationDegrees + inst.locator("Hop_Hand_R").rotationDegrees, 1e-6);
    // Drawn just before the anchor drawing.
    const DrawData& data = inst.drawData();
    size_t anchorItem = data.items.size(), lastPropItem = data.items.size();
    for (size_t k = 0; k < data.items.size(); ++k) {
      if (data.items[k].prop == *id) lastPropItem = k;
      if (data.items[k].prop == kNoIndex && data.items[k].poseIndex == anchor) anchorItem = k;
    }
    ASSERT_LT(lastPropItem, data.items.size());
    ASSERT_LT(anchorItem, data.items.size());
    EXPECT_EQ(lastPropItem + 1, anchorItem);
  }
  const size_t withProp = inst.drawData().items.size();
  ASSERT_TRUE(inst.detachProp(*id));
  EXPECT_EQ(inst.propPose(*id), nullptr);
  EXPECT_LT(inst.drawData().items.size(), withProp);
  EXPECT_FALSE(inst.detachProp(*id));
}

TEST_F(ClipInstanceTest, PropsPlayOnTheirOwnTimeAndFollowIntoTheNextClip) {
  ClipInstance inst(project_);
  ASSERT_TRUE(inst.play("Hop_Idle"));
  auto id = inst.attachProp("Hop_Props", "Hop_Balloon", "Hop_Hand_R");
  ASSERT_TRUE(id);
  ASSERT_TRUE(inst.playProp(*id, PlayOptions{}));
  inst.update(0.5);
  EXPECT_DOUBLE_EQ(inst.propPose(*id)->frame(), 13);
  ASSERT_TRUE(inst.play("Hop_Wave"));
  inst.update(0.1);
  ASSERT_NE(inst.propPose(*id), nullptr);
  const Index anchor = inst.pose().findNode("Hop_Hand_R", false);
  const Affine& m = inst.pose().nodes()[anchor].world;
  ClipPose alone(project(), clip("Hop_Props"));
  alone.evaluate(inst.propPose(*id)->frame());
  EXPECT_NEAR(inst.propPose(*id)->nodes()[0].world.tx, m.a * alone.nodes()[0].world.tx + m.c * alone.nodes()[0].world.ty + m.tx, 1e-9);
}

TEST_F(ClipInstanceTest, CrossfadeEndpointsAreThePureClips) {
  ClipInstance inst(project_);
  ASSERT_TRUE(inst.play("Hop_Idle"));
  inst.update(0.3);
  const double idleFrame = inst.frame();
  ASSERT_TRUE(inst.crossfade("Hop_Wave", 0.5));
  EXPECT_TRUE(inst.crossfading());
  ClipPose idle(project(), clip("Hop_Idle"));
  idle.evaluate(idleFrame);
  expectSamePoses(inst.pose(), idle);   // weight 0: all Idle, drawings included

  inst.update(0.2);   // weight 0.4: Idle's drawings still, channel values in between
  idle.evaluate(idleFrame + 0.2 * 24);
  for (size_t i = 0; i < idle.nodes().size(); ++i) EXPECT_EQ(inst.pose().nodes()[i].sprite, idle.nodes()[i].sprite);

  inst.update(0.3);   // the fade is over: all Wave
  EXPECT_FALSE(inst.crossfading());
  ClipPose wave(project(), clip("Hop_Wave"));
  wave.evaluate(inst.frame());
  EXPECT_DOUBLE_EQ(inst.frame(), 1 + 0.5 * 24);
  expectSamePoses(inst.pose(), wave);
}

TEST(CrossfadeBlend, RotatesTheShortWayRoundAndInterpolatesTheRest) {
  eval::NodeValues a, b;
  a.rotation = 3.0;           // radians, just under π
  b.rotation = -3.0;          // just over −π: the short way passes through π, not 0
  a.deformRotation = 0.1;
  b.deformRotation = 0.1 + 4 * 3.14159265358979323846;   // two full turns more: no spinning
  a.x = 10;
  b.x = 20;
  a.opacity = 1;
  b.opacity = 0;
  const eval::NodeValues mid = eval::blendNodeValues(a, b, 0.5);
  EXPECT_NEAR(std::abs(mid.rotation), 3.14159265358979323846, 1e-12);
  EXPECT_NEAR(mid.deformRotation, 0.1, 1e-12);
  EXPECT_DOUBLE_EQ(mid.x, 15);
  EXPECT_DOUBLE_EQ(mid.opacity, 0.5);
  EXPECT_EQ(eval::blendNodeValues(a, b, 0).rotation, 3.0);
  EXPECT_EQ(eval::blendNodeValues(a, b, 1).rotation, -3.0);
}

TEST(ClipInstanceCrossfade, RefusesClipsOfOtherSkeletons) {
  testing::MiniExport e;
  e.stage = R"(<stages><stage name="one"><play name="p" skeleton="S" animation="A" drawingAnimation="D"/></stage>
    <stage name="two"><play name="p" skeleton="T" animation="A" drawingAnimation="D"/></stage></stages>)";
  e.skeleton = R"(<skeletons><skeleton name="S"><nodes><read id="1" name="a"/></nodes><links><link in="S" out="1"/></links></skeleton>
    <skeleton name="T"><nodes><peg id="0" name="P"/><read id="1" name="a"/></nodes>
    <links><link in="T" out="0"/><link in="0" out="1"/></links></skeleton></skeletons>)";
  e.drawingAnimation = R"(<drawingAnimations><drawingAnimation name="D" spritesheet="sheet">
    <drawing node="a"><drw name="s1" frame="1" repeat="4"/></drawing></drawingAnimation></drawingAnimations>)";
  e.spriteSheets = testing::simpleSheet();
  testing::TempDir dir;
  auto loaded = e.load(dir);
  ASSERT_TRUE(loaded) << loaded.error().toString();
  ClipInstance inst(loaded->project);
  ASSERT_TRUE(inst.play("one"));
  Status s = inst.crossfade("two", 0.5);
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("different skeletons"), std::string::npos) << s.error().message;
  // Queued after a fade between compatible clips, an incompatible clip ends the fade cleanly.
  PlayOptions once;
  once.mode = PlayMode::Once;
  ASSERT_TRUE(inst.crossfade("one", 1.0, once));
  ASSERT_TRUE(inst.queue("two"));
  inst.update(0.5);
  EXPECT_EQ(inst.clip(), loaded->project->findClip("two"));
  EXPECT_FALSE(inst.crossfading());
  EXPECT_EQ(inst.pose().draws().size(), 1u);
}

TEST_F(ClipInstanceTest, MetadataAnchorsAndQueries) {
  ClipInstance inst(project_);
  ASSERT_TRUE(inst.play("Hop_Idle"));
  EXPECT_EQ(inst.metaValue("hitbox", "Hop_Body"), "-120,-200,120,220");
  EXPECT_EQ(inst.metaValue("loop"), "true");
  EXPECT_EQ(inst.metaValue("missing"), "");
  ASSERT_EQ(inst.anchors().size(), 1u);
  EXPECT_EQ(project().str(inst.anchors()[0].node), "Hop_Hand_R");

  inst.update(0.2);
  const DrawData& data = inst.drawData();
  ASSERT_FALSE(data.items.empty());
  const Bounds b = inst.bounds();
  ASSERT_FALSE(b.empty());
  std::vector<Vec2> hull;
  inst.convexHull(hull);
  ASSERT_GE(hull.size(), 3u);
  double hullArea = 0;
  for (size_t i = 0; i < hull.size(); ++i) {
    const Vec2& p = hull[i];
    const Vec2& q = hull[(i + 1) % hull.size()];
    hullArea += p.x * q.y - q.x * p.y;
  }
  hullArea /= 2;
  EXPECT_GT(hullArea, 0);   // counter-clockwise
  for (const VertexPosition& v : data.positions) {   // every vertex inside or on the hull
    for (size_t i = 0; i < hull.size(); ++i) {
      const Vec2& p = hull[i];
      const Vec2& q = hull[(i + 1) % hull.size()];
      EXPECT_GE((q.x - p.x) * (v.y - p.y) - (q.y - p.y) * (v.x - p.x), -1e-3);
    }
  }
  std::vector<std::vector<Vec2>> outlines;
  inst.outlinePolygons(outlines);
  ASSERT_FALSE(outlines.empty());
  double area = 0;
  for (const auto& ring : outlines) {
    for (size_t i = 0; i < ring.size(); ++i) {
      area += ring[i].x * ring[(i + 1) % ring.size()].y - ring[(i + 1) % ring.size()].x * ring[i].y;
    }
  }
  area /= 2;
  EXPECT_GT(area, 0);
  EXPECT_LE(area, hullArea * 1.0001);

  // Picking: the centre of the front-most item's first triangle is that item.
  const DrawnItem& front = data.items.back();
  Vec2 c{0, 0};
  for (int k = 0; k < 3; ++k) {
    const VertexPosition& v = data.positions[data.indices[front.firstIndex + k]];
    c.x += v.x / 3;
    c.y += v.y / 3;
  }
  DrawingHit hit;
  ASSERT_TRUE(inst.drawingAt(c.x, c.y, hit));
  EXPECT_EQ(hit.poseIndex, front.poseIndex);
  EXPECT_EQ(hit.node, front.node);
  EXPECT_FALSE(inst.drawingAt(b.x1 + 100, b.y1 + 100, hit));

  const Bounds whole = clipBounds(project(), clip("Hop_Idle"));
  EXPECT_LE(whole.x0, b.x0);
  EXPECT_GE(whole.x1, b.x1 - 1e-3);
  EXPECT_GT(inst.memoryBytes(), 0u);
}

TEST_F(ClipInstanceTest, SkinsFollowTheChoice) {
  const std::string path = std::string(HRT_SOURCE_DIR) + "/../shared/samples/perry_gamesdk_sprites_props";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "../shared/samples is absent: skin test needs perry_gamesdk_sprites_props";
  auto loaded = loadProject(path);
  ASSERT_TRUE(loaded) << loaded.error().toString();
  const Project& p = *loaded->project;
  Index stage = kNoIndex;
  for (Index c = 0; c < p.clips.size() && stage == kNoIndex; ++c) {
    if (p.clips[c].kind == ClipKind::Stage && p.clips[c].groups.count > 0) stage = c;
  }
  ASSERT_NE(stage, kNoIndex);
  ClipInstance inst(loaded->project);
  ASSERT_TRUE(inst.play(stage));
  auto sprites = [&] {
    std::vector<Index> s;
    for (const DrawItem& d : inst.pose().draws()) s.push_back(d.sprite);
    return s;
  };
  const auto all = sprites();
  ASSERT_TRUE(inst.setSkin("Glasses", "Sunglasses"));
  const auto sun = sprites();
  ASSERT_TRUE(inst.setSkin("Glasses", "Empty"));
  const auto empty = sprites();
  EXPECT_NE(sun, empty);
  EXPECT_LT(empty.size(), all.size() + 1);
  ASSERT_TRUE(inst.setSkin("Glasses", ""));
  EXPECT_EQ(sprites(), all);
  // The same choice made through ClipPose directly.
  ClipPose direct(p, stage);
  const Clip& c = p.clips[stage];
  for (Index g = 0; g < c.groups.count; ++g) {
    if (p.str(p.groups[c.groups.first + g].name) != "Glasses") continue;
    for (Index k = 0; k < c.skins.count; ++k) {
      if (p.str(p.skins[c.skins.first + k].name) == "Sunglasses") direct.setSkin(g, p.skins[c.skins.first + k].id);
    }
  }
  direct.evaluate(inst.frame());
  ASSERT_TRUE(inst.setSkin("Glasses", "Sunglasses"));
  expectSamePoses(inst.pose(), direct);
}

// Instances share the Project; updating them from several threads gives what one thread gives.
TEST_F(ClipInstanceTest, ThreadsUpdatingInstancesAgreeWithOneThread) {
  constexpr int kInstances = 8, kSteps = 40;
  auto run = [&](std::vector<ClipInstance>& all, int threads) {
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t) {
      pool.emplace_back([&, t] {
        for (int i = t; i < kInstances; i += threads) {
          for (int s = 0; s < kSteps; ++s) {
            all[i].update(0.013 * (1 + i % 3));
            all[i].drawData();
          }
        }
      });
    }
    for (auto& th : pool) th.join();
  };
  auto make = [&] {
    std::vector<ClipInstance> all;
    for (int i = 0; i < kInstances; ++i) {
      all.emplace_back(project_);
      EXPECT_TRUE(all.back().play(i % 2 ? "Hop_Walk" : "Hop_Idle"));
      all.back().seek(1 + i);
      if (i % 4 == 0) {
        EXPECT_TRUE(all.back().attachProp("Hop_Props", "Hop_Balloon", "Hop_Hand_R"));
      }
    }
    return all;
  };
  auto one = make();
  auto two = make();
  run(one, 1);
  run(two, 2);
  for (int i = 0; i < kInstances; ++i) {
    const DrawData& a = one[i].drawData();
    const DrawData& b = two[i].drawData();
    ASSERT_EQ(a.positions.size(), b.positions.size());
    for (size_t v = 0; v < a.positions.size(); ++v) {
      EXPECT_EQ(a.positions[v].x, b.positions[v].x);
      EXPECT_EQ(a.positions[v].y, b.positions[v].y);
    }
    EXPECT_EQ(one[i].frame(), two[i].frame());
  }
}

}  // namespace
}  // namespace hrt
