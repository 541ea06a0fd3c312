// --script parsing (ui_script.hpp).
#include "ui_script.hpp"

#include <sstream>

namespace hrt::viewer {

namespace {

std::string trimmed(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t\n");
  if (a == std::string::npos) return {};
  return s.substr(a, s.find_last_not_of(" \t\n") - a + 1);
}

}  // namespace

std::vector<ScriptCommand> parseScript(const std::string& script) {
  std::vector<ScriptCommand> out;
  std::stringstream in(script);
  for (std::string part; std::getline(in, part, ';');) {
    part = trimmed(part);
    if (part.empty()) continue;
    const size_t space = part.find(' ');
    if (space == std::string::npos) {
      out.push_back({part, {}});
    } else {
      out.push_back({part.substr(0, space), trimmed(part.substr(space + 1))});
    }
  }
  return out;
}

}  // namespace hrt::viewer
