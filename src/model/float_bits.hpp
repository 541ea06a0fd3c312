// The bits of a float, as std::bit_cast<uint32_t> gives them. std::bit_cast is C++20 but missing
// from some standard libraries hrt builds with (libc++ 13, the WebAssembly build's); memcpy is
// the portable spelling and compiles to the same single move.
#pragma once

#include <cstdint>
#include <cstring>

namespace hrt {

inline uint32_t floatBits(float value) {
  static_assert(sizeof(float) == sizeof(uint32_t));
  uint32_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  return bits;
}

}  // namespace hrt
