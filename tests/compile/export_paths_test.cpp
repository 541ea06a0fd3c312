// Every path an export names stays inside the export: a sound whose name climbs out of audio/
// is an error of the load and of hrt validate, and never reaches soundFilePath (issue 13, #10).
#include <gtest/gtest.h>

#include "hrt/load.hpp"
#include "hrt/playback.hpp"
#include "support/mini_export.hpp"

namespace hrt::testing {
namespace {

MiniExport withSound(const std::string& name) {
  MiniExport e;
  e.stage = R"(<stages><stage name="clip"><play name="p" skeleton="S" animation="A" drawingAnimation="D"/>
<sound name=")" + name + R"(" time="1"/></stage></stages>)";
  e.skeleton = R"(<skeletons><skeleton name="S"><nodes><read id="1" name="a"/></nodes><links><link in="S" out="1"/></links></skeleton></skeletons>)";
  e.drawingAnimation = R"(<drawingAnimations><drawingAnimation name="D" spritesheet="sheet">
<drawing node="a"><drw name="s1" frame="1" repeat="4"/></drawing></drawingAnimation></drawingAnimations>)";
  e.spriteSheets = simpleSheet();
  return e;
}

TEST(ExportPaths, ASoundOutsideTheExportIsAnError) {
  for (const char* name : {"../../../../etc/passwd", "..\\..\\secret.wav", "a/../../up.wav", "../audio2/x.wav"}) {
    SCOPED_TRACE(name);
    TempDir dir;
    const MiniExport e = withSound(name);
    Result<LoadedProject> loaded = e.load(dir);
    ASSERT_FALSE(loaded) << "the escaping sound was accepted";
    EXPECT_EQ(loaded.error().where.file, "stage.xml");
    EXPECT_EQ(loaded.error().where.line, 2u);
    EXPECT_NE(loaded.error().message.find("names a file outside the export's audio folder"), std::string::npos)
        << loaded.error().toString();
    bool reported = false;
    for (const Diagnostic& d : validateExport(dir.str())) {
      reported = reported || (d.severity == Severity::Error && d.message.find("outside the export") != std::string::npos);
    }
    EXPECT_TRUE(reported) << "hrt validate must call it an error";
  }
}

TEST(ExportPaths, SoundsInsideTheExportStillLoad) {
  for (const char* name : {"hop.wav", "sub/step.wav", "./x.wav"}) {
    SCOPED_TRACE(name);
    TempDir dir;
    Result<LoadedProject> loaded = withSound(name).load(dir);
    ASSERT_TRUE(loaded) << loaded.error().toString();
    const std::string path(soundFilePath(*loaded->project, 0));
    EXPECT_EQ(path.rfind(dir.str(), 0), 0u) << path;
    EXPECT_EQ(path.find(".."), std::string::npos) << path;
  }
}

}  // namespace
}  // namespace hrt::testing
