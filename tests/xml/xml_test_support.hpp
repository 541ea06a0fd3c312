// Small helpers shared by the xml/ reader tests.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "hrt/error.hpp"
#include "hrt/limits.hpp"

namespace hrt::xml::test {

// Real exports live beside the repository, never inside it (they carry no licence).
inline std::filesystem::path samplesDir() {
  return std::filesystem::path(HRT_SOURCE_DIR) / ".." / "shared" / "samples";
}

inline std::string readWholeFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Count of warnings whose message contains `part`.
inline int countWarnings(const Diagnostics& d, const std::string& part) {
  int n = 0;
  for (const Diagnostic& x : d) {
    if (x.severity == Severity::Warning && x.message.find(part) != std::string::npos) ++n;
  }
  return n;
}

inline std::string describe(const Diagnostics& d) {
  std::string s;
  for (const Diagnostic& x : d) s += x.toString() + "\n";
  return s;
}

// The error names the file, the line and the problem.
#define HRT_EXPECT_ERROR(result_, file_, line_, part_)                                  \
  do {                                                                                 \
    ASSERT_FALSE((result_).ok()) << "expected an error containing: " << (part_);       \
    const std::string text_ = (result_).error().toString();                            \
    EXPECT_EQ((result_).error().where.file, (file_)) << text_;                         \
    EXPECT_EQ((result_).error().where.line, static_cast<uint32_t>(line_)) << text_;    \
    EXPECT_NE(text_.find(std::string(file_) + ":" + std::to_string(line_) + ":"),      \
              std::string::npos) << text_;                                             \
    EXPECT_NE(text_.find(part_), std::string::npos) << text_;                          \
  } while (0)

}  // namespace hrt::xml::test
