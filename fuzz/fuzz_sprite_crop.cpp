// libFuzzer target: xml::readSpriteCrop on its own. The input is the text of one loose-sprite
// crop file (sprites/<sheet>/<resolution>/<name>.png.sprite).
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "xml/readers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const hrt::LoadLimits limits = hrt::fuzz::fuzzLimits();
  hrt::Diagnostics diagnostics;
  auto result = hrt::xml::readSpriteCrop(hrt::fuzz::asText(data, size), "sprites/s/r/a.png.sprite", "a.png",
                                         limits, diagnostics);
  (void)result;
  return 0;
}
