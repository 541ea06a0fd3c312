// The hrt CLI's subcommands. Each command lives in its own file (tools/hrt/*_command.cpp), where
// it registers itself with its name, its options and what runs it (RegisterCommand below): adding
// a command touches nothing else. Options shared by several commands are added through the
// functions below, so that one name keeps one meaning everywhere.
//
// Exit codes: 0 success, 1 the export has errors (validate, which counts an export it cannot read
// at all among them), 2 bad usage or, for the other commands, an export that cannot be loaded.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace hrt::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitInvalid = 1;
inline constexpr int kExitFailure = 2;

// What a command is: its place in `hrt --help`, its name and summary, and `define`, which adds the
// command's options to its CLI::App (binding them to state it owns) and returns what runs it.
struct CommandSpec {
  int order;
  const char* name;
  const char* summary;
  std::function<std::function<int()>(CLI::App& command)> define;
};

// Every registered command, in registration order (main sorts them by `order`).
std::vector<CommandSpec>& registeredCommands();

// A command file registers itself with one static `const RegisterCommand k…{{…}};`.
struct RegisterCommand {
  explicit RegisterCommand(CommandSpec spec) { registeredCommands().push_back(std::move(spec)); }
};

// ---- options shared by several commands: one name, one meaning, one help text --------------
void addExportArgument(CLI::App& command, std::string& input);       // EXPORT (folder, .tbg or .hrt)
CLI::Option* addClipOption(CLI::App& command, std::string& clip, const char* what = "stage or props clip name");
void addResolutionOption(CLI::App& command, std::string& resolution);
void addSkinOption(CLI::App& command, std::vector<std::string>& skins);   // GROUP=SKIN, repeatable
void addStepOption(CLI::App& command, int& step);                    // deformed drawings' grid step
void addFpsOption(CLI::App& command, double& fps);                   // the clip's frames per second
void addMaxTextureSideOption(CLI::App& command, uint32_t& side, const char* what);
void addJsonFlag(CLI::App& command, bool& json, const char* what);

}  // namespace hrt::cli
