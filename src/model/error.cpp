#include "hrt/error.hpp"

namespace hrt {

namespace {
// "file:line: ", "file at byte N: ", "file: ", or nothing for a problem that is in no file (a
// bad argument to a runtime call).
std::string prefix(const Location& where) {
  if (where.file.empty()) return {};
  std::string s = where.container.empty() ? where.file : where.container + "/" + where.file;
  if (where.line > 0) {
    s += ':' + std::to_string(where.line);
  } else if (where.offset >= 0) {
    s += " at byte " + std::to_string(where.offset);
  }
  return s + ": ";
}
}  // namespace

std::string Error::toString() const { return prefix(where) + message; }

std::string Diagnostic::toString() const {
  return prefix(where) + (severity == Severity::Error ? "error: " : "warning: ") + message;
}

}  // namespace hrt
