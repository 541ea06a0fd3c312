#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <system_error>

#include "io/directory_source.hpp"
#include "io/export_source.hpp"
#include "io/zip_source.hpp"

namespace hrt::io {

std::string hexBytes(std::string_view bytes) {
  if (bytes.empty()) return "<empty file>";
  std::string out;
  for (unsigned char c : bytes) {
    char buf[4];
    std::snprintf(buf, sizeof buf, "%s%02x", out.empty() ? "" : " ", c);
    out += buf;
  }
  return out;
}

Result<std::unique_ptr<ExportSource>> openExport(const std::string& path,
                                                 const LoadLimits& limits) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    const int error = errno;
    return makeError(error == ENOENT ? ErrorCode::NotFound : ErrorCode::Io, path, 0,
                     error == ENOENT ? std::string("no such folder or file")
                                     : "cannot open: " + std::generic_category().message(error));
  }
  if (S_ISDIR(st.st_mode)) return openDirectory(path, limits);
  if (!S_ISREG(st.st_mode)) return makeError(ErrorCode::Unsupported, path, 0, "neither a folder nor a regular file");

  // Decided by content, not by the .tbg extension: renamed archives still open.
  char head[4] = {};
  ssize_t got = -1;
  int readError = 0;
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd >= 0) {
    do {
      got = ::read(fd, head, sizeof head);
    } while (got < 0 && errno == EINTR);
    if (got < 0) readError = errno;
    ::close(fd);
  } else {
    readError = errno;
  }
  if (got < 0) {
    return makeError(ErrorCode::Io, path, 0, "cannot read: " + std::generic_category().message(readError));
  }
  const std::string_view first(head, static_cast<size_t>(got));
  if (!looksLikeZip(first)) {
    return makeError(ErrorCode::Unsupported, path, 0,
                     "not a ZIP archive (it starts with bytes " +
                         hexBytes(first) +
                         ", expected 50 4b 03 04); give an export folder or a .tbg archive");
  }
  return openZipFile(path, limits);
}

}  // namespace hrt::io
