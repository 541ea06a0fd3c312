// Progress of a command that runs for more than a moment (render, convert, validate): one line on
// standard error, rewritten in place, shown only when standard error is a terminal, so that piped
// and redirected output stays exactly the command's results. Erased when the command is done.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdio>
#include <string>

namespace hrt::cli {

class Progress {
 public:
  Progress();
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // "what done/total", at most ten times a second (and always for the last item).
  void count(const std::string& what, size_t done, size_t total);
  // A step without a count ("loading /games/hop.tbg").
  void phase(const std::string& what);
  // Erases the line, before the command prints its result.
  void clear();
  // Erases the line of the progress being shown, if any: for error paths that do not hold it.
  static void clearShown();

 private:
  void write(const std::string& line);

  std::FILE* out_ = nullptr;   // null: not a terminal, nothing is shown
  size_t shownWidth_ = 0;
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace hrt::cli
