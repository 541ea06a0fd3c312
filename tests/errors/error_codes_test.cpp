// Every ErrorCode, provoked through the public C++ API and through the C API, which must give the
// one hrt_status of that code (docs/c-api.md). Runtime errors carry no file location: their text
// is the message alone. OutOfMemory is provoked in tests/oom (each allocation failing in turn, in
// C++ and through hrt_import_open); Internal has no input that provokes it (it marks a bug).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <set>
#include <span>
#include <string>

#include "errors/damaged_export.hpp"
#include "hrt/convert.hpp"
#include "hrt/error.hpp"
#include "hrt/hrt.h"
#include "hrt/hrt_import.h"
#include "hrt/load.hpp"
#include "hrt/open.hpp"
#include "hrt/playback.hpp"
#include "hrt/textures.hpp"
#include "io/io_test_helpers.hpp"
#include "support/scripted_reader.hpp"

namespace hrt::testing {
namespace {

std::string codeText(const Error& e) { return std::string(errorCodeName(e.code)) + ": " + e.toString(); }

// The demo compiled to a .hrt, in memory.
std::string demoHrtBytes() {
  Result<LoadedProject> loaded = loadProject(demoExport().string());
  EXPECT_TRUE(loaded.ok()) << loaded.error().toString();
  if (!loaded) return {};
  TempDir dir;
  const std::string out = (std::filesystem::path(dir.path()) / "demo.hrt").string();
  ConvertOptions options;
  const Status written = writeCompiledProject(*loaded->project, out, options);
  EXPECT_TRUE(written.ok()) << written.error().toString();
  return readFile(out);
}

std::span<const std::byte> bytesOf(const std::string& s) { return std::as_bytes(std::span<const char>(s.data(), s.size())); }

// An instance of the demo, in C++ and in C.
struct Instances {
  Instances() {
    Result<LoadedProject> loaded = loadProject(demoExport().string());
    EXPECT_TRUE(loaded.ok());
    if (loaded) cpp = std::make_unique<ClipInstance>(loaded->project);
    EXPECT_EQ(hrt_import_open(demoExport().c_str(), nullptr, &project), HRT_OK) << hrt_last_error();
    if (project) {
      EXPECT_EQ(hrt_instance_create(project, &c), HRT_OK) << hrt_last_error();
    }
  }
  ~Instances() {
    if (c) hrt_instance_destroy(c);
    if (project) hrt_project_release(project);
  }
  std::unique_ptr<ClipInstance> cpp;
  hrt_project* project = nullptr;
  hrt_instance* c = nullptr;
};

hrt_status importOpen(const std::string& path, const hrt_open_options* options = nullptr) {
  hrt_project* project = nullptr;
  const hrt_status s = hrt_import_open(path.c_str(), options, &project);
  if (project) hrt_project_release(project);
  return s;
}

// Loading `damaged` fails with `code` in C++ and with `status` through hrt_import_open; the error.
Error expectLoadFails(const DamagedExport& damaged, ErrorCode code, hrt_status status) {
  Result<LoadedProject> loaded = damaged.load();
  EXPECT_FALSE(loaded.ok());
  if (loaded) return {};
  EXPECT_EQ(loaded.error().code, code) << codeText(loaded.error());
  EXPECT_EQ(importOpen(damaged.root()), status) << hrt_last_error();
  return loaded.error();
}

// Expects a runtime error: `code`, no location, a text that is the message alone.
void expectRuntime(const Status& s, ErrorCode code) {
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().code, code) << codeText(s.error());
  EXPECT_TRUE(s.error().where.file.empty()) << s.error().where.file;
  EXPECT_EQ(s.error().toString(), s.error().message);
  EXPECT_EQ(s.error().toString().find("<input>"), std::string::npos);
}

TEST(ErrorCodes, EveryCodeHasItsOwnNameAndItsOwnStatusName) {
  std::set<std::string> names, statusNames;
  for (int c = 0; c <= static_cast<int>(ErrorCode::Internal); ++c) names.insert(errorCodeName(static_cast<ErrorCode>(c)));
  EXPECT_EQ(names.size(), 11u);
  EXPECT_EQ(names.count("unknown"), 0u);
  EXPECT_STREQ(errorCodeName(static_cast<ErrorCode>(200)), "unknown");
  // The C statuses, old and new: every one named, each name once.
  for (hrt_status s = HRT_OK; s <= HRT_ERROR_LIMIT; ++s) statusNames.insert(hrt_status_name(s));
  EXPECT_EQ(statusNames.size(), static_cast<size_t>(HRT_ERROR_LIMIT + 1));
  EXPECT_STREQ(hrt_status_name(HRT_ERROR_IO), "HRT_ERROR_IO");
  EXPECT_STREQ(hrt_status_name(HRT_ERROR_PARSE), "HRT_ERROR_PARSE");
  EXPECT_STREQ(hrt_status_name(HRT_ERROR_INCONSISTENT), "HRT_ERROR_INCONSISTENT");
  EXPECT_STREQ(hrt_status_name(HRT_ERROR_CORRUPT), "HRT_ERROR_CORRUPT");
  EXPECT_STREQ(hrt_status_name(HRT_ERROR_LIMIT), "HRT_ERROR_LIMIT");
  // The numbers of the C ABI do not move.
  EXPECT_EQ(HRT_ERROR_INVALID_ARGUMENT, 1);
  EXPECT_EQ(HRT_ERROR_LOAD, 2);
  EXPECT_EQ(HRT_ERROR_NOT_FOUND, 3);
  EXPECT_EQ(HRT_ERROR_STATE, 4);
  EXPECT_EQ(HRT_ERROR_BUFFER_TOO_SMALL, 5);
  EXPECT_EQ(HRT_ERROR_OUT_OF_MEMORY, 6);
  EXPECT_EQ(HRT_ERROR_INTERNAL, 7);
  EXPECT_EQ(HRT_ERROR_UNSUPPORTED, 8);
  EXPECT_EQ(HRT_ERROR_IO, 9);
  EXPECT_EQ(HRT_ERROR_LIMIT, 13);
}

TEST(ErrorCodes, InvalidArgument) {
  Instances in;
  ASSERT_TRUE(in.cpp && in.c);
  PlayOptions backwards;
  backwards.firstFrame = 5;
  backwards.lastFrame = 2;
  expectRuntime(in.cpp->play("Hop_Idle", backwards), ErrorCode::InvalidArgument);
  expectRuntime(in.cpp->play("Hop_Props"), ErrorCode::InvalidArgument);   // a props clip
  expectRuntime(in.cpp->crossfade("Hop_Walk", std::numeric_limits<double>::quiet_NaN()), ErrorCode::InvalidArgument);

  hrt_play_options options;
  ASSERT_EQ(hrt_play_options_default(&options), HRT_OK);
  options.first_frame = 5;
  options.last_frame = 2;
  EXPECT_EQ(hrt_instance_play(in.c, "Hop_Idle", &options), HRT_ERROR_INVALID_ARGUMENT) << hrt_last_error();
  EXPECT_NE(std::strstr(hrt_last_error(), "frame range"), nullptr) << hrt_last_error();
  EXPECT_EQ(hrt_instance_play(in.c, "Hop_Props", nullptr), HRT_ERROR_INVALID_ARGUMENT) << hrt_last_error();
  EXPECT_NE(std::strstr(hrt_last_error(), "props clip"), nullptr) << hrt_last_error();
}

TEST(ErrorCodes, NotFound) {
  Instances in;
  ASSERT_TRUE(in.cpp && in.c);
  expectRuntime(in.cpp->play("Nope"), ErrorCode::NotFound);
  expectRuntime(in.cpp->setSkin("Nope", ""), ErrorCode::NotFound);
  expectRuntime(in.cpp->setResolution("Nope"), ErrorCode::NotFound);
  EXPECT_EQ(hrt_instance_set_skin(in.c, "Nope", ""), HRT_ERROR_NOT_FOUND) << hrt_last_error();
  EXPECT_STREQ(hrt_last_error(), "no skin group named 'Nope'");   // no location prefix
  EXPECT_EQ(hrt_instance_set_resolution(in.c, "Nope"), HRT_ERROR_NOT_FOUND) << hrt_last_error();

  Result<LoadedProject> missing = loadProject("/nonexistent/hrt/export");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().code, ErrorCode::NotFound) << codeText(missing.error());
  EXPECT_EQ(importOpen("/nonexistent/hrt/export"), HRT_ERROR_NOT_FOUND) << hrt_last_error();
  Result<LoadedProject> noHrt = openCompiledProject("/nonexistent/demo.hrt");
  ASSERT_FALSE(noHrt.ok());
  EXPECT_EQ(noHrt.error().code, ErrorCode::NotFound) << codeText(noHrt.error());

  // A file the export names that is not there.
  DamagedExport damaged;
  damaged.remove("skeleton.xml");
  expectLoadFails(damaged, ErrorCode::NotFound, HRT_ERROR_NOT_FOUND);
}

TEST(ErrorCodes, State) {
  Instances in;
  ASSERT_TRUE(in.cpp && in.c);
  // A prop hangs off a node of the playing clip: nothing plays yet.
  Result<PropId> prop = in.cpp->attachProp("Hop_Props", "Hop_Balloon", "Hop_Hand_R");
  ASSERT_FALSE(prop.ok());
  EXPECT_EQ(prop.error().code, ErrorCode::State) << codeText(prop.error());
  EXPECT_TRUE(prop.error().where.file.empty());
  uint32_t id = 0;
  EXPECT_EQ(hrt_instance_attach_prop(in.c, "Hop_Props", "Hop_Balloon", "Hop_Hand_R", nullptr, &id), HRT_ERROR_STATE)
      << hrt_last_error();
}

TEST(ErrorCodes, Io) {
  const std::string hrt = demoHrtBytes();
  ASSERT_FALSE(hrt.empty());
  ScriptedReader reader(hrt, hrt.size());
  reader.failAt = hrt.size() / 2;
  Result<LoadedProject> opened = openCompiledProject(reader, "failing.hrt");
  ASSERT_FALSE(opened.ok());
  EXPECT_EQ(opened.error().code, ErrorCode::Io) << codeText(opened.error());

  struct Failing {
    static hrt_status read(void*, uint64_t, void*, size_t) { return HRT_ERROR_INTERNAL; }
  };
  const hrt_reader failing{nullptr, hrt.size(), &Failing::read};
  hrt_project* project = nullptr;
  EXPECT_EQ(hrt_project_open_reader(&failing, "failing.hrt", nullptr, &project), HRT_ERROR_IO) << hrt_last_error();
  EXPECT_EQ(project, nullptr);

  // A file of the export that cannot be read: a folder where a file should be.
  DamagedExport damaged;
  damaged.remove("skeleton.xml");
  std::filesystem::create_directory(damaged.path("skeleton.xml"));
  expectLoadFails(damaged, ErrorCode::Io, HRT_ERROR_IO);
}

TEST(ErrorCodes, Parse) {
  DamagedExport damaged;
  damaged.replace("stage.xml", "<stage name=\"Hop_Idle\">", "<stage name=\"Hop_Idle\"");
  const Error e = expectLoadFails(damaged, ErrorCode::Parse, HRT_ERROR_PARSE);
  EXPECT_NE(e.toString().find("stage.xml:"), std::string::npos) << e.toString();
  EXPECT_NE(std::strstr(hrt_last_error(), "stage.xml:"), nullptr) << hrt_last_error();
}

TEST(ErrorCodes, Inconsistent) {
  DamagedExport damaged;
  const uint32_t line = damaged.replace("stage.xml", "skeleton=\"Hop\"", "skeleton=\"NoSuchSkeleton\"");
  EXPECT_EQ(expectLoadFails(damaged, ErrorCode::Inconsistent, HRT_ERROR_INCONSISTENT).where.line, line);
}

TEST(ErrorCodes, Corrupt) {
  // A truncated PNG in an export: loading takes the sheet's stated size, decoding finds the damage.
  DamagedExport damaged;
  const std::string png = "spriteSheets/demo-hd.png";
  damaged.write(png, damaged.read(png).substr(0, 20));
  Result<LoadedProject> loaded = damaged.load();
  ASSERT_TRUE(loaded.ok()) << loaded.error().toString();
  int decoded = 0;
  for (Index s = 0; s < loaded->project->sheets.size(); ++s) {
    if (loaded->project->str(loaded->project->sheets[s].filename) != png) continue;
    Result<SheetPixels> pixels = loadSheetPixels(*loaded->project, s);
    ASSERT_FALSE(pixels.ok());
    EXPECT_EQ(pixels.error().code, ErrorCode::Corrupt) << codeText(pixels.error());
    ++decoded;
  }
  EXPECT_EQ(decoded, 1);
  hrt_project* project = nullptr;
  ASSERT_EQ(hrt_import_open(damaged.root().c_str(), nullptr, &project), HRT_OK) << hrt_last_error();
  uint32_t sheets = 0, corrupt = 0;
  EXPECT_EQ(hrt_project_sheet_count(project, &sheets), HRT_OK);
  for (uint32_t s = 0; s < sheets; ++s) {
    int32_t w = 0, h = 0;
    const hrt_status status = hrt_project_sheet_pixels(project, s, nullptr, 0, &w, &h);
    if (status == HRT_ERROR_CORRUPT) {
      ++corrupt;
    } else {
      EXPECT_EQ(status, HRT_ERROR_BUFFER_TOO_SMALL) << hrt_last_error();
    }
  }
  EXPECT_EQ(corrupt, 1u);
  hrt_project_release(project);
  project = nullptr;

  // A truncated .tbg archive.
  const std::string tbgPath = damaged.dir() / "demo.tbg";
  zipFolder(demoExport(), tbgPath, "", true);
  const std::string tbg = readFile(tbgPath);
  const std::string halfTbg = tbg.substr(0, tbg.size() / 2);
  loaded = loadProject(bytesOf(halfTbg), "half.tbg");
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(loaded.error().code, ErrorCode::Corrupt) << codeText(loaded.error());
  EXPECT_EQ(hrt_import_open_memory(halfTbg.data(), halfTbg.size(), "half.tbg", nullptr, &project), HRT_ERROR_CORRUPT)
      << hrt_last_error();

  // A truncated .hrt, C++ and both parts of the C API.
  const std::string hrt = demoHrtBytes();
  ASSERT_FALSE(hrt.empty());
  const std::string half = hrt.substr(0, hrt.size() / 2);
  Result<LoadedProject> opened = openCompiledProject(bytesOf(half), "half.hrt");
  ASSERT_FALSE(opened.ok());
  EXPECT_EQ(opened.error().code, ErrorCode::Corrupt) << codeText(opened.error());
  EXPECT_EQ(hrt_project_open_memory(half.data(), half.size(), "half.hrt", nullptr, &project), HRT_ERROR_CORRUPT)
      << hrt_last_error();
  EXPECT_EQ(hrt_import_open_memory(half.data(), half.size(), "half.hrt", nullptr, &project), HRT_ERROR_CORRUPT)
      << hrt_last_error();
  EXPECT_EQ(project, nullptr);
}

TEST(ErrorCodes, Unsupported) {
  // An export given to the runtime, which opens compiled files only.
  Result<LoadedProject> opened = openCompiledProject(demoExport().string());
  ASSERT_FALSE(opened.ok());
  EXPECT_EQ(opened.error().code, ErrorCode::Unsupported) << codeText(opened.error());
  hrt_project* project = nullptr;
  EXPECT_EQ(hrt_project_open(demoExport().c_str(), &project), HRT_ERROR_UNSUPPORTED) << hrt_last_error();

  // Bytes that are neither an archive nor a compiled project.
  const std::string junk = "neither a ZIP archive nor a .hrt file";
  Result<LoadedProject> loaded = loadProject(bytesOf(junk), "junk.bin");
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(loaded.error().code, ErrorCode::Unsupported) << codeText(loaded.error());
  EXPECT_EQ(hrt_import_open_memory(junk.data(), junk.size(), "junk.bin", nullptr, &project), HRT_ERROR_UNSUPPORTED)
      << hrt_last_error();

  // A .hrt of a newer major version.
  std::string newer = demoHrtBytes();
  ASSERT_GT(newer.size(), 10u);
  newer[8] = static_cast<char>(newer[8] + 1);   // the major version (docs/binary-format.md)
  Result<LoadedProject> future = openCompiledProject(bytesOf(newer), "newer.hrt");
  ASSERT_FALSE(future.ok());
  EXPECT_EQ(future.error().code, ErrorCode::Unsupported) << codeText(future.error());
  EXPECT_EQ(hrt_project_open_memory(newer.data(), newer.size(), "newer.hrt", nullptr, &project), HRT_ERROR_UNSUPPORTED)
      << hrt_last_error();
}

TEST(ErrorCodes, Limit) {
  LoadOptions few;
  few.limits.maxNodesPerSkeleton = 1;
  Result<LoadedProject> loaded = loadProject(demoExport().string(), few);
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(loaded.error().code, ErrorCode::Limit) << codeText(loaded.error());

  LoadOptions small;
  small.maxTextureSide = 300;   // the balloon is 340 pixels tall
  loaded = loadProject(demoExport().string(), small);
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(loaded.error().code, ErrorCode::Limit) << codeText(loaded.error());
  hrt_open_options options{};
  options.max_texture_side = 300;
  EXPECT_EQ(importOpen(demoExport().string(), &options), HRT_ERROR_LIMIT) << hrt_last_error();

  // A reader whose size passes the load limit: refused before reading.
  ScriptedReader huge("", std::numeric_limits<uint64_t>::max());
  Result<LoadedProject> opened = openCompiledProject(huge, "huge.hrt");
  ASSERT_FALSE(opened.ok());
  EXPECT_EQ(opened.error().code, ErrorCode::Limit) << codeText(opened.error());
  struct Never {
    static hrt_status read(void*, uint64_t, void*, size_t) { return HRT_ERROR_INTERNAL; }
  };
  const hrt_reader reader{nullptr, std::numeric_limits<uint64_t>::max(), &Never::read};
  hrt_project* project = nullptr;
  EXPECT_EQ(hrt_project_open_reader(&reader, "huge.hrt", nullptr, &project), HRT_ERROR_LIMIT) << hrt_last_error();
}

}  // namespace
}  // namespace hrt::testing
