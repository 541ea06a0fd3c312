#include "xml/xml_support.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>

#include "model/from_chars_double.hpp"

namespace hrt::xml::detail {

namespace {

// A hostile file could produce one warning per element; past this many, one notice says so.
constexpr uint32_t kMaxWarningsPerFile = 100;
// Values quoted in messages are cut to this many bytes.
constexpr std::size_t kMaxQuoted = 60;

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

// from_chars reports both overflow and underflow as out of range; only overflow is an error.
bool hasNegativeExponent(std::string_view s) {
  const std::size_t e = s.find_first_of("eE");
  return e != std::string_view::npos && e + 1 < s.size() && s[e + 1] == '-';
}

std::size_t newlines(const char* p, const char* end) {
  std::size_t n = 0;
  while (p < end) {
    const void* hit = std::memchr(p, '\n', static_cast<std::size_t>(end - p));
    if (hit == nullptr) break;
    ++n;
    p = static_cast<const char*>(hit) + 1;
  }
  return n;
}

}  // namespace

std::string_view trimSpaces(std::string_view text) {
  while (!text.empty() && isSpace(text.front())) text.remove_prefix(1);
  while (!text.empty() && isSpace(text.back())) text.remove_suffix(1);
  return text;
}

// Plain decimals ("-12.5", "3", "0.25") whose digits, read as an integer, are at most 2^53 and
// which have at most 22 decimals: digits / 10^k with both exact as doubles is correctly rounded,
// the same double that from_chars gives (Clinger's fast path). Anything else (exponents, longer
// mantissas) is left to from_chars.
static bool parseSimpleDecimal(std::string_view s, double& out) {
  static constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                      1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
  std::size_t i = 0;
  const bool negative = !s.empty() && s[0] == '-';
  if (negative) i = 1;
  uint64_t digits = 0;
  int count = 0, fraction = -1;   // fraction: digits after the point, -1 without one
  for (; i < s.size(); ++i) {
    const char c = s[i];
    if (c >= '0' && c <= '9') {
      if (++count > 19) return false;   // 19 digits cannot overflow 64 bits
      digits = digits * 10 + static_cast<uint64_t>(c - '0');
      if (fraction >= 0) ++fraction;
    } else if (c == '.' && fraction < 0) {
      fraction = 0;
    } else {
      return false;
    }
  }
  if (count == 0 || digits > (uint64_t{1} << 53) || fraction > 22) return false;
  double value = static_cast<double>(digits);   // ≤ 2^53: exact
  if (fraction > 0) value /= kPow10[fraction];
  out = negative ? -value : value;
  return true;
}

bool parseDouble(std::string_view text, double& out) {
  std::string_view s = trimSpaces(text);
  if (s.size() > 1 && s.front() == '+' && s[1] != '-') s.remove_prefix(1);  // from_chars refuses '+'
  if (s.empty()) return false;
  if (parseSimpleDecimal(s, out)) return true;
  // from_chars accepts "inf" and "nan"; a number must start with a digit, '.' or '-'.
  const char first = s.front() == '-' && s.size() > 1 ? s[1] : s.front();
  if (!(first >= '0' && first <= '9') && first != '.') return false;
  double value = 0;
  const auto [end, ec] = fromCharsDouble(s.data(), s.data() + s.size(), value);
  if (end != s.data() + s.size()) return false;
  if (ec == std::errc::result_out_of_range) {
    if (!hasNegativeExponent(s)) return false;
    value = 0;  // underflow: the value is as good as zero
  } else if (ec != std::errc()) {
    return false;
  }
  if (!std::isfinite(value)) return false;
  out = value;
  return true;
}

bool parseInt(std::string_view text, int32_t& out) {
  std::string_view s = trimSpaces(text);
  if (s.size() > 1 && s.front() == '+' && s[1] != '-') s.remove_prefix(1);
  if (s.empty()) return false;
  int32_t value = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec != std::errc() || end != s.data() + s.size()) return false;
  out = value;
  return true;
}

uint32_t LineIndex::lineOf(std::ptrdiff_t offset) {
  if (offset < 0) return 0;
  const std::size_t to = std::min(static_cast<std::size_t>(offset), text_.size());
  const char* p = text_.data();
  if (to >= offset_) {
    line_ += newlines(p + offset_, p + to);
  } else {
    line_ -= newlines(p + to, p + offset_);
  }
  offset_ = to;
  return static_cast<uint32_t>(std::min<std::size_t>(line_, std::numeric_limits<uint32_t>::max()));
}

Context::Context(std::string_view text, const std::string& file, const LoadLimits& limits,
                 Diagnostics& diagnostics)
    : text_(text), file_(file), limits_(limits), diagnostics_(diagnostics), lines_(text) {}

pugi::xml_node Context::parseRoot(pugi::xml_document& doc, const char* rootName) {
  // parse_default skips DOCTYPE declarations (spriteSheets.xml starts with one) and comments.
  const char* data = text_.data() != nullptr ? text_.data() : "";
  const pugi::xml_parse_result result = doc.load_buffer(data, text_.size(), pugi::parse_default);
  if (!result) {
    throw ReadFailure{makeError(result.status == pugi::status_out_of_memory ? ErrorCode::OutOfMemory : ErrorCode::Parse, file_, std::max<uint32_t>(1, lines_.lineOf(result.offset)),
                                std::string("malformed XML: ") + result.description())};
  }
  pugi::xml_node root;
  for (pugi::xml_node child : doc.children()) {
    if (child.type() != pugi::node_element) continue;
    if (!root) {
      root = child;
    } else {
      warn(child, "extra top-level element <" + elementName(child) + "> ignored");
    }
  }
  if (!root) throw ReadFailure{makeError(ErrorCode::Parse, file_, 1, "no root element")};
  if (std::strcmp(root.name(), rootName) != 0) {
    fail(root, std::string("root element is <") + elementName(root) + ">, expected <" + rootName +
                   ">");
  }
  return root;
}

uint32_t Context::line(pugi::xml_node node) const { return lines_.lineOf(node.offset_debug()); }

void Context::fail(pugi::xml_node node, const std::string& message) const {
  throw ReadFailure{makeError(ErrorCode::Parse, file_, line(node), message)};
}

void Context::failLimit(pugi::xml_node node, const std::string& message) const {
  throw ReadFailure{makeError(ErrorCode::Limit, file_, line(node), message)};
}

void Context::warn(pugi::xml_node node, const std::string& message) {
  ++warnings_;
  if (warnings_ > kMaxWarningsPerFile + 1) return;
  Diagnostic d{Severity::Warning, Location{file_, line(node), -1}, message};
  if (warnings_ == kMaxWarningsPerFile + 1) d.message = "too many warnings; the rest are not shown";
  diagnostics_.push_back(std::move(d));
}

std::string Context::quote(std::string_view value) {
  std::string out(value.substr(0, kMaxQuoted));
  for (char& c : out) {
    if (static_cast<unsigned char>(c) < 0x20) c = ' ';
  }
  if (value.size() > kMaxQuoted) out += "...";
  return "'" + out + "'";
}

std::string Context::elementName(pugi::xml_node node) const {
  const std::string_view name = node.name();
  return std::string(name.substr(0, kMaxQuoted)) + (name.size() > kMaxQuoted ? "..." : "");
}

void Context::checkLength(pugi::xml_node node, std::string_view name, std::string_view value) const {
  if (name.size() > limits_.maxStringLength || value.size() > limits_.maxStringLength) {
    failLimit(node, "attribute " + quote(name) + " of <" + elementName(node) + "> is longer than " +
                   std::to_string(limits_.maxStringLength) + " bytes");
  }
}

void Context::warnUnknownAttribute(pugi::xml_node node, std::string_view name) {
  warn(node, "unknown attribute " + quote(name) + " on <" + elementName(node) + "> ignored");
}

void Context::readAttributes(pugi::xml_node node, std::initializer_list<std::string_view> known,
                             std::string_view* values) {
  const std::size_t n = known.size();
  for (std::size_t k = 0; k < n; ++k) values[k] = std::string_view();
  for (pugi::xml_attribute a : node.attributes()) {
    const std::string_view name = a.name();
    const std::string_view value = a.value();
    checkLength(node, name, value);
    std::size_t k = 0;   // the known names are short: compare size and first byte before the rest
    for (const std::string_view& kn : known) {
      if (kn.size() == name.size() && !name.empty() && kn[0] == name[0] && kn == name) break;
      ++k;
    }
    if (k == n) {
      warnUnknownAttribute(node, name);
    } else if (values[k].data() == nullptr) {
      values[k] = value;
    }
  }
}

void Context::checkAttributes(pugi::xml_node node, std::initializer_list<std::string_view> known) {
  for (pugi::xml_attribute a : node.attributes()) {
    const std::string_view name = a.name();
    const std::string_view value = a.value();
    checkLength(node, name, value);
    if (std::find(known.begin(), known.end(), name) == known.end()) {
      warnUnknownAttribute(node, name);
    }
  }
}

std::vector<pugi::xml_node> Context::children(pugi::xml_node node) {
  std::vector<pugi::xml_node> out;
  std::size_t count = 0;
  for (pugi::xml_node child = node.first_child(); child; child = child.next_sibling()) ++count;
  out.reserve(count);
  for (pugi::xml_node child : node.children()) {
    if (child.type() == pugi::node_element) {
      if (std::strlen(child.name()) > limits_.maxStringLength) {
        failLimit(child, "element name longer than " + std::to_string(limits_.maxStringLength) +
                        " bytes");
      }
      out.push_back(child);
    } else if (child.type() == pugi::node_pcdata || child.type() == pugi::node_cdata) {
      // Text has no meaning anywhere in these files; whitespace-only text is not even kept.
      warn(node, "text inside <" + elementName(node) + "> ignored");
    }
  }
  return out;
}

void Context::warnUnknownElement(pugi::xml_node node) {
  warn(node, "unknown element <" + elementName(node) + "> ignored");
}

std::string Context::text(pugi::xml_node node, const char* name, bool required) {
  const pugi::xml_attribute a = node.attribute(name);
  if (!a && required) {
    warn(node, std::string("<") + elementName(node) + "> has no '" + name + "' attribute");
  }
  return a.value();
}

std::optional<std::string> Context::optText(pugi::xml_node node, const char* name) {
  const pugi::xml_attribute a = node.attribute(name);
  if (!a) return std::nullopt;
  return std::string(a.value());
}

std::optional<double> Context::optNumber(pugi::xml_node node, const char* name) {
  const pugi::xml_attribute a = node.attribute(name);
  if (!a) return std::nullopt;
  double value = 0;
  if (!parseDouble(a.value(), value)) {
    fail(node, std::string("attribute '") + name + "' of <" + elementName(node) +
                   "> is not a finite number: " + quote(a.value()));
  }
  return value;
}

double Context::number(pugi::xml_node node, const char* name, std::string_view value, double fallback) {
  if (value.data() == nullptr) return fallback;
  double out = 0;
  if (!parseDouble(value, out)) {
    fail(node, std::string("attribute '") + name + "' of <" + elementName(node) +
                   "> is not a finite number: " + quote(value));
  }
  return out;
}

double Context::frameNumber(pugi::xml_node node, const char* name, std::string_view value, double fallback) {
  const double out = number(node, name, value, fallback);
  if (value.data() != nullptr && std::fabs(out) > limits_.maxFrame) {
    failLimit(node, std::string("attribute '") + name + "' of <" + elementName(node) + "> is " + quote(value) +
                   ", beyond the frame limit " + std::to_string(static_cast<int64_t>(limits_.maxFrame)));
  }
  return out;
}

double Context::number(pugi::xml_node node, const char* name, double fallback) {
  return optNumber(node, name).value_or(fallback);
}

std::optional<double> Context::optFrameNumber(pugi::xml_node node, const char* name) {
  const std::optional<double> value = optNumber(node, name);
  if (value && std::fabs(*value) > limits_.maxFrame) {
    failLimit(node, std::string("attribute '") + name + "' of <" + elementName(node) + "> is " +
                   quote(node.attribute(name).value()) + ", beyond the frame limit " +
                   std::to_string(static_cast<int64_t>(limits_.maxFrame)));
  }
  return value;
}

double Context::frameNumber(pugi::xml_node node, const char* name, double fallback) {
  return optFrameNumber(node, name).value_or(fallback);
}

std::optional<int32_t> Context::optInt(pugi::xml_node node, const char* name) {
  const pugi::xml_attribute a = node.attribute(name);
  if (!a) return std::nullopt;
  int32_t value = 0;
  if (!parseInt(a.value(), value)) {
    fail(node, std::string("attribute '") + name + "' of <" + elementName(node) +
                   "> is not a 32-bit integer: " + quote(a.value()));
  }
  return value;
}

int32_t Context::integer(pugi::xml_node node, const char* name, int32_t fallback) {
  return optInt(node, name).value_or(fallback);
}

int32_t Context::version(pugi::xml_node root) { return integer(root, "version", 0); }

}  // namespace hrt::xml::detail
