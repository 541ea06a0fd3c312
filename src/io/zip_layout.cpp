#include "io/zip_layout.hpp"

#include <algorithm>

namespace hrt::io {

namespace {

constexpr size_t kEndRecordBytes = 22;
constexpr size_t kMaxCommentBytes = 65535;
constexpr size_t kCentralHeaderBytes = 46;

uint32_t little(const std::string& b, size_t at, int bytes) {
  uint32_t v = 0;
  for (int k = bytes - 1; k >= 0; --k) v = v << 8 | static_cast<unsigned char>(b[at + static_cast<size_t>(k)]);
  return v;
}

}  // namespace

std::optional<uint64_t> findEndOfCentralDirectory(uint64_t size, const ZipBytes& read) {
  if (size < kEndRecordBytes) return std::nullopt;
  const uint64_t window = std::min<uint64_t>(size, kEndRecordBytes + kMaxCommentBytes);
  const uint64_t start = size - window;
  const std::string tail = read(start, static_cast<size_t>(window));
  if (tail.size() < kEndRecordBytes) return std::nullopt;
  for (size_t at = tail.size() - kEndRecordBytes + 1; at-- > 0;) {   // the last record wins
    if (tail.compare(at, 4, "PK\x05\x06", 4) == 0) return start + at;
  }
  return std::nullopt;
}

std::optional<uint64_t> localHeaderOffset(uint64_t size, const ZipBytes& read, uint64_t index) {
  const std::optional<uint64_t> end = findEndOfCentralDirectory(size, read);
  if (!end) return std::nullopt;
  const std::string record = read(*end, kEndRecordBytes);
  if (record.size() < kEndRecordBytes) return std::nullopt;
  const uint32_t entries = little(record, 10, 2);
  const uint32_t directoryBytes = little(record, 12, 4);
  const uint32_t directoryStart = little(record, 16, 4);
  // 0xFFFF / 0xFFFFFFFF: the real values are in ZIP64 records, which messages do without.
  if (entries == 0xFFFF || directoryBytes == 0xFFFFFFFFu || directoryStart == 0xFFFFFFFFu) return std::nullopt;
  if (index >= entries || uint64_t{directoryStart} + directoryBytes > *end) return std::nullopt;
  const std::string directory = read(directoryStart, directoryBytes);
  size_t at = 0;
  for (uint64_t i = 0;; ++i) {
    if (directory.size() < kCentralHeaderBytes || at > directory.size() - kCentralHeaderBytes) return std::nullopt;
    if (directory.compare(at, 4, "PK\x01\x02", 4) != 0) return std::nullopt;
    if (i == index) {
      const uint32_t local = little(directory, at + 42, 4);
      if (local == 0xFFFFFFFFu || local >= size) return std::nullopt;
      return local;
    }
    at += kCentralHeaderBytes + little(directory, at + 28, 2) + little(directory, at + 30, 2) +
          little(directory, at + 32, 2);
  }
}

}  // namespace hrt::io
