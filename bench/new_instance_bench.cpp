// A new ClipInstance of a clip already in use against a steady frame (issue 14: its first frame may
// cost at most twice a steady one, since the clip's ClipData — plan, bone weights, skin plans, cues —
// is shared), and for comparison the first instance of a clip nobody has played (ClipData built).
#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "bench_common.hpp"
#include "hrt/load.hpp"
#include "hrt/playback.hpp"

namespace hrt::bench {

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kStep = 1.0 / 24;

// One frame of a game: time, evaluation and draw data.
void frame(ClipInstance& instance) {
  instance.update(kStep);
  benchmark::DoNotOptimize(instance.drawData().positions.data());
}

// Creating the instance, playing the clip and its first frame, timed; destroying it is not.
void firstFrame(benchmark::State& state, const std::shared_ptr<const Project>& project, const std::string& clip,
                bool coldClipData) {
  ClipInstance warm(project);   // the clip in use elsewhere: its ClipData exists
  if (!warm.play(clip)) {
    state.SkipWithError("clip not found");
    return;
  }
  frame(warm);
  for (auto _ : state) {
    // Cold: a copy of the project starts with an empty cache, as a project nobody has played.
    std::shared_ptr<const Project> target = coldClipData ? std::make_shared<const Project>(*project) : project;
    std::optional<ClipInstance> instance;
    const Clock::time_point start = Clock::now();
    instance.emplace(target);
    (void)instance->play(clip);
    frame(*instance);
    state.SetIterationTime(std::chrono::duration<double>(Clock::now() - start).count());
    state.counters["instance_bytes"] = static_cast<double>(instance->memoryBytes());
  }
}

void steadyFrame(benchmark::State& state, const std::shared_ptr<const Project>& project, const std::string& clip) {
  ClipInstance instance(project);
  if (!instance.play(clip)) {
    state.SkipWithError("clip not found");
    return;
  }
  frame(instance);
  for (auto _ : state) frame(instance);
}

void registerFor(const std::string& path, const std::string& clip, const std::string& label) {
  if (!std::filesystem::exists(path)) return;
  Result<LoadedProject> loaded = loadProject(path);
  if (!loaded) return;
  std::shared_ptr<const Project> project = loaded->project;
  benchmark::RegisterBenchmark(("new_instance/steady_frame/" + label).c_str(),
                               [=](benchmark::State& s) { steadyFrame(s, project, clip); });
  benchmark::RegisterBenchmark(("new_instance/first_frame/" + label).c_str(),
                               [=](benchmark::State& s) { firstFrame(s, project, clip, false); })
      ->UseManualTime();
  benchmark::RegisterBenchmark(("new_instance/first_frame_unshared/" + label).c_str(),
                               [=](benchmark::State& s) { firstFrame(s, project, clip, true); })
      ->UseManualTime();
}

}  // namespace

void registerNewInstanceBenchmarks() {
  registerFor(demoDir(), "Hop_Walk", "demo/Hop_Walk");
  registerFor(samplesDir() + "/wishling", "Wishling_Idle", "wishling/Wishling_Idle");
  registerFor(samplesDir() + "/spaceduck", "SD_run_SD_run", "spaceduck/SD_run_SD_run");
}

}  // namespace hrt::bench
