#include <cstdio>
#include <filesystem>

#include "commands.hpp"
#include "hrt/convert.hpp"
#include "load_or_report.hpp"

namespace hrt::cli {

int runConvert(const ConvertArgs& args) {
  LoadOptions loadOptions;
  loadOptions.maxTextureSide = args.maxTextureSide;
  auto loaded = loadOrReport(args.input, loadOptions);
  if (!loaded) return kExitFailure;
  ConvertOptions options;
  options.embedTextures = args.embedTextures;
  Status s = writeCompiledProject(*loaded->project, args.output, options);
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

}  // namespace hrt::cli
