#include "xml_mutator.hpp"

#include <array>
#include <cstdlib>
#include <iterator>
#include <random>
#include <string_view>
#include <utility>
#include <vector>

namespace hrt::fuzz {

namespace {

struct Span {
  size_t begin, end;   // [begin, end) in the text
};

// Attribute values: the text between `="` and the next `"`.
std::vector<Span> attributeValues(const std::string& text) {
  std::vector<Span> out;
  for (size_t at = text.find("=\""); at != std::string::npos; at = text.find("=\"", at + 2)) {
    const size_t close = text.find('"', at + 2);
    if (close == std::string::npos) break;
    out.push_back({at + 2, close});
  }
  return out;
}

// Self-closing elements `<name … />`, the unit an export repeats (drw, pt, sprite, link, read …).
std::vector<Span> selfClosingElements(const std::string& text) {
  std::vector<Span> out;
  for (size_t at = text.find('<'); at != std::string::npos; at = text.find('<', at + 1)) {
    if (at + 1 >= text.size() || text[at + 1] == '/' || text[at + 1] == '?' || text[at + 1] == '!') continue;
    const size_t close = text.find('>', at);
    if (close == std::string::npos) break;
    if (close > at && text[close - 1] == '/') out.push_back({at, close + 1});
  }
  return out;
}

constexpr std::array<std::string_view, 24> kHostileValues = {
    "0",     "-1",   "1",          "-0",          "2147483647", "2147483648", "-2147483649", "4294967296",
    "1e300", "-1e300", "1e-300",   "nan",         "inf",        "-inf",       "1e6",         "1000001",
    "0.5",   "",     "99999999999", "0,0,0,0",    "1,2,3",      "-5,-5,10,10", "true",       "../x"};

}  // namespace

bool mutateXmlStructure(std::string& text, uint32_t seed) {
  std::mt19937 random(seed);
  const std::vector<Span> values = attributeValues(text);
  const std::vector<Span> elements = selfClosingElements(text);
  if (values.empty() && elements.empty()) return false;
  auto pick = [&](size_t n) { return static_cast<size_t>(random() % n); };
  for (int attempt = 0; attempt < 4; ++attempt) {
    switch (random() % 6) {
      case 0:   // a hostile value
        if (values.empty()) break;
        {
          const Span v = values[pick(values.size())];
          text.replace(v.begin, v.end - v.begin, kHostileValues[pick(kHostileValues.size())]);
        }
        return true;
      case 1:   // another value of the input: names that refer to other things
        if (values.size() < 2) break;
        {
          const Span from = values[pick(values.size())], to = values[pick(values.size())];
          const std::string name = text.substr(from.begin, from.end - from.begin);
          text.replace(to.begin, to.end - to.begin, name);
        }
        return true;
      case 2:   // a number nudged: ±1, negated, scaled
        if (values.empty()) break;
        {
          const Span v = values[pick(values.size())];
          const std::string old = text.substr(v.begin, v.end - v.begin);
          char* end = nullptr;
          const double x = std::strtod(old.c_str(), &end);
          if (end == old.c_str()) break;
          const double changed[] = {x + 1, x - 1, -x, x * 1000, x / 3, x + 0.5};
          text.replace(v.begin, v.end - v.begin, std::to_string(changed[pick(std::size(changed))]));
        }
        return true;
      case 3:   // an element repeated
        if (elements.empty()) break;
        {
          const Span e = elements[pick(elements.size())];
          const std::string copy = text.substr(e.begin, e.end - e.begin);
          text.insert(e.end, copy);
        }
        return true;
      case 4:   // an element dropped
        if (elements.empty()) break;
        {
          const Span e = elements[pick(elements.size())];
          text.erase(e.begin, e.end - e.begin);
        }
        return true;
      case 5:   // two elements swapped (the later first, so the earlier span stays valid)
        if (elements.size() < 2) break;
        {
          Span a = elements[pick(elements.size())], b = elements[pick(elements.size())];
          if (a.begin == b.begin) break;
          if (b.begin < a.begin) std::swap(a, b);
          if (a.end > b.begin) break;
          const std::string first = text.substr(a.begin, a.end - a.begin), second = text.substr(b.begin, b.end - b.begin);
          text.replace(b.begin, b.end - b.begin, first);
          text.replace(a.begin, a.end - a.begin, second);
        }
        return true;
    }
  }
  return false;
}

}  // namespace hrt::fuzz
