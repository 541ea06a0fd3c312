// PNG images: size from the header, decode to premultiplied RGBA8, encode.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "hrt/export.hpp"
#include "hrt/error.hpp"
#include "hrt/limits.hpp"

namespace hrt::image {

struct ImageSize {
  int32_t width = 0, height = 0;
};

// RGBA8 pixels, rows top to bottom, colour premultiplied by alpha (as textures are drawn,
// reference-behaviour.md §8). rgba.size() == width * height * 4.
struct Image {
  int32_t width = 0, height = 0;
  std::vector<uint8_t> rgba;
};

// Reads the size from the IHDR chunk without decoding. Errors (naming `file`) for a missing PNG
// signature, a truncated header, a first chunk that is not a 13-byte IHDR, and zero or >2^31-1
// sides. It reads at most the first kPngSizeBytes (a caller can read only those).
inline constexpr size_t kPngSizeBytes = 64;   // signature and IHDR (33 bytes) with room to spare
HRT_INTERNAL_API Result<ImageSize> readPngSize(std::string_view bytes, const std::string& file);

// Decodes any PNG colour type and bit depth to premultiplied RGBA8. The declared size is checked
// against limits.maxImageSide before anything is decoded, and the decoder may not allocate much
// more than the image needs (a zlib bomb in IDAT is an error, not gigabytes).
HRT_INTERNAL_API Result<Image> decodePng(std::string_view bytes, const std::string& file, const LoadLimits& limits);

// Encodes a premultiplied image as a straight-alpha RGBA PNG (what viewers and editors expect);
// rgba.size() must be width * height * 4.
HRT_INTERNAL_API Result<std::string> encodePng(int32_t width, int32_t height, std::span<const uint8_t> rgba);
inline Result<std::string> encodePng(const Image& image) { return encodePng(image.width, image.height, image.rgba); }

}  // namespace hrt::image
