// Draw data per frame (quads, tessellation, CPU skinning, masks, batching) and the software
// rasteriser's throughput on a 1024×1024 frame.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <memory>

#include "bench_common.hpp"
#include "hrt/textures.hpp"
#include "hrt/load.hpp"
#include "hrt/render.hpp"

namespace hrt::bench {

namespace {

struct Scene {
  std::shared_ptr<const Project> project;
  Index clip = kNoIndex;
};

Scene loadScene(const std::string& path, const std::string& clip) {
  Result<LoadedProject> loaded = loadProject(path);
  if (!loaded) return {};
  Scene s{loaded->project, loaded->project->findClip(clip)};
  return s;
}

void drawDataBenchmark(benchmark::State& state, const Scene& scene) {
  const Project& p = *scene.project;
  ClipPose pose(p, scene.clip);
  DrawDataBuilder builder(pose, DrawSettings{});
  DrawData data;
  const double length = std::max(1.0f, p.clips[scene.clip].length);
  // Poses are evaluated outside the timed region: only the draw-data build is measured.
  std::vector<ClipPose> poses;
  for (double f = 1; f <= length; f += 1) {
    poses.push_back(pose);
    poses.back().evaluate(f);
  }
  size_t i = 0, vertices = 0;
  for (auto _ : state) {
    builder.build(poses[i++ % poses.size()], data);
    vertices += data.vertexCount();
    benchmark::DoNotOptimize(data.positions.data());
  }
  state.counters["vertices"] = static_cast<double>(vertices) / static_cast<double>(state.iterations());
  state.counters["batches"] = static_cast<double>(data.batches.size());
  state.counters["time_per_vertex"] = benchmark::Counter(static_cast<double>(vertices),
                                                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void rasterBenchmark(benchmark::State& state, const Scene& scene) {
  const Project& p = *scene.project;
  ClipPose pose(p, scene.clip);
  DrawDataBuilder builder(pose, DrawSettings{});
  std::map<Index, RasterImage> textures;
  SoftwareRasterizer rasterizer;
  for (Index k = 0; k < p.clips[scene.clip].plays.count; ++k) {
    const Index sheet = pose.sheetOfPlay(k);
    if (sheet == kNoIndex || textures.count(sheet)) continue;
    Result<SheetPixels> px = loadSheetPixels(p, sheet);
    if (!px) {
      state.SkipWithError(px.error().toString().c_str());
      return;
    }
    textures[sheet] = RasterImage{px->width, px->height, std::move(px->rgba)};
    rasterizer.setTexture(sheet, &textures[sheet]);
  }
  pose.evaluate(1);
  DrawData data;
  builder.build(pose, data);
  const Bounds b = boundsOf(data);
  const Affine toPixel = viewTransform(b.x0, b.y0, b.x1, b.y1, 1024, 1024);
  RasterImage target{1024, 1024, std::vector<uint8_t>(1024 * 1024 * 4)};
  for (auto _ : state) {
    std::fill(target.rgba.begin(), target.rgba.end(), uint8_t{0});
    rasterizer.draw(data, toPixel, target);
    benchmark::DoNotOptimize(target.rgba.data());
  }
  state.counters["triangles"] = static_cast<double>(data.indices.size() / 3);
  state.counters["pixels_per_second"] =
      benchmark::Counter(1024.0 * 1024.0, benchmark::Counter::kIsIterationInvariantRate);
}

void registerScene(const std::string& name, const std::string& path, const std::string& clip) {
  auto scene = std::make_shared<Scene>(loadScene(path, clip));
  if (!scene->project || scene->clip == kNoIndex) {
    std::fprintf(stderr, "hrt_bench: note: %s (%s) not found; render/%s skipped\n", clip.c_str(), path.c_str(),
                 name.c_str());
    return;
  }
  benchmark::RegisterBenchmark(("draw_data/" + name + "/step:20").c_str(),
                               [scene](benchmark::State& s) { drawDataBenchmark(s, *scene); })
      ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark(("raster_1024/" + name).c_str(),
                               [scene](benchmark::State& s) { rasterBenchmark(s, *scene); })
      ->Unit(benchmark::kMillisecond);
}

}  // namespace

void registerRenderBenchmarks() {
  registerScene("Wishling_Idle", samplesDir() + "/wishling", "Wishling_Idle");
  registerScene("Hop_Idle", demoDir(), "Hop_Idle");
}

}  // namespace hrt::bench
