#include "image/png_chunks.hpp"

#include <array>

namespace hrt::image {

namespace {

constexpr size_t kSignatureBytes = 8;

uint32_t bigEndian32(std::string_view bytes, size_t at) {
  return static_cast<uint32_t>(static_cast<unsigned char>(bytes[at])) << 24 |
         static_cast<uint32_t>(static_cast<unsigned char>(bytes[at + 1])) << 16 |
         static_cast<uint32_t>(static_cast<unsigned char>(bytes[at + 2])) << 8 |
         static_cast<uint32_t>(static_cast<unsigned char>(bytes[at + 3]));
}

// CRC-32 as PNG defines it (ISO 3309, polynomial 0xEDB88320), over chunk type and data.
uint32_t crc32(std::string_view bytes) {
  static const std::array<uint32_t, 256> table = [] {
    std::array<uint32_t, 256> t{};
    for (uint32_t n = 0; n < 256; ++n) {
      uint32_t c = n;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[n] = c;
    }
    return t;
  }();
  uint32_t c = 0xFFFFFFFFu;
  for (unsigned char b : bytes) c = table[(c ^ b) & 0xFF] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

// Chunk types are four ASCII letters; anything else is shown escaped.
std::string printable(std::string_view type) {
  std::string out;
  for (unsigned char c : type) {
    if ((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z')) {
      out += static_cast<char>(c);
    } else {
      static const char* hex = "0123456789abcdef";
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out;
}

}  // namespace

PngDamage locatePngDamage(std::string_view bytes, std::string_view decoderReason) {
  const auto size = static_cast<int64_t>(bytes.size());
  int64_t firstIdat = -1;
  size_t at = kSignatureBytes;
  while (at < bytes.size()) {
    const auto chunk = static_cast<int64_t>(at);
    if (bytes.size() - at < 12) {
      return {chunk, "truncated PNG: a chunk starts at byte " + std::to_string(chunk) + " but the file ends at byte " +
                         std::to_string(size)};
    }
    const uint32_t length = bigEndian32(bytes, at);
    const std::string_view type = bytes.substr(at + 4, 4);
    const std::string name = printable(type);
    if (length > bytes.size() - at - 12) {
      return {chunk, "truncated PNG: chunk '" + name + "' at byte " + std::to_string(chunk) + " holds " +
                         std::to_string(length) + " bytes but the file ends at byte " + std::to_string(size)};
    }
    const uint32_t stored = bigEndian32(bytes, at + 8 + length);
    if (crc32(bytes.substr(at + 4, 4 + static_cast<size_t>(length))) != stored) {
      return {chunk, "corrupt PNG: chunk '" + name + "' at byte " + std::to_string(chunk) + " fails its CRC check"};
    }
    if (type == "IDAT" && firstIdat < 0) firstIdat = chunk;
    if (type == "IEND") break;
    at += 12 + static_cast<size_t>(length);
  }
  if (firstIdat < 0) {
    return {size, "corrupt PNG: no IDAT chunk (image data) before byte " + std::to_string(size)};
  }
  if (at >= bytes.size()) {
    return {size, "truncated PNG: no IEND chunk before the end of the file at byte " + std::to_string(size)};
  }
  // "outofmem" is the allocation cap of decodePng: the data inflates beyond what the size needs.
  const std::string why = decoderReason == "outofmem" ? "it inflates to more than the image size allows"
                                                      : "stb_image: " + std::string(decoderReason);
  return {firstIdat, "corrupt PNG: the image data from the IDAT chunk at byte " + std::to_string(firstIdat) +
                         " does not decode (" + why + ")"};
}

}  // namespace hrt::image
