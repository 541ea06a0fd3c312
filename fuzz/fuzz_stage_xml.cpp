// libFuzzer target: xml::readStage on its own. The input is the text of stage.xml.
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "xml/readers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const hrt::LoadLimits limits = hrt::fuzz::fuzzLimits();
  hrt::Diagnostics diagnostics;
  auto result = hrt::xml::readStage(hrt::fuzz::asText(data, size), "stage.xml", limits, diagnostics);
  (void)result;
  return 0;
}
