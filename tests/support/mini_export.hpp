// Tiny exports written to a temporary folder, for tests of compile/ and eval/ behaviour.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "hrt/load.hpp"
#include "io/io_test_helpers.hpp"

namespace hrt::testing {

// The five files of an export. The sprite sheet PNG is generated (a 64×64 transparent image).
struct MiniExport {
  std::string stage = R"(<stages><stage name="clip"><play name="p" skeleton="S" animation="A" drawingAnimation="D"/></stage></stages>)";
  std::string skeleton;
  std::string animation = R"(<animations><animation name="A"><attrlinks/><timedvalues/></animation></animations>)";
  std::string drawingAnimation;
  std::string spriteSheets;

  // Writes the files under dir and loads them.
  Result<LoadedProject> load(const TempDir& dir) const {
    writeFile(dir / "stage.xml", stage);
    writeFile(dir / "skeleton.xml", skeleton);
    writeFile(dir / "animation.xml", animation);
    writeFile(dir / "drawingAnimation.xml", drawingAnimation);
    writeFile(dir / "spriteSheets.xml", spriteSheets);
    writeFile(dir / "sheet.png", solidPng(64, 64, 0, 0, 0, 0));
    return loadProject(dir.str());
  }
};

// A sheet with sprites s1..s4 (16×8 each) at scale 1, no offset.
inline std::string simpleSheet() {
  return R"(<spritesheets><spritesheet name="sheet" resolution="r" filename="sheet.png">
<sprite name="s1" rect="0,0,16,8"/><sprite name="s2" rect="16,0,16,8"/>
<sprite name="s3" rect="0,8,16,8"/><sprite name="s4" rect="16,8,16,8"/>
</spritesheet></spritesheets>)";
}

}  // namespace hrt::testing
