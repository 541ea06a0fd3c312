// hrt bench: how fast one clip of an export loads, evaluates and turns into draw data on this
// machine, what an instance costs in memory, and how many instances a 16.6 ms frame holds.
//
// What it reports is meant to hold on a busy machine too: per-frame times are medians of frames
// timed one by one (a frame the process was switched out in is an outlier, not a share of a
// mean), CPU time stands beside wall time, and the first load in a fresh process (as a game
// loads) is measured apart from loads repeated in one process, which find their memory already
// mapped; page faults are counted for both. `--compare A.json B.json` prints B / A for every figure.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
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
  std::vector<std::string> compare;   // two JSON outputs of --json: print their ratios instead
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

// CPU time of this thread (what it ran, not what the machine let it wait), in nanoseconds.
double threadCpuNs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e9 + static_cast<double>(t.tv_nsec);
}

long minorFaults() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_minflt;
}

// Medians of one measured operation.
struct Timing {
  double wallNs = 0;   // median wall time per unit
  double cpuNs = 0;    // median CPU time per unit
};

// Each repetition first runs `once` (one unit of work) unit by unit, each timed alone, until
// minTime has passed; the wall time is the median of every unit timed. Then it runs as many units
// again untimed, between two reads of the thread's CPU clock (too slow and coarse to read per
// unit); the CPU time is the median over repetitions of that CPU time per unit.
template <class Once>
Timing timeEach(const BenchArgs& args, Once&& once) {
  std::vector<double> wall, cpu;
  for (int r = 0; r < args.repetitions; ++r) {
    const Clock::time_point start = Clock::now();
    long units = 0;
    Clock::time_point t = start;
    do {
      once(units);
      const Clock::time_point now = Clock::now();
      wall.push_back(std::chrono::duration<double, std::nano>(now - t).count());
      t = now;
      ++units;
    } while (std::chrono::duration<double, std::milli>(t - start).count() < args.minTimeMs);
    const double cpuStart = threadCpuNs();
    for (long k = 0; k < units; ++k) once(k);
    cpu.push_back((threadCpuNs() - cpuStart) / static_cast<double>(units));
  }
  return {median(std::move(wall)), median(std::move(cpu))};
}

Index chooseClip(const Project& p, const std::string& name) {
  if (!name.empty()) return p.findClip(name);
  for (Index c = 0; c < p.clips.size(); ++c) {
    if (p.clips[c].kind == ClipKind::Stage && p.clips[c].plays.count > 0) return c;
  }
  return p.clips.empty() ? kNoIndex : 0;
}

// The first load of the export in a fresh process, as a game does it: a child forked before this
// process loaded anything loads it once and reports its wall and CPU time and page faults. With
// `clipName`, the child also reports the name of the clip `clipArg` chooses (chooseClip), so the
// clip can be loaded alone in fresh processes before this one loads anything.
struct FirstLoad {
  double wallNs = 0, cpuNs = 0;
  long faults = 0;
};
// Several of them, for their medians.
struct FirstLoads {
  std::vector<double> wall, cpu, faults;
  void add(const FirstLoad& f) {
    wall.push_back(f.wallNs);
    cpu.push_back(f.cpuNs);
    faults.push_back(static_cast<double>(f.faults));
  }
  bool empty() const { return wall.empty(); }
};
std::optional<FirstLoad> firstLoadInFreshProcess(const std::string& input, const LoadOptions& options,
                                                 const std::string& clipArg = {}, std::string* clipName = nullptr) {
  int fds[2];
  if (pipe(fds) != 0) return std::nullopt;
  const pid_t child = fork();
  if (child < 0) {
    close(fds[0]);
    close(fds[1]);
    return std::nullopt;
  }
  if (child == 0) {
    close(fds[0]);
    const long faults = minorFaults();
    const double cpu = threadCpuNs();
    const Clock::time_point start = Clock::now();
    Result<LoadedProject> loaded = loadProject(input, options);
    FirstLoad r{elapsedNs(start), threadCpuNs() - cpu, minorFaults() - faults};
    bool ok = loaded.ok() && write(fds[1], &r, sizeof r) == static_cast<ssize_t>(sizeof r);
    if (ok && clipName != nullptr) {
      const Project& p = *loaded->project;
      const Index clip = chooseClip(p, clipArg);
      const std::string name = clip == kNoIndex ? std::string() : std::string(p.str(p.clips[clip].name));
      const auto size = static_cast<uint32_t>(name.size());
      ok = write(fds[1], &size, sizeof size) == static_cast<ssize_t>(sizeof size) &&
           write(fds[1], name.data(), name.size()) == static_cast<ssize_t>(name.size());
    }
    _exit(ok ? 0 : 1);
  }
  close(fds[1]);
  FirstLoad r;
  ssize_t n = read(fds[0], &r, sizeof r);
  bool ok = n == static_cast<ssize_t>(sizeof r);
  if (ok && clipName != nullptr) {
    uint32_t size = 0;
    ok = read(fds[0], &size, sizeof size) == static_cast<ssize_t>(sizeof size);
    clipName->assign(ok ? size : 0, '\0');
    for (size_t got = 0; ok && got < clipName->size(); got += static_cast<size_t>(n)) {
      n = read(fds[0], clipName->data() + got, clipName->size() - got);
      ok = n > 0;
    }
  }
  close(fds[0]);
  int status = 0;
  waitpid(child, &status, 0);
  if (!ok || !WIFEXITED(status) || WEXITSTATUS(status) != 0) return std::nullopt;
  return r;
}

// `hrt bench --compare A.json B.json`: every number both runs report, with B / A.
int compareRuns(const std::vector<std::string>& files) {
  nlohmann::ordered_json runs[2];
  for (int k = 0; k < 2; ++k) {
    std::ifstream in(files[static_cast<size_t>(k)]);
    if (!in) {
      std::fprintf(stderr, "hrt: error: %s: cannot be read\n", files[static_cast<size_t>(k)].c_str());
      return kExitFailure;
    }
    runs[k] = nlohmann::ordered_json::parse(in, nullptr, false);
    if (!runs[k].is_object()) {
      std::fprintf(stderr, "hrt: error: %s: not the JSON object of `hrt bench --json`\n",
                   files[static_cast<size_t>(k)].c_str());
      return kExitFailure;
    }
  }
  std::printf("%-36s %14s %14s %9s\n", "", "A", "B", "B / A");
  for (const auto& [key, a] : runs[0].items()) {
    if (!a.is_number() || !runs[1].contains(key) || !runs[1][key].is_number()) continue;
    const double x = a.get<double>(), y = runs[1][key].get<double>();
    if (x != 0) {
      std::printf("%-36s %14.6g %14.6g %8.3fx\n", key.c_str(), x, y, y / x);
    } else {
      std::printf("%-36s %14.6g %14.6g %9s\n", key.c_str(), x, y, "-");
    }
  }
  std::printf("A: %s\nB: %s\n", files[0].c_str(), files[1].c_str());
  return kExitOk;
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

// What an engine following the versions uploads for `d`: positions and masked matte coordinates,
// the colours when colorVersion is not `colors`, the static streams when staticVersion is not
// `statics` (both then updated).
double uploadBytes(const DrawData& d, uint64_t& colors, uint64_t& statics) {
  size_t bytes = d.positions.size() * sizeof(VertexPosition) +
                 size_t{d.maskedVertices.end - d.maskedVertices.first} * sizeof(MatteCoord);
  if (d.colorVersion != colors) bytes += d.colors.size() * sizeof(VertexColor);
  if (d.staticVersion != statics) {
    bytes += d.uvs.size() * sizeof(VertexUv) + d.matteCoords.size() * sizeof(MatteCoord) +
             d.indices.size() * sizeof(uint32_t);
  }
  colors = d.colorVersion;
  statics = d.staticVersion;
  return static_cast<double>(bytes);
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
  if (!args.compare.empty()) return compareRuns(args.compare);
  // Load time: the whole export (every clip), first in fresh processes (before this one loads
  // anything), then repeated in this one.
  FirstLoads first;
  std::string clipName;
  for (int r = 0; r < std::max(1, args.repetitions); ++r) {
    const std::optional<FirstLoad> one = firstLoadInFreshProcess(args.input, {}, args.clip, r == 0 ? &clipName : nullptr);
    if (!one) break;   // the export does not load: loadOrReport below says why
    first.add(*one);
  }
  // The measured clip alone (LoadOptions::clips), as a game that plays one clip loads an export.
  // A compiled .hrt always opens whole.
  FirstLoads alone;
  if (!clipName.empty() && !compiledFileVersion(args.input)) {
    LoadOptions options;
    options.clips = {clipName};
    for (int r = 0; r < std::max(1, args.repetitions); ++r) {
      const std::optional<FirstLoad> one = firstLoadInFreshProcess(args.input, options);
      if (!one) break;
      alone.add(*one);
    }
  }
  std::vector<double> loadNs, loadCpuNs, loadFaults;
  std::optional<LoadedProject> loaded;
  for (int r = 0; r < std::max(1, args.repetitions); ++r) {
    loaded.reset();
    const long faults = minorFaults();
    const double cpu = threadCpuNs();
    const Clock::time_point start = Clock::now();
    loaded = loadOrReport(args.input);
    if (!loaded) return kExitFailure;
    loadNs.push_back(elapsedNs(start));
    loadCpuNs.push_back(threadCpuNs() - cpu);
    loadFaults.push_back(static_cast<double>(minorFaults() - faults));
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
    vertices += static_cast<double>(data.vertexCount());
  }
  // The clip played again in order, as a game plays it: the second pass counts allocations, then
  // the bytes a third uploads (no counting inside the allocation pass).
  const long allocationsBefore = allocationCount();
  for (double f : frames) {
    pose.evaluate(f);
    builder.build(pose, data);
  }
  const long allocations = allocationCount() - allocationsBefore;
  double uploaded = 0;
  uint64_t colorsSeen = data.colorVersion, staticSeen = data.staticVersion;
  for (double f : frames) {
    pose.evaluate(f);
    builder.build(pose, data);
    uploaded += uploadBytes(data, colorsSeen, staticSeen);
  }

  const size_t frameTotal = frames.size();
  const Timing eval = timeEach(args, [&](long k) { pose.evaluate(frames[static_cast<size_t>(k) % frameTotal]); });
  const Timing frame = timeEach(args, [&](long k) {
    pose.evaluate(frames[static_cast<size_t>(k) % frameTotal]);
    builder.build(pose, data);
  });
  const double evalNs = eval.wallNs, frameNs = frame.wallNs;
  const auto nodes = static_cast<double>(pose.nodes().size());
  const unsigned threads = std::max(1u, args.threads);
  const double crowd = crowdPer16ms(args, pose, settings, length, threads, args.crowd);
  const double crowdOne = threads > 1 ? crowdPer16ms(args, pose, settings, length, 1, args.crowd) : crowd;

  nlohmann::ordered_json j;
  j["input"] = args.input;
  j["clip"] = std::string(p.str(p.clips[clip].name));
  j["step"] = args.step;
  j["repetitions"] = args.repetitions;
  j["first_load_ms"] = median(first.wall) / 1e6;
  j["first_load_cpu_ms"] = median(first.cpu) / 1e6;
  j["first_load_page_faults"] = median(first.faults);
  if (!alone.empty()) {
    j["first_load_one_clip_ms"] = median(alone.wall) / 1e6;
    j["first_load_one_clip_cpu_ms"] = median(alone.cpu) / 1e6;
    j["first_load_one_clip_page_faults"] = median(alone.faults);
  }
  j["load_ms"] = median(loadNs) / 1e6;
  j["load_cpu_ms"] = median(loadCpuNs) / 1e6;
  j["load_page_faults"] = median(loadFaults);
  j["nodes"] = pose.nodes().size();
  j["drawn_nodes"] = draws / frameCount;
  j["eval_ns_per_frame"] = evalNs;
  j["eval_cpu_ns_per_frame"] = eval.cpuNs;
  j["eval_ns_per_node"] = nodes > 0 ? evalNs / nodes : 0;
  j["frame_ns"] = frameNs;
  j["frame_cpu_ns"] = frame.cpuNs;
  j["vertices"] = vertices / frameCount;
  j["upload_bytes_per_frame"] = uploaded / frameCount;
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
  std::printf("hrt bench %s, clip '%s', step %d (medians; %d repetitions)\n", args.input.c_str(),
              j["clip"].get<std::string>().c_str(), args.step, args.repetitions);
  std::printf("  %-34s %12s %12s %12s\n", "", "wall", "CPU", "page faults");
  std::printf("  %-34s %9.3f ms %9.3f ms %12.0f\n", "first load in a fresh process", median(first.wall) / 1e6,
              median(first.cpu) / 1e6, median(first.faults));
  if (!alone.empty()) {   // LoadOptions::clips
    std::printf("  %-34s %9.3f ms %9.3f ms %12.0f\n", "  that clip alone", median(alone.wall) / 1e6,
                median(alone.cpu) / 1e6, median(alone.faults));
  }
  std::printf("  %-34s %9.3f ms %9.3f ms %12.0f\n", "load repeated in one process", median(loadNs) / 1e6,
              median(loadCpuNs) / 1e6, median(loadFaults));
  std::printf("  %-34s %12.0f\n", "nodes", nodes);
  std::printf("  %-34s %12.1f\n", "drawn nodes per frame", draws / frameCount);
  std::printf("  %-34s %9.1f ns %9.1f ns\n", "evaluation per frame", evalNs, eval.cpuNs);
  std::printf("  %-34s %12.1f ns\n", "evaluation per node", nodes > 0 ? evalNs / nodes : 0);
  std::printf("  %-34s %9.1f ns %9.1f ns\n", "frame (evaluation + draw data)", frameNs, frame.cpuNs);
  std::printf("  %-34s %12.1f\n", "vertices per frame", vertices / frameCount);
  std::printf("  %-34s %12.0f bytes\n", "uploaded per frame, by version", uploaded / frameCount);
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
  cmd.add_option("EXPORT", args->input, "export folder, .tbg or .hrt");
  cmd.add_option("--compare", args->compare, "A.json B.json: print B / A for every figure of two --json runs")
      ->expected(2);
  addClipOption(cmd, args->clip, "clip name (default: the first stage clip)");
  addStepOption(cmd, args->step);
  cmd.add_option("--threads", args->threads, "threads of the crowd update")->check(CLI::Range(1, 64));
  addJsonFlag(cmd, args->json, "print one JSON object");
  cmd.add_option("--repetitions", args->repetitions, "repetitions per measurement (median)")->check(CLI::Range(1, 1000));
  cmd.add_option("--min-time", args->minTimeMs, "milliseconds per repetition")->check(CLI::Range(0.0, 60000.0));
  cmd.add_option("--crowd", args->crowd, "instances in the crowd measurement")->check(CLI::Range(1, 1000000));
  return std::function<int()>([args] {
    if (args->input.empty() == args->compare.empty()) {
      std::fprintf(stderr, "hrt: error: bench takes an EXPORT, or --compare A.json B.json\n");
      return kExitFailure;
    }
    return runBench(*args);
  });
}}};

}  // namespace

}  // namespace hrt::cli
