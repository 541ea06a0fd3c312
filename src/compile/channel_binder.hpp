// Binds an animation's attrlinks to the nodes of one skeleton (reference §2).
#pragma once

#include "hrt/error.hpp"
#include "hrt/project.hpp"
#include "model/project_data.hpp"
#include "xml/documents.hpp"

namespace hrt::compile {

// Maps an attrlink attribute name to its channel; false for names the runtime ignores.
bool channelFromAttribute(std::string_view attr, Channel& channel);

// Appends one channel set per animated node to project.channelSets and fills
// project.nodeChannelSets[firstSlot + i] for each node i of the skeleton. `curveBase` is the index
// of the animation's first curve (its timed values, in file order, were compiled before).
void bindChannels(const xml::AnimationDoc& doc, const std::string& file, Index curveBase,
                  const Skeleton& skeleton, Index firstSlot, ProjectData& project,
                  Diagnostics& diagnostics);

}  // namespace hrt::compile
