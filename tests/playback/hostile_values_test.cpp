// Every public entry point of playback and evaluation, C++ and C, given NaN, ±∞, negative and huge
// numbers, empty and very long strings and unknown names: a clear status or the documented clamp
// (docs/playback.md, "Hostile values"), never a NaN pose, a crash or a hang (issue 13).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "hrt/convert.hpp"
#include "hrt/crowd.hpp"
#include "hrt/evaluate.hpp"
#include "hrt/hrt.h"
#include "hrt/hrt_import.h"
#include "hrt/load.hpp"
#include "hrt/playback.hpp"
#include "hrt/render.hpp"
#include "hrt/textures.hpp"

namespace hrt {
namespace {

const std::string kDemo = std::string(HRT_SOURCE_DIR) + "/examples/demo";
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kHostile[] = {kNaN, kInf, -kInf, -1, -1e300, 1e300, 0, 1e-300, std::numeric_limits<double>::max(),
                           std::numeric_limits<double>::denorm_min()};
const std::string kLong(100000, 'x');
const std::string kNames[] = {"", kLong, "Nope", std::string("Hop_Idle\0x", 10), "../../etc/passwd"};

bool finite(const Affine& m) {
  return std::isfinite(m.a) && std::isfinite(m.b) && std::isfinite(m.c) && std::isfinite(m.d) && std::isfinite(m.tx) &&
         std::isfinite(m.ty);
}

// Every matrix, vertex and the frame of the instance are finite numbers.
void expectFinite(ClipInstance& in, const std::string& what) {
  SCOPED_TRACE(what);
  if (in.clip() == kNoIndex) return;
  ASSERT_TRUE(std::isfinite(in.frame())) << in.frame();
  for (const NodePose& n : in.pose().nodes()) ASSERT_TRUE(finite(n.world));
  for (const VertexPosition& v : in.drawData().positions) ASSERT_TRUE(std::isfinite(v.x) && std::isfinite(v.y));
  const Bounds b = in.bounds();
  if (b.x0 <= b.x1) {
    ASSERT_TRUE(std::isfinite(b.x0) && std::isfinite(b.y1));
  }
}

class HostileValues : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    auto loaded = loadProject(kDemo);
    ASSERT_TRUE(loaded) << loaded.error().toString();
    loaded_ = new LoadedProject(std::move(*loaded));
  }
  static void TearDownTestSuite() {
    delete loaded_;
    loaded_ = nullptr;
  }
  const Project& project() const { return *loaded_->project; }
  static LoadedProject* loaded_;
};
LoadedProject* HostileValues::loaded_ = nullptr;

TEST_F(HostileValues, CrossfadeRefusesSecondsThatAreNotFinite) {
  for (const double seconds : {kInf, -kInf, kNaN}) {
    ClipInstance in(loaded_->project);
    ASSERT_TRUE(in.play("Hop_Idle"));
    const Status s = in.crossfade("Hop_Walk", seconds);
    ASSERT_FALSE(s) << seconds;
    EXPECT_NE(s.error().message.find("is not a finite number of seconds"), std::string::npos) << s.error().message;
    EXPECT_EQ(s.error().toString(), s.error().message) << "a runtime error names no file";
    in.update(1.0 / 60);
    expectFinite(in, "after crossfade " + std::to_string(seconds));
  }
  for (const double seconds : {0.0, -1.0, 1e-300, 1e300}) {   // a cut, and fades short or long
    ClipInstance in(loaded_->project);
    ASSERT_TRUE(in.play("Hop_Idle"));
    ASSERT_TRUE(in.crossfade("Hop_Walk", seconds)) << seconds;
    for (int k = 0; k < 5; ++k) in.update(1.0 / 60);
    expectFinite(in, "crossfade " + std::to_string(seconds));
  }
}

TEST_F(HostileValues, TimeSpeedSeekAndFrameRatesClampOrFail) {
  for (const double v : kHostile) {
    const std::string what = std::to_string(v);
    ClipInstance in(loaded_->project);
    ASSERT_TRUE(in.play("Hop_Walk"));
    in.setSpeed(v);
    in.update(v);
    in.update(1.0 / 60);
    expectFinite(in, "speed and step " + what);
    in.seek(v);
    expectFinite(in, "seek " + what);
    in.setDefaultFrameRate(v);
    in.addMarker(in.clip(), v, 1);
    in.addMarker(kNoIndex, v, 2);
    in.update(1e300);
    expectFinite(in, "default rate and markers " + what);

    PlayOptions o;
    o.frameRate = v;
    const Status rate = in.play("Hop_Walk", o);
    if (!(v > 0 && std::isfinite(v)) && v != 0) {
      EXPECT_FALSE(rate) << "frame rate " << what;
    }
    in.update(1.0 / 60);
    expectFinite(in, "frame rate " + what);
    for (const bool first : {true, false}) {
      PlayOptions r;
      (first ? r.firstFrame : r.lastFrame) = v;
      (void)in.play("Hop_Walk", r);
      in.update(0.5);
      expectFinite(in, std::string(first ? "first" : "last") + " frame " + what);
    }
    PlayOptions s;
    s.speed = v;
    ASSERT_TRUE(in.play("Hop_Walk", s));
    in.update(1.0 / 30);
    expectFinite(in, "play speed " + what);
  }
}

TEST_F(HostileValues, NamesThatDoNotExistAreErrors) {
  ClipInstance in(loaded_->project);
  for (const std::string& name : kNames) {
    EXPECT_FALSE(in.play(name)) << name.substr(0, 20);
    EXPECT_FALSE(in.queue(name)) << name.substr(0, 20);
    EXPECT_FALSE(in.crossfade(name, 1)) << name.substr(0, 20);
    EXPECT_FALSE(in.setSkin(name, name)) << name.substr(0, 20);
    EXPECT_FALSE(in.attachProp(name, name, name)) << name.substr(0, 20);
    if (!name.empty()) {
      EXPECT_FALSE(in.setResolution(name)) << name.substr(0, 20);
    }
  }
  ASSERT_TRUE(in.play("Hop_Idle"));
  for (const std::string& name : kNames) {
    EXPECT_FALSE(in.play(name));
    if (!name.empty()) {
      EXPECT_FALSE(in.setResolution(name));
    }
    EXPECT_FALSE(in.locator(name).valid);
    EXPECT_EQ(in.metaValue(name, name), "");
    EXPECT_FALSE(in.playProp(static_cast<PropId>(name.size()), {}));
    EXPECT_FALSE(in.detachProp(static_cast<PropId>(name.size())));
  }
  EXPECT_TRUE(in.setResolution(""));   // the default: the first of every sheet
  in.update(0.1);
  expectFinite(in, "after unknown names");
}

TEST_F(HostileValues, SheetsAndFilesThatDoNotExistAreErrors) {
  for (const Index sheet : {static_cast<Index>(project().sheets.size()), Index{1000000}, kNoIndex}) {
    Result<SheetPixels> pixels = loadSheetPixels(project(), sheet);
    ASSERT_FALSE(pixels) << sheet;
    EXPECT_NE(pixels.error().message.find("no sheet"), std::string::npos) << pixels.error().toString();
  }
  for (const std::string& name : kNames) {
    Result<std::string> file = readExportFile(project(), name);
    EXPECT_FALSE(file) << name.substr(0, 20);
    if (!file) {
      EXPECT_FALSE(file.error().message.empty());
    }
  }
  EXPECT_TRUE(readExportFile(project(), "stage.xml"));
}

TEST_F(HostileValues, AnUnknownResolutionKeepsTheOneInUse) {
  ClipInstance in(loaded_->project);
  ASSERT_TRUE(in.play("Hop_Idle"));
  const std::string known(project().str(project().sheets[project().sheets.size() - 1].resolution));
  ASSERT_TRUE(in.setResolution(known));
  const Index before = in.pose().sheetOfPlay(0);
  const Status s = in.setResolution("nope");
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("no resolution named 'nope' (the export has "), std::string::npos) << s.error().message;
  EXPECT_EQ(in.pose().sheetOfPlay(0), before);

  ClipPose pose(project(), project().findClip("Hop_Idle"));
  ASSERT_TRUE(pose.setResolution(known));
  const Index poseBefore = pose.sheetOfPlay(0);
  EXPECT_FALSE(pose.setResolution("nope"));
  EXPECT_EQ(pose.sheetOfPlay(0), poseBefore);
}

TEST_F(HostileValues, PosesAndDrawDataAtAnyFrame) {
  for (Index clip = 0; clip < project().clips.size(); ++clip) {
    ClipPose pose(project(), clip);
    for (const int32_t step : {std::numeric_limits<int32_t>::min(), -5, 0, 1, 1000, std::numeric_limits<int32_t>::max()}) {
      DrawSettings settings;
      settings.step = step;
      settings.tint = {static_cast<float>(kNaN), std::numeric_limits<float>::infinity(), -1, static_cast<float>(kNaN)};
      DrawDataBuilder builder(pose, settings);
      DrawData data;
      for (const double frame : kHostile) {
        pose.evaluate(frame);
        for (const NodePose& n : pose.nodes()) ASSERT_TRUE(finite(n.world)) << "clip " << clip << " frame " << frame;
        builder.build(pose, data);
        for (const VertexPosition& v : data.positions) ASSERT_TRUE(std::isfinite(v.x) && std::isfinite(v.y));
      }
    }
  }
}

TEST_F(HostileValues, CrowdsAndClipBoundsTakeHostileFrames) {
  ClipPose prototype(project(), project().findClip("Hop_Walk"));
  Crowd crowd(prototype, DrawSettings{}, std::size(kHostile), 2);
  ThreadPool pool(3);   // larger than promised: still every instance
  crowd.update(pool, kHostile);
  for (size_t i = 0; i < crowd.size(); ++i) {
    for (const NodePose& n : crowd.pose(i).nodes()) ASSERT_TRUE(finite(n.world)) << i;
  }
  const Bounds b = clipBounds(project(), project().findClip("Hop_Walk"), kLong);
  EXPECT_TRUE(std::isfinite(b.x0) && std::isfinite(b.x1));
}

// The C API over the same values: a status other than HRT_OK with a message, or a finite result.
TEST_F(HostileValues, TheCApi) {
  hrt_project* p = nullptr;
  ASSERT_EQ(hrt_import_open(kDemo.c_str(), nullptr, &p), HRT_OK) << hrt_last_error();
  hrt_instance* in = nullptr;
  ASSERT_EQ(hrt_instance_create(p, &in), HRT_OK);
  auto expectFailure = [](hrt_status s, const char* what) {
    EXPECT_NE(s, HRT_OK) << what;
    EXPECT_STRNE(hrt_last_error(), "") << what;
  };
  expectFailure(hrt_instance_seek(in, 1), "seek before play");
  for (const std::string& name : kNames) {
    if (std::strlen(name.c_str()) != name.size()) continue;   // a C string ends at the NUL: "Hop_Idle" exists
    expectFailure(hrt_instance_play(in, name.c_str(), nullptr), "play");
    if (!name.empty()) {
      expectFailure(hrt_instance_set_resolution(in, name.c_str()), "set_resolution");
    }
    uint32_t clip = 0;
    expectFailure(hrt_project_find_clip(p, name.c_str(), &clip), "find_clip");
    hrt_bounds bounds;
    if (!name.empty()) {
      expectFailure(hrt_project_clip_bounds(p, 0, name.c_str(), &bounds), "clip_bounds");
    }
  }
  expectFailure(hrt_instance_play(in, nullptr, nullptr), "null clip");
  ASSERT_EQ(hrt_instance_play(in, "Hop_Walk", nullptr), HRT_OK);
  ASSERT_EQ(hrt_instance_set_resolution(in, ""), HRT_OK);
  for (const double v : kHostile) {
    const bool fine = std::isfinite(v);
    hrt_status s = hrt_instance_seek(in, v);
    if (!fine) {
      expectFailure(s, "seek");
    }
    s = hrt_instance_set_speed(in, v);
    if (!fine) {
      expectFailure(s, "speed");
    }
    s = hrt_instance_set_default_frame_rate(in, v);
    if (!(fine && v > 0)) {
      expectFailure(s, "default frame rate");
    }
    s = hrt_instance_add_marker(in, "Hop_Walk", v, 7);
    if (!fine) {
      expectFailure(s, "marker");
    }
    s = hrt_instance_crossfade(in, "Hop_Idle", v, nullptr);
    if (!(fine && v >= 0)) {
      expectFailure(s, "crossfade");
    }
    hrt_play_options o;
    ASSERT_EQ(hrt_play_options_default(&o), HRT_OK);
    o.frame_rate = v;
    s = hrt_instance_queue(in, "Hop_Idle", &o);
    if (!(fine && v >= 0)) {
      expectFailure(s, "frame rate option");
    }
    const hrt_event* events = nullptr;
    size_t count = 0;
    s = hrt_instance_update(in, v, &events, &count);
    if (!(fine && v >= 0)) {
      expectFailure(s, "update");
    }
    ASSERT_EQ(hrt_instance_update(in, 1.0 / 60, &events, &count), HRT_OK);
    double frame = 0;
    ASSERT_EQ(hrt_instance_frame(in, &frame), HRT_OK);
    EXPECT_TRUE(std::isfinite(frame)) << v;
    hrt_draw_data draw;
    ASSERT_EQ(hrt_instance_draw_data(in, &draw), HRT_OK);
    hrt_node_hit hit;
    (void)hrt_instance_node_at(in, v, v, &hit);
    // Whatever was refused above, the overlay's skeleton and bones stay finite.
    const hrt_joint* joints = nullptr;
    const hrt_bone* bones = nullptr;
    ASSERT_EQ(hrt_instance_skeleton(in, &joints, &count), HRT_OK);
    for (size_t k = 0; k < count; ++k) EXPECT_TRUE(std::isfinite(joints[k].x) && std::isfinite(joints[k].y)) << v;
    ASSERT_EQ(hrt_instance_bones(in, &bones, &count), HRT_OK);
    for (size_t k = 0; k < count; ++k) EXPECT_TRUE(std::isfinite(bones[k].end.x) && std::isfinite(bones[k].end.y)) << v;
    hrt_locator loc;
    expectFailure(hrt_instance_locator(in, kLong.c_str(), &loc), "locator");
  }
  hrt_draw_settings settings;
  ASSERT_EQ(hrt_draw_settings_default(&settings), HRT_OK);
  settings.mesh_step = 0;
  expectFailure(hrt_instance_set_draw_settings(in, &settings), "mesh step 0");
  settings.mesh_step = std::numeric_limits<int32_t>::max();
  expectFailure(hrt_instance_set_draw_settings(in, &settings), "huge mesh step");
  EXPECT_EQ(hrt_instance_destroy(in), HRT_OK);
  EXPECT_EQ(hrt_project_release(p), HRT_OK);
}

}  // namespace
}  // namespace hrt
