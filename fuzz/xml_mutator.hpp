// Structure-aware mutation of XML text for the fuzzers whose inputs are whole exports
// (fuzz_project_xml): instead of flipping bytes, which mostly breaks the XML and stops at the
// parser, it changes what the loader looks at inside well-formed files — attribute values
// (numbers made hostile, names swapped for other names of the input, so that references stay
// plausible) and the order and number of elements.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace hrt::fuzz {

// Mutates `text` in place with one structural change chosen by `seed`; returns false when the
// text offers nothing to change (no attribute, no element), so the caller falls back to a byte
// mutation. The result may be longer than the input.
bool mutateXmlStructure(std::string& text, uint32_t seed);

}  // namespace hrt::fuzz
