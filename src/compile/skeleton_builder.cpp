#include "compile/skeleton_builder.hpp"

#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace hrt::compile {

namespace {

// A child as it was appended: a link that moves a node elsewhere leaves its old entry behind,
// recognised as stale because the node's move count has gone on (removing it would cost the
// length of the sibling list, O(n²) over a skeleton's links).
struct ChildRef {
  int node;
  uint32_t move;
};

struct TempNode {
  std::string identity, name;
  NodeKind kind = NodeKind::Peg;
  bool declared = true;
  int parent = -1;
  uint32_t moves = 0;              // how often a link has moved it
  std::vector<ChildRef> children;  // in append order; stale entries included
  uint32_t line = 0;
};

bool kindFromTag(const std::string& tag, NodeKind& kind) {
  static const std::pair<const char*, NodeKind> kTags[] = {
      {"peg", NodeKind::Peg},         {"read", NodeKind::Read},
      {"bone", NodeKind::Bone},       {"cutter", NodeKind::Cutter},
      {"inverseCutter", NodeKind::InverseCutter}, {"cutterInverse", NodeKind::InverseCutter},
      {"matte", NodeKind::Matte},     {"deform", NodeKind::Deform},
      {"deformRoot", NodeKind::DeformRoot}};
  for (const auto& [name, k] : kTags) {
    if (tag == name) {
      kind = k;
      return true;
    }
  }
  return false;
}

bool isEffect(NodeKind k) {
  return k == NodeKind::Cutter || k == NodeKind::InverseCutter || k == NodeKind::Deform;
}
bool isMatte(NodeKind k) { return k == NodeKind::Matte || k == NodeKind::DeformRoot; }

constexpr std::string_view kHarmonyTopGroup = "Top";

class Builder {
 public:
  Builder(const xml::SkeletonDoc& doc, const std::string& file, const LoadLimits& limits,
          StringTable& strings, ProjectData& project, Diagnostics& diagnostics)
      : doc_(doc), file_(file), limits_(limits), strings_(strings), project_(project),
        diagnostics_(diagnostics) {}

  Status run() {
    temp_.push_back(TempNode{});  // the temporary root
    for (const auto& n : doc_.nodes) {
      NodeKind kind;
      if (!kindFromTag(n.tag, kind)) {
        warn(n.line, "node <" + n.tag + "> '" + n.name + "' is not supported and is ignored");
        continue;
      }
      std::string identity = n.id ? *n.id : n.name;
      if (byIdentity_.count(identity)) {
        warn(n.line, "duplicate node id '" + identity + "': this declaration is ignored");
        continue;
      }
      add(identity, n.name, kind, true, n.line);
    }
    for (const auto& link : doc_.links) {
      int in = find(link.in);
      if (in < 0) {
        // Harmony links a skeleton's roots to the skeleton itself, by its name or as "Top" (the
        // scene's top group, whatever the skeleton is called): neither is declared, and the
        // reference makes it a root peg. Only another undeclared name may be a lost node.
        if (link.in != doc_.name && link.in != kHarmonyTopGroup) {
          warn(link.line, "link names undeclared node '" + link.in + "': it becomes a peg");
        }
        in = add(link.in, link.in, NodeKind::Peg, false, link.line);
      }
      int out = find(link.out);
      if (out < 0) {
        warn(link.line, "link names undeclared node '" + link.out + "': it becomes a peg");
        out = add(link.out, link.out, NodeKind::Peg, false, link.line);
      }
      // Walk up from `in` (bounded: a tree deeper than the limit is refused anyway).
      uint32_t steps = 0;
      for (int a = in; a >= 0; a = temp_[a].parent) {
        if (++steps > limits_.maxTreeDepth + 2) {
          return makeError(ErrorCode::Limit, file_, link.line, "skeleton '" + doc_.name + "' is deeper than " +
                                                 std::to_string(limits_.maxTreeDepth) + " levels");
        }
        if (a == out) {
          return makeError(ErrorCode::Inconsistent, file_, link.line,
                           "cyclic link: '" + link.out + "' is already an ancestor of '" +
                               link.in + "' in skeleton '" + doc_.name + "'");
        }
      }
      ++temp_[out].moves;   // its entry under the old parent is stale from now on
      temp_[in].children.push_back({out, temp_[out].moves});
      temp_[out].parent = in;
    }

    if (tooMany_) {
      return makeError(ErrorCode::Limit, file_, doc_.line, "skeleton '" + doc_.name + "' has more than " +
                                             std::to_string(limits_.maxNodesPerSkeleton) + " nodes");
    }
    Skeleton skeleton;
    skeleton.name = strings_.add(doc_.name);
    skeleton.nodes.first = static_cast<Index>(project_.nodes.size());
    for (const ChildRef& child : temp_[0].children) {
      if (!current(child)) continue;
      Status s = emit(child.node, kNoIndex, kNoIndex, 0);
      if (!s) return s;
    }
    skeleton.nodes.count = static_cast<uint32_t>(project_.nodes.size() - skeleton.nodes.first);
    if (skeleton.nodes.count > limits_.maxNodesPerSkeleton) {
      return makeError(ErrorCode::Limit, file_, doc_.line, "skeleton '" + doc_.name + "' has more than " +
                                             std::to_string(limits_.maxNodesPerSkeleton) + " nodes");
    }
    project_.skeletons.push_back(skeleton);
    return {};
  }

 private:
  int add(const std::string& identity, const std::string& name, NodeKind kind, bool declared,
          uint32_t line) {
    if (temp_.size() > limits_.maxNodesPerSkeleton) tooMany_ = true;
    int index = static_cast<int>(temp_.size());
    TempNode n;
    n.identity = identity;
    n.name = name;
    n.kind = kind;
    n.declared = declared;
    n.parent = 0;
    n.line = line;
    temp_.push_back(std::move(n));
    temp_[0].children.push_back({index, 0});
    byIdentity_.emplace(identity, index);
    return index;
  }

  bool current(const ChildRef& child) const { return temp_[child.node].moves == child.move; }

  int find(const std::string& identity) const {
    auto it = byIdentity_.find(identity);
    return it == byIdentity_.end() ? -1 : it->second;
  }

  // Appends node t and everything beneath it: the node, its effect's matte subtree (whose
  // transform parent is t's parent, reference §10/§11), then its other children in link order.
  Status emit(int t, Index parent, Index effectOwner, uint32_t depth) {
    if (depth > limits_.maxTreeDepth) {
      return makeError(ErrorCode::Limit, file_, temp_[t].line, "skeleton '" + doc_.name + "' is deeper than " +
                                                 std::to_string(limits_.maxTreeDepth) + " levels");
    }
    const TempNode& tn = temp_[t];
    Index index = static_cast<Index>(project_.nodes.size());
    SkeletonNode node;
    node.name = strings_.add(tn.name);
    node.parent = parent;
    node.kind = tn.kind;
    node.declared = tn.declared ? 1 : 0;
    node.effectOwner = effectOwner;
    node.inMatte = effectOwner != kNoIndex ? 1 : 0;
    node.depth = depth;
    project_.nodes.push_back(node);

    int matteChild = -1;
    std::vector<int> normal;
    for (const ChildRef& ref : tn.children) {
      if (!current(ref)) continue;
      const int c = ref.node;
      if (isMatte(temp_[c].kind) && isEffect(tn.kind)) {
        if (matteChild >= 0) {
          warn(temp_[c].line, "effect '" + tn.name + "' already has a matte; '" + temp_[c].name +
                                  "' and its subtree are ignored");
          continue;
        }
        matteChild = c;
      } else {
        if (isMatte(temp_[c].kind)) {
          warn(temp_[c].line, "matte '" + temp_[c].name + "' is not under a cutter or deform node; " +
                                  "it is treated as a peg");
        }
        normal.push_back(c);
      }
    }
    if (matteChild >= 0) {
      project_.nodes[index].matte = static_cast<Index>(project_.nodes.size());
      Status s = emit(matteChild, parent, index, depth);
      if (!s) return s;
    }
    for (int c : normal) {
      Status s = emit(c, index, effectOwner, depth + 1);
      if (!s) return s;
    }
    project_.nodes[index].subtreeEnd = static_cast<Index>(project_.nodes.size());
    return {};
  }

  void warn(uint32_t line, std::string message) {
    diagnostics_.push_back({Severity::Warning, {file_, line, -1}, std::move(message)});
  }

  const xml::SkeletonDoc& doc_;
  const std::string& file_;
  const LoadLimits& limits_;
  StringTable& strings_;
  ProjectData& project_;
  Diagnostics& diagnostics_;
  std::vector<TempNode> temp_;
  std::unordered_map<std::string, int> byIdentity_;
  bool tooMany_ = false;
};

}  // namespace

Status buildSkeleton(const xml::SkeletonDoc& doc, const std::string& file, const LoadLimits& limits,
                     StringTable& strings, ProjectData& project, Diagnostics& diagnostics) {
  return Builder(doc, file, limits, strings, project, diagnostics).run();
}

}  // namespace hrt::compile
