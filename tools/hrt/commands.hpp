// The hrt CLI's subcommands. Exit codes: 0 success, 1 the export has errors (validate, which
// counts an export it cannot read at all among them), 2 bad usage or, for the other commands, an
// export that cannot be loaded.
#pragma once

#include <cstdint>
#include <cstddef>
#include <string>
#include <vector>

namespace hrt::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitInvalid = 1;
inline constexpr int kExitFailure = 2;

struct InfoArgs {
  std::string input;
  bool clipsOnly = false;
};
int runInfo(const InfoArgs& args);

struct ValidateArgs {
  std::string input;
};
int runValidate(const ValidateArgs& args);

struct PoseArgs {
  std::string input, clip, resolution, frames;
  int meshStep = 4;
  std::vector<std::string> skins;   // GROUP=SKIN
};
int runPose(const PoseArgs& args);

struct ConvertArgs {
  std::string input, output;
  bool embedTextures = false;
  uint32_t maxTextureSide = 0;   // 0: sheets as they are
};
int runConvert(const ConvertArgs& args);

struct RenderArgs {
  std::string input, clip, frame, frames, resolution, size, view, background = "transparent", output,
      contactSheet;
  std::vector<std::string> skins;
  int step = 20;
  double fps = 0;
  uint32_t maxTextureSide = 0;
};
int runRender(const RenderArgs& args);

struct PlayArgs {
  std::string input, clip, mode = "loop", range;
  std::vector<std::string> then;   // clips queued after it
  std::vector<double> markers;     // marker frames (their id is the frame)
  uint32_t passes = 0;
  bool reverse = false, wholeFrames = false, json = false;
  double seconds = 2, rate = 60, speed = 1, fps = 0;
};
int runPlay(const PlayArgs& args);

struct BenchArgs {
  std::string input, clip;   // clip: empty = the first stage clip
  int step = 20;
  unsigned threads = 1;
  bool json = false;
  int repetitions = 7;
  double minTimeMs = 100;    // per repetition
  size_t crowd = 2000;       // instances in the crowd measurement
};
int runBench(const BenchArgs& args);

}  // namespace hrt::cli
