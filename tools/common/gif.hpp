// Animated GIF (GIF89a) encoding of rendered frames.
#pragma once

#include <span>
#include <cstdint>
#include <string>
#include <vector>

#include "hrt/error.hpp"
#include "hrt/render.hpp"

namespace hrt::tools {

// Encodes premultiplied RGBA frames (all the same size, 1…65535 pixels a side) as an animated
// GIF89a: each frame shown for `delayCentiseconds` (clamped to 0…65535), looping forever when
// `loop` (NETSCAPE2.0 extension) or played once.
//
// Colours are un-premultiplied; pixels with alpha < 128 become a transparent palette index, the
// others opaque. When all frames together use ≤ 256 colours (255 if some pixel is transparent) they
// share one exact global palette; otherwise each frame gets its own palette from a median-cut
// quantiser (no dithering). Frames replace each other entirely (disposal "restore to background").
// The output is a pure function of the input: the same frames give the same bytes.
Result<std::string> encodeGif(std::span<const RasterImage> frames, int delayCentiseconds, bool loop);

// The same encoding one frame at a time, so that a long animation need not be held in memory:
// first every frame is shown to a GifColours (which keeps at most 257 colours, whatever the
// number of frames), then GifEncoder writes the header, each frame and the trailer. Given the
// same frames twice, the bytes are those of encodeGif.
// One distinct colour (0xRRGGBB) and how many pixels use it.
struct GifColourCount {
  uint32_t rgb;
  uint64_t count;
};

class GifColours {
 public:
  void add(const RasterImage& frame);
  bool fitOnePalette() const;   // all frames together use ≤ 256 colours (255 with transparency)

 private:
  friend class GifEncoder;
  std::vector<GifColourCount> all_;   // sorted by colour; no longer tracked once past 256
  bool anyTransparent_ = false;
};

class GifEncoder {
 public:
  // Appends the header (and the global palette when the colours fit one) to `out`.
  static Result<GifEncoder> begin(int32_t width, int32_t height, const GifColours& colours, int delayCentiseconds,
                                  bool loop, std::string& out);
  // Appends one frame; it must be the size given to begin and among the colours gathered.
  Status addFrame(const RasterImage& frame, std::string& out);
  void finish(std::string& out);

 private:
  GifEncoder() = default;
  int32_t width_ = 0, height_ = 0;
  uint32_t delay_ = 0;
  size_t frames_ = 0;
  bool global_ = false, anyTransparent_ = false;
  std::vector<GifColourCount> allColours_;
  std::vector<uint32_t> globalColours_;
  std::vector<uint8_t> globalIndexOfColour_;
  int globalBits_ = 0;
};

}  // namespace hrt::tools
