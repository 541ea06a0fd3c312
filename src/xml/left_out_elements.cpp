#include "xml/left_out_elements.hpp"

#include <algorithm>

namespace hrt::xml::detail {

namespace {

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }
bool isNameStart(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || c == ':' || static_cast<unsigned char>(c) >= 0x80;
}
bool isNameChar(char c) { return isNameStart(c) || (c >= '0' && c <= '9') || c == '-' || c == '.'; }

// A position in the text and the two ways the scan moves it.
struct Scanner {
  explicit Scanner(std::string_view text) : text_(text) {}

  // One start tag at pos_ ('<' then a name): its name, the raw value of its first `name`
  // attribute, whether it closes itself. False when it is not well-formed as scanned.
  struct StartTag {
    std::string_view element, nameValue;
    bool hasName = false, selfClosing = false;
  };

  std::string_view text_;
  size_t pos_ = 0;

  bool skipPast(std::string_view end) {
    const size_t at = text_.find(end, pos_);
    if (at == std::string_view::npos) return false;
    pos_ = at + end.size();
    return true;
  }

  // A start tag below the root's children, where only its end matters: quoted values may
  // hold '>', nothing else needs reading.
  bool skipStartTag(bool& selfClosing) {
    if (pos_ + 1 >= text_.size() || !isNameStart(text_[pos_ + 1])) return false;
    // One pass without calls: the tags of animation.xml are short and full of quotes.
    char quote = 0;
    for (size_t p = pos_ + 1; p < text_.size(); ++p) {
      const char c = text_[p];
      if (quote != 0) {
        if (c == quote) quote = 0;
      } else if (c == '"' || c == '\'') {
        quote = c;
      } else if (c == '>') {
        selfClosing = text_[p - 1] == '/';
        pos_ = p + 1;
        return true;
      }
    }
    return false;
  }

  bool startTag(StartTag& tag) {
    size_t p = pos_ + 1;
    const size_t nameStart = p;
    if (p >= text_.size() || !isNameStart(text_[p])) return false;
    while (p < text_.size() && isNameChar(text_[p])) ++p;
    tag.element = text_.substr(nameStart, p - nameStart);
    for (;;) {
      const size_t before = p;
      while (p < text_.size() && isSpace(text_[p])) ++p;
      if (p >= text_.size()) return false;
      if (text_[p] == '>') break;
      if (text_[p] == '/') {
        if (p + 1 >= text_.size() || text_[p + 1] != '>') return false;
        tag.selfClosing = true;
        ++p;
        break;
      }
      if (p == before || !isNameStart(text_[p])) return false;   // attributes are space-separated
      const size_t attrStart = p;
      while (p < text_.size() && isNameChar(text_[p])) ++p;
      const std::string_view attr = text_.substr(attrStart, p - attrStart);
      while (p < text_.size() && isSpace(text_[p])) ++p;
      if (p >= text_.size() || text_[p] != '=') return false;
      ++p;
      while (p < text_.size() && isSpace(text_[p])) ++p;
      if (p >= text_.size() || (text_[p] != '"' && text_[p] != '\'')) return false;
      const size_t close = text_.find(text_[p], p + 1);
      if (close == std::string_view::npos) return false;
      if (attr == "name" && !tag.hasName) {
        tag.hasName = true;
        tag.nameValue = text_.substr(p + 1, close - p - 1);
      }
      p = close + 1;
    }
    pos_ = p + 1;
    return true;
  }
};

// Just past the end tag of a root child named `tag` whose start tag ends at `body`, found
// without reading the tags between: its first "</tag>", when nothing before it could hide or nest
// one (a comment, CDATA, a processing instruction, an element of that name). npos: the caller
// scans the element tag by tag instead.
size_t quickEnd(std::string_view text, size_t body, std::string_view tag) {
  for (size_t lt = text.find('<', body); lt != std::string_view::npos; lt = text.find('<', lt + 1)) {
    const std::string_view rest = text.substr(lt + 1);
    if (rest.starts_with('!') || rest.starts_with('?')) return std::string_view::npos;
    const bool closing = rest.starts_with('/');
    const std::string_view name = rest.substr(closing ? 1 : 0);
    if (!name.starts_with(tag) || (name.size() > tag.size() && isNameChar(name[tag.size()]))) continue;
    if (!closing) return std::string_view::npos;   // nested: count depth the slow way
    size_t p = lt + 2 + tag.size();
    while (p < text.size() && isSpace(text[p])) ++p;
    return p < text.size() && text[p] == '>' ? p + 1 : std::string_view::npos;
  }
  return std::string_view::npos;
}

}  // namespace

std::optional<std::string> withoutLeftOutElements(std::string_view text, std::string_view tag, const NameSet& keep) {
  Scanner s(text);
  std::string out;
  size_t copied = 0;           // text before this is in `out`
  int depth = 0;
  size_t cutFrom = std::string_view::npos;   // start of the root's child being cut
  const auto cutOut = [&](size_t from, size_t to) {   // [from, to) leaves only its line breaks
    out.append(text.substr(copied, from - copied));
    out.append(static_cast<size_t>(std::count(text.begin() + from, text.begin() + to, '\n')), '\n');
    copied = to;
  };
  for (;;) {
    const size_t lt = text.find('<', s.pos_);
    if (lt == std::string_view::npos) break;
    s.pos_ = lt;
    const std::string_view rest = text.substr(lt);
    if (rest.starts_with("<!--")) {
      if (!s.skipPast("-->")) return std::nullopt;
    } else if (rest.starts_with("<![CDATA[")) {
      if (!s.skipPast("]]>")) return std::nullopt;
    } else if (rest.starts_with("<?")) {
      if (!s.skipPast("?>")) return std::nullopt;
    } else if (rest.starts_with("<!")) {   // <!DOCTYPE ...>, without an internal subset
      const size_t end = text.find('>', lt);
      if (end == std::string_view::npos || text.substr(lt, end - lt).find('[') != std::string_view::npos) return std::nullopt;
      s.pos_ = end + 1;
    } else if (rest.starts_with("</")) {
      if (!s.skipPast(">") || --depth < 0) return std::nullopt;
      if (depth == 1 && cutFrom != std::string_view::npos) {
        cutOut(cutFrom, s.pos_);
        cutFrom = std::string_view::npos;
      }
    } else if (depth >= 2) {
      bool selfClosing = false;
      if (!s.skipStartTag(selfClosing)) return std::nullopt;
      if (!selfClosing) ++depth;
    } else {
      Scanner::StartTag start;
      if (!s.startTag(start)) return std::nullopt;
      size_t cutEnd = std::string_view::npos;
      const bool cut = depth == 1 && start.element == tag && start.hasName &&
                       start.nameValue.find_first_of("&\t\n\r") == std::string_view::npos && !keep.contains(start.nameValue);
      if (cut && start.selfClosing) {
        cutOut(lt, s.pos_);
      } else if (cut && (cutEnd = quickEnd(text, s.pos_, tag)) != std::string_view::npos) {
        cutOut(lt, cutEnd);
        s.pos_ = cutEnd;
      } else if (!start.selfClosing) {
        if (cut) cutFrom = lt;
        ++depth;
      }
    }
  }
  if (depth != 0) return std::nullopt;
  out.append(text.substr(copied));
  return out;
}

std::string_view textToParse(std::string_view text, std::string_view tag, const NameSet* only, std::string& storage) {
  if (only == nullptr) return text;
  std::optional<std::string> cut = withoutLeftOutElements(text, tag, *only);
  if (!cut) return text;
  storage = std::move(*cut);
  return storage;
}

}  // namespace hrt::xml::detail
