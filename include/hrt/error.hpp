// Errors and diagnostics shared by every layer: what went wrong, in which file, where.
#pragma once

#include "hrt/export.hpp"

#include <cstdint>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace hrt {

// Where a problem is: a file (relative to the export root, or a path given by the caller) and
// either a 1-based line (text files) or a byte offset (binary files). 0 / -1 mean "unknown".
// `container` is the export (folder or .tbg, as given to loadProject) that `file` lies in, set
// by loadProject and validateExport, so that a game loading many exports can tell them apart.
struct Location {
  Location() = default;
  Location(std::string fileName, uint32_t lineNumber, int64_t byteOffset = -1, std::string containerPath = {})
      : file(std::move(fileName)), line(lineNumber), offset(byteOffset), container(std::move(containerPath)) {}

  std::string file;
  uint32_t line = 0;
  int64_t offset = -1;
  std::string container;
};

// What kind of failure an Error is, for a program to act on (the message is for people). Like
// pugixml's xml_parse_status; the C API maps each code to one hrt_status (docs/c-api.md).
enum class ErrorCode : uint8_t {
  InvalidArgument,  // a bad value from the caller: NaN, an index or size out of range, an empty name
  NotFound,         // no clip, skin, group, node, prop, sheet, resolution or file of that name
  State,            // not possible now: nothing plays yet, the clips cannot be blended
  Io,               // a file or the caller's reader cannot be opened, read or written
  Parse,            // malformed XML, a missing attribute, a text value that is not a number
  Inconsistent,     // well-formed files that do not fit together: a reference to nothing, a cycle
  Corrupt,          // a damaged or truncated binary: .hrt, PNG, ZIP
  Unsupported,      // the wrong kind of input (an export given to the runtime), an unknown version
  Limit,            // a LoadLimits bound (or a fixed cap of the format) exceeded
  OutOfMemory,
  Internal,         // an unexpected failure inside hrt (or the graphics driver)
};

// "InvalidArgument", "NotFound", …; "unknown" for a value outside the enum. Never null.
HRT_API const char* errorCodeName(ErrorCode code);

// Built with a code always: Error{code, where, message} or makeError (no default hides a missing
// code; a default-constructed Error, as inside an ok Status, is never reported).
struct HRT_API Error {
  ErrorCode code = ErrorCode::Internal;
  Location where;
  std::string message;

  // "file:line: message", "file at byte N: message", "file: message", or just "message" when
  // the problem is in no file (a bad argument to a runtime call); with a container,
  // "container/file:line: message".
  std::string toString() const;
};

enum class Severity : uint8_t { Warning, Error };

struct HRT_API Diagnostic {
  Severity severity = Severity::Warning;
  Location where;
  std::string message;
  std::string toString() const;  // "file:line: warning: message" (prefix as Error::toString)
};

// Collects the warnings (and, for validation, errors) a load produced without stopping it.
using Diagnostics = std::vector<Diagnostic>;

// A value or the error that prevented it. Small on purpose: C++20 has no std::expected.
template <class T>
class Result {
 public:
  Result(T value) : v_(std::move(value)) {}                // NOLINT: implicit by design
  Result(Error error) : v_(std::move(error)) {}            // NOLINT: implicit by design
  bool ok() const { return v_.index() == 0; }
  explicit operator bool() const { return ok(); }
  T& value() & { return std::get<0>(v_); }
  const T& value() const& { return std::get<0>(v_); }
  T&& value() && { return std::get<0>(std::move(v_)); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }
  const Error& error() const { return std::get<1>(v_); }

 private:
  std::variant<T, Error> v_;
};

// Result of an operation that produces nothing but may fail.
struct Status {
  Status() = default;
  Status(Error e) : error_(std::move(e)), ok_(false) {}  // NOLINT: implicit by design
  bool ok() const { return ok_; }
  explicit operator bool() const { return ok_; }
  const Error& error() const { return error_; }

 private:
  Error error_;
  bool ok_ = true;
};

// An error in `file` at `line` (0: unknown); an empty `file` is a runtime error, in no file.
inline Error makeError(ErrorCode code, std::string file, uint32_t line, std::string message) {
  return Error{code, Location{std::move(file), line, -1}, std::move(message)};
}

// An error in no file: a bad argument to a runtime call, a state that does not allow it.
inline Error runtimeError(ErrorCode code, std::string message) {
  return Error{code, Location{}, std::move(message)};
}

}  // namespace hrt
