// Opening a compiled .hrt: the runtime's loading (libhrt_runtime, no XML). Exports (folders,
// .tbg archives) are the importer's: hrt/load.hpp (libhrt_import), or `hrt convert` ahead of time.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "hrt/export.hpp"
#include "hrt/byte_reader.hpp"
#include "hrt/error.hpp"
#include "hrt/limits.hpp"
#include "hrt/project.hpp"

namespace hrt {

struct LoadOptions {
  LoadLimits limits;
  // The largest texture side the engine takes (0: any). Sheets wider or taller are repacked into
  // pages of at most that side, and draw data names each batch's page (Project::textureOf). A
  // compiled .hrt keeps the pages it was converted with; opening one whose textures exceed this
  // side is an error that says to convert it with the side.
  uint32_t maxTextureSide = 0;
  // The clips to load from an export, by name (stage or props clips); empty loads every clip.
  // Only what they play is read and compiled: their skeletons, animations, drawing animations and
  // sprite sheets, so a game that plays one clip of many skips most of animation.xml. A name the
  // export has no clip of is an error (NotFound) listing the clips it has. A compiled .hrt always
  // opens whole: `hrt convert --clip` makes one with fewer clips. Validation checks every clip.
  std::vector<std::string> clips;
};

struct LoadedProject {
  std::shared_ptr<const Project> project;
  Diagnostics diagnostics;   // warnings: unknown tags/attributes, missing sprites, ...
};

// A version of the .hrt format (docs/binary-format.md): a reader opens files of its own major
// version and any minor (later minors only add sections).
struct FormatVersion {
  uint16_t major = 0, minor = 0;
};
// The version this library writes, and the newest it reads.
HRT_API FormatVersion compiledFormatVersion();
// The version the header of the file at `path` states; nullopt when it is no compiled project
// (or cannot be read). Reads the header only: the file may still fail to open.
HRT_API std::optional<FormatVersion> compiledFileVersion(const std::string& path);

// Opens a compiled .hrt file: read into one buffer, verified (errors give the byte offset),
// evaluated in place. A folder or a .tbg is refused with a message saying it is an export, to be
// loaded with hrt::loadProject (the importer) or converted with `hrt convert`. Project::origin is
// the file's folder joined with the texture root recorded at conversion.
HRT_API Result<LoadedProject> openCompiledProject(const std::string& path, const LoadOptions& options = {});

// The same from bytes in memory, which are copied (they need not outlive the call). `name` names
// the input in messages. The project has no origin: textures not embedded in the file, and the
// export's other files (sounds), cannot be read through it; convert with --embed-textures.
HRT_API Result<LoadedProject> openCompiledProject(std::span<const std::byte> bytes, std::string_view name,
                                          const LoadOptions& options = {});

// The same through a reader: reader.size() is checked against options.limits.maxTotalBytes before
// anything is read, then the bytes are read in pieces into one buffer.
HRT_API Result<LoadedProject> openCompiledProject(ByteReader& reader, std::string_view name, const LoadOptions& options = {});

}  // namespace hrt
