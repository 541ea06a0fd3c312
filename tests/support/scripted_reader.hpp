// A ByteReader over bytes for tests of reading through a caller's reader: it records what it was
// asked, can fail at one offset, and can state a size other than its bytes' (a lying size()).
#pragma once

#include <algorithm>
#include <cstring>
#include <optional>
#include <string>

#include "hrt/byte_reader.hpp"

namespace hrt::testing {

class ScriptedReader final : public ByteReader {
 public:
  ScriptedReader(std::string bytes, uint64_t statedSize) : bytes_(std::move(bytes)), size_(statedSize) {}
  uint64_t size() const override { return size_; }
  Status read(uint64_t offset, std::span<std::byte> out) override {
    ++reads;
    largest = std::max<uint64_t>(largest, out.size());
    if (offset + out.size() > size_) ++outOfRange;
    if (failAt && *failAt >= offset && *failAt < offset + out.size()) return Error{ErrorCode::Io, Location{}, failure};
    if (offset > bytes_.size() || out.size() > bytes_.size() - offset) return Error{ErrorCode::Io, Location{}, "no such bytes"};
    std::memcpy(out.data(), bytes_.data() + offset, out.size());
    return {};
  }

  std::optional<uint64_t> failAt;   // the read covering this offset fails with `failure`
  std::string failure = "disk on fire";
  int reads = 0, outOfRange = 0;    // reads asked; reads past size() (hrt must never ask one)
  uint64_t largest = 0;             // the largest piece asked

 private:
  std::string bytes_;
  uint64_t size_;
};

}  // namespace hrt::testing
