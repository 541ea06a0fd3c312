#include "hrt/atomic_write.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <filesystem>
#include <system_error>

namespace hrt {

namespace {

Error writeError(const std::string& path, const std::string& what, int error) {
  return makeError(ErrorCode::Io, path, 0, what + ": " + std::generic_category().message(error));
}

// Creates "<folder>/.<name>.tmp-<pid>-<n>" exclusively; the counter keeps concurrent writers
// of one process apart, the pid those of different processes.
int createTemporary(const std::string& path, std::string& tempPath, int& error) {
  static std::atomic<unsigned> counter{0};
  const std::filesystem::path target(path);
  for (int attempt = 0; attempt < 100; ++attempt) {
    const std::string name = "." + target.filename().string() + ".tmp-" +
                             std::to_string(::getpid()) + "-" + std::to_string(counter++);
    tempPath = (target.parent_path() / name).string();
    const int fd = ::open(tempPath.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) return fd;
    error = errno;
    if (error != EEXIST) return -1;
  }
  return -1;
}

bool writeAll(int fd, std::string_view bytes, int& error) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      error = errno;
      return false;
    }
    bytes.remove_prefix(static_cast<size_t>(n));
  }
  return true;
}

}  // namespace

AtomicFileWriter::~AtomicFileWriter() { discard(); }

void AtomicFileWriter::discard() {
  if (fd_ >= 0) ::close(fd_);
  if (!tempPath_.empty()) ::unlink(tempPath_.c_str());
  fd_ = -1;
  tempPath_.clear();
}

Status AtomicFileWriter::open(const std::string& path) {
  discard();
  path_ = path;
  if (path.empty()) return makeError(ErrorCode::InvalidArgument, path, 0, "cannot write: empty file name");
  int error = 0;
  fd_ = createTemporary(path, tempPath_, error);
  if (fd_ < 0) {
    const std::string temp = tempPath_;
    tempPath_.clear();
    return writeError(path, "cannot create temporary file " + temp, error);
  }
  return {};
}

Status AtomicFileWriter::append(std::string_view bytes) {
  if (fd_ < 0) return makeError(ErrorCode::State, path_, 0, "cannot write: the file is not open");
  int error = 0;
  if (!writeAll(fd_, bytes, error)) {
    discard();
    return writeError(path_, "cannot write", error);
  }
  return {};
}

Status AtomicFileWriter::commit() {
  if (fd_ < 0) return makeError(ErrorCode::State, path_, 0, "cannot write: the file is not open");
  int error = 0;
  const char* failed = nullptr;
  if (::fsync(fd_) != 0) {
    error = errno;
    failed = "cannot flush to disk";
  }
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0 && failed == nullptr) {
    error = errno;
    failed = "cannot write";  // NFS and friends report write errors at close
  }
  if (failed == nullptr && ::rename(tempPath_.c_str(), path_.c_str()) != 0) {
    error = errno;
    failed = "cannot replace the file";
  }
  if (failed != nullptr) {
    discard();
    return writeError(path_, failed, error);
  }
  tempPath_.clear();

  // Make the rename itself durable; a failure here cannot be undone, so it is not reported.
  const std::filesystem::path folder = std::filesystem::path(path_).parent_path();
  const int dirFd =
      ::open(folder.empty() ? "." : folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dirFd >= 0) {
    ::fsync(dirFd);
    ::close(dirFd);
  }
  return {};
}

Status writeFileAtomically(const std::string& path, std::string_view bytes) {
  AtomicFileWriter writer;
  if (Status s = writer.open(path); !s) return s;
  if (Status s = writer.append(bytes); !s) return s;
  return writer.commit();
}

}  // namespace hrt
