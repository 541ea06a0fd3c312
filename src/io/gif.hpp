// Animated GIF (GIF89a) encoding of rendered frames.
#pragma once

#include <span>
#include <string>

#include "hrt/error.hpp"
#include "io/png.hpp"

namespace hrt::io {

// Encodes premultiplied RGBA frames (all the same size, 1…65535 pixels a side) as an animated
// GIF89a: each frame shown for `delayCentiseconds` (clamped to 0…65535), looping forever when
// `loop` (NETSCAPE2.0 extension) or played once.
//
// Colours are un-premultiplied; pixels with alpha < 128 become a transparent palette index, the
// others opaque. When all frames together use ≤ 256 colours (255 if some pixel is transparent) they
// share one exact global palette; otherwise each frame gets its own palette from a median-cut
// quantiser (no dithering). Frames replace each other entirely (disposal "restore to background").
// The output is a pure function of the input: the same frames give the same bytes.
Result<std::string> encodeGif(std::span<const Image> frames, int delayCentiseconds, bool loop);

}  // namespace hrt::io
