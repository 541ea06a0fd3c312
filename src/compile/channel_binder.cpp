#include "compile/channel_binder.hpp"

#include "compile/to_float.hpp"

#include <string>
#include <unordered_map>
#include <vector>

namespace hrt::compile {

bool channelFromAttribute(std::string_view attr, Channel& channel) {
  static const std::pair<std::string_view, Channel> kAttrs[] = {
      {"position.x", Channel::X},
      {"offset.x", Channel::X},
      {"position.y", Channel::Y},
      {"offset.y", Channel::Y},
      {"position.z", Channel::Z},
      {"offset.z", Channel::Z},
      {"position.attr3dpath", Channel::XYZ},
      {"offset.attr3dpath", Channel::XYZ},
      {"offset", Channel::XYZ},
      {"velocity", Channel::Velocity},
      {"scale.x", Channel::ScaleX},
      {"scale.y", Channel::ScaleY},
      {"scale.xy", Channel::ScaleXY},
      {"rotation.anglez", Channel::RotationZ},
      {"rotation.z", Channel::RotationZ},
      {"skew", Channel::Skew},
      {"pivot", Channel::Pivot},
      {"rest.offset.x", Channel::RestOffsetX},
      {"rest.offset.y", Channel::RestOffsetY},
      {"rest.length", Channel::RestLength},
      {"rest.rotation.anglez", Channel::RestRotation},
      {"rest.rotation.z", Channel::RestRotation},
      {"deform.offset.x", Channel::DeformOffsetX},
      {"deform.offset.y", Channel::DeformOffsetY},
      {"deform.length", Channel::DeformLength},
      {"deform.rotation.anglez", Channel::DeformRotation},
      {"deform.rotation.z", Channel::DeformRotation},
      {"opacity", Channel::Opacity},
  };
  for (const auto& [name, c] : kAttrs) {
    if (attr == name) {
      channel = c;
      return true;
    }
  }
  return false;
}

namespace {

bool isTransformChannel(Channel c) { return c <= Channel::Pivot; }
bool isDeformChannel(Channel c) { return c >= Channel::RestOffsetX && c <= Channel::DeformRotation; }

struct PendingLink {
  Index node;        // skeleton-relative node index (first node of that name)
  Channel channel;
};

}  // namespace

void bindChannels(const xml::AnimationDoc& doc, const std::string& file, Index curveBase,
                  const Skeleton& skeleton, Index firstSlot, ProjectData& project,
                  Diagnostics& diagnostics) {
  const uint32_t n = skeleton.nodes.count;
  std::unordered_map<std::string_view, Index> firstByName;
  for (uint32_t i = 0; i < n; ++i) {
    firstByName.emplace(project.str(project.nodes[skeleton.nodes.first + i].name), i);
  }
  // Channel sets under construction (dense), for the first node of each animated name.
  struct DenseSet {
    ChannelSet set;
    ChannelRef channels[kChannelCount];
  };
  std::vector<DenseSet> sets(n);
  std::vector<uint8_t> used(n, 0);

  auto create = [&](Index node, Channel c, ChannelRef ref) {
    ChannelSet& s = sets[node].set;
    used[node] = 1;
    if (s.has(c)) return;   // the first channel of a type wins (reference §2)
    sets[node].channels[static_cast<int>(c)] = ref;
    s.present |= 1u << static_cast<int>(c);
    if (isTransformChannel(c)) s.hasTransform = 1;
    if (isDeformChannel(c)) s.hasDeform = 1;
  };

  // Keyed by views of the document's names, which outlive this call.
  std::unordered_multimap<std::string_view, PendingLink> pending;
  pending.reserve(64);
  std::unordered_map<std::string, int> unknownAttrs;
  Index curve = curveBase;
  for (const auto& section : doc.sections) {
    if (section.kind == xml::AnimationSection::Kind::AttrLinks) {
      pending.clear();   // entering <attrlinks> forgets the links remembered so far
      for (const auto& link : section.attrLinks) {
        Channel c;
        if (!channelFromAttribute(link.attr, c)) {
          if (unknownAttrs[link.attr]++ == 0) {
            diagnostics.push_back({Severity::Warning, {file, link.line, -1},
                                   "attribute '" + link.attr + "' is not animated by hrt (ignored)"});
          }
          continue;
        }
        auto it = firstByName.find(link.node);
        if (it == firstByName.end()) {
          diagnostics.push_back({Severity::Warning, {file, link.line, -1},
                                 "attrlink names node '" + link.node + "', which skeleton '" +
                                     std::string(project.str(skeleton.name)) + "' does not have"});
          continue;
        }
        if (link.value) {
          create(it->second, c, ChannelRef{kNoIndex, toFloat(*link.value)});
        } else if (link.timedValue) {
          pending.emplace(std::string_view(*link.timedValue), PendingLink{it->second, c});
        }
      }
    } else {
      for (const auto& tv : section.timedValues) {
        auto [b, e] = pending.equal_range(tv.name);
        // Links are created in attrlink order; a multimap keeps insertion order per key.
        for (auto it = b; it != e; ++it) create(it->second.node, it->second.channel, ChannelRef{curve, 0});
        ++curve;
      }
    }
  }

  for (uint32_t i = 0; i < n; ++i) project.nodeChannelSets[firstSlot + i] = kNoIndex;
  std::vector<Index> setOfFirst(n, kNoIndex);
  for (uint32_t i = 0; i < n; ++i) {
    if (!used[i]) continue;
    setOfFirst[i] = static_cast<Index>(project.channelSets.size());
    ChannelSet set = sets[i].set;
    set.firstRef = static_cast<Index>(project.channelRefs.size());
    for (int c = 0; c < kChannelCount; ++c) {
      if (set.has(static_cast<Channel>(c))) project.channelRefs.push_back(sets[i].channels[c]);
    }
    project.channelSets.push_back(set);
  }
  // Same-named nodes share the first node's channels (reference §2).
  for (uint32_t i = 0; i < n; ++i) {
    Index first = firstByName[project.str(project.nodes[skeleton.nodes.first + i].name)];
    project.nodeChannelSets[firstSlot + i] = setOfFirst[first];
  }
}

}  // namespace hrt::compile
