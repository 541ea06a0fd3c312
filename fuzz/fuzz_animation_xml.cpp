// libFuzzer target: xml::readAnimations on its own. The input is the text of animation.xml.
// The text is also read as a load naming one clip reads it (only the first animation's name,
// the rest cut out before parsing by left_out_elements): what that read keeps must be what the
// whole read gives for that name, line for line.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_support.hpp"
#include "xml/readers.hpp"

namespace {

using namespace hrt::xml;

void expectSame(const AnimationDoc& a, const AnimationDoc& b) {
  bool same = a.name == b.name && a.line == b.line && a.sections.size() == b.sections.size();
  for (size_t s = 0; same && s < a.sections.size(); ++s) {
    const AnimationSection& x = a.sections[s];
    const AnimationSection& y = b.sections[s];
    same = x.kind == y.kind && x.line == y.line && x.attrLinks.size() == y.attrLinks.size() &&
           x.timedValues.size() == y.timedValues.size();
    for (size_t t = 0; same && t < x.timedValues.size(); ++t) {
      same = x.timedValues[t].name == y.timedValues[t].name && x.timedValues[t].line == y.timedValues[t].line &&
             x.timedValues[t].points.size() == y.timedValues[t].points.size();
    }
  }
  if (!same) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const hrt::LoadLimits limits = hrt::fuzz::fuzzLimits();
  const std::string_view text = hrt::fuzz::asText(data, size);
  hrt::Diagnostics diagnostics;
  auto whole = readAnimations(text, "animation.xml", limits, diagnostics);
  if (!whole || whole->animations.empty()) return 0;
  const NameSet one = {whole->animations[0].name};
  hrt::Diagnostics oneDiagnostics;
  auto some = readAnimations(text, "animation.xml", limits, oneDiagnostics, &one);
  if (hrt::fuzz::quotesALessThan(text)) return 0;
  if (!some) __builtin_trap();   // cutting whole elements out of a well-formed text keeps it well-formed
  size_t k = 0;
  for (const AnimationDoc& a : whole->animations) {
    if (a.name != *one.begin()) continue;
    if (k >= some->animations.size()) __builtin_trap();
    expectSame(a, some->animations[k++]);
  }
  if (k != some->animations.size()) __builtin_trap();
  return 0;
}
