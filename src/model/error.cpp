#include "hrt/error.hpp"

namespace hrt {

namespace {
std::string prefix(const Location& where) {
  std::string s = where.file.empty() ? std::string("<input>") : where.file;
  if (where.line > 0) {
    s += ':' + std::to_string(where.line);
  } else if (where.offset >= 0) {
    s += " at byte " + std::to_string(where.offset);
  }
  return s;
}
}  // namespace

std::string Error::toString() const { return prefix(where) + ": " + message; }

std::string Diagnostic::toString() const {
  return prefix(where) + (severity == Severity::Error ? ": error: " : ": warning: ") + message;
}

}  // namespace hrt
