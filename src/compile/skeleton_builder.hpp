// Builds one skeleton.xml <skeleton> into the runtime tree (reference §6).
#pragma once

#include "compile/string_table.hpp"
#include "hrt/error.hpp"
#include "hrt/limits.hpp"
#include "hrt/project.hpp"
#include "model/project_data.hpp"
#include "xml/documents.hpp"

namespace hrt::compile {

// Appends the skeleton's nodes to project.nodes (build order) and the skeleton to
// project.skeletons. Cyclic links and trees deeper than the limit are errors; duplicate ids,
// unknown tags and misplaced mattes are warnings.
Status buildSkeleton(const xml::SkeletonDoc& doc, const std::string& file, const LoadLimits& limits,
                     StringTable& strings, ProjectData& project, Diagnostics& diagnostics);

}  // namespace hrt::compile
