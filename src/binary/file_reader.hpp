// Regular files read with the system's own calls (open, fstat, pread): the libraries' file reads,
// without iostreams, whose locale machinery was a quarter of the WebAssembly runtime module.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "hrt/byte_reader.hpp"
#include "hrt/export.hpp"
#include "hrt/error.hpp"

namespace hrt::binary {

// A reader over a regular file; errors name `path` (NotFound when it does not exist, Io when it
// cannot be opened or is not a regular file: a folder, a FIFO or a device is refused without
// reading from it).
HRT_INTERNAL_API Result<std::unique_ptr<ByteReader>> openFileReader(const std::string& path);

// The whole file, at most maxBytes (a Limit error beyond); errors name `name`.
HRT_INTERNAL_API Result<std::string> readFileBytes(const std::string& path, const std::string& name, uint64_t maxBytes);

}  // namespace hrt::binary
