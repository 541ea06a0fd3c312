#include "commands.hpp"

namespace hrt::cli {

std::vector<CommandSpec>& registeredCommands() {
  static std::vector<CommandSpec> commands;   // filled by static RegisterCommand objects before main
  return commands;
}

void addExportArgument(CLI::App& command, std::string& input) {
  command.add_option("EXPORT", input, "export folder, .tbg or .hrt")->required();
}

CLI::Option* addClipOption(CLI::App& command, std::string& clip, const char* what) {
  return command.add_option("--clip", clip, what);
}

void addResolutionOption(CLI::App& command, std::string& resolution) {
  command.add_option("--resolution", resolution, "sheet resolution (default: the first listed)");
}

void addSkinOption(CLI::App& command, std::vector<std::string>& skins) {
  command.add_option("--skin", skins, "GROUP=SKIN (repeatable)")->allow_extra_args(false);   // "--skin a=b EXPORT"
}

void addStepOption(CLI::App& command, int& step) {
  command.add_option("--step", step, "discretization step of deformed drawings")
      ->check(CLI::Range(1, 200))
      ->capture_default_str();
}

void addFpsOption(CLI::App& command, double& fps) {
  // Checked by the command, which says what it does with a rate that is not positive.
  command.add_option("--fps", fps, "frames of the clip per second (default: the export's, else 24)");
}

void addMaxTextureSideOption(CLI::App& command, uint32_t& side, const char* what) {
  command.add_option("--max-texture-side", side, what)->check(CLI::Range(16u, 65536u));
}

void addJsonFlag(CLI::App& command, bool& json, const char* what) { command.add_flag("--json", json, what); }

}  // namespace hrt::cli
