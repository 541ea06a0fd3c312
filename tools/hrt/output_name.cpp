#include "output_name.hpp"

#include <algorithm>
#include <cctype>

namespace hrt::cli {

namespace {

bool endsWithNoCase(const std::string& s, const std::string& suffix) {
  if (s.size() < suffix.size()) return false;
  return std::equal(suffix.begin(), suffix.end(), s.end() - static_cast<std::ptrdiff_t>(suffix.size()),
                    [](char a, char b) { return std::tolower(static_cast<unsigned char>(a)) == std::tolower(static_cast<unsigned char>(b)); });
}

Error badName(const std::string& name, const std::string& why) {
  return runtimeError(ErrorCode::InvalidArgument, "-o '" + name + "': " + why);
}

}  // namespace

std::string OutputName::forFrame(size_t n) const {
  if (!numbered) return before;
  std::string digits = std::to_string(n);
  if (digits.size() < static_cast<size_t>(width)) digits.insert(0, static_cast<size_t>(width) - digits.size(), zeroPad ? '0' : ' ');
  return before + digits + after;
}

Result<OutputName> parseOutputName(const std::string& name) {
  constexpr int kMaxWidth = 32;
  OutputName out;
  std::string* text = &out.before;
  for (size_t i = 0; i < name.size(); ++i) {
    if (name[i] != '%') {
      text->push_back(name[i]);
      continue;
    }
    if (i + 1 < name.size() && name[i + 1] == '%') {
      text->push_back('%');
      ++i;
      continue;
    }
    size_t j = i + 1;
    const bool zero = j < name.size() && name[j] == '0';
    int width = 0;
    while (j < name.size() && std::isdigit(static_cast<unsigned char>(name[j])) && width <= kMaxWidth) {
      width = width * 10 + (name[j] - '0');
      ++j;
    }
    if (j >= name.size() || name[j] != 'd' || width > kMaxWidth) {
      return badName(name, "'%" + name.substr(i + 1, std::min<size_t>(j + 1, name.size()) - i - 1) +
                               "' is not a frame-number placeholder (use %d, %4d or %04d, up to " +
                               std::to_string(kMaxWidth) + " wide, and %% for a percent sign)");
    }
    if (out.numbered) return badName(name, "has more than one frame-number placeholder");
    out.numbered = true;
    out.width = width;
    out.zeroPad = zero;
    text = &out.after;
    i = j;
  }
  const std::string& tail = out.numbered ? out.after : out.before;
  if (endsWithNoCase(tail, ".png")) {
    out.kind = OutputName::Kind::Png;
  } else if (endsWithNoCase(tail, ".gif")) {
    out.kind = OutputName::Kind::Gif;
    if (out.numbered) return badName(name, "a GIF holds every frame: give it a name without a frame number");
  } else {
    return badName(name, "hrt render writes .png and .gif files only");
  }
  return out;
}

}  // namespace hrt::cli
