// Compiled .hrt files: opening them (read, verified, used in place); writing is the
// converter's (compile/convert_export.cpp).
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "hrt/export.hpp"
#include "hrt/byte_reader.hpp"
#include "hrt/error.hpp"
#include "hrt/limits.hpp"
#include "hrt/project.hpp"
#include "model/project_data.hpp"

namespace hrt::binary {

// True when the file starts with the compiled-project magic.
HRT_INTERNAL_API bool isProjectFile(const std::string& path);

// Fills `out` with the reader's first out.size() bytes, in pieces; errors name `name` and the offset.
HRT_INTERNAL_API Status readAll(ByteReader& reader, std::span<std::byte> out, const std::string& name);

// Reads a compiled project through `reader` into one aligned buffer and verifies it; `name`
// names it in errors. reader.size() is checked against limits.maxTotalBytes first.
Result<Project> readProject(ByteReader& reader, const std::string& name, const LoadLimits& limits);

// Reads the file into one aligned buffer, verifies it and returns the Project viewing it. Project::origin is
// the file's folder joined with the texture root recorded at conversion.
HRT_INTERNAL_API Result<Project> readProjectFile(const std::string& path, const LoadLimits& limits);

// The builder's arrays copied back out of a Project (to change it and pack it again).
HRT_INTERNAL_API ProjectData unpackProject(const Project& project);

}  // namespace hrt::binary
