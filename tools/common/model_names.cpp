// Model enum names (model_names.hpp).
#include "model_names.hpp"

namespace hrt::tools {

const char* nodeKindName(NodeKind k) {
  switch (k) {
    case NodeKind::Peg: return "peg";
    case NodeKind::Read: return "read";
    case NodeKind::Bone: return "bone";
    case NodeKind::Cutter: return "cutter";
    case NodeKind::InverseCutter: return "inverseCutter";
    case NodeKind::Matte: return "matte";
    case NodeKind::Deform: return "deform";
    case NodeKind::DeformRoot: return "deformRoot";
  }
  return "?";
}

}  // namespace hrt::tools
