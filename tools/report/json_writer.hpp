// A minimal streaming JSON writer: numbers printed with %.9g (as the conformance files are),
// non-finite numbers as null. Callers emit commas through the Array/Object helpers.
#pragma once

#include <cmath>
#include <cstdio>
#include <string>
#include <string_view>

namespace hrt::report {

class JsonWriter {
 public:
  std::string& out() { return out_; }

  void number(double v) {
    if (!std::isfinite(v)) {
      out_ += "null";
      return;
    }
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", v);
    out_ += buf;
  }
  void string(std::string_view s) {
    out_ += '"';
    for (char ch : s) {
      const auto c = static_cast<unsigned char>(ch);
      if (c == '"' || c == '\\') {
        out_ += '\\';
        out_ += ch;
      } else if (c < 0x20) {
        char buf[8];
        std::snprintf(buf, sizeof buf, "\\u%04x", c);
        out_ += buf;
      } else {
        out_ += ch;
      }
    }
    out_ += '"';
  }
  void raw(std::string_view s) { out_ += s; }
  void key(std::string_view k) {
    string(k);
    out_ += ':';
  }
  template <class It>
  void numbers(It begin, It end) {
    out_ += '[';
    for (It it = begin; it != end; ++it) {
      if (it != begin) out_ += ',';
      number(*it);
    }
    out_ += ']';
  }

 private:
  std::string out_;
};

}  // namespace hrt::report
