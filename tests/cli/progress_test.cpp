// Commands that run for more than a moment show progress on a terminal and stay quiet when their
// output is piped (issue 14 item 7). The terminal is a pseudo-terminal made by util-linux's
// `script`; without it the terminal case is skipped.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "cli/cli_run.hpp"
#include "io/io_test_helpers.hpp"

namespace hrt::testing {
namespace {

const std::string kDemo = std::string(HRT_SOURCE_DIR) + "/examples/demo";

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// Runs the CLI with standard output and error on a pseudo-terminal; returns what it showed.
CliRun runOnTerminal(const std::string& args) {
  const std::string command = std::string(HRT_CLI_PATH) + " " + args;
  CliRun r{-1, {}};
  FILE* pipe = popen(("script -qec " + quoted(command) + " /dev/null").c_str(), "r");
  if (!pipe) return r;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, pipe)) > 0) r.out.append(buf, n);
  const int status = pclose(pipe);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

TEST(Progress, ShownOnATerminalAndErasedBeforeTheResult) {
  if (std::system("command -v script >/dev/null 2>&1") != 0) GTEST_SKIP() << "util-linux's script is not installed";
  TempDir dir;
  const std::string gif = dir / "walk.gif";
  const CliRun r = runOnTerminal("render " + quoted(kDemo) + " --clip Hop_Walk --size 48x48 -o " + quoted(gif));
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(contains(r.out, "\rloading ")) << r.out;
  EXPECT_TRUE(contains(r.out, "rendering (encoding) 16/16")) << r.out;
  // The result line starts on a line of its own, after the progress was erased.
  const size_t result = r.out.find(gif + ": 16 frames");
  ASSERT_NE(result, std::string::npos) << r.out;
  EXPECT_EQ(r.out[result - 1], '\r') << r.out;
  EXPECT_EQ(r.out.find("rendering", result), std::string::npos) << r.out;

  const CliRun v = runOnTerminal("validate " + quoted(kDemo));
  EXPECT_EQ(v.status, 0) << v.out;
  EXPECT_TRUE(contains(v.out, "\rvalidating ")) << v.out;
}

TEST(Progress, QuietWhenPiped) {
  TempDir dir;
  const std::string gif = dir / "walk.gif";
  const CliRun r = runCli("render " + quoted(kDemo) + " --clip Hop_Walk --size 48x48 -o " + quoted(gif), true);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_FALSE(contains(r.out, "\r")) << r.out;
  EXPECT_FALSE(contains(r.out, "rendering")) << r.out;
  const CliRun c = runCli("convert " + quoted(kDemo) + " -o " + quoted(dir / "demo.hrt"), true);
  ASSERT_EQ(c.status, 0) << c.out;
  EXPECT_FALSE(contains(c.out, "\r")) << c.out;
}

}  // namespace
}  // namespace hrt::testing
