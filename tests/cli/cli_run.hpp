// Running the hrt CLI from tests: its exit code and what it printed.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace hrt::testing {

struct CliRun {
  int status;
  std::string out;
};

// Runs the CLI with arguments (shell-quoted by the caller), capturing stdout; stderr is merged
// when `withStderr`.
inline CliRun runCli(const std::string& args, bool withStderr = false) {
  std::string cmd = std::string(HRT_CLI_PATH) + " " + args + (withStderr ? " 2>&1" : " 2>/dev/null");
  FILE* pipe = popen(cmd.c_str(), "r");
  CliRun r{-1, {}};
  if (!pipe) return r;
  std::array<char, 65536> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) r.out.append(buf.data(), n);
  const int status = pclose(pipe);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

inline std::string quoted(const std::string& s) { return "'" + s + "'"; }

}  // namespace hrt::testing
