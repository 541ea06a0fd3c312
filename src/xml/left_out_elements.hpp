// Cutting the elements a load that names its clips does not want out of the text before pugixml
// parses it: a game that plays one clip of eighteen then builds a DOM of a tenth of animation.xml.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "xml/readers.hpp"

namespace hrt::xml::detail {

// `text` with every child of the root element named `tag` whose name attribute is not in `keep`
// replaced by its line breaks alone, so every line number (all that messages give) stays the
// file's. nullopt when the text holds what this lexical scan does not follow: a DOCTYPE with an
// internal subset, unterminated or unbalanced markup, bytes that are not ASCII-compatible markup
// (UTF-16). The reader then parses the whole text. A name pugixml reads differently from its
// bytes (an entity reference such as &amp;, a tab or line break, which become spaces) is kept,
// for the reader to decide once pugixml has decoded it. What is cut is not read: a left-out
// element is taken to end at its first end tag when no comment, CDATA, processing instruction or
// element of its name comes before it, so a '<' inside one of its attribute values (which XML
// forbids and Harmony escapes) can end it early.
std::optional<std::string> withoutLeftOutElements(std::string_view text, std::string_view tag, const NameSet& keep);

// What a reader parses: `text`, or with `only` its cut copy (kept in `storage`) where the scan
// follows it.
std::string_view textToParse(std::string_view text, std::string_view tag, const NameSet* only, std::string& storage);

}  // namespace hrt::xml::detail
