// libFuzzer target: xml::readSkeletons on its own. The input is the text of skeleton.xml.
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "xml/readers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const hrt::LoadLimits limits = hrt::fuzz::fuzzLimits();
  hrt::Diagnostics diagnostics;
  auto result = hrt::xml::readSkeletons(hrt::fuzz::asText(data, size), "skeleton.xml", limits, diagnostics);
  (void)result;
  return 0;
}
