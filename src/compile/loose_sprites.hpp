// The loose-sprite layout of Xml2Bin-era and .tbg exports: no spriteSheets.xml, but
// sprites/<sheet>/<resolution>/<sprite>.png, each with a <sprite>.png.sprite crop file. The
// loader packs each (sheet, resolution) folder into one sheet, as if spriteSheets.xml existed.
#pragma once

#include "hrt/error.hpp"
#include "hrt/limits.hpp"
#include "io/export_source.hpp"
#include "image/png.hpp"
#include "xml/documents.hpp"
#include "xml/readers.hpp"

namespace hrt::compile {

// One SpriteSheetDoc per sprites/<sheet>/<resolution>/ folder, sheets and resolutions in byte
// order of their folder names, so the first resolution (by name) of a sheet is its fallback
// (reference-behaviour.md §8: "the first <spritesheet> listed"). Sprites are named after their
// PNG file ("Hole_0.png", as drw@name spells it), in name order.
//
// Placement (reference-behaviour §8.1, Toon Boom's .tbg importer): the PNG's centre is drawn at
// −pivot; the quad is the crop rect, so its offset is −pivot plus the rect centre's shift from the
// PNG's centre (y up). Every pixel then lands where the whole PNG would put it.
//
// Each sprite's w×h region (the crop rect, or the whole PNG when the crop has none) is placed
// with stb_rect_pack, surrounded by one transparent pixel of its own: neighbours are 2 pixels
// apart and 1 from the sheet edge, so linear filtering — even half a pixel off, as the plain
// renderer's integer half-sizes are for odd sizes (§8) — only ever blends a sprite with
// transparency, never with its neighbour. The sheet width is the smallest power of two for which
// the packed height is at most the width (else the widest allowed), up to limits.maxImageSide;
// the height is what the packing uses. The result is deterministic.
//
// Errors: a crop rect outside its PNG (naming the .png.sprite), a sprite larger than
// limits.maxImageSide, a folder that does not fit one maxImageSide² sheet, unreadable files.
// Warnings: a PNG without .png.sprite (skipped: its offset and scale are unknown; Harmony's
// "bake_" images are like that), a .png.sprite without its PNG (skipped: the Perry SDK sample
// has one for an empty anchor drawing, and the export must still load), an empty crop rect,
// an empty resolution folder. No sprites/ folder gives no sheets. With `only`, sheet folders not
// named in it are skipped unread.
Result<xml::SpriteSheetFile> readLooseSprites(io::ExportSource& source, const LoadLimits& limits,
                                              Diagnostics& diagnostics, const xml::NameSet* only = nullptr);

// Builds the sheet image of a packed SpriteSheetDoc: transparent, with each sprite's
// (sourceX, sourceY, w, h) region of its sourceImage copied to (x, y). Premultiplied RGBA.
Result<image::Image> assemblePackedSheet(io::ExportSource& source, const xml::SpriteSheetDoc& sheet,
                                      const LoadLimits& limits);

}  // namespace hrt::compile
