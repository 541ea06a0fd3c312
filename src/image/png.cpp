#include "image/png.hpp"

#include <stb_image.h>
#include <stb_image_write.h>

#include <algorithm>
#include <climits>
#include <cstdint>
#include <memory>

#include "image/png_chunks.hpp"
#include "image/stb_impl.hpp"

namespace hrt::image {

namespace {

constexpr std::string_view kSignature("\x89PNG\r\n\x1a\n", 8);
constexpr size_t kHeaderBytes = 8 + 8 + 13;  // signature, IHDR length + type, IHDR data

uint32_t bigEndian32(std::string_view bytes, size_t at) {
  return static_cast<uint32_t>(static_cast<unsigned char>(bytes[at])) << 24 |
         static_cast<uint32_t>(static_cast<unsigned char>(bytes[at + 1])) << 16 |
         static_cast<uint32_t>(static_cast<unsigned char>(bytes[at + 2])) << 8 |
         static_cast<uint32_t>(static_cast<unsigned char>(bytes[at + 3]));
}

Error pngError(ErrorCode code, const std::string& file, int64_t offset, std::string message) {
  return Error{code, Location{file, 0, offset}, std::move(message)};
}

uint8_t premultiply(uint8_t c, uint8_t a) {
  return static_cast<uint8_t>((static_cast<unsigned>(c) * a + 127) / 255);
}

uint8_t unpremultiply(uint8_t c, uint8_t a) {
  const unsigned v = (static_cast<unsigned>(c) * 255 + a / 2u) / a;
  return static_cast<uint8_t>(v > 255 ? 255 : v);
}

void appendToString(void* context, void* data, int size) {
  static_cast<std::string*>(context)->append(static_cast<const char*>(data),
                                             static_cast<size_t>(size));
}

}  // namespace

Result<ImageSize> readPngSize(std::string_view bytes, const std::string& file) {
  if (bytes.substr(0, kSignature.size()) != kSignature.substr(0, bytes.size())) {
    return pngError(ErrorCode::Unsupported, file, 0, "not a PNG file (no PNG signature)");
  }
  if (bytes.size() < kHeaderBytes) {
    return pngError(ErrorCode::Corrupt, file, static_cast<int64_t>(bytes.size()),
                    "truncated PNG: " + std::to_string(bytes.size()) +
                        " bytes, the header alone needs " + std::to_string(kHeaderBytes));
  }
  if (bigEndian32(bytes, 8) != 13 || bytes.substr(12, 4) != "IHDR") {
    return pngError(ErrorCode::Corrupt, file, 8, "corrupt PNG: the first chunk is not a 13-byte IHDR");
  }
  const uint32_t width = bigEndian32(bytes, 16);
  const uint32_t height = bigEndian32(bytes, 20);
  // PNG allows 1 .. 2^31-1 per side.
  if (width == 0 || height == 0 || width > INT32_MAX || height > INT32_MAX) {
    return pngError(ErrorCode::Corrupt,
        file, 16,
        "corrupt PNG: invalid size " + std::to_string(width) + "x" + std::to_string(height));
  }
  return ImageSize{static_cast<int32_t>(width), static_cast<int32_t>(height)};
}

Result<Image> decodePng(std::string_view bytes, const std::string& file, const LoadLimits& limits) {
  Result<ImageSize> size = readPngSize(bytes, file);
  if (!size) return size.error();
  const auto w = static_cast<uint64_t>(size->width);
  const auto h = static_cast<uint64_t>(size->height);
  if (w > limits.maxImageSide || h > limits.maxImageSide) {
    return pngError(ErrorCode::Limit, file, 16,
                    "image is " + std::to_string(w) + "x" + std::to_string(h) +
                        " pixels, more than the limit of " + std::to_string(limits.maxImageSide) +
                        " per side");
  }
  if (bytes.size() > limits.maxFileBytes || bytes.size() > static_cast<size_t>(INT_MAX)) {
    return pngError(ErrorCode::Limit, file, -1, "PNG file is too large (" + std::to_string(bytes.size()) + " bytes)");
  }

  // stb_image needs at most: the IDAT data (≤ the file, in a buffer that grows by doubling), the
  // inflated rows (16-bit RGBA worst case: 8 bytes a pixel plus a filter byte a row) and the
  // output. Twice that is generous for any real PNG; a deflate bomb in IDAT hits the cap.
  const uint64_t pixelCount = w * h;  // ≤ 2^62: both sides are ≤ 2^31-1
  const uint64_t budget = pixelCount > (UINT64_MAX >> 5)
                              ? UINT64_MAX
                              : 2 * bytes.size() + 16 * pixelCount + 2 * h + (1u << 20);
  StbAllocationCap cap(static_cast<size_t>(std::min<uint64_t>(budget, SIZE_MAX)));
  int x = 0, y = 0, channels = 0;
  // Owned at once: copying them out below may throw (out of memory), and must not leak them.
  const std::unique_ptr<stbi_uc, void (*)(void*)> pixels(
      stbi_load_from_memory(reinterpret_cast<const stbi_uc*>(bytes.data()), static_cast<int>(bytes.size()), &x, &y,
                            &channels, 4),
      stbi_image_free);
  if (pixels == nullptr) {
    if (cap.outOfMemory()) return pngError(ErrorCode::OutOfMemory, file, -1, "out of memory while decoding the PNG");
    const char* reason = stbi_failure_reason();
    PngDamage damage = locatePngDamage(bytes, reason != nullptr ? reason : "unknown");
    return pngError(ErrorCode::Corrupt, file, damage.offset, std::move(damage.message));
  }
  Image image;
  image.width = x;
  image.height = y;
  const size_t count = static_cast<size_t>(x) * static_cast<size_t>(y) * 4;
  image.rgba.assign(pixels.get(), pixels.get() + count);
  if (x != size->width || y != size->height) {
    return pngError(ErrorCode::Corrupt, file, 16, "corrupt PNG: decoded size differs from the header");
  }
  for (size_t i = 0; i < count; i += 4) {
    const uint8_t a = image.rgba[i + 3];
    if (a == 255) continue;
    image.rgba[i] = premultiply(image.rgba[i], a);
    image.rgba[i + 1] = premultiply(image.rgba[i + 1], a);
    image.rgba[i + 2] = premultiply(image.rgba[i + 2], a);
  }
  return image;
}

Result<std::string> encodePng(int32_t width, int32_t height, std::span<const uint8_t> rgba) {
  if (width <= 0 || height <= 0 || width > INT_MAX / 4 ||
      rgba.size() != static_cast<size_t>(width) * static_cast<size_t>(height) * 4) {
    return runtimeError(ErrorCode::InvalidArgument, "cannot encode PNG: invalid image " + std::to_string(width) +
                                                        "x" + std::to_string(height) + " with " +
                                                        std::to_string(rgba.size()) + " bytes");
  }
  std::vector<uint8_t> straight(rgba.begin(), rgba.end());
  for (size_t i = 0; i < straight.size(); i += 4) {
    const uint8_t a = straight[i + 3];
    if (a == 255) continue;
    if (a == 0) {
      straight[i] = straight[i + 1] = straight[i + 2] = 0;
      continue;
    }
    straight[i] = unpremultiply(straight[i], a);
    straight[i + 1] = unpremultiply(straight[i + 1], a);
    straight[i + 2] = unpremultiply(straight[i + 2], a);
  }
  std::string out;
  if (stbi_write_png_to_func(appendToString, &out, width, height, 4, straight.data(), width * 4) == 0) {
    return runtimeError(ErrorCode::OutOfMemory, "cannot encode PNG (out of memory)");
  }
  return out;
}

}  // namespace hrt::image
