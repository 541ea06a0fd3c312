#include "progress.hpp"

#include <unistd.h>

#include <algorithm>

namespace hrt::cli {

namespace {
Progress* shown = nullptr;   // the one progress a command shows (the CLI is single-threaded)
}  // namespace

Progress::Progress() {
  if (isatty(fileno(stderr))) out_ = stderr;
  shown = this;
}

Progress::~Progress() {
  clear();
  if (shown == this) shown = nullptr;
}

void Progress::clearShown() {
  if (shown) shown->clear();
}

void Progress::count(const std::string& what, size_t done, size_t total) {
  if (!out_) return;
  const auto now = std::chrono::steady_clock::now();
  if (done != total && now - last_ < std::chrono::milliseconds(100)) return;
  last_ = now;
  write(what + " " + std::to_string(done) + "/" + std::to_string(total));
}

void Progress::phase(const std::string& what) {
  if (!out_) return;
  last_ = std::chrono::steady_clock::now();
  write(what);
}

void Progress::clear() {
  if (!out_ || shownWidth_ == 0) return;
  std::fprintf(out_, "\r%*s\r", static_cast<int>(shownWidth_), "");
  std::fflush(out_);
  shownWidth_ = 0;
}

void Progress::write(const std::string& line) {
  // The text is the user's (an export's path): written as data, never as a format.
  std::fputs("\r", out_);
  std::fputs(line.c_str(), out_);
  if (line.size() < shownWidth_) std::fprintf(out_, "%*s", static_cast<int>(shownWidth_ - line.size()), "");
  std::fflush(out_);
  shownWidth_ = std::max(shownWidth_, line.size());
}

}  // namespace hrt::cli
