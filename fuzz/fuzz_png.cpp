// libFuzzer target: PNG bytes. image::readPngSize, then image::decodePng with maxImageSide 2048 (the
// size check, the allocation cap against deflate bombs, every colour type and bit depth), and for
// small images image::encodePng of the result and a decode of that, which must succeed with the
// same size.
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "fuzz_support.hpp"
#include "image/png.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace hrt;
  static const LoadLimits limits = fuzz::fuzzLimits();   // maxImageSide 2048
  const std::string_view bytes = fuzz::asText(data, size);
  Result<image::ImageSize> header = image::readPngSize(bytes, "fuzz.png");
  Result<image::Image> image = image::decodePng(bytes, "fuzz.png", limits);
  if (!image) return 0;
  if (!header || header->width != image->width || header->height != image->height ||
      image->rgba.size() != static_cast<size_t>(image->width) * static_cast<size_t>(image->height) * 4) {
    std::abort();   // a decoded image must match its header
  }
  if (int64_t{image->width} * image->height > 256 * 256) return 0;
  Result<std::string> encoded = image::encodePng(*image);
  if (!encoded) std::abort();
  Result<image::Image> again = image::decodePng(*encoded, "encoded.png", limits);
  if (!again || again->width != image->width || again->height != image->height) std::abort();
  return 0;
}
