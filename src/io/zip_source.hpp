// A .tbg export: a ZIP archive (stored or deflated entries) read in place with libzip.
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "io/export_source.hpp"

namespace hrt::io {

// True when `firstBytes` starts with a ZIP local-file signature (PK\3\4), or the end-of-archive
// signature an empty archive starts with (PK\5\6).
bool looksLikeZip(std::string_view firstBytes);

// The export is at the archive's root when it holds stage.xml there, else inside the one
// top-level folder holding `<folder>/stage.xml` (other top-level entries, such as macOS's
// __MACOSX/, are then invisible). The whole archive is refused when an entry name is absolute or
// has a '..' component, when it has more than limits.maxArchiveEntries entries, or when it holds
// duplicate names. Entry sizes and total bytes are checked on read.
Result<std::unique_ptr<ExportSource>> openZipFile(const std::string& path,
                                                  const LoadLimits& limits);

// Same, from archive bytes in memory; `name` is used in messages and description(). Bytes that
// do not start as looksLikeZip() wants are refused (openExport checks that for files).
Result<std::unique_ptr<ExportSource>> openZipMemory(std::string bytes, const std::string& name,
                                                    const LoadLimits& limits);

}  // namespace hrt::io
