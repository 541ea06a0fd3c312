// Notices when an export changes on disk: polls the modification times of the file, or of every
// file in the folder (recursively, up to a bound), at most twice a second.
#pragma once

#include <cstdint>
#include <string>

namespace hrt::viewer {

class ExportWatcher {
 public:
  void watch(const std::string& path);   // remembers the current state
  // True once after the export changed and then stayed unchanged for one poll (a writer done).
  bool changed(uint64_t nowMilliseconds);

 private:
  uint64_t stamp() const;
  std::string path_;
  uint64_t seen_ = 0, pending_ = 0, lastPoll_ = 0;
};

}  // namespace hrt::viewer
