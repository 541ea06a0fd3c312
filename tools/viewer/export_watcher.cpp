// Polling for changes of an export on disk (export_watcher.hpp).
#include "export_watcher.hpp"

#include <filesystem>
#include <system_error>

namespace hrt::viewer {

namespace {

namespace fs = std::filesystem;

uint64_t timeOf(const fs::path& p, std::error_code& ec) {
  const auto t = fs::last_write_time(p, ec);
  return ec ? 0 : static_cast<uint64_t>(t.time_since_epoch().count());
}

}  // namespace

// A combination of every file's time and size, so that an added, removed or rewritten file shows.
uint64_t ExportWatcher::stamp() const {
  if (path_.empty()) return 0;
  std::error_code ec;
  if (!fs::is_directory(path_, ec)) {
    const uint64_t size = fs::file_size(path_, ec);
    return timeOf(path_, ec) ^ (ec ? 0 : size * 0x9E3779B97F4A7C15ull);
  }
  uint64_t h = 1469598103934665603ull;
  int files = 0;
  for (auto it = fs::recursive_directory_iterator(path_, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec)) {
    if (++files > 4096) break;   // a huge folder is not an export: stop looking
    std::error_code fileEc;
    if (!it->is_regular_file(fileEc)) continue;
    h = (h ^ timeOf(it->path(), fileEc)) * 1099511628211ull;
    h = (h ^ static_cast<uint64_t>(it->file_size(fileEc))) * 1099511628211ull;
  }
  return h;
}

void ExportWatcher::watch(const std::string& path) {
  path_ = path;
  seen_ = pending_ = stamp();
}

bool ExportWatcher::changed(uint64_t now) {
  if (path_.empty() || now - lastPoll_ < 500) return false;
  lastPoll_ = now;
  const uint64_t s = stamp();
  if (s != pending_) {   // still changing: wait for the next poll
    pending_ = s;
    return false;
  }
  if (s == seen_) return false;
  seen_ = s;
  return true;
}

}  // namespace hrt::viewer
