// Bytes the caller supplies: a game's pak file, Godot's FileAccess, a browser's ArrayBuffer.
// hrt reads a compiled .hrt (or, through the importer, a .tbg) through this interface instead of
// a path, in pieces, never more than LoadLimits allow.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>

#include "hrt/export.hpp"
#include "hrt/error.hpp"

namespace hrt {

class HRT_API ByteReader {
 public:
  virtual ~ByteReader() = default;
  // Total bytes. hrt checks it against LoadLimits before reading, and a size larger than what
  // read() can give is an error of read(), not a crash.
  virtual uint64_t size() const = 0;
  // Fills `out` with the bytes at `offset` (offset + out.size() <= size()), or returns an error.
  virtual Status read(uint64_t offset, std::span<std::byte> out) = 0;
};

// Bytes already in memory (viewed, not copied: they must outlive the reader).
class MemoryReader final : public ByteReader {
 public:
  explicit MemoryReader(std::span<const std::byte> bytes) : bytes_(bytes) {}
  uint64_t size() const override { return bytes_.size(); }
  Status read(uint64_t offset, std::span<std::byte> out) override {
    if (offset > bytes_.size() || out.size() > bytes_.size() - offset) {
      return Error{ErrorCode::Io, Location{{}, 0, static_cast<int64_t>(offset)}, "read past the end of the bytes"};
    }
    if (!out.empty()) std::memcpy(out.data(), bytes_.data() + offset, out.size());
    return {};
  }

 private:
  std::span<const std::byte> bytes_;
};

}  // namespace hrt
