// What an input is, told by its first bytes (and for a path, whether it is a folder): the runtime
// opens compiled .hrt files and refuses exports with a message that says where they go instead.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <string_view>

#include "hrt/export.hpp"
#include "hrt/byte_reader.hpp"

namespace hrt::binary {

enum class InputKind { Compiled, Archive, Folder, Other };

// Compiled: the .hrt magic; Archive: a ZIP signature (PK\3\4, or PK\5\6 for an empty archive).
HRT_INTERNAL_API InputKind kindOfBytes(std::span<const std::byte> head);
// The same for a file's first bytes; Folder for a directory; Other when it cannot be read.
InputKind kindOfPath(const std::string& path);

// The same for a reader's first bytes; Other when they cannot be read (reading them all then
// reports the reader's error).
InputKind kindOfReader(ByteReader& reader);

// "is an export folder (not a compiled .hrt): …": why the runtime does not open an Archive or a
// Folder, and what to do instead (`api` names the importer's call and where it is).
std::string exportRefusal(InputKind kind, std::string_view api);

}  // namespace hrt::binary
