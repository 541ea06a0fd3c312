// The hrt command line: exit codes, errors on stderr, .tbg archives read like folders.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <sys/wait.h>

#include <nlohmann/json.hpp>

#include "binary/format.hpp"
#include "hrt/hrt.h"
#include "cli/cli_run.hpp"
#include "io/io_test_helpers.hpp"

namespace hrt {
namespace {

namespace fs = std::filesystem;

using testing::CliRun;
using testing::quoted;
CliRun hrt(const std::string& args, bool withStderr = false) { return testing::runCli(args, withStderr); }

const std::string kDemo = std::string(HRT_SOURCE_DIR) + "/examples/demo";

// Zips a folder into a .tbg (stored entries, as Harmony writes them).
void zipFolder(const fs::path& folder, const std::string& archive) {
  std::vector<testing::ZipEntry> entries;
  for (const auto& e : fs::recursive_directory_iterator(folder)) {
    if (!e.is_regular_file()) continue;
    entries.push_back({fs::relative(e.path(), folder).generic_string(), testing::readFile(e.path()), false});
  }
  testing::writeZip(archive, entries);
}

TEST(Cli, InfoValidateAndPoseOnTheDemoExport) {
  CliRun info = hrt("info " + quoted(kDemo));
  EXPECT_EQ(info.status, 0);
  EXPECT_NE(info.out.find("Hop_Idle"), std::string::npos);
  CliRun clips = hrt("info --clips " + quoted(kDemo));
  EXPECT_EQ(clips.out, "Hop_Idle\nHop_Walk\nHop_Wave\nHop_Props\n");
  CliRun validate = hrt("validate " + quoted(kDemo));
  EXPECT_EQ(validate.status, 0) << validate.out;
  CliRun pose = hrt("pose " + quoted(kDemo) + " --clip Hop_Idle --frames 1,2..3");
  EXPECT_EQ(pose.status, 0);
  EXPECT_EQ(pose.out.rfind("{\"export\":\"demo\",\"clip\":\"Hop_Idle\",\"kind\":\"stage\"", 0), 0u) << pose.out.substr(0, 200);
  EXPECT_NE(pose.out.find("{\"frame\":3,"), std::string::npos);
}

TEST(Cli, VersionNamesTheLibraryAndTheFormat) {
  CliRun version = hrt("--version");
  EXPECT_EQ(version.status, 0);
  const std::string expected = "hrt " + std::to_string(HRT_VERSION_MAJOR) + "." + std::to_string(HRT_VERSION_MINOR) +
                               "." + std::to_string(HRT_VERSION_PATCH) + "\n.hrt format " +
                               std::to_string(binary::kMajorVersion) + "." + std::to_string(binary::kMinorVersion) + "\n";
  EXPECT_EQ(version.out.rfind(expected, 0), 0u) << version.out;
  // Then at most the git revision, on a line of its own.
  const std::string rest = version.out.substr(std::min(expected.size(), version.out.size()));
  EXPECT_TRUE(rest.empty() || (rest.rfind("git ", 0) == 0 && rest.find('\n') == rest.size() - 1)) << rest;
}

TEST(Cli, PlayPrintsEventsAtTheirTimes) {
  CliRun run = hrt("play " + quoted(kDemo) + " --clip Hop_Wave --mode once --then Hop_Walk --seconds 1.6 --json");
  ASSERT_EQ(run.status, 0) << run.out;
  const auto json = nlohmann::json::parse(run.out);
  std::vector<std::string> seen;
  for (const auto& e : json["events"]) seen.push_back(e["event"].get<std::string>() + ":" + e["clip"].get<std::string>());
  EXPECT_EQ(seen, (std::vector<std::string>{"started:Hop_Wave", "ended:Hop_Wave", "started:Hop_Walk", "sound:Hop_Walk",
                                            "looped:Hop_Walk"}));
  // Wave is 20 frames at 24 fps; the walk's sound is at its frame 5, 4 frames later.
  EXPECT_NEAR(json["events"][1]["time"].get<double>(), 20.0 / 24, 1e-9);
  EXPECT_NEAR(json["events"][3]["time"].get<double>(), 24.0 / 24, 1e-9);
  EXPECT_NE(json["events"][3]["detail"].get<std::string>().find("audio/hop.wav"), std::string::npos);
  EXPECT_EQ(json["final_clip"], "Hop_Walk");

  CliRun bad = hrt("play " + quoted(kDemo) + " --clip Hop_Props", true);
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.out.find("props clip"), std::string::npos) << bad.out;
  // It reads only the clips it plays: an unknown one is refused at load, naming the export's clips.
  CliRun unknown = hrt("play " + quoted(kDemo) + " --clip Hop_Wave --then Hop_Jump", true);
  EXPECT_EQ(unknown.status, 2);
  EXPECT_NE(unknown.out.find("Hop_Jump"), std::string::npos) << unknown.out;
  EXPECT_NE(unknown.out.find("Hop_Walk"), std::string::npos) << unknown.out;
}

TEST(Cli, ErrorsGoToStderrWithExitCodes) {
  CliRun missing = hrt("info /nonexistent/export", true);
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.out.find("hrt: error:"), std::string::npos) << missing.out;
  CliRun noClip = hrt("pose " + quoted(kDemo) + " --clip Nope", true);
  EXPECT_EQ(noClip.status, 2);
  EXPECT_NE(noClip.out.find("no clip named 'Nope'"), std::string::npos) << noClip.out;
  CliRun badFrames = hrt("pose " + quoted(kDemo) + " --clip Hop_Idle --frames 1,x", true);
  EXPECT_EQ(badFrames.status, 2);
  CliRun usage = hrt("frobnicate", true);
  EXPECT_EQ(usage.status, 2);
}

TEST(Cli, ValidateExitsOneOnErrors) {
  testing::TempDir dir;
  for (const auto& e : fs::directory_iterator(kDemo)) {
    fs::copy(e.path(), dir.path() / e.path().filename(), fs::copy_options::recursive);
  }
  std::string skeleton = testing::readFile(dir.path() / "skeleton.xml");
  // Hop_Body (id 31) is a descendant of Hop_MASTER (id 0): this link closes a cycle.
  skeleton.insert(skeleton.find("</links>"), "<link in=\"31\" out=\"0\"/>\n");
  testing::writeFile(dir.path() / "skeleton.xml", skeleton);
  CliRun r = hrt("validate " + quoted(dir.str()));
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("skeleton.xml:"), std::string::npos) << r.out;
}

// README: validate exits 1 for an export it cannot read at all (it has errors) and 2 only for usage.
TEST(Cli, ValidateExitCodesAreTheReadmes) {
  testing::TempDir dir;
  testing::writeFile(dir / "empty.tbg", "");
  testing::writeFile(dir / "notanexport/readme.txt", "hello");
  for (const std::string& path : {std::string("/nonexistent/export"), dir / "empty.tbg", dir / "notanexport"}) {
    CliRun r = hrt("validate " + quoted(path), true);
    EXPECT_EQ(r.status, 1) << path << "\n" << r.out;
    EXPECT_NE(r.out.find("error"), std::string::npos) << r.out;
  }
  EXPECT_EQ(hrt("validate", true).status, 2);
  EXPECT_EQ(hrt("validate " + quoted(kDemo) + " --bogus", true).status, 2);
}

TEST(Cli, TbgArchiveGivesTheSamePoseAsItsFolder) {
  testing::TempDir dir;
  const std::string tbg = dir / "demo.tbg";
  zipFolder(kDemo, tbg);
  for (const char* clip : {"Hop_Idle", "Hop_Walk", "Hop_Props"}) {
    CliRun folder = hrt("pose " + quoted(kDemo) + " --clip " + clip);
    CliRun archive = hrt("pose " + quoted(tbg) + " --clip " + clip);
    ASSERT_EQ(archive.status, 0);
    EXPECT_EQ(folder.out, archive.out) << clip;
  }
}

TEST(Cli, ConvertedFileGivesByteIdenticalPoses) {
  testing::TempDir dir;
  const std::string hrtFile = dir / "demo.hrt";   // same stem as the folder: same "export" field
  CliRun convert = hrt("convert " + quoted(kDemo) + " -o " + quoted(hrtFile));
  ASSERT_EQ(convert.status, 0) << convert.out;
  CliRun info = hrt("info " + quoted(hrtFile));
  EXPECT_NE(info.out.find("compiled hrt file, format 1.1"), std::string::npos) << info.out;
  for (const char* clip : {"Hop_Idle", "Hop_Walk", "Hop_Wave", "Hop_Props"}) {
    CliRun folder = hrt("pose " + quoted(kDemo) + " --clip " + clip);
    CliRun compiled = hrt("pose " + quoted(hrtFile) + " --clip " + clip);
    ASSERT_EQ(compiled.status, 0);
    EXPECT_EQ(folder.out, compiled.out) << clip;
  }
  CliRun validate = hrt("validate " + quoted(hrtFile));
  EXPECT_EQ(validate.status, 0) << validate.out;
  testing::writeFile(hrtFile, testing::readFile(hrtFile).substr(0, 100));
  CliRun truncated = hrt("info " + quoted(hrtFile), true);
  EXPECT_EQ(truncated.status, 2);
  EXPECT_NE(truncated.out.find("at byte"), std::string::npos) << truncated.out;
}

TEST(Cli, ConvertKeepsTheClipsNamed) {
  testing::TempDir dir;
  const std::string out = dir / "walk.hrt";
  // --clip takes one name each time, before or after the export.
  CliRun convert = hrt("convert --clip Hop_Walk " + quoted(kDemo) + " --clip Hop_Props -o " + quoted(out));
  ASSERT_EQ(convert.status, 0) << convert.out;
  EXPECT_NE(convert.out.find(": 2 clips,"), std::string::npos) << convert.out;
  CliRun clips = hrt("info --clips " + quoted(out));
  EXPECT_EQ(clips.out, "Hop_Walk\nHop_Props\n");
  const std::string alone = hrt("pose " + quoted(out) + " --clip Hop_Walk").out;
  const std::string whole = hrt("pose " + quoted(kDemo) + " --clip Hop_Walk").out;
  ASSERT_NE(alone.find(",\"clip\""), std::string::npos) << alone;
  EXPECT_EQ(alone.substr(alone.find(",\"clip\"")), whole.substr(whole.find(",\"clip\"")));   // "export" differs
  CliRun unknown = hrt("convert " + quoted(kDemo) + " --clip 'Hop_%s%n' -o " + quoted(out), true);
  EXPECT_EQ(unknown.status, 2);
  EXPECT_NE(unknown.out.find("no clip named 'Hop_%s%n'; its clips are 'Hop_Idle'"), std::string::npos) << unknown.out;
}

TEST(Cli, TbgSamplesLoadFromTheirArchives) {
  const fs::path samples = testing::samplesDir();
  if (!fs::exists(samples)) GTEST_SKIP() << samples << " not found: sample tests skipped";
  for (const char* name : {"tbg_carcity_manhole", "tbg_carcity_bulldozer", "tbg_sly_character"}) {
    testing::TempDir dir;
    const std::string tbg = dir / (std::string(name) + ".tbg");
    zipFolder(samples / name, tbg);
    CliRun clips = hrt("info --clips " + quoted(tbg));
    ASSERT_EQ(clips.status, 0) << name;
    const std::string first = clips.out.substr(0, clips.out.find('\n'));
    CliRun folder = hrt("pose " + quoted((samples / name).string()) + " --clip " + quoted(first));
    CliRun archive = hrt("pose " + quoted(tbg) + " --clip " + quoted(first));
    EXPECT_EQ(folder.status, 0);
    EXPECT_EQ(folder.out.substr(folder.out.find(",\"clip\"")), archive.out.substr(archive.out.find(",\"clip\"")))
        << name;
  }
}

// hrt bench with few, short repetitions (a quick run): every key, each with a plausible value.
TEST(Cli, BenchPrintsEveryFigureAsJson) {
  CliRun run = hrt("bench " + quoted(kDemo) +
                   " --clip Hop_Walk --json --repetitions 2 --min-time 1 --crowd 12 --threads 2 --step 10");
  ASSERT_EQ(run.status, 0) << run.out;
  const nlohmann::json j = nlohmann::json::parse(run.out, nullptr, false);
  ASSERT_TRUE(j.is_object()) << run.out;
  for (const char* key : {"first_load_ms", "first_load_cpu_ms", "first_load_page_faults", "load_ms", "load_cpu_ms",
                          "load_page_faults", "nodes", "drawn_nodes", "eval_ns_per_frame", "eval_cpu_ns_per_frame",
                          "eval_ns_per_node", "frame_ns", "frame_cpu_ns", "vertices", "upload_bytes_per_frame",
                          "allocations_per_frame",
                          "instance_bytes", "crowd_instances_per_16ms", "crowd_threads",
                          "crowd_instances_per_16ms_one_thread", "first_load_one_clip_ms",
                          "first_load_one_clip_cpu_ms", "first_load_one_clip_page_faults"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  // A fresh process maps its memory anew: its first load faults in more pages than a repeated one.
  EXPECT_GT(j.value("first_load_ms", 0.0), 0);
  EXPECT_GT(j.value("first_load_cpu_ms", 0.0), 0);
  EXPECT_GT(j.value("first_load_page_faults", 0.0), j.value("load_page_faults", 0.0));
  EXPECT_GT(j.value("first_load_one_clip_ms", 0.0), 0);   // Hop_Walk alone (LoadOptions::clips)
  EXPECT_GT(j.value("first_load_one_clip_page_faults", 0.0), 0);
  EXPECT_GT(j.value("eval_cpu_ns_per_frame", 0.0), 0);
  EXPECT_GT(j.value("frame_cpu_ns", 0.0), 0);
  EXPECT_EQ(j.value("clip", ""), "Hop_Walk");
  EXPECT_GT(j.value("load_ms", 0.0), 0);
  const double nodes = j.value("nodes", 0.0);
  EXPECT_GT(nodes, 10);
  EXPECT_GT(j.value("drawn_nodes", 0.0), 0);
  EXPECT_LE(j.value("drawn_nodes", 0.0), nodes);
  const double evalNs = j.value("eval_ns_per_frame", 0.0);
  EXPECT_GT(evalNs, 0);
  EXPECT_NEAR(j.value("eval_ns_per_node", 0.0), evalNs / nodes, 1e-6 * evalNs);
  EXPECT_GT(j.value("frame_ns", 0.0), 0);
  EXPECT_GT(j.value("vertices", 0.0), 4);   // Hop's body is deformed: a mesh, not a quad per draw
  // Hop_Walk keeps its draws and fades its shadow: positions (8 bytes a vertex), masked matte
  // coordinates and colours (4) a frame, far below the whole 28 bytes a vertex plus indices.
  const double vertices = j.value("vertices", 0.0), uploaded = j.value("upload_bytes_per_frame", 0.0);
  EXPECT_GE(uploaded, 8 * vertices);
  EXPECT_LT(uploaded, 16 * vertices);
  if (!j["allocations_per_frame"].is_null()) {   // null: not counted (AddressSanitizer build)
    EXPECT_EQ(j["allocations_per_frame"].get<double>(), 0);
  }
  EXPECT_GT(j.value("instance_bytes", 0.0), nodes * 64);   // at least a world matrix and z per node
  EXPECT_GT(j.value("crowd_instances_per_16ms", 0.0), 0);
  EXPECT_EQ(j.value("crowd_threads", 0), 2);

  CliRun table = hrt("bench " + quoted(kDemo) + " --repetitions 1 --min-time 0 --crowd 2");
  EXPECT_EQ(table.status, 0);
  EXPECT_NE(table.out.find("evaluation per node"), std::string::npos) << table.out;
  EXPECT_EQ(hrt("bench " + quoted(kDemo) + " --clip NoSuchClip --repetitions 1 --min-time 0").status, 2);
}

// hrt bench --compare A.json B.json: B / A for every figure both have; bad files are errors.
TEST(Cli, BenchComparesTwoRuns) {
  using testing::TempDir;
  using testing::writeFile;
  TempDir dir;
  writeFile(dir / "a.json", R"({"clip":"x","frame_ns":2000,"load_ms":4,"only_a":1,"zero":0})");
  writeFile(dir / "b.json", R"({"clip":"y","frame_ns":1000,"load_ms":6,"zero":3})");
  CliRun run = hrt("bench --compare " + quoted(dir / "a.json") + " " + quoted(dir / "b.json"));
  ASSERT_EQ(run.status, 0) << run.out;
  EXPECT_NE(run.out.find("frame_ns"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("0.500x"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("1.500x"), std::string::npos) << run.out;
  EXPECT_EQ(run.out.find("only_a"), std::string::npos) << run.out;   // not in both
  writeFile(dir / "bad.json", "[1, 2");
  EXPECT_EQ(hrt("bench --compare " + quoted(dir / "a.json") + " " + quoted(dir / "bad.json")).status, 2);
  EXPECT_EQ(hrt("bench --compare " + quoted(dir / "a.json") + " " + quoted(dir / "missing.json")).status, 2);
  EXPECT_EQ(hrt("bench --compare " + quoted(dir / "a.json")).status, 2);   // needs two
  EXPECT_EQ(hrt("bench").status, 2);
}

}  // namespace
}  // namespace hrt
