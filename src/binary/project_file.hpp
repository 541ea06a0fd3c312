// Compiled .hrt files on disk: writing (atomically) and opening (read, verified, used in place).
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "hrt/byte_reader.hpp"
#include "hrt/error.hpp"
#include "hrt/limits.hpp"
#include "hrt/project.hpp"
#include "model/project_data.hpp"

namespace hrt::binary {

// True when the file starts with the compiled-project magic.
bool isProjectFile(const std::string& path);

// The format version a compiled file's header states (0.0 when it cannot be read).
struct FormatVersion {
  uint16_t major = 0, minor = 0;
};
FormatVersion projectFileVersion(const std::string& path);

// Writes the project's image to `path` through a temporary file renamed into place: a failure
// leaves no partial file and keeps any previous one.
Status writeProjectFile(const Project& project, const std::string& path);

// Fills `out` with the reader's first out.size() bytes, in pieces; errors name `name` and the offset.
Status readAll(ByteReader& reader, std::span<std::byte> out, const std::string& name);

// Reads a compiled project through `reader` into one aligned buffer and verifies it; `name`
// names it in errors. reader.size() is checked against limits.maxTotalBytes first.
Result<Project> readProject(ByteReader& reader, const std::string& name, const LoadLimits& limits);

// Reads the file into one aligned buffer, verifies it and returns the Project viewing it. Project::origin is
// the file's folder joined with the texture root recorded at conversion.
Result<Project> readProjectFile(const std::string& path, const LoadLimits& limits);

// The builder's arrays copied back out of a Project (to change it and pack it again).
ProjectData unpackProject(const Project& project);

}  // namespace hrt::binary
