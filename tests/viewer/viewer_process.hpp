// Running hrt-viewer from tests: on the display the test has, or under `xvfb-run -a` with Mesa's
// software GL; neither available means the viewer tests skip themselves.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>

namespace hrt::test {

struct ViewerRun {
  int status = -1;
  std::string output;   // stdout and stderr
};

inline bool onPath(const char* tool) {
  return std::system((std::string("command -v ") + tool + " >/dev/null 2>&1").c_str()) == 0;
}

// The command prefix that gives the viewer an X display, or nullopt when there is none to be had.
inline std::optional<std::string> displayPrefix() {
#ifndef HRT_VIEWER_PATH
  return std::nullopt;
#else
  // Software GL for reproducible images; the dummy audio driver so sound code runs without a device.
  // Leak checking is off for the viewer process alone: Mesa and X libraries keep allocations
  // until exit that LeakSanitizer would report as the viewer's.
  std::string env = "LIBGL_ALWAYS_SOFTWARE=1 SDL_AUDIODRIVER=dummy ASAN_OPTIONS=\"${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0\" ";
  const char* display = std::getenv("DISPLAY");
  if (display != nullptr && *display != '\0') return env;
  if (!onPath("xvfb-run") || !onPath("Xvfb")) return std::nullopt;
  // -n: start the display search at a number of this process's own, so that tests running in
  // parallel rarely race for the same display.
  const int start = 100 + static_cast<int>(getpid() % 800);
  return env + "xvfb-run -a -n " + std::to_string(start) + " -s '-screen 0 1280x800x24' ";
#endif
}

inline ViewerRun runCommand(const std::string& command) {
  ViewerRun r;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return r;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) r.output.append(buf.data(), n);
  const int status = pclose(pipe);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

inline std::string quoted(const std::string& s) { return "'" + s + "'"; }

}  // namespace hrt::test
