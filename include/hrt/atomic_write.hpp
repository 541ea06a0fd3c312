// Writing output files so that a crash or a full disk never leaves a half-written file behind
// (libhrt_import: what `hrt convert` and `hrt render` write through).
#pragma once

#include <string>
#include <string_view>

#include "hrt/export.hpp"
#include "hrt/error.hpp"

namespace hrt {

// Writes `bytes` to a new temporary file in the same folder as `path`, flushes it to disk, then
// renames it over `path` (atomic on POSIX file systems). On any failure the temporary file is
// removed, `path` keeps its previous contents, and the Error names `path` and the system's reason.
// A new file gets the usual permissions (0666 minus the umask).
HRT_API Status writeFileAtomically(const std::string& path, std::string_view bytes);

// The same, for output written piece by piece (an animation as its frames are encoded), so that
// it need not be held in memory whole: open() makes the temporary file, append() adds to it,
// commit() flushes and renames it over `path`. Destroyed without a successful commit (an error,
// an exception), it removes the temporary file and leaves `path` as it was.
class HRT_API AtomicFileWriter {
 public:
  AtomicFileWriter() = default;
  ~AtomicFileWriter();
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

  Status open(const std::string& path);
  Status append(std::string_view bytes);
  Status commit();

 private:
  void discard();

  std::string path_, tempPath_;
  int fd_ = -1;
};

}  // namespace hrt
