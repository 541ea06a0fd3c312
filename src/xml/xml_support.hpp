// Shared machinery of the xml/ readers: parsing with pugixml, file:line locations, strict number
// parsing, known-attribute checks and capped warnings. Internal to xml/; nothing here escapes it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <pugixml.hpp>

#include "hrt/error.hpp"
#include "hrt/limits.hpp"
#include "xml/readers.hpp"

namespace hrt::xml::detail {

// Thrown inside a reader and caught at its entry point, which turns it into Result's error.
// Readers nest a few levels deep; this keeps every helper a plain value-returning call.
struct ReadFailure {
  Error error;
};

// Whole string is a finite number, optional surrounding spaces (std::from_chars: no locale).
bool parseDouble(std::string_view text, double& out);
// Whole string is a base-10 int32, optional surrounding spaces.
bool parseInt(std::string_view text, int32_t& out);
std::string_view trimSpaces(std::string_view text);

// Maps byte offsets of the parsed buffer to 1-based lines. Readers ask in file order, so it counts
// the newlines between the previous offset asked and this one (either direction): exact, and
// linear in the file over a whole read.
class LineIndex {
 public:
  explicit LineIndex(std::string_view text) : text_(text) {}
  uint32_t lineOf(std::ptrdiff_t offset);

 private:
  std::string_view text_;
  std::size_t offset_ = 0;   // the last offset asked (clamped to the text)
  std::size_t line_ = 1;     // its line
};

// One file being read: where messages go, the limits, and attribute helpers that fail or warn
// with the element's line. Attribute values are checked against maxStringLength by
// checkAttributes, which every reader calls once per element before reading it.
class Context {
 public:
  Context(std::string_view text, const std::string& file, const LoadLimits& limits,
          Diagnostics& diagnostics);

  const std::string& file() const { return file_; }
  const LoadLimits& limits() const { return limits_; }

  // Parses the text and returns its root element, which must be named `rootName`.
  pugi::xml_node parseRoot(pugi::xml_document& doc, const char* rootName);

  uint32_t line(pugi::xml_node node) const;
  [[noreturn]] void fail(pugi::xml_node node, const std::string& message) const;
  // The same for a LoadLimits bound exceeded (ErrorCode::Limit; fail is ErrorCode::Parse).
  [[noreturn]] void failLimit(pugi::xml_node node, const std::string& message) const;
  void warn(pugi::xml_node node, const std::string& message);

  // Warns about attributes not in `known`; fails on over-long names or values.
  void checkAttributes(pugi::xml_node node, std::initializer_list<std::string_view> known);
  // checkAttributes, also giving the value of each known attribute (the first of its name, as
  // node.attribute() finds it); absent ones have a null data(). `values` has known.size() entries.
  void readAttributes(pugi::xml_node node, std::initializer_list<std::string_view> known,
                      std::string_view* values);
  // Child elements in file order; warns about stray text. Fails on over-long element names.
  std::vector<pugi::xml_node> children(pugi::xml_node node);
  void warnUnknownElement(pugi::xml_node node);

  // String attribute; "" when absent. With `required`, a missing attribute is warned about.
  std::string text(pugi::xml_node node, const char* name, bool required = false);
  std::optional<std::string> optText(pugi::xml_node node, const char* name);

  std::optional<double> optNumber(pugi::xml_node node, const char* name);
  // The same checks and messages, for a value already looked up (null: absent).
  double number(pugi::xml_node node, const char* name, std::string_view value, double fallback);
  double frameNumber(pugi::xml_node node, const char* name, std::string_view value, double fallback);
  double number(pugi::xml_node node, const char* name, double fallback);
  // A number on the time axis (frame, repeat, start, ...): also |v| <= limits.maxFrame.
  double frameNumber(pugi::xml_node node, const char* name, double fallback);
  std::optional<double> optFrameNumber(pugi::xml_node node, const char* name);
  std::optional<int32_t> optInt(pugi::xml_node node, const char* name);
  int32_t integer(pugi::xml_node node, const char* name, int32_t fallback);
  // Root @version, 0 when absent.
  int32_t version(pugi::xml_node root);

  // Short, printable excerpt of a value for messages.
  static std::string quote(std::string_view value);

 private:
  std::string elementName(pugi::xml_node node) const;
  void checkLength(pugi::xml_node node, std::string_view name, std::string_view value) const;
  void warnUnknownAttribute(pugi::xml_node node, std::string_view name);

  std::string_view text_;
  const std::string& file_;
  const LoadLimits& limits_;
  Diagnostics& diagnostics_;
  mutable LineIndex lines_;
  uint32_t warnings_ = 0;
};

// True when `only` leaves this top-level element out: its name attribute is not in the set.
inline bool leftOut(const NameSet* only, pugi::xml_node node) {
  return only != nullptr && !only->contains(std::string_view(node.attribute("name").value()));
}

// Runs `body` (which returns T or throws ReadFailure) and wraps the outcome as a Result.
template <class T, class Body>
Result<T> guarded(Body&& body) {
  try {
    return body();
  } catch (ReadFailure& failure) {
    return std::move(failure.error);
  }
}

}  // namespace hrt::xml::detail
