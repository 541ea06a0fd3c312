#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "hrt/convert.hpp"
#include "load_or_report.hpp"

namespace hrt::cli {

namespace {

struct ConvertArgs {
  std::string input, output;
  bool embedTextures = false;
  bool keepCurveNames = false;
  uint32_t maxTextureSide = 0;   // 0: sheets as they are
  std::vector<std::string> clips;   // empty: every clip
};

int runConvert(const ConvertArgs& args) {
  LoadOptions loadOptions;
  loadOptions.maxTextureSide = args.maxTextureSide;
  loadOptions.clips = args.clips;
  Progress progress;
  auto loaded = loadOrReport(args.input, loadOptions, &progress);
  if (!loaded) return kExitFailure;
  ConvertOptions options;
  options.embedTextures = args.embedTextures;
  options.keepCurveNames = args.keepCurveNames;
  progress.phase("writing " + args.output);
  Status s = writeCompiledProject(*loaded->project, args.output, options);
  progress.clear();
  if (!s) {
    std::fprintf(stderr, "hrt: error: %s\n", s.error().toString().c_str());
    return kExitFailure;
  }
  std::error_code ec;
  const auto size = std::filesystem::file_size(args.output, ec);
  std::printf("%s: %zu clips, %ju bytes%s\n", args.output.c_str(), loaded->project->clips.size(),
              static_cast<uintmax_t>(size), args.embedTextures ? " (textures embedded)" : "");
  return kExitOk;
}

const RegisterCommand kConvert{{40, "convert", "Compile an export into one verified binary .hrt file", [](CLI::App& cmd) {
  auto args = std::make_shared<ConvertArgs>();
  addExportArgument(cmd, args->input);
  cmd.add_option("-o,--output", args->output, "output .hrt file")->required();
  cmd.add_flag("--embed-textures", args->embedTextures, "store the sheet PNGs in the file");
  cmd.add_flag("--keep-curve-names", args->keepCurveNames,
               "keep the timed values' names, and so every copy of a curve (default: equal curves shared)");
  addMaxTextureSideOption(cmd, args->maxTextureSide, "repack sheets larger than N pixels a side into pages of at most N");
  cmd.add_option("--clip", args->clips,
                 "keep only this stage or props clip and what it plays (repeatable; default: every clip)")
      ->allow_extra_args(false);   // one name per --clip: "--clip A EXPORT" leaves EXPORT alone
  return std::function<int()>([args] { return runConvert(*args); });
}}};

}  // namespace

}  // namespace hrt::cli
