// libFuzzer target: PNG bytes. io::readPngSize, then io::decodePng with maxImageSide 2048 (the
// size check, the allocation cap against deflate bombs, every colour type and bit depth), and for
// small images io::encodePng of the result and a decode of that, which must succeed with the
// same size.
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "fuzz_support.hpp"
#include "io/png.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace hrt;
  static const LoadLimits limits = fuzz::fuzzLimits();   // maxImageSide 2048
  const std::string_view bytes = fuzz::asText(data, size);
  Result<io::ImageSize> header = io::readPngSize(bytes, "fuzz.png");
  Result<io::Image> image = io::decodePng(bytes, "fuzz.png", limits);
  if (!image) return 0;
  if (!header || header->width != image->width || header->height != image->height ||
      image->rgba.size() != static_cast<size_t>(image->width) * static_cast<size_t>(image->height) * 4) {
    std::abort();   // a decoded image must match its header
  }
  if (int64_t{image->width} * image->height > 256 * 256) return 0;
  Result<std::string> encoded = io::encodePng(*image);
  if (!encoded) std::abort();
  Result<io::Image> again = io::decodePng(*encoded, "encoded.png", limits);
  if (!again || again->width != image->width || again->height != image->height) std::abort();
  return 0;
}
