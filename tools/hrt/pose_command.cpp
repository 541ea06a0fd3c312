#include <cstdio>
#include <filesystem>
#include <memory>

#include "commands.hpp"
#include "load_or_report.hpp"
#include "report/pose_report.hpp"

namespace hrt::cli {

namespace {

struct PoseArgs {
  std::string input, clip, resolution, frames;
  int step = 4;
  std::vector<std::string> skins;   // GROUP=SKIN
};

int runPose(const PoseArgs& args) {
  LoadOptions load;
  load.clips = {args.clip};   // an export's other clips are not read (an unknown name lists them)
  auto loaded = loadOrReport(args.input, load);
  if (!loaded) return kExitFailure;
  const Project& project = *loaded->project;
  const Index clip = project.findClip(args.clip);
  if (clip == kNoIndex) {
    std::fprintf(stderr, "hrt: error: %s: no clip named '%s' (try: hrt info --clips %s)\n",
                 args.input.c_str(), args.clip.c_str(), args.input.c_str());
    return kExitFailure;
  }
  report::PoseReportOptions options;
  std::filesystem::path p(args.input);
  options.exportName = (p.has_filename() ? p : p.parent_path()).stem().string();
  options.resolution = args.resolution;
  options.meshStep = args.step;
  if (!args.frames.empty()) {
    auto frames = report::parseFrameList(args.frames);
    if (!frames) {
      std::fprintf(stderr, "hrt: error: %s\n", frames.error().toString().c_str());
      return kExitFailure;
    }
    options.frames = std::move(frames.value());
  }
  for (const std::string& s : args.skins) {
    const size_t eq = s.find('=');
    if (eq == std::string::npos) {
      std::fprintf(stderr, "hrt: error: --skin expects GROUP=SKIN, got '%s'\n", s.c_str());
      return kExitFailure;
    }
    options.skins.emplace_back(s.substr(0, eq), s.substr(eq + 1));
  }
  Result<std::string> json = report::poseReport(project, clip, options);
  if (!json) {
    std::fprintf(stderr, "hrt: error: %s\n", json.error().toString().c_str());
    return kExitFailure;
  }
  std::fwrite(json->data(), 1, json->size(), stdout);
  return kExitOk;
}

const RegisterCommand kPose{{30, "pose", "Evaluate a clip and print the pose as JSON", [](CLI::App& cmd) {
  auto args = std::make_shared<PoseArgs>();
  addExportArgument(cmd, args->input);
  addClipOption(cmd, args->clip)->required();
  addResolutionOption(cmd, args->resolution);
  cmd.add_option("--frames", args->frames, "comma-separated frames and ranges a..b");
  addStepOption(cmd, args->step);
  addSkinOption(cmd, args->skins);
  return std::function<int()>([args] { return runPose(*args); });
}}};

}  // namespace

}  // namespace hrt::cli
