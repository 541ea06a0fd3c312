// An export unpacked in a folder on disk.
#pragma once

#include <memory>
#include <string>

#include "io/export_source.hpp"

namespace hrt::io {

// `root` must be an existing folder; it is not checked for stage.xml here (reading it reports
// "stage.xml: file not found in <root>"). Paths given to the source are checked with
// normalizeRelativePath: absolute paths and ".." are refused, so reads stay inside `root`
// (symbolic links inside the export are followed, as the artist made them).
Result<std::unique_ptr<ExportSource>> openDirectory(const std::string& root,
                                                    const LoadLimits& limits);

}  // namespace hrt::io
