#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "hrt/load.hpp"
#include "progress.hpp"

namespace hrt::cli {

namespace {

struct ValidateArgs {
  std::string input;
};

int runValidate(const ValidateArgs& args) {
  Progress progress;
  progress.phase("validating " + args.input);
  const Diagnostics diagnostics = validateExport(args.input);
  progress.clear();
  int errors = 0, warnings = 0;
  for (const Diagnostic& d : diagnostics) {
    std::printf("%s\n", d.toString().c_str());
    (d.severity == Severity::Error ? errors : warnings)++;
  }
  std::printf("%s: %d error(s), %d warning(s)\n", args.input.c_str(), errors, warnings);
  return errors ? kExitInvalid : kExitOk;
}

const RegisterCommand kValidate{{20, "validate", "Report every problem of an export with file:line", [](CLI::App& cmd) {
  auto args = std::make_shared<ValidateArgs>();
  addExportArgument(cmd, args->input);
  return std::function<int()>([args] { return runValidate(*args); });
}}};

}  // namespace

}  // namespace hrt::cli
