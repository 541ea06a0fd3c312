// libFuzzer target: a compiled .hrt image from an untrusted source. binary::openImage verifies
// it (header, section table, then every index and range of the model); whatever it accepts must
// be safe to use: every clip is evaluated at frames 0, 1, 2.5 and its length, with draws, bones,
// skinned meshes, locators and channel values (exerciseProject), and the project must survive
// unpacking and packing again. A crash here is a gap in the verifier (or in the evaluator).
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "binary/project_image.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace hrt;
  static const LoadLimits limits = fuzz::fuzzLimits();
  // A real file is mapped (page-aligned) or read into an allocateImage buffer: copy, so that the
  // views are aligned as they are there and ASan sees the exact end of the bytes.
  std::shared_ptr<std::byte> bytes = binary::allocateImage(size);
  if (size) std::memcpy(bytes.get(), data, size);
  Result<Project> project = binary::openImage(binary::Image{bytes, size}, "fuzz.hrt", limits);
  if (!project) return 0;
  fuzz::keep(fuzz::exerciseProject(*project));
  fuzz::checkImageRoundTrip(*project, limits, false);
  return 0;
}
