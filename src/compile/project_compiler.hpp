// compile/: from the plain descriptions of the five files to the immutable Project.
#pragma once

#include "hrt/error.hpp"
#include "hrt/limits.hpp"
#include "model/project_data.hpp"
#include "xml/documents.hpp"

namespace hrt::compile {

struct ExportDocuments {
  xml::StageFile stage;
  xml::SkeletonFile skeletons;
  xml::AnimationFile animations;
  xml::DrawingAnimationFile drawingAnimations;
  xml::SpriteSheetFile spriteSheets;   // sheet width/height filled from the PNGs when absent
};

// Resolves every name once. Problems that make a clip impossible to build (a play naming a
// skeleton that does not exist, cyclic links) are Severity::Error diagnostics; the first one is
// also returned as the error. Everything else is a warning and the load goes on.
Result<ProjectData> compileProject(const ExportDocuments& docs, const LoadLimits& limits,
                               Diagnostics& diagnostics);

}  // namespace hrt::compile
