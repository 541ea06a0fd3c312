// hrt convert and hrt render into a read-only folder and onto a full disk: a non-zero exit, a
// message naming the output and the reason, the previous output intact, no temporary left.
#include <gtest/gtest.h>

#include <filesystem>

#include "io/io_test_helpers.hpp"
#include "io/restricted_child.hpp"

namespace hrt::testing {
namespace {

namespace fs = std::filesystem;

// The CLI and the demo copied into a folder everyone can read, so an unprivileged child (the
// read-only case as root) can run them whatever the permissions of the build tree.
struct Workspace {
  TempDir dir;
  std::string cli = dir / "bin/hrt";
  std::string demo = dir / "demo";
  fs::path out = dir.path() / "out";
  Workspace() {
    fs::permissions(dir.path(), fs::perms(0755));
    fs::create_directories(dir.path() / "bin");
    fs::copy_file(HRT_CLI_PATH, cli);
    fs::permissions(cli, fs::perms(0755));
    copyReadableByAll(fs::path(HRT_SOURCE_DIR) / "examples" / "demo", demo);
    fs::create_directories(out);
  }
  ~Workspace() {
    std::error_code ec;
    fs::permissions(out, fs::perms(0755), ec);
  }
};

struct Command {
  const char* what;
  std::string output;             // file name in out/
  std::vector<std::string> args;  // after the CLI path; "OUT" stands for the output path
};

std::vector<Command> writingCommands() {
  return {
      {"convert", "demo.hrt", {"convert", "DEMO", "-o", "OUT"}},
      {"convert embedded", "demo.hrt", {"convert", "DEMO", "--embed-textures", "-o", "OUT"}},
      {"render PNG", "frame.png", {"render", "DEMO", "--clip", "Hop_Idle", "--frame", "3", "--size", "200x200", "-o", "OUT"}},
      {"render GIF", "idle.gif", {"render", "DEMO", "--clip", "Hop_Idle", "--frames", "1..6", "--size", "200x200", "-o", "OUT"}},
      {"contact sheet", "sheet.png",
       {"render", "DEMO", "--clip", "Hop_Walk", "--frames", "1..4", "--size", "100x100", "--contact-sheet", "2x2", "-o", "OUT"}},
  };
}

void expectCleanFailure(Restriction restriction, const char* reason) {
  for (const Command& c : writingCommands()) {
    SCOPED_TRACE(c.what);
    Workspace w;
    const std::string out = (w.out / c.output).string();
    writeFile(out, "previous contents");
    if (restriction == Restriction::ReadOnlyDir) fs::permissions(w.out, fs::perms(0555));
    std::vector<std::string> argv = {w.cli};
    for (const std::string& a : c.args) argv.push_back(a == "OUT" ? out : a == "DEMO" ? w.demo : a);
    const ChildOutcome run = runProgramRestricted(restriction, argv);
    ASSERT_TRUE(run.started) << run.output;
    EXPECT_EQ(run.exitCode, 2) << run.output;
    EXPECT_NE(run.output.find("hrt: error: " + out + ": cannot "), std::string::npos) << run.output;
    EXPECT_NE(run.output.find(reason), std::string::npos) << run.output;
    EXPECT_EQ(readFile(out), "previous contents");
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(w.out)) names.push_back(e.path().filename().string());
    EXPECT_EQ(names, std::vector<std::string>{c.output}) << "a temporary file was left behind";
  }
}

TEST(CliPartialWrites, IntoAReadOnlyFolder) { expectCleanFailure(Restriction::ReadOnlyDir, "Permission denied"); }

TEST(CliPartialWrites, OntoAFullDisk) { expectCleanFailure(Restriction::FullDisk, "File too large"); }

// The same commands succeed without the restriction (so the failures above are the restriction's).
TEST(CliPartialWrites, TheCommandsWriteTheirOutputOtherwise) {
  for (const Command& c : writingCommands()) {
    SCOPED_TRACE(c.what);
    Workspace w;
    const std::string out = (w.out / c.output).string();
    writeFile(out, "previous contents");
    std::string cmd = w.cli;
    for (const std::string& a : c.args) cmd += " '" + (a == "OUT" ? out : a == "DEMO" ? w.demo : a) + "'";
    ASSERT_EQ(std::system((cmd + " >/dev/null").c_str()), 0) << cmd;
    EXPECT_GT(readFile(out).size(), 1000u) << "the output is smaller than the full-disk limit";
  }
}

}  // namespace
}  // namespace hrt::testing
