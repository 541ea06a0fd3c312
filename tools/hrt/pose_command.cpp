#include <cstdio>
#include <filesystem>

#include "commands.hpp"
#include "load_or_report.hpp"
#include "report/pose_report.hpp"

namespace hrt::cli {

int runPose(const PoseArgs& args) {
  auto loaded = loadOrReport(args.input);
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
  options.meshStep = args.meshStep;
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

}  // namespace hrt::cli
