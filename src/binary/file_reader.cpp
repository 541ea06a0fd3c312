#include "binary/file_reader.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <span>

#include "binary/project_file.hpp"

namespace hrt::binary {

namespace {

Error fileError(const std::string& path, const std::string& what) {
  const int error = errno;   // before anything below can change it
  return Error{error == ENOENT ? ErrorCode::NotFound : ErrorCode::Io, Location{path, 0, -1},
               what + ": " + std::strerror(error)};
}

// The descriptor is owned and closed by the reader.
class FileReader final : public ByteReader {
 public:
  FileReader(int fd, uint64_t size) : fd_(fd), size_(size) {}
  ~FileReader() override { ::close(fd_); }
  FileReader(const FileReader&) = delete;
  FileReader& operator=(const FileReader&) = delete;
  uint64_t size() const override { return size_; }
  Status read(uint64_t offset, std::span<std::byte> out) override {
    size_t done = 0;
    while (done < out.size()) {
      const ssize_t n = ::pread(fd_, out.data() + done, out.size() - done, static_cast<off_t>(offset + done));
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) return Error{ErrorCode::Io, Location{{}, 0, static_cast<int64_t>(offset + done)}, std::strerror(errno)};
      if (n == 0) return Error{ErrorCode::Io, Location{{}, 0, static_cast<int64_t>(offset + done)}, "the file ended early"};
      done += static_cast<size_t>(n);
    }
    return {};
  }

 private:
  int fd_;
  uint64_t size_;
};

}  // namespace

Result<std::unique_ptr<ByteReader>> openFileReader(const std::string& path) {
  // O_NONBLOCK: opening a FIFO for reading would otherwise wait for a writer before fstat could
  // refuse it (it changes nothing for regular files).
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return fileError(path, "cannot open");
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    return Error{ErrorCode::Io, Location{path, 0, -1}, "not a regular file"};
  }
  return std::unique_ptr<ByteReader>(std::make_unique<FileReader>(fd, static_cast<uint64_t>(st.st_size)));
}

Result<std::string> readFileBytes(const std::string& path, const std::string& name, uint64_t maxBytes) {
  Result<std::unique_ptr<ByteReader>> reader = openFileReader(path);
  if (!reader) {
    Error e = reader.error();
    e.where.file = name;
    e.message = "cannot read " + path + " (" + e.message + ")";
    return e;
  }
  const uint64_t size = (*reader)->size();
  if (size > maxBytes || size > SIZE_MAX) {
    return makeError(ErrorCode::Limit, name, 0, "file of " + std::to_string(size) + " bytes exceeds the limit of " +
                                                    std::to_string(maxBytes));
  }
  std::string bytes(static_cast<size_t>(size), '\0');
  if (Status s = readAll(**reader, std::as_writable_bytes(std::span(bytes.data(), bytes.size())), name); !s) {
    return s.error();
  }
  return bytes;
}

}  // namespace hrt::binary
