// XML load + compile (hrt::loadProject) of every sample export, one benchmark per export, and of
// the project's own demo export; the same with its first stage clip alone (LoadOptions::clips, as
// a game that plays one clip loads); the compiled file's open. Absent exports register nothing (a
// note goes to stderr).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "bench_common.hpp"
#include "hrt/convert.hpp"
#include "hrt/load.hpp"

namespace hrt::bench {

namespace {

void loadBenchmark(benchmark::State& state, const std::string& path, const LoadOptions& options = {}) {
  size_t clips = 0, nodes = 0;
  for (auto _ : state) {
    Result<LoadedProject> loaded = loadProject(path, options);
    if (!loaded) {
      state.SkipWithError(loaded.error().toString().c_str());
      return;
    }
    clips = loaded->project->clips.size();
    nodes = loaded->project->nodes.size();
    benchmark::DoNotOptimize(loaded);
  }
  state.counters["clips"] = static_cast<double>(clips);
  state.counters["skeleton_nodes"] = static_cast<double>(nodes);
}

bool isExport(const std::filesystem::path& dir) {
  std::error_code ec;
  return std::filesystem::is_regular_file(dir / "stage.xml", ec);
}

// Converts the export once to a compiled file in the temp folder; empty on failure.
std::string compiledCopy(const std::string& name, const Project& project) {
  const std::string out = (std::filesystem::temp_directory_path() / ("hrt-bench-" + name + ".hrt")).string();
  if (!writeCompiledProject(project, out, {})) return {};
  std::error_code ec;
  std::printf("hrt_bench: %s: %ju bytes compiled\n", name.c_str(),
              static_cast<uintmax_t>(std::filesystem::file_size(out, ec)));
  return out;
}

void registerLoad(const std::string& name, const std::string& path) {
  benchmark::RegisterBenchmark(("load/" + name).c_str(),
                               [path](benchmark::State& state) { loadBenchmark(state, path); })
      ->Unit(benchmark::kMillisecond);
  Result<LoadedProject> loaded = loadProject(path);
  if (!loaded) return;
  const Project& project = *loaded->project;
  for (const Clip& clip : project.clips) {
    if (clip.kind != ClipKind::Stage) continue;
    LoadOptions one;
    one.clips = {std::string(project.str(clip.name))};
    benchmark::RegisterBenchmark(("load_one_clip/" + name).c_str(),
                                 [path, one](benchmark::State& state) { loadBenchmark(state, path, one); })
        ->Unit(benchmark::kMillisecond);
    break;
  }
  const std::string compiled = compiledCopy(name, project);
  if (compiled.empty()) return;
  // Opening and verifying the compiled file (hrt convert's output) of the same export.
  benchmark::RegisterBenchmark(("open_hrt/" + name).c_str(),
                               [compiled](benchmark::State& state) { loadBenchmark(state, compiled); })
      ->Unit(benchmark::kMicrosecond);
}

}  // namespace

void registerLoadBenchmarks() {
  namespace fs = std::filesystem;
  std::error_code ec;
  std::vector<fs::path> exports;
  const fs::path samples = samplesDir();
  if (fs::is_directory(samples, ec)) {
    for (const fs::directory_entry& e : fs::directory_iterator(samples, ec)) {
      if (e.is_directory(ec) && isExport(e.path())) exports.push_back(e.path());
    }
  }
  std::sort(exports.begin(), exports.end());
  if (exports.empty()) {
    std::fprintf(stderr, "hrt_bench: note: no sample exports in %s; load/<sample> benchmarks skipped\n",
                 samples.string().c_str());
  }
  for (const fs::path& p : exports) registerLoad(p.filename().string(), p.string());

  const fs::path demo = demoDir();
  if (isExport(demo)) {
    registerLoad("demo", demo.string());
  } else {
    std::fprintf(stderr, "hrt_bench: note: no demo export in %s; load/demo skipped\n", demo.string().c_str());
  }
}

}  // namespace hrt::bench
