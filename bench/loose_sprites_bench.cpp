// Loose-sprite exports (Harmony 22+ .tbg archives): what `hrt render` of one frame costs in one
// process (load, the sheet's pixels assembled from its PNGs, one frame drawn), and loading an
// archive of 1 against 4 resolutions of 90 sprites each (only the sprites' PNG headers are read
// at load, so the extra resolutions should cost next to nothing).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "bench_common.hpp"
#include "hrt/textures.hpp"
#include "hrt/load.hpp"
#include "hrt/render.hpp"
#include "image/png.hpp"

namespace hrt::bench {

namespace {

namespace fs = std::filesystem;

// Everything `hrt render EXPORT --clip CLIP --frame F --size 512x512 --view …` does but writing.
void firstFrameBenchmark(benchmark::State& state, const std::string& path, const std::string& clipName,
                         double frame) {
  for (auto _ : state) {
    Result<LoadedProject> loaded = loadProject(path);
    if (!loaded) {
      state.SkipWithError(loaded.error().toString().c_str());
      return;
    }
    const Project& p = *loaded->project;
    const Index clip = p.findClip(clipName);
    if (clip == kNoIndex) {
      state.SkipWithError("no such clip");
      return;
    }
    ClipPose pose(p, clip);
    Result<SheetPixels> pixels = loadSheetPixels(p, pose.sheetOfPlay(0));
    if (!pixels) {
      state.SkipWithError(pixels.error().toString().c_str());
      return;
    }
    RasterImage texture{pixels->width, pixels->height, std::move(pixels->rgba)};
    SoftwareRasterizer rasterizer;
    rasterizer.setTexture(pose.sheetOfPlay(0), &texture);
    DrawDataBuilder builder(pose, DrawSettings{});
    DrawData data;
    pose.evaluate(frame);
    builder.build(pose, data);
    const Bounds b = boundsOf(data);
    RasterImage image{512, 512, std::vector<uint8_t>(512 * 512 * 4, 0)};
    rasterizer.draw(data, viewTransform(b.x0, b.y0, b.x1, b.y1, 512, 512), image);
    benchmark::DoNotOptimize(image.rgba.data());
  }
}

// A .tbg with `resolutions` folders of 90 loose sprites (96×96 PNGs, crops away from the corner),
// made once in the temp folder with `zip` (deflated, as archives usually are). Empty on failure.
std::string generatedArchive(int resolutions) {
  const fs::path root = fs::temp_directory_path() / ("hrt-bench-loose-" + std::to_string(resolutions));
  const std::string archive = root.string() + ".tbg";
  std::error_code ec;
  if (fs::exists(archive, ec)) return archive;
  fs::remove_all(root, ec);
  fs::create_directories(root, ec);
  auto write = [](const fs::path& file, const std::string& bytes) {
    fs::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary) << bytes;
  };
  std::string drawings, skeleton, links;
  for (int s = 0; s < 90; ++s) {
    const std::string name = "part_" + std::to_string(s);
    skeleton += "<read id=\"" + std::to_string(s + 1) + "\" name=\"" + name + "\"/>";
    links += "<link in=\"Top\" out=\"" + std::to_string(s + 1) + "\"/>";
    drawings += "<drawing name=\"" + name + "\" node=\"" + name + "\"><drw name=\"" + name +
                ".png\" frame=\"1\" repeat=\"10\"/></drawing>";
  }
  write(root / "stage.xml", "<stages><stage name=\"Idle\"><play name=\"p\" skeleton=\"S\" animation=\"A\" "
                            "drawingAnimation=\"D\"/></stage></stages>");
  write(root / "skeleton.xml", "<skeletons><skeleton name=\"S\"><nodes>" + skeleton + "</nodes><links>" + links +
                                   "</links></skeleton></skeletons>");
  write(root / "animation.xml", "<animations><animation name=\"A\"><attrlinks/><timedvalues/></animation></animations>");
  write(root / "drawingAnimation.xml", "<drawingAnimations><drawingAnimation name=\"D\" spritesheet=\"sheet\">" +
                                           drawings + "</drawingAnimation></drawingAnimations>");
  image::Image png{96, 96, std::vector<uint8_t>(96 * 96 * 4)};
  for (size_t i = 0; i < png.rgba.size(); ++i) png.rgba[i] = static_cast<uint8_t>((i * 2654435761u) >> 24);
  for (int r = 0; r < resolutions; ++r) {
    for (int s = 0; s < 90; ++s) {
      const fs::path base = root / "sprites/sheet" / ("res" + std::to_string(r)) / ("part_" + std::to_string(s) + ".png");
      Result<std::string> bytes = image::encodePng(png);
      if (!bytes) return {};
      write(base, *bytes);
      write(base.string() + ".sprite", "<crop pivotX=\"3\" pivotY=\"-2\" scaleX=\"1\" scaleY=\"1\" rectX=\"4\" "
                                       "rectY=\"5\" rectWidth=\"80\" rectHeight=\"70\"/>");
    }
  }
  const std::string cmd = "cd '" + root.string() + "' && zip -qr '" + archive + "' . > /dev/null 2>&1";
  if (std::system(cmd.c_str()) != 0) return {};
  return archive;
}

void loadArchiveBenchmark(benchmark::State& state) {
  const std::string archive = generatedArchive(static_cast<int>(state.range(0)));
  if (archive.empty()) {
    state.SkipWithError("could not generate the archive (is zip installed?)");
    return;
  }
  for (auto _ : state) {
    Result<LoadedProject> loaded = loadProject(archive);
    if (!loaded) {
      state.SkipWithError(loaded.error().toString().c_str());
      return;
    }
    benchmark::DoNotOptimize(loaded);
  }
  state.counters["sprites"] = 90.0 * static_cast<double>(state.range(0));
}

}  // namespace

void registerLooseSpriteBenchmarks() {
  const std::string loose = HRT_SOURCE_DIR "/examples/demo_loose.tbg";
  benchmark::RegisterBenchmark("loose/first_frame/demo_loose", [loose](benchmark::State& s) {
    firstFrameBenchmark(s, loose, "Hop_Idle", 1);
  })->Unit(benchmark::kMillisecond);
  const std::string sly = samplesDir() + "/tbg_sly_character";
  if (fs::exists(sly)) {
    benchmark::RegisterBenchmark("loose/first_frame/tbg_sly_character", [sly](benchmark::State& s) {
      firstFrameBenchmark(s, sly, "Sly_Fox-P_sly_idle", 36);
    })->Unit(benchmark::kMillisecond);
  } else {
    std::fprintf(stderr, "hrt_bench: note: %s not found; loose/first_frame/tbg_sly_character skipped\n", sly.c_str());
  }
  benchmark::RegisterBenchmark("loose/load_archive/resolutions", loadArchiveBenchmark)
      ->Arg(1)
      ->Arg(4)
      ->Unit(benchmark::kMillisecond);
}

}  // namespace hrt::bench
