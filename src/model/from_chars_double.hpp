// std::from_chars for double, with a fallback where the standard library lacks it (libc++ 13,
// the WebAssembly build's, has only the integer overloads).
#pragma once

#include <cerrno>
#include <charconv>
#include <cstdlib>
#include <string>
#include <system_error>

namespace hrt {

inline std::from_chars_result fromCharsDouble(const char* first, const char* last, double& value) {
#if defined(__cpp_lib_to_chars)
  return std::from_chars(first, last, value);
#else
  // strtod accepts more than from_chars (leading spaces, '+', hexadecimal): only the characters of
  // a decimal number (or inf / nan) are handed to it, and it must use all of them. The C locale is
  // the only one where this fallback is built (emscripten).
  const char* end = first;
  while (end != last && ((*end >= '0' && *end <= '9') || *end == '.' || *end == 'e' || *end == 'E' ||
                         *end == '-' || *end == '+' || *end == 'i' || *end == 'n' || *end == 'f' ||
                         *end == 'a' || *end == 'I' || *end == 'N' || *end == 'F' || *end == 'A')) {
    ++end;
  }
  if (first != last && *first == '+') return {first, std::errc::invalid_argument};
  const std::string text(first, end);
  char* stop = nullptr;
  errno = 0;
  const double parsed = std::strtod(text.c_str(), &stop);
  if (stop == text.c_str()) return {first, std::errc::invalid_argument};
  const char* ptr = first + (stop - text.c_str());
  if (errno == ERANGE) return {ptr, std::errc::result_out_of_range};
  value = parsed;
  return {ptr, std::errc()};
#endif
}

}  // namespace hrt
