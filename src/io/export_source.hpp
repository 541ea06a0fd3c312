// Where an export's files come from: a folder on disk or a .tbg (ZIP) archive. Everything above
// io/ reads through this interface with paths relative to the export root, '/'-separated.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "hrt/error.hpp"
#include "hrt/limits.hpp"

namespace hrt::io {

class ExportSource {
 public:
  virtual ~ExportSource() = default;
  // Whole file contents. Errors name the file (relative path) and say why (missing, too large,
  // unreadable, corrupt archive entry). Counts the bytes against limits.maxTotalBytes.
  virtual Result<std::string> read(const std::string& relativePath) = 0;
  // The first min(file size, `bytes`) bytes, with read()'s errors: what a PNG's size needs, without
  // inflating the image (loading a .tbg reads every loose sprite's header, and only that).
  virtual Result<std::string> readHead(const std::string& relativePath, size_t bytes) {
    Result<std::string> whole = read(relativePath);
    if (whole && whole->size() > bytes) whole->resize(bytes);
    return whole;
  }
  virtual bool exists(const std::string& relativePath) const = 0;
  // Files (not folders) directly inside a folder, names only, sorted. Empty when absent.
  virtual std::vector<std::string> listFiles(const std::string& relativeDir) const = 0;
  // Sub-folders directly inside a folder, names only, sorted.
  virtual std::vector<std::string> listDirs(const std::string& relativeDir) const = 0;
  // Human-readable origin, e.g. "/path/to/export" or "/path/to/Manhole.tbg".
  virtual const std::string& description() const = 0;
};

// A file's first bytes as hex ("50 4b 03 04"; "<empty file>"), for messages about what it is not.
std::string hexBytes(std::string_view bytes);

// Opens a folder or a .tbg archive (detected by content: ZIP signature). The archive may hold
// the export at its root or inside a single top-level folder. Entries with absolute paths or '..'
// and archives beyond limits.maxArchiveEntries are refused.
Result<std::unique_ptr<ExportSource>> openExport(const std::string& path, const LoadLimits& limits);

}  // namespace hrt::io
