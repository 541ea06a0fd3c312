// The XML load pipeline over any ExportSource (a folder, a .tbg archive, or bytes in memory, as
// the fuzzers use): what hrt::loadProject and hrt::validateExport run once they have opened the path.
#pragma once

#include "hrt/load.hpp"
#include "io/export_source.hpp"

namespace hrt {

// Where a loaded project's sheets are read from later: the export (Project::origin is
// source.description()), or embedded in the project (sources that are gone after the load,
// such as an archive in memory; the project then has no origin).
enum class SheetImages { FromSource, Embedded };

// Reads and compiles the export `source` holds.
Result<LoadedProject> loadProject(io::ExportSource& source, const LoadOptions& options = {},
                                  SheetImages images = SheetImages::FromSource);

// Every problem found in the export `source` holds (decodes every image, checks sound files).
Diagnostics validateExport(io::ExportSource& source, const LoadOptions& options = {});

}  // namespace hrt
