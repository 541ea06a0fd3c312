// A sheet's pixels as the runtime has them: a PNG embedded in the compiled file, or a PNG file of
// the export folder the project refers to. Sheets inside a .tbg and packed loose sprites need the
// importer (hrt::loadSheetPixels, libhrt_import) or a .hrt converted with --embed-textures.
#pragma once

#include "hrt/error.hpp"
#include "hrt/limits.hpp"
#include "hrt/project.hpp"
#include "image/png.hpp"

namespace hrt::render {

// Premultiplied RGBA8. Errors name the sheet's file and say what is missing.
Result<image::Image> sheetImage(const Project& project, Index sheet, const LoadLimits& limits);

}  // namespace hrt::render
