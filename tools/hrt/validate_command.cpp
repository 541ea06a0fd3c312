#include <cstdio>

#include "commands.hpp"
#include "hrt/load.hpp"

namespace hrt::cli {

int runValidate(const ValidateArgs& args) {
  const Diagnostics diagnostics = validateExport(args.input);
  int errors = 0, warnings = 0;
  for (const Diagnostic& d : diagnostics) {
    std::printf("%s\n", d.toString().c_str());
    (d.severity == Severity::Error ? errors : warnings)++;
  }
  std::printf("%s: %d error(s), %d warning(s)\n", args.input.c_str(), errors, warnings);
  return errors ? kExitInvalid : kExitOk;
}

}  // namespace hrt::cli
