// Evaluation of one frame (ClipPose::evaluate: world matrices, z sort, draw list, bones) of a
// character clip, and the deformed-mesh work `hrt pose` does per frame (not yet optimised; the
// render layer will own it). Frames cycle through the clip in half-frame steps so that no two
// consecutive iterations evaluate the same frame.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <system_error>
#include <vector>

#include "bench_common.hpp"
#include "hrt/deform.hpp"
#include "hrt/evaluate.hpp"
#include "hrt/load.hpp"

namespace hrt::bench {

namespace {

using benchmark::Counter;

// A counter whose value is the time per `perIteration` things, in seconds (an inverted
// iteration-invariant rate: CPU time, or real time under UseRealTime). The console shows it with
// an SI prefix ("286.8ns"); JSON and CSV give seconds.
Counter timePer(double perIteration) {
  return Counter(perIteration, Counter::kIsIterationInvariantRate | Counter::kInvert);
}

// The frames cycled through: 1, 1.5, 2, …, length (clip frames are 1-based).
std::vector<double> cycleFrames(const Clip& clip) {
  const int steps = std::max(1, static_cast<int>(std::floor(2.0 * (clip.length - 1.0))) + 1);
  std::vector<double> frames(static_cast<size_t>(steps));
  for (int k = 0; k < steps; ++k) frames[static_cast<size_t>(k)] = 1.0 + 0.5 * k;
  return frames;
}

struct ClipFixture {
  std::shared_ptr<const Project> project;
  Index clip = kNoIndex;
};

// Loads an export once (at registration) and finds a clip; prints a note when either is missing.
bool loadClip(const std::string& exportName, const std::string& clipName, ClipFixture& out) {
  const std::string path = samplesDir() + "/" + exportName;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path + "/stage.xml", ec)) {
    std::fprintf(stderr, "hrt_bench: note: sample export %s absent; its eval benchmarks skipped\n", path.c_str());
    return false;
  }
  Result<LoadedProject> loaded = loadProject(path);
  if (!loaded) {
    std::fprintf(stderr, "hrt_bench: note: %s\n", loaded.error().toString().c_str());
    return false;
  }
  out.project = loaded->project;
  out.clip = out.project->findClip(clipName);
  if (out.clip == kNoIndex) {
    std::fprintf(stderr, "hrt_bench: note: %s has no clip %s; skipped\n", path.c_str(), clipName.c_str());
    return false;
  }
  return true;
}

void evalBenchmark(benchmark::State& state, const ClipFixture& fx) {
  ClipPose pose(*fx.project, fx.clip);
  const std::vector<double> frames = cycleFrames(fx.project->clips[fx.clip]);
  size_t i = 0;
  double draws = 0;
  for (auto _ : state) {
    pose.evaluate(frames[i]);
    benchmark::DoNotOptimize(pose.nodes().data());
    benchmark::DoNotOptimize(pose.draws().data());
    benchmark::ClobberMemory();
    draws += static_cast<double>(pose.draws().size());
    if (++i == frames.size()) i = 0;
  }
  const auto nodes = static_cast<double>(pose.nodes().size());
  state.counters["nodes"] = nodes;
  state.counters["draws"] = Counter(draws, Counter::kAvgIterations);
  state.counters["time_per_frame"] = timePer(1);
  state.counters["time_per_node"] = timePer(nodes);
}

// What `hrt pose` does per frame for each deformed draw: grid, cached weights (computing them
// when the cache has none, as the report does), skinning into a preallocated buffer. The poses
// are evaluated beforehand so that only the mesh work is timed.
void deformBenchmark(benchmark::State& state, const ClipFixture& fx, int32_t step) {
  const Project& pr = *fx.project;
  ClipPose pose(pr, fx.clip);
  const DeformWeights weights(pose, step);
  std::vector<ClipPose> poses;
  size_t maxVertices = 0;
  for (double f : cycleFrames(pr.clips[fx.clip])) {
    pose.evaluate(f);
    poses.push_back(pose);
    for (const DrawItem& d : pose.draws()) {
      if (d.bones.count == 0) continue;
      const MeshGrid g = meshGrid(pr.sprites[d.sprite].w, pr.sprites[d.sprite].h, step);
      maxVertices = std::max(maxVertices, static_cast<size_t>(g.cols * g.rows));
    }
  }
  std::vector<Vec2> mesh(maxVertices);
  std::vector<VertexWeight> fallback(maxVertices);
  size_t i = 0;
  double vertices = 0, deformedDraws = 0, weighedNow = 0;
  for (auto _ : state) {
    const ClipPose& p = poses[i];
    for (const DrawItem& d : p.draws()) {
      if (d.bones.count == 0) continue;
      const Sprite& s = pr.sprites[d.sprite];
      const MeshGrid grid = meshGrid(s.w, s.h, step);
      const size_t count = static_cast<size_t>(grid.cols * grid.rows);
      std::span<const VertexWeight> vw = weights.weightsFor(p, d);
      if (vw.size() != count) {
        computeWeights(p, d, grid, std::span(fallback).first(count));
        vw = std::span(fallback).first(count);
        weighedNow += 1;
      }
      skinVertices(p, d, grid, vw, std::span(mesh).first(count));
      benchmark::DoNotOptimize(mesh.data());
      benchmark::ClobberMemory();
      vertices += static_cast<double>(count);
      deformedDraws += 1;
    }
    if (++i == poses.size()) i = 0;
  }
  const auto iterations = static_cast<double>(state.iterations());
  state.counters["deformed_draws"] = Counter(deformedDraws, Counter::kAvgIterations);
  state.counters["vertices"] = Counter(vertices, Counter::kAvgIterations);
  state.counters["weighed_per_frame"] = Counter(weighedNow, Counter::kAvgIterations);
  state.counters["time_per_frame"] = timePer(1);
  state.counters["time_per_vertex"] = timePer(iterations > 0 ? vertices / iterations : 0);
}

}  // namespace

void registerEvalBenchmarks() {
  struct Case {
    const char* exportName;
    const char* clip;
    bool deform;
  };
  static const Case cases[] = {{"wishling", "Wishling_Idle", true}, {"spaceduck", "SD_run_SD_run", false}};
  for (const Case& c : cases) {
    ClipFixture fx;
    if (!loadClip(c.exportName, c.clip, fx)) continue;
    benchmark::RegisterBenchmark((std::string("eval/") + c.clip).c_str(),
                                 [fx](benchmark::State& state) { evalBenchmark(state, fx); })
        ->Unit(benchmark::kMicrosecond);
    if (c.deform) {
      constexpr int32_t kStep = 20;
      benchmark::RegisterBenchmark((std::string("deform/") + c.clip + "/step:" + std::to_string(kStep)).c_str(),
                                   [fx](benchmark::State& state) { deformBenchmark(state, fx, kStep); })
          ->Unit(benchmark::kMicrosecond);
    }
  }
}

}  // namespace hrt::bench
