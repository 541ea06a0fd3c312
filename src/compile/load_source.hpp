// The XML load pipeline over any ExportSource (a folder, a .tbg archive, or bytes in memory, as
// the fuzzers use): what hrt::loadProject and hrt::validateExport run once they have opened the path.
#pragma once

#include "hrt/load.hpp"
#include "io/export_source.hpp"

namespace hrt {

// Reads and compiles the export `source` holds; Project::origin is source.description().
Result<LoadedProject> loadProject(io::ExportSource& source, const LoadOptions& options = {});

// Every problem found in the export `source` holds (decodes every image, checks sound files).
Diagnostics validateExport(io::ExportSource& source, const LoadOptions& options = {});

}  // namespace hrt
