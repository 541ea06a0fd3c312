// libFuzzer target: the whole XML path, from the five files to evaluated clips.
//
// The input is an export in the container format of fuzz_support.hpp (splitContainer): sections
// separated by lines "--8<--", in the order stage.xml, skeleton.xml, animation.xml,
// drawingAnimation.xml, spriteSheets.xml, and further files named by "--8<-- PATH" separators.
// The files go into a MemorySource that the loader proper reads (hrt::loadProject and
// hrt::validateExport over an ExportSource, compile/load_source.hpp), so the fuzzer runs exactly
// the pipeline a folder or a .tbg goes through. An input of odd size is validated (which decodes
// every sheet PNG and assembles every packed loose-sprite sheet); one of even size is loaded, and
// a project that loads must verify as a compiled image (checkImageRoundTrip) and every clip is
// evaluated (exerciseProject): evaluation must not fail on anything that loads. Half of those load
// again with only their first clip named (LoadOptions::clips), which must load too.
//
// LLVMFuzzerCustomMutator makes most mutations structural (xml_mutator.hpp): whole exports are
// large, and byte flips mostly stop at the XML parser, so the loader and compiler behind it
// were reached by few inputs.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

#include "compile/load_source.hpp"
#include "fuzz_support.hpp"
#include "xml_mutator.hpp"

extern "C" size_t LLVMFuzzerMutate(uint8_t* data, size_t size, size_t maxSize);

extern "C" size_t LLVMFuzzerCustomMutator(uint8_t* data, size_t size, size_t maxSize, unsigned int seed) {
  // One in four mutations stays a byte mutation, so the parser's own paths are still explored.
  if (seed % 4 != 0) {
    std::string text(reinterpret_cast<const char*>(data), size);
    if (hrt::fuzz::mutateXmlStructure(text, seed / 4) && text.size() <= maxSize) {
      std::memcpy(data, text.data(), text.size());
      return text.size();
    }
  }
  return LLVMFuzzerMutate(data, size, maxSize);
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace hrt;
  static const LoadOptions options = [] {
    LoadOptions o;
    o.limits = fuzz::fuzzLimits();
    o.limits.maxImageSide = 1024;   // packed sheets are assembled: at most 4 MB of pixels each (the demo's is 1024x512)
    return o;
  }();
  const std::string_view input = fuzz::asText(data, size);
  fuzz::MemorySource source(options.limits);
  fuzz::splitContainer(input, source);
  // An input takes one of the two passes, chosen by its size (so always the same one): each parses
  // and compiles the whole export, and doing both halved the executions per second.
  if (size % 2 == 1) {
    fuzz::keep(static_cast<double>(validateExport(source, options).size()));
    return 0;
  }
  Result<LoadedProject> loaded = loadProject(source, options);
  if (!loaded) return 0;
  fuzz::checkImageRoundTrip(*loaded->project, options.limits, true);
  fuzz::keep(fuzz::exerciseProject(*loaded->project));
  // Half of those are loaded again naming their first clip (LoadOptions::clips): reading less of
  // an export that loads whole cannot fail, and what it loads is evaluated too.
  const Project& whole = *loaded->project;
  if (size % 4 != 2 || whole.clips.empty()) return 0;
  LoadOptions one = options;
  one.clips = {std::string(whole.str(whole.clips[0].name))};
  fuzz::MemorySource again(options.limits);
  fuzz::splitContainer(input, again);
  Result<LoadedProject> alone = loadProject(again, one);
  if (!alone) {
    if (!fuzz::quotesALessThan(input)) __builtin_trap();
    return 0;
  }
  fuzz::keep(fuzz::exerciseProject(*alone->project));
  return 0;
}
