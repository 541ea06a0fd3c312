// hrt: command-line tools over the library (info, validate, pose, convert, render, play, bench).
#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "version.hpp"

int main(int argc, char** argv) {
  using namespace hrt::cli;
  CLI::App app{"hrt: Toon Boom Harmony game export runtime tools"};
  app.require_subcommand(1);
  // The text ends in a newline; CLI11 adds one of its own.
  std::string version = versionText();
  version.pop_back();
  app.set_version_flag("--version", version, "print hrt's version, the .hrt format version and the git revision");

  InfoArgs info;
  auto* infoCmd = app.add_subcommand("info", "Summarise an export: clips, skeletons, curves, sheets");
  infoCmd->add_option("EXPORT", info.input, "export folder, .tbg or .hrt")->required();
  infoCmd->add_flag("--clips", info.clipsOnly, "print only the clip names, one per line");

  ValidateArgs validate;
  auto* validateCmd = app.add_subcommand("validate", "Report every problem of an export with file:line");
  validateCmd->add_option("EXPORT", validate.input, "export folder, .tbg or .hrt")->required();

  PoseArgs pose;
  auto* poseCmd = app.add_subcommand("pose", "Evaluate a clip and print the pose as JSON");
  poseCmd->add_option("EXPORT", pose.input, "export folder, .tbg or .hrt")->required();
  poseCmd->add_option("--clip", pose.clip, "stage or props clip name")->required();
  poseCmd->add_option("--resolution", pose.resolution, "sheet resolution (default: the first listed)");
  poseCmd->add_option("--frames", pose.frames, "comma-separated frames and ranges a..b");
  poseCmd->add_option("--mesh-step", pose.meshStep, "discretization step of deformed drawings")
      ->check(CLI::Range(1, 200));
  poseCmd->add_option("--skin", pose.skins, "GROUP=SKIN (repeatable)");

  ConvertArgs convert;
  auto* convertCmd = app.add_subcommand("convert", "Compile an export into one verified binary .hrt file");
  convertCmd->add_option("EXPORT", convert.input, "export folder, .tbg or .hrt")->required();
  convertCmd->add_option("-o,--output", convert.output, "output .hrt file")->required();
  convertCmd->add_flag("--embed-textures", convert.embedTextures, "store the sheet PNGs in the file");
  convertCmd->add_option("--max-texture-side", convert.maxTextureSide,
                         "repack sheets larger than N pixels a side into pages of at most N")
      ->check(CLI::Range(16u, 65536u));

  RenderArgs render;
  auto* renderCmd = app.add_subcommand("render", "Draw frames of a clip to PNG, GIF or a contact sheet");
  renderCmd->add_option("EXPORT", render.input, "export folder, .tbg or .hrt")->required();
  renderCmd->add_option("--clip", render.clip, "stage or props clip name")->required();
  renderCmd->add_option("--frame", render.frame, "one frame (1-based, fractional allowed)");
  renderCmd->add_option("--frames", render.frames, "frames and ranges a..b (default: every frame)");
  renderCmd->add_option("--resolution", render.resolution, "sheet resolution (default: the first listed)");
  renderCmd->add_option("--skin", render.skins, "GROUP=SKIN (repeatable)");
  renderCmd->add_option("--size", render.size, "image size WxH (default: 512 on the longer side)");
  renderCmd->add_option("--view", render.view, "world rectangle x0,y0,x1,y1, y up (default: the clip's bounds)");
  renderCmd->add_option("--background", render.background, "#rrggbb or transparent");
  renderCmd->add_option("--step", render.step, "discretization step of deformed drawings")->check(CLI::Range(1, 200));
  renderCmd->add_option("--fps", render.fps, "GIF frame rate (default: the clip's, else 24)");
  renderCmd->add_option("--contact-sheet", render.contactSheet, "COLSxROWS grid of frames in one PNG");
  renderCmd->add_option("-o,--output", render.output, "out.png, frames_%03d.png or out.gif")->required();
  renderCmd->add_option("--max-texture-side", render.maxTextureSide,
                        "draw from pages of at most N pixels a side, as an engine with that limit would")
      ->check(CLI::Range(16u, 65536u));

  PlayArgs play;
  auto* playCmd = app.add_subcommand("play", "Play a clip as a game would and print its events with their times");
  playCmd->add_option("EXPORT", play.input, "export folder, .tbg or .hrt")->required();
  playCmd->add_option("--clip", play.clip, "stage clip name")->required();
  playCmd->add_option("--then", play.then, "clip queued after it (repeatable)");
  playCmd->add_option("--seconds", play.seconds, "how long to play (default 2)");
  playCmd->add_option("--rate", play.rate, "game updates per second (default 60)");
  playCmd->add_option("--mode", play.mode, "once, loop, pingpong or static (default loop)");
  playCmd->add_option("--passes", play.passes, "loop / ping-pong passes (default 0: forever)");
  playCmd->add_flag("--reverse", play.reverse, "first pass backwards");
  playCmd->add_option("--range", play.range, "frames FIRST..LAST");
  playCmd->add_option("--speed", play.speed, "time multiplier (default 1)");
  playCmd->add_option("--fps", play.fps, "clip frame rate (default: the export's, else 24)");
  playCmd->add_flag("--whole-frames", play.wholeFrames, "floor frames as Toon Boom's Unity plugin");
  playCmd->add_option("--marker", play.markers, "a marker at this frame of --clip (repeatable)");
  playCmd->add_flag("--json", play.json, "print the events as JSON");

  BenchArgs bench;
  auto* benchCmd = app.add_subcommand("bench", "Measure load, evaluation, draw data, memory and crowd size");
  benchCmd->add_option("INPUT", bench.input, "export folder, .tbg or .hrt")->required();
  benchCmd->add_option("--clip", bench.clip, "clip name (default: the first stage clip)");
  benchCmd->add_option("--step", bench.step, "discretization step of deformed drawings")->check(CLI::Range(1, 200));
  benchCmd->add_option("--threads", bench.threads, "threads of the crowd update")->check(CLI::Range(1, 64));
  benchCmd->add_flag("--json", bench.json, "print one JSON object");
  benchCmd->add_option("--repetitions", bench.repetitions, "repetitions per measurement (median)")
      ->check(CLI::Range(1, 1000));
  benchCmd->add_option("--min-time", bench.minTimeMs, "milliseconds per repetition")->check(CLI::Range(0.0, 60000.0));
  benchCmd->add_option("--crowd", bench.crowd, "instances in the crowd measurement")->check(CLI::Range(1, 1000000));

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitFailure;
  }
  if (*infoCmd) return runInfo(info);
  if (*validateCmd) return runValidate(validate);
  if (*poseCmd) return runPose(pose);
  if (*convertCmd) return runConvert(convert);
  if (*renderCmd) return runRender(render);
  if (*playCmd) return runPlay(play);
  if (*benchCmd) return runBench(bench);
  return kExitFailure;
}
