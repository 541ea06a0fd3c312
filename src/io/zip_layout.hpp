// Byte offsets inside a ZIP archive, for error messages. libzip says what is wrong with an
// archive or an entry but not where; these find the end-of-central-directory record and an
// entry's local header from the raw bytes, so a message can point at them (DESIGN.md "Bad input").
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

namespace hrt::io {

// Reads up to `count` bytes at `offset` of the archive (fewer at its end, none past it).
using ZipBytes = std::function<std::string(uint64_t offset, size_t count)>;

// Offset of the end-of-central-directory record (signature PK\5\6) of an archive of `size`
// bytes, searched where the format allows it (the last 22 + 65535 bytes); nullopt when absent.
std::optional<uint64_t> findEndOfCentralDirectory(uint64_t size, const ZipBytes& read);

// Offset of the local header of central-directory entry `index` (libzip's entry index), or
// nullopt when the directory cannot be walked that far (damaged, or ZIP64 fields).
std::optional<uint64_t> localHeaderOffset(uint64_t size, const ZipBytes& read, uint64_t index);

}  // namespace hrt::io
