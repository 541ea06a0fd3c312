// hrt: command-line tools over the library. The commands register themselves from their own
// files (commands.hpp); main only builds the parser from them and runs the one chosen.
#include <CLI/CLI.hpp>

#include <algorithm>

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

  std::vector<CommandSpec>& commands = registeredCommands();
  std::stable_sort(commands.begin(), commands.end(),
                   [](const CommandSpec& a, const CommandSpec& b) { return a.order < b.order; });
  std::vector<std::pair<CLI::App*, std::function<int()>>> runs;
  for (const CommandSpec& spec : commands) {
    CLI::App* command = app.add_subcommand(spec.name, spec.summary);
    runs.emplace_back(command, spec.define(*command));
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitFailure;
  }
  for (auto& [command, run] : runs) {
    if (*command) return run();
  }
  return kExitFailure;
}
