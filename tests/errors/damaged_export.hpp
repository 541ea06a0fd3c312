// The error catalogue's inputs (docs/errors.md): a copy of examples/demo in a temporary folder,
// damaged one edit at a time, and checks that a message names the file, the line or byte offset,
// and the problem.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "hrt/error.hpp"
#include "hrt/load.hpp"
#include "io/io_test_helpers.hpp"

namespace hrt::testing {

inline std::filesystem::path demoExport() { return std::filesystem::path(HRT_SOURCE_DIR) / "examples" / "demo"; }

class DamagedExport {
 public:
  DamagedExport() { std::filesystem::copy(demoExport(), root(), std::filesystem::copy_options::recursive); }

  std::string root() const { return dir_ / "demo"; }
  std::string path(const std::string& file) const { return (std::filesystem::path(root()) / file).string(); }
  const TempDir& dir() const { return dir_; }
  std::string read(const std::string& file) const { return readFile(path(file)); }
  void write(const std::string& file, const std::string& bytes) const { writeFile(path(file), bytes); }
  void remove(const std::string& file) const { std::filesystem::remove(path(file)); }

  // Replaces the first `from` in `file` by `to` and returns the 1-based line where it was. The
  // edit must apply: a test whose damage missed would test nothing.
  uint32_t replace(const std::string& file, const std::string& from, const std::string& to) const {
    std::string text = read(file);
    const size_t at = text.find(from);
    if (at == std::string::npos) {
      ADD_FAILURE() << file << " has no '" << from << "': the damage does not apply";
      return 0;
    }
    text.replace(at, from.size(), to);
    write(file, text);
    return 1 + static_cast<uint32_t>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
  }

  Result<LoadedProject> load(const LoadOptions& options = {}) const { return loadProject(root(), options); }

 private:
  TempDir dir_;
};

// Line of the first `needle` in `text` (1-based), 0 when absent.
inline uint32_t lineOf(const std::string& text, const std::string& needle) {
  const size_t at = text.find(needle);
  if (at == std::string::npos) return 0;
  return 1 + static_cast<uint32_t>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

inline bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// An error (or diagnostic) located at file:line whose text says `problem`.
template <class E>
void expectAt(const E& e, const std::string& file, uint32_t line, const std::string& problem) {
  const std::string text = e.toString();
  EXPECT_EQ(e.where.file, file) << text;
  EXPECT_EQ(e.where.line, line) << text;
  EXPECT_GT(line, 0u) << "a text file's problem must have a line: " << text;
  EXPECT_TRUE(contains(text, file + ":" + std::to_string(line) + ":")) << text;
  EXPECT_TRUE(contains(text, problem)) << "expected '" << problem << "' in: " << text;
}

// An error located in `file` at byte `offset`, whose text says `problem`.
inline void expectAtByte(const Error& e, const std::string& file, int64_t offset, const std::string& problem) {
  const std::string text = e.toString();
  EXPECT_EQ(e.where.file, file) << text;
  EXPECT_EQ(e.where.offset, offset) << text;
  EXPECT_TRUE(contains(text, "byte " + std::to_string(offset))) << text;
  EXPECT_TRUE(contains(text, problem)) << "expected '" << problem << "' in: " << text;
}

// The one warning of `diagnostics` whose message contains `problem` (fails when there is none).
inline const Diagnostic* findWarning(const Diagnostics& diagnostics, const std::string& problem) {
  for (const Diagnostic& d : diagnostics) {
    if (d.severity == Severity::Warning && contains(d.message, problem)) return &d;
  }
  std::string all;
  for (const Diagnostic& d : diagnostics) all += "\n  " + d.toString();
  ADD_FAILURE() << "no warning says '" << problem << "'; diagnostics:" << all;
  return nullptr;
}

}  // namespace hrt::testing
