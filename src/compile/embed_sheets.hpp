// Sheet PNGs stored in the project itself: `hrt convert --embed-textures`, and exports loaded
// from memory, which have no file to read their textures from later.
#pragma once

#include "hrt/error.hpp"
#include "hrt/limits.hpp"
#include "hrt/project.hpp"
#include "io/export_source.hpp"
#include "model/project_data.hpp"

namespace hrt {

// Fills data.imageBytes and every sheet's image range with that sheet's PNG file: embedded
// already in `project` (data's packed form), read from `source`, or, for packed sheets,
// assembled from their loose sprites and encoded.
Status embedSheetImages(ProjectData& data, const Project& project, io::ExportSource* source, const LoadLimits& limits);

}  // namespace hrt
