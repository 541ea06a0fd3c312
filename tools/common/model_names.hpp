// Names of model enums as stage.xml / skeleton.xml spell them, for the tools' output.
#pragma once

#include "hrt/project.hpp"

namespace hrt::tools {

const char* nodeKindName(NodeKind kind);   // "peg", "read", "bone", "cutter", …

}  // namespace hrt::tools
