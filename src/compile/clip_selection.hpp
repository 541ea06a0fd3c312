// A load that names its clips (LoadOptions::clips): which parts of the export it reads.
#pragma once

#include <string>
#include <vector>

#include "hrt/error.hpp"
#include "xml/documents.hpp"
#include "xml/readers.hpp"

namespace hrt::compile {

// What the kept clips play, by name: the readers of the other files read only these.
struct ClipSelection {
  xml::NameSet skeletons, animations, drawingAnimations;
};

// Keeps in `stage` only the clips (stage or props) named in `names`, every clip of a name the
// file repeats, and returns what their plays name. A name no clip has is an error (NotFound)
// naming stage.xml and listing the clips it does have.
Result<ClipSelection> selectClips(xml::StageFile& stage, const std::vector<std::string>& names);

// The sprite sheets the drawing animations name (spriteSheet=).
xml::NameSet sheetsNamedBy(const xml::DrawingAnimationFile& drawingAnimations);

}  // namespace hrt::compile
