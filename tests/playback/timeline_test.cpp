// Play modes, frames and event delivery of a Timeline (docs/playback.md).
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "hrt/timeline.hpp"

namespace hrt {
namespace {

constexpr double kFps = 24;

struct Playhead {
  Timeline t;
  std::vector<PlaybackEvent> events;
  std::vector<Cue> cues;
  std::vector<double> frames;   // frame after each step
  void step(double seconds) {
    t.advance(seconds, seconds, cues, 0, events);
    frames.push_back(t.frame());
  }
};

size_t count(const std::vector<PlaybackEvent>& events, EventType type) {
  size_t n = 0;
  for (const auto& e : events) n += e.type == type;
  return n;
}

PlayOptions mode(PlayMode m, uint32_t passes = 0, bool reverse = false) {
  PlayOptions o;
  o.mode = m;
  o.passes = passes;
  o.reverse = reverse;
  return o;
}

TEST(Timeline, RejectsBadRangesAndRates) {
  Timeline t;
  PlayOptions o;
  o.firstFrame = 5;
  o.lastFrame = 4;
  EXPECT_FALSE(t.start(o, 10, kFps));
  o.firstFrame = -1;
  o.lastFrame = 0;
  EXPECT_FALSE(t.start(o, 10, kFps));
  EXPECT_FALSE(t.start({}, 10, 0));
  EXPECT_FALSE(t.start({}, 10, std::nan("")));
  EXPECT_TRUE(t.start({}, 10, kFps));
}

TEST(Timeline, OncePlaysEachFrameForOneFrameTimeThenHoldsTheEnd) {
  Playhead r;
  ASSERT_TRUE(r.t.start(mode(PlayMode::Once), 10, kFps));
  EXPECT_DOUBLE_EQ(r.t.frame(), 1);
  r.step(4.5 / kFps);
  EXPECT_DOUBLE_EQ(r.t.frame(), 5.5);
  EXPECT_EQ(count(r.events, EventType::ClipStarted), 1u);
  EXPECT_DOUBLE_EQ(r.t.advance(6.0 / kFps, 6.0 / kFps, r.cues, 0, r.events), 0.5 / kFps);   // 0.5 frame left
  EXPECT_TRUE(r.t.ended());
  EXPECT_EQ(count(r.events, EventType::ClipEnded), 1u);
  EXPECT_LT(r.t.frame(), 11);
  EXPECT_GT(r.t.frame(), 10.99);   // the last exposure [10, 11) still shows
  const size_t n = r.events.size();
  r.step(1);   // an ended clip reports nothing more
  EXPECT_EQ(r.events.size(), n);
}

TEST(Timeline, WholeFramesFloorLikeTheUnityPlugin) {
  Playhead r;
  PlayOptions o = mode(PlayMode::Loop);
  o.wholeFrames = true;
  ASSERT_TRUE(r.t.start(o, 4, kFps));
  std::vector<double> seen;
  for (int i = 0; i < 12; ++i) {
    seen.push_back(r.t.frame());
    r.step(0.5 / kFps);
  }
  EXPECT_EQ(seen, (std::vector<double>{1, 1, 2, 2, 3, 3, 4, 4, 1, 1, 2, 2}));
}

TEST(Timeline, ReverseWholeFramesMirrorForward) {
  Playhead r;
  PlayOptions o = mode(PlayMode::Loop, 0, true);
  o.wholeFrames = true;
  ASSERT_TRUE(r.t.start(o, 4, kFps));
  std::vector<double> seen;
  for (int i = 0; i < 6; ++i) {
    seen.push_back(r.t.frame());
    r.step(1 / kFps);
  }
  EXPECT_EQ(seen, (std::vector<double>{4, 3, 2, 1, 4, 3}));
}

TEST(Timeline, PingPongTurnsAtTheEndsAndCountsEachDirectionAsAPass) {
  Playhead r;
  PlayOptions o = mode(PlayMode::PingPong, 3);
  o.wholeFrames = true;
  ASSERT_TRUE(r.t.start(o, 3, kFps));
  std::vector<double> seen;
  for (int i = 0; i < 11; ++i) {
    seen.push_back(r.t.frame());
    r.step(1 / kFps);
  }
  EXPECT_EQ(seen, (std::vector<double>{1, 2, 3, 3, 2, 1, 1, 2, 3, 3, 3}));
  EXPECT_EQ(count(r.events, EventType::ClipLooped), 2u);
  EXPECT_EQ(count(r.events, EventType::ClipEnded), 1u);
  EXPECT_TRUE(r.t.ended());
}

TEST(Timeline, RangeAndStaticFrame) {
  Playhead r;
  PlayOptions o = mode(PlayMode::Loop);
  o.firstFrame = 3;
  o.lastFrame = 5;
  ASSERT_TRUE(r.t.start(o, 10, kFps));
  r.step(2.5 / kFps);
  EXPECT_DOUBLE_EQ(r.t.frame(), 5.5);
  r.step(1 / kFps);
  EXPECT_DOUBLE_EQ(r.t.frame(), 3.5);
  EXPECT_EQ(count(r.events, EventType::ClipLooped), 1u);

  Playhead s;
  PlayOptions still = mode(PlayMode::Static);
  still.firstFrame = 7;
  ASSERT_TRUE(s.t.start(still, 10, kFps));
  s.step(100);
  EXPECT_DOUBLE_EQ(s.t.frame(), 7);
  EXPECT_FALSE(s.t.ended());
  EXPECT_EQ(count(s.events, EventType::ClipStarted), 1u);
  EXPECT_EQ(s.events.size(), 1u);
}

TEST(Timeline, CueTimeIsMeasuredFromTheEndOfTheUpdate) {
  Playhead r;
  r.cues = {{5, EventType::Sound, 0, 0}};
  ASSERT_TRUE(r.t.start(mode(PlayMode::Loop), 16, kFps));
  r.step(1.0);
  ASSERT_EQ(count(r.events, EventType::Sound), 2u);   // 24 frames: frame 5 of passes 1 and 2
  EXPECT_NEAR(r.events[1].secondsAgo, 1.0 - 4.0 / kFps, 1e-12);
  EXPECT_DOUBLE_EQ(r.events[1].soundOffset, 0);
}

TEST(Timeline, SoundsBeforeTheRangeStartWithEachForwardPassPartWayIn) {
  Playhead r;
  r.cues = {{-3, EventType::Sound, 0, 0}, {2, EventType::Sound, 1, 0}};
  ASSERT_TRUE(r.t.start(mode(PlayMode::PingPong), 4, kFps));
  r.step(8.0 / kFps);   // forward then backward
  std::vector<std::pair<Index, double>> sounds;
  for (const auto& e : r.events) {
    if (e.type == EventType::Sound) sounds.emplace_back(e.sound, e.soundOffset);
  }
  ASSERT_EQ(sounds.size(), 3u);   // early sound once (forward only), frame 2 on both passes
  EXPECT_EQ(sounds[0].first, 0u);
  EXPECT_DOUBLE_EQ(sounds[0].second, 4.0 / kFps);
  EXPECT_EQ(sounds[1].first, 1u);
  EXPECT_EQ(sounds[2].first, 1u);
}

// Whatever the step sizes, each cue fires exactly once per pass, in time order, in every mode.
void checkExactlyOnce(PlayMode m, bool reverse, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> stepFrames(0.0, 7.0);
  Playhead r;
  r.cues = {{1, EventType::Marker, kNoIndex, 1}, {4.5, EventType::Marker, kNoIndex, 2},
            {9, EventType::Sound, 3, 0}, {12, EventType::Marker, kNoIndex, 3}};
  const double length = 12;
  ASSERT_TRUE(r.t.start(mode(m, 0, reverse), length, kFps));
  double total = 0;
  while (total < 40 * length) {
    const double f = stepFrames(rng) < 1 ? 0 : stepFrames(rng);
    total += f;
    r.t.advance(f / kFps, f / kFps, r.cues, 0, r.events);
  }
  // Passes completed, and the cues of each pass in the order the playhead meets them.
  std::vector<uint32_t> ids;
  size_t looped = 0;
  for (const auto& e : r.events) {
    if (e.type == EventType::ClipLooped) ++looped;
    if (e.type == EventType::Marker) ids.push_back(e.marker);
    if (e.type == EventType::Sound) ids.push_back(100 + e.sound);
  }
  EXPECT_EQ(looped, static_cast<size_t>(total / length));
  std::vector<uint32_t> forward{1, 2, 103, 3}, backward{3, 103, 2, 1};
  bool back = reverse;
  size_t k = 0;
  for (size_t pass = 0; pass < looped; ++pass, back = m == PlayMode::PingPong ? !back : back) {
    const auto& expect = back ? backward : forward;
    for (uint32_t id : expect) {
      ASSERT_LT(k, ids.size());
      ASSERT_EQ(ids[k], id) << "pass " << pass;
      ++k;
    }
  }
  EXPECT_LE(ids.size() - k, 4u);   // the pass under way has met some of them
}

TEST(Timeline, EventsFireExactlyOncePerPassUnderRandomSteps) {
  for (uint32_t seed = 1; seed <= 20; ++seed) {
    checkExactlyOnce(PlayMode::Loop, false, seed);
    checkExactlyOnce(PlayMode::Loop, true, seed);
    checkExactlyOnce(PlayMode::PingPong, false, seed);
    checkExactlyOnce(PlayMode::PingPong, true, seed);
  }
}

TEST(Timeline, EventsWithinOneUpdateAreInTimeOrder) {
  Playhead r;
  r.cues = {{2, EventType::Marker, kNoIndex, 1}, {3, EventType::Marker, kNoIndex, 2}};
  ASSERT_TRUE(r.t.start(mode(PlayMode::Loop), 3, kFps));
  r.step(10.0 / kFps);
  for (size_t i = 1; i < r.events.size(); ++i) EXPECT_GE(r.events[i - 1].secondsAgo, r.events[i].secondsAgo);
}

TEST(Timeline, AHugeStepEndsAFiniteLoopAndKeepsAnEndlessOneBounded) {
  Playhead once;
  ASSERT_TRUE(once.t.start(mode(PlayMode::Loop, 1000000), 10, kFps));
  once.step(1e9);
  EXPECT_TRUE(once.t.ended());
  EXPECT_EQ(count(once.events, EventType::ClipEnded), 1u);
  EXPECT_LT(once.events.size(), 1000u);

  Playhead forever;
  forever.cues = {{2, EventType::Marker, kNoIndex, 1}};
  ASSERT_TRUE(forever.t.start(mode(PlayMode::PingPong), 10, kFps));
  forever.step(1e12);
  EXPECT_FALSE(forever.t.ended());
  EXPECT_LT(forever.events.size(), 2000u);
}

TEST(Timeline, SeekAndSpeed) {
  Playhead r;
  ASSERT_TRUE(r.t.start(mode(PlayMode::Loop), 10, kFps));
  r.t.seek(7);
  EXPECT_DOUBLE_EQ(r.t.frame(), 7);
  r.t.setSpeed(2);
  r.step(1 / kFps);
  EXPECT_DOUBLE_EQ(r.t.frame(), 9);
  r.t.setSpeed(-5);   // negative is stopped, not reversed
  r.step(1);
  EXPECT_DOUBLE_EQ(r.t.frame(), 9);
}

}  // namespace
}  // namespace hrt
