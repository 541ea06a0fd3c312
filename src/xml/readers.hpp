// One reader per export file: XML text in, plain description out (documents.hpp).
// Every reader takes the file's bytes and the name to use in messages. Malformed XML, a wrong root
// element, non-numeric / NaN / infinite numbers, over-long strings and counts beyond the limits
// are errors naming file and line. Unknown elements and attributes are not errors: they are added
// to `diagnostics` as warnings (file:line) and skipped.
#pragma once

#include <functional>
#include <set>
#include <string>
#include <string_view>

#include "hrt/error.hpp"
#include "hrt/limits.hpp"
#include "xml/documents.hpp"

namespace hrt::xml {

// The names of the top-level elements a reader reads (<skeleton>, <animation>,
// <drawingAnimation>, <spritesheet>), for a load that names its clips: the others are skipped
// unread and unchecked. Null reads every one.
using NameSet = std::set<std::string, std::less<>>;

Result<StageFile> readStage(std::string_view text, const std::string& file, const LoadLimits& limits,
                            Diagnostics& diagnostics);
Result<SkeletonFile> readSkeletons(std::string_view text, const std::string& file,
                                   const LoadLimits& limits, Diagnostics& diagnostics, const NameSet* only = nullptr);
Result<AnimationFile> readAnimations(std::string_view text, const std::string& file,
                                     const LoadLimits& limits, Diagnostics& diagnostics, const NameSet* only = nullptr);
Result<DrawingAnimationFile> readDrawingAnimations(std::string_view text, const std::string& file,
                                                   const LoadLimits& limits,
                                                   Diagnostics& diagnostics, const NameSet* only = nullptr);
Result<SpriteSheetFile> readSpriteSheets(std::string_view text, const std::string& file,
                                         const LoadLimits& limits, Diagnostics& diagnostics, const NameSet* only = nullptr);

// One loose-sprite crop file (`<crop centreX centreY pivotX pivotY scaleX scaleY angleDegrees
// rectX rectY rectWidth rectHeight/>`), as a SpriteDoc: offset = −pivot (the PNG's centre relative
// to the node's origin; the caller adds the crop rect's shift from the PNG's centre), rect size =
// rectWidth × rectHeight, source = rectX/rectY inside the sprite's PNG. `name` becomes the sprite
// name.
Result<SpriteDoc> readSpriteCrop(std::string_view text, const std::string& file,
                                 const std::string& name, const LoadLimits& limits,
                                 Diagnostics& diagnostics);

}  // namespace hrt::xml
