// Drives the interactive viewer (its real UI loop, ImGui windows and overlays included) under
// Xvfb with a --script: open, play, pause, switch clip (crossfading), attach a prop, reload on change, and load
// errors shown instead of crashing. The state the viewer prints at exit is checked.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "viewer/viewer_process.hpp"

namespace hrt {
namespace {

namespace fs = std::filesystem;

const std::string kDemo = std::string(HRT_SOURCE_DIR) + "/examples/demo";

test::ViewerRun runScript(const std::string& exportPath, const std::string& script) {
  const std::optional<std::string> prefix = test::displayPrefix();
#ifdef HRT_VIEWER_PATH
  return test::runCommand(*prefix + HRT_VIEWER_PATH + " " + (exportPath.empty() ? "" : test::quoted(exportPath)) +
                          " --script " + test::quoted(script));
#else
  (void)prefix, (void)exportPath, (void)script;
  return {};
#endif
}

// The value of `key` in the "hrt-viewer: state: …" line.
std::string stateValue(const std::string& output, const std::string& key) {
  std::smatch m;
  if (!std::regex_search(output, m, std::regex("state: .*\\b" + key + "=(\\S*)"))) return "<no state line>";
  return m[1];
}

#define SKIP_WITHOUT_DISPLAY()                                                                                  \
  if (!test::displayPrefix()) GTEST_SKIP() << "no X display and no xvfb-run/Xvfb (scripts/install-deps.sh installs " \
                                              "xvfb), or no viewer built"

TEST(ViewerUi, PlaysPausesSwitchesClipsAndPlaysSounds) {
  SKIP_WITHOUT_DISPLAY();
  const fs::path shot = fs::temp_directory_path() / ("hrt_viewer_ui_" + std::to_string(getpid()) + ".png");
  // Hop_Walk has a sound at frame 5; 60 UI frames at 1/60 s and 24 fps play 24 frames, a full loop.
  const test::ViewerRun r = runScript(kDemo,
                                      "wait 2; play; wait 30; pause; clip Hop_Walk; seek 1; play; wait 60; pause; "
                                      "step 1; overlays on; select Hop_Head; prop Hop_Props 0; wait 3; screenshot " +
                                          shot.string() + "; crossfade 0.5; mode pingpong; speed 2; clip Hop_Wave; play; wait 10");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(stateValue(r.output, "clip"), "Hop_Wave") << r.output;
  EXPECT_EQ(stateValue(r.output, "playing"), "1") << r.output;
  // 11 updates of 1/60 s into a 0.5 s fade (fades run on real time, not the clip's speed).
  EXPECT_EQ(stateValue(r.output, "fading"), "1") << r.output;
  EXPECT_EQ(stateValue(r.output, "props"), "1") << r.output;   // the prop follows to the new clip
  EXPECT_GE(std::stoi(stateValue(r.output, "sounds").c_str() + 0), 1) << r.output;
  EXPECT_EQ(stateValue(r.output, "error"), "none") << r.output;
  EXPECT_TRUE(fs::exists(shot)) << r.output;
  EXPECT_GT(fs::file_size(shot), 10000u);   // the window with the UI, not an empty image
  fs::remove(shot);
}

TEST(ViewerUi, LoadErrorsAreShownNotFatal) {
  SKIP_WITHOUT_DISPLAY();
  const fs::path dir = fs::temp_directory_path() / ("hrt_viewer_bad_" + std::to_string(getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "stage.xml") << "<stages><stage name=\"x\"><play";   // truncated XML
  const test::ViewerRun r = runScript(dir.string(), "wait 3; play; step 1; clip Nothing; open " +
                                                        (dir / "missing").string() + "; wait 3");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(stateValue(r.output, "clip"), "") << r.output;
  EXPECT_NE(stateValue(r.output, "error"), "none") << r.output;
  fs::remove_all(dir);
}

TEST(ViewerUi, ReloadsWhenTheExportChangesOnDisk) {
  SKIP_WITHOUT_DISPLAY();
  const fs::path dir = fs::temp_directory_path() / ("hrt_viewer_reload_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::copy(kDemo, dir, fs::copy_options::recursive);
  // Once the viewer shows the export (it writes a screenshot as the sign), stage.xml is replaced by
  // one where Hop_Idle is renamed.
  std::ifstream in(dir / "stage.xml");
  std::string stage((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::ofstream(dir / "stage.next") << std::regex_replace(stage, std::regex("Hop_Idle"), "Hop_Rest");
  const std::string marker = test::quoted((dir / "shown.png").string());
  const std::string change = "(for i in $(seq 200); do [ -f " + marker + " ] && break; sleep 0.1; done; mv " +
                             test::quoted((dir / "stage.next").string()) + " " + test::quoted((dir / "stage.xml").string()) +
                             ") & ";
#ifdef HRT_VIEWER_PATH
  const test::ViewerRun r = test::runCommand(change + *test::displayPrefix() + HRT_VIEWER_PATH + " " +
                                             test::quoted(dir.string()) + " --script 'clip Hop_Wave; screenshot " +
                                             (dir / "shown.png").string() + "; wait-reload 15; print; wait 2'");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(stateValue(r.output, "reloads"), "1") << r.output;
  EXPECT_EQ(stateValue(r.output, "clip"), "Hop_Wave") << r.output;   // the clip shown is kept
  EXPECT_NE(r.output.find("reloading"), std::string::npos);
  EXPECT_NE(r.output.find("Hop_Rest"), std::string::npos) << "the reloaded export lists the renamed clip";
#endif
  fs::remove_all(dir);
}

}  // namespace
}  // namespace hrt

namespace hrt {
namespace {

// --gpu-skinning, --step and --skin reach the interactive viewer, not only screenshot mode
// (issue 13, #9), and a bad --skin or --resolution is reported, not dropped.
TEST(ViewerUi, DrawOptionsAndLooksApplyInteractively) {
  SKIP_WITHOUT_DISPLAY();
#ifdef HRT_VIEWER_PATH
  const std::optional<std::string> prefix = test::displayPrefix();
  const test::ViewerRun r = test::runCommand(*prefix + HRT_VIEWER_PATH + " " + test::quoted(kDemo) +
                                             " --clip Hop_Walk --gpu-skinning --step 7 --script " + test::quoted("wait 2"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(stateValue(r.output, "gpu"), "1") << r.output;
  EXPECT_EQ(stateValue(r.output, "step"), "7") << r.output;
  const test::ViewerRun bad = test::runCommand(*prefix + HRT_VIEWER_PATH + " " + test::quoted(kDemo) +
                                               " --clip Hop_Walk --skin Nope=Never --resolution nope --script " +
                                               test::quoted("wait 2"));
  ASSERT_EQ(bad.status, 0) << bad.output;
  EXPECT_NE(bad.output.find("--skin 'Nope=Never': clip 'Hop_Walk' has no skin group 'Nope'"), std::string::npos)
      << bad.output;
  EXPECT_NE(bad.output.find("--resolution: no resolution named 'nope'"), std::string::npos) << bad.output;
#endif
}

}  // namespace
}  // namespace hrt
