// Where a PNG that fails to decode is damaged. stb_image only says why it gave up, not where:
// walking the chunk list (lengths, types, CRCs) finds the byte offset of the first broken chunk,
// so the error can point into the file (DESIGN.md "Bad input").
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace hrt::image {

struct PngDamage {
  int64_t offset = -1;   // byte offset of the damaged chunk (or of the end of a truncated file)
  std::string message;   // what is wrong there
};

// The first structural problem after the signature: a chunk running past the end of the file, a
// CRC mismatch, a missing IDAT or IEND. When the chunk list is sound the damage is in the
// compressed image data, located at the first IDAT chunk; `decoderReason` (stb_image's) is
// quoted then.
PngDamage locatePngDamage(std::string_view bytes, std::string_view decoderReason);

}  // namespace hrt::image
