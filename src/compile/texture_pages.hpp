// Sheets larger than a GPU takes, split into pages (LoadOptions::maxTextureSide). Real exports have
// sheets 7,744 pixels wide; many GPUs and engines stop at 4,096 or less.
#pragma once

#include <cstdint>

#include "hrt/error.hpp"
#include "model/project_data.hpp"

namespace hrt::compile {

// Repacks the sprites of every sheet wider or taller than `maxSide` into pages of at most
// maxSide × maxSide (each sprite keeps a transparent pixel of its own on every side, as packed loose
// sprites do). The sheet itself becomes the first page and further pages are appended to
// project.sheets (in no sheet group: they are textures, not resolutions); every page is a packed
// sheet whose sprites are copied from the original sheet's PNG (or, for loose sprites, their own
// PNGs) when its pixels are asked for. project.spriteTextures then names each sprite's page
// (kNoIndex for sprites of sheets that were not split). maxSide 0 splits nothing.
// Errors: a sprite larger than a page can be, naming the sheet and the sprite.
Status splitSheetsIntoPages(ProjectData& project, uint32_t maxSide);

}  // namespace hrt::compile
