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

const char* errorCodeName(ErrorCode code) {
  switch (code) {
    case ErrorCode::InvalidArgument: return "InvalidArgument";
    case ErrorCode::NotFound: return "NotFound";
    case ErrorCode::State: return "State";
    case ErrorCode::Io: return "Io";
    case ErrorCode::Parse: return "Parse";
    case ErrorCode::Inconsistent: return "Inconsistent";
    case ErrorCode::Corrupt: return "Corrupt";
    case ErrorCode::Unsupported: return "Unsupported";
    case ErrorCode::Limit: return "Limit";
    case ErrorCode::OutOfMemory: return "OutOfMemory";
    case ErrorCode::Internal: return "Internal";
  }
  return "unknown";
}

std::string Error::toString() const { return prefix(where) + message; }

std::string Diagnostic::toString() const {
  return prefix(where) + (severity == Severity::Error ? "error: " : "warning: ") + message;
}

}  // namespace hrt
