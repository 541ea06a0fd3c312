// Each loader stage over inputs of growing size: a drawing's exposures, a curve's points, a
// skeleton's nodes and links, a sheet's sprites. Each benchmark reads the one XML file that grows
// ("xml") or compiles all five documents ("compile"), and Google Benchmark fits the complexity
// (BigO, RMS): every stage should come out O(N) (issue 13: no superlinear work on any input).
//   hrt_bench --benchmark_filter=scaling_
#include <benchmark/benchmark.h>

#include <string>

#include "compile/project_compiler.hpp"
#include "xml/readers.hpp"

namespace hrt::bench {

namespace {

// The five files of a one-node export with `n` of one kind of thing.
enum class Grows { Exposures, Points, Nodes, Sprites };

struct Texts {
  std::string stage, skeleton, animation, drawingAnimation, spriteSheets;
};

Texts exportOf(Grows grows, int64_t n) {
  Texts t;
  t.stage = R"(<stages><stage name="c"><play name="p" skeleton="S" animation="A" drawingAnimation="D"/></stage></stages>)";
  t.skeleton = R"(<skeletons><skeleton name="S"><nodes><read id="0" name="a"/>)";
  if (grows == Grows::Nodes) {
    for (int64_t k = 1; k <= n; ++k) t.skeleton += "<peg id=\"" + std::to_string(k) + "\" name=\"p" + std::to_string(k) + "\"/>";
  }
  t.skeleton += R"(</nodes><links><link in="S" out="0"/>)";
  if (grows == Grows::Nodes) {   // a tree of fan-out 4, so that depth stays within the limit
    for (int64_t k = 1; k <= n; ++k) {
      t.skeleton += "<link in=\"" + std::to_string((k - 1) / 4) + "\" out=\"" + std::to_string(k) + "\"/>";
    }
  }
  t.skeleton += "</links></skeleton></skeletons>";

  t.animation = R"(<animations><animation name="A"><attrlinks><attrlink attr="position.x" node="a" timedvalue="X"/></attrlinks><timedvalues><bezier name="X">)";
  const int64_t points = grows == Grows::Points ? n : 2;
  for (int64_t k = 0; k < points; ++k) {
    const std::string x = std::to_string(1 + 2 * k);
    t.animation += "<pt x=\"" + x + "\" y=\"" + std::to_string(k % 7) + "\" lx=\"" + x + "\" ly=\"0\" rx=\"" + x +
                   "\" ry=\"0\" constSeg=\"false\"/>";
  }
  t.animation += "</bezier></timedvalues></animation></animations>";

  t.drawingAnimation = R"(<drawingAnimations><drawingAnimation name="D" spritesheet="sheet"><drawing node="a">)";
  const int64_t exposures = grows == Grows::Exposures ? n : 1;
  for (int64_t k = 0; k < exposures; ++k) {   // overlapping exposures of four sprites in turn
    t.drawingAnimation += "<drw name=\"s" + std::to_string(k % 4) + "\" frame=\"" + std::to_string(1 + k) + "\" repeat=\"2\"/>";
  }
  t.drawingAnimation += "</drawing></drawingAnimation></drawingAnimations>";

  t.spriteSheets = R"(<spritesheets><spritesheet name="sheet" resolution="r" filename="sheet.png" width="4096" height="4096">)";
  const int64_t sprites = grows == Grows::Sprites ? n : 4;
  for (int64_t k = 0; k < sprites; ++k) {
    t.spriteSheets += "<sprite name=\"s" + std::to_string(k) + "\" rect=\"" + std::to_string(k % 256 * 16) + "," +
                      std::to_string(k / 256 % 256 * 16) + ",16,16\"/>";
  }
  t.spriteSheets += "</spritesheet></spritesheets>";
  return t;
}

Result<compile::ExportDocuments> read(const Texts& t, const LoadLimits& limits, Diagnostics& d) {
  compile::ExportDocuments docs;
  auto stage = xml::readStage(t.stage, "stage.xml", limits, d);
  auto skeleton = xml::readSkeletons(t.skeleton, "skeleton.xml", limits, d);
  auto animation = xml::readAnimations(t.animation, "animation.xml", limits, d);
  auto drawing = xml::readDrawingAnimations(t.drawingAnimation, "drawingAnimation.xml", limits, d);
  auto sheets = xml::readSpriteSheets(t.spriteSheets, "spriteSheets.xml", limits, d);
  if (!stage) return stage.error();
  if (!skeleton) return skeleton.error();
  if (!animation) return animation.error();
  if (!drawing) return drawing.error();
  if (!sheets) return sheets.error();
  docs.stage = std::move(stage.value());
  docs.skeletons = std::move(skeleton.value());
  docs.animations = std::move(animation.value());
  docs.drawingAnimations = std::move(drawing.value());
  docs.spriteSheets = std::move(sheets.value());
  return docs;
}

// Reading the one file that grows.
void scaling_xml(benchmark::State& state, Grows grows) {
  const Texts t = exportOf(grows, state.range(0));
  const LoadLimits limits;
  for (auto _ : state) {
    Diagnostics d;
    bool ok = false;
    switch (grows) {
      case Grows::Exposures: ok = bool(xml::readDrawingAnimations(t.drawingAnimation, "drawingAnimation.xml", limits, d)); break;
      case Grows::Points: ok = bool(xml::readAnimations(t.animation, "animation.xml", limits, d)); break;
      case Grows::Nodes: ok = bool(xml::readSkeletons(t.skeleton, "skeleton.xml", limits, d)); break;
      case Grows::Sprites: ok = bool(xml::readSpriteSheets(t.spriteSheets, "spriteSheets.xml", limits, d)); break;
    }
    if (!ok) {
      state.SkipWithError("the generated file does not read");
      return;
    }
  }
  state.SetComplexityN(state.range(0));
}

// Compiling the documents read once.
void scaling_compile(benchmark::State& state, Grows grows) {
  const Texts t = exportOf(grows, state.range(0));
  const LoadLimits limits;
  Diagnostics d;
  Result<compile::ExportDocuments> docs = read(t, limits, d);
  if (!docs) {
    state.SkipWithError(docs.error().toString().c_str());
    return;
  }
  for (auto _ : state) {
    Diagnostics warnings;
    Result<ProjectData> project = compile::compileProject(*docs, limits, warnings);
    if (!project) {
      state.SkipWithError(project.error().toString().c_str());
      return;
    }
    benchmark::DoNotOptimize(project);
  }
  state.SetComplexityN(state.range(0));
}

#define HRT_SCALING(name, grows)                                                                          \
  BENCHMARK_CAPTURE(scaling_xml, name, grows)->RangeMultiplier(4)->Range(1 << 8, 1 << 16)                  \
      ->Unit(benchmark::kMillisecond)->Complexity(benchmark::oN);                                         \
  BENCHMARK_CAPTURE(scaling_compile, name, grows)->RangeMultiplier(4)->Range(1 << 8, 1 << 16)              \
      ->Unit(benchmark::kMillisecond)->Complexity(benchmark::oN)

HRT_SCALING(exposures, Grows::Exposures);
HRT_SCALING(points, Grows::Points);
HRT_SCALING(nodes, Grows::Nodes);
HRT_SCALING(sprites, Grows::Sprites);

}  // namespace

}  // namespace hrt::bench
