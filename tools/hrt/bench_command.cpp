// hrt bench: how fast one clip of an export loads, evaluates and turns into draw data on this
// machine, what an instance costs in memory, and how many instances a 16.6 ms frame holds.
// Every time is the median over repetitions, each repetition running for at least --min-time.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "commands.hpp"
#include "allocation_counter.hpp"
#include "hrt/crowd.hpp"
#include "hrt/evaluate.hpp"
#include "hrt/load.hpp"
#include "hrt/render.hpp"
#include "hrt/thread_pool.hpp"
#include "load_or_report.hpp"

namespace hrt::cli {

namespace {

struct BenchArgs {
  std::string input, clip;   // clip: empty = the first stage clip
  int step = 20;
  unsigned threads = 1;
  bool json = false;
  int repetitions = 7;
  double minTimeMs = 100;    // per repetition
  size_t crowd = 2000;       // instances in the crowd measurement
};


using Clock = std::chrono::steady_clock;

double elapsedNs(Clock::time_point since) {
  return std::chrono::duration<double, std::nano>(Clock::now() - since).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n == 0 ? 0 : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Median over repetitions of the time per unit of `round` (which does `units` units of work),
// each repetition repeating the round until it has run for minTimeNs.
template <class Round>
double medianPerUnit(const BenchArgs& args, double units, Round&& round) {
  std::vector<double> perUnit;
  for (int r = 0; r < args.repetitions; ++r) {
    long rounds = 0;
    const Clock::time_point start = Clock::now();
    double ns = 0;
    do {
      round();
      ++rounds;
      ns = elapsedNs(start);
    } while (ns < args.minTimeMs * 1e6);
    perUnit.push_back(ns / (static_cast<double>(rounds) * units));
  }
  return median(perUnit);
}

// 1, 1.5, 2, …, length: integer and half frames alternate, no two consecutive frames are equal.
std::vector<double> cycleFrames(double length) {
  const int steps = std::max(1, static_cast<int>(std::floor(2.0 * (length - 1.0))) + 1);
  std::vector<double> frames(static_cast<size_t>(steps));
  for (int k = 0; k < steps; ++k) frames[static_cast<size_t>(k)] = 1.0 + 0.5 * k;
  return frames;
}

Index chooseClip(const Project& p, const std::string& name) {
  if (!name.empty()) return p.findClip(name);
  for (Index c = 0; c < p.clips.size(); ++c) {
    if (p.clips[c].kind == ClipKind::Stage && p.clips[c].plays.count > 0) return c;
  }
  return p.clips.empty() ? kNoIndex : 0;
}

// Instances per 16.6 ms: `count` copies at phases spread over the clip, advanced by one frame per
// update, evaluated and built on `threads` threads.
double crowdPer16ms(const BenchArgs& args, const ClipPose& prototype, const DrawSettings& settings, double length,
                    unsigned threads, size_t count) {
  Crowd crowd(prototype, settings, count, threads);
  ThreadPool pool(threads);
  std::vector<double> frames(count);
  double t = 0;
  auto round = [&] {
    for (size_t i = 0; i < count; ++i) {
      frames[i] = 1 + std::fmod(0.618033988749895 * static_cast<double>(i) * length + t, std::max(1.0, length - 1));
    }
    crowd.update(pool, frames);
    t += 1;
  };
  round();   // every instance's buffers grow once
  const double nsPerInstance = medianPerUnit(args, static_cast<double>(count), round);
  return nsPerInstance > 0 ? 16.6e6 / nsPerInstance : 0;
}

int runBench(const BenchArgs& args) {
  // Load time: the whole export (every clip), as a game loading it would.
  std::vector<double> loadNs;
  std::optional<LoadedProject> loaded;
  for (int r = 0; r < std::max(1, args.repetitions); ++r) {
    const Clock::time_point start = Clock::now();
    loaded = loadOrReport(args.input);
    if (!loaded) return kExitFailure;
    loadNs.push_back(elapsedNs(start));
  }
  const Project& p = *loaded->project;
  const Index clip = chooseClip(p, args.clip);
  if (clip == kNoIndex) {
    std::fprintf(stderr, "hrt: error: %s has no clip '%s'\n", args.input.c_str(), args.clip.c_str());
    return kExitFailure;
  }
  const double length = std::max(1.0f, p.clips[clip].length);
  const std::vector<double> frames = cycleFrames(length);
  const auto frameCount = static_cast<double>(frames.size());
  DrawSettings settings;
  settings.step = args.step;

  ClipPose pose(p, clip);
  DrawDataBuilder builder(pose, settings);
  DrawData data;
  double draws = 0, vertices = 0;
  for (double f : frames) {   // warm-up: every buffer reaches its largest size
    pose.evaluate(f);
    builder.build(pose, data);
    draws += static_cast<double>(pose.draws().size());
    vertices += static_cast<double>(data.vertices.size());
  }
  const long allocationsBefore = allocationCount();
  for (double f : frames) {
    pose.evaluate(f);
    builder.build(pose, data);
  }
  const long allocations = allocationCount() - allocationsBefore;

  const double evalNs = medianPerUnit(args, frameCount, [&] {
    for (double f : frames) pose.evaluate(f);
  });
  const double frameNs = medianPerUnit(args, frameCount, [&] {
    for (double f : frames) {
      pose.evaluate(f);
      builder.build(pose, data);
    }
  });
  const auto nodes = static_cast<double>(pose.nodes().size());
  const unsigned threads = std::max(1u, args.threads);
  const double crowd = crowdPer16ms(args, pose, settings, length, threads, args.crowd);
  const double crowdOne = threads > 1 ? crowdPer16ms(args, pose, settings, length, 1, args.crowd) : crowd;

  nlohmann::ordered_json j;
  j["input"] = args.input;
  j["clip"] = std::string(p.str(p.clips[clip].name));
  j["step"] = args.step;
  j["repetitions"] = args.repetitions;
  j["load_ms"] = median(loadNs) / 1e6;
  j["nodes"] = pose.nodes().size();
  j["drawn_nodes"] = draws / frameCount;
  j["eval_ns_per_frame"] = evalNs;
  j["eval_ns_per_node"] = nodes > 0 ? evalNs / nodes : 0;
  j["frame_ns"] = frameNs;
  j["vertices"] = vertices / frameCount;
  if (countingAllocations()) {
    j["allocations_per_frame"] = static_cast<double>(allocations) / frameCount;
  } else {
    j["allocations_per_frame"] = nullptr;   // not counted in this build (AddressSanitizer)
  }
  j["instance_bytes"] = pose.instanceBytes();
  j["crowd_threads"] = threads;
  j["crowd_instances"] = args.crowd;
  j["crowd_instances_per_16ms"] = crowd;
  j["crowd_instances_per_16ms_one_thread"] = crowdOne;
  j["crowd_speedup"] = crowdOne > 0 ? crowd / crowdOne : 0;
  if (args.json) {
    std::printf("%s\n", j.dump().c_str());
    return kExitOk;
  }
  std::printf("hrt bench %s, clip '%s', step %d (medians of %d repetitions)\n", args.input.c_str(),
              j["clip"].get<std::string>().c_str(), args.step, args.repetitions);
  std::printf("  %-34s %12.3f ms\n", "load (all clips)", median(loadNs) / 1e6);
  std::printf("  %-34s %12.0f\n", "nodes", nodes);
  std::printf("  %-34s %12.1f\n", "drawn nodes per frame", draws / frameCount);
  std::printf("  %-34s %12.1f ns\n", "evaluation per frame", evalNs);
  std::printf("  %-34s %12.1f ns\n", "evaluation per node", nodes > 0 ? evalNs / nodes : 0);
  std::printf("  %-34s %12.1f ns\n", "frame (evaluation + draw data)", frameNs);
  std::printf("  %-34s %12.1f\n", "vertices per frame", vertices / frameCount);
  if (countingAllocations()) {
    std::printf("  %-34s %12.2f\n", "allocations per frame", static_cast<double>(allocations) / frameCount);
  } else {
    std::printf("  %-34s %12s\n", "allocations per frame", "not counted");
  }
  std::printf("  %-34s %12zu bytes\n", "per instance (render buffers apart)", pose.instanceBytes());
  std::printf("  %-34s %12.0f (%u thread%s, %zu instances)\n", "crowd instances per 16.6 ms", crowd, threads,
              threads == 1 ? "" : "s", args.crowd);
  if (threads > 1) {
    std::printf("  %-34s %12.0f (%.2fx)\n", "  on one thread", crowdOne, crowdOne > 0 ? crowd / crowdOne : 0);
  }
  return kExitOk;
}

const RegisterCommand kBench{{70, "bench", "Measure load, evaluation, draw data, memory and crowd size", [](CLI::App& cmd) {
  auto args = std::make_shared<BenchArgs>();
  addExportArgument(cmd, args->input);
  addClipOption(cmd, args->clip, "clip name (default: the first stage clip)");
  addStepOption(cmd, args->step);
  cmd.add_option("--threads", args->threads, "threads of the crowd update")->check(CLI::Range(1, 64));
  addJsonFlag(cmd, args->json, "print one JSON object");
  cmd.add_option("--repetitions", args->repetitions, "repetitions per measurement (median)")->check(CLI::Range(1, 1000));
  cmd.add_option("--min-time", args->minTimeMs, "milliseconds per repetition")->check(CLI::Range(0.0, 60000.0));
  cmd.add_option("--crowd", args->crowd, "instances in the crowd measurement")->check(CLI::Range(1, 1000000));
  return std::function<int()>([args] { return runBench(*args); });
}}};

}  // namespace

}  // namespace hrt::cli
