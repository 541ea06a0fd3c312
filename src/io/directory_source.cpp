#include "io/directory_source.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <filesystem>
#include <system_error>

#include "model/relative_path.hpp"

namespace hrt::io {

namespace fs = std::filesystem;

namespace {

std::string errnoText(int error) { return std::generic_category().message(error); }

class DirectorySource final : public ExportSource {
 public:
  DirectorySource(std::string root, const LoadLimits& limits)
      : root_(std::move(root)), limits_(limits) {}

  Result<std::string> read(const std::string& relativePath) override { return readUpTo(relativePath, SIZE_MAX); }

  Result<std::string> readHead(const std::string& relativePath, size_t bytes) override {
    return readUpTo(relativePath, bytes);
  }

  // The file, or its first `most` bytes.
  Result<std::string> readUpTo(const std::string& relativePath, size_t most) {
    std::optional<std::string> rel = model::normalizeRelativePath(relativePath);
    if (!rel) return makeError(ErrorCode::InvalidArgument, relativePath, 0, "path is absolute or contains '..'; refused");
    if (rel->empty()) return makeError(ErrorCode::InvalidArgument, relativePath, 0, "not a file name");
    const std::string full = (fs::path(root_) / *rel).string();

    // O_NONBLOCK: opening a FIFO planted in the export must not hang the loader.
    const int fd = ::open(full.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0) {
      const int error = errno;
      if (error == ENOENT || error == ENOTDIR) {
        return makeError(ErrorCode::NotFound, *rel, 0, "file not found in " + root_);
      }
      return makeError(ErrorCode::Io, *rel, 0, "cannot open: " + errnoText(error));
    }
    Result<std::string> result = readOpenFile(fd, *rel, most);
    ::close(fd);
    return result;
  }

  bool exists(const std::string& relativePath) const override {
    std::optional<std::string> rel = model::normalizeRelativePath(relativePath);
    if (!rel || rel->empty()) return false;
    std::error_code ec;
    return fs::is_regular_file(fs::path(root_) / *rel, ec);
  }

  std::vector<std::string> listFiles(const std::string& relativeDir) const override {
    return list(relativeDir, /*wantDirs=*/false);
  }

  std::vector<std::string> listDirs(const std::string& relativeDir) const override {
    return list(relativeDir, /*wantDirs=*/true);
  }

  const std::string& description() const override { return root_; }

 private:
  Result<std::string> readOpenFile(int fd, const std::string& rel, size_t most) {
    struct stat st {};
    if (::fstat(fd, &st) != 0) return makeError(ErrorCode::Io, rel, 0, "cannot read: " + errnoText(errno));
    if (S_ISDIR(st.st_mode)) return makeError(ErrorCode::Io, rel, 0, "is a folder, not a file");
    if (!S_ISREG(st.st_mode)) return makeError(ErrorCode::Io, rel, 0, "not a regular file");
    const auto declared = static_cast<uint64_t>(st.st_size);
    if (declared > limits_.maxFileBytes) return tooLarge(rel, declared);
    if (totalRead_ + declared > limits_.maxTotalBytes) return totalTooLarge(rel);

    // The size can change while we read (a file being written): read at most one byte past
    // the cap instead of trusting fstat.
    // Read straight into the string (one copy, from the kernel), one byte past the stated size so
    // that growth shows.
    std::string bytes;
    const uint64_t cap = std::min<uint64_t>(limits_.maxFileBytes + uint64_t{1}, most);
    bytes.resize(static_cast<size_t>(std::min<uint64_t>(declared + 1, cap)));
    size_t size = 0;
    while (true) {
      if (size == bytes.size()) {
        if (bytes.size() >= cap) break;
        bytes.resize(static_cast<size_t>(std::min<uint64_t>(uint64_t{bytes.size()} * 2 + 1, cap)));
      }
      const ssize_t n = ::read(fd, bytes.data() + size, bytes.size() - size);
      if (n < 0) {
        if (errno == EINTR) continue;
        return makeError(ErrorCode::Io, rel, 0, "cannot read: " + errnoText(errno));
      }
      if (n == 0) break;
      size += static_cast<size_t>(n);
    }
    bytes.resize(size);
    if (bytes.size() > limits_.maxFileBytes) return tooLarge(rel, bytes.size());
    if (totalRead_ + bytes.size() > limits_.maxTotalBytes) return totalTooLarge(rel);
    totalRead_ += bytes.size();
    return bytes;
  }

  Error tooLarge(const std::string& rel, uint64_t size) const {
    return makeError(ErrorCode::Limit, rel, 0,
                     "file is " + std::to_string(size) + " bytes, more than the limit of " +
                         std::to_string(limits_.maxFileBytes));
  }

  Error totalTooLarge(const std::string& rel) const {
    return makeError(ErrorCode::Limit, rel, 0,
                     "reading it would pass the limit of " + std::to_string(limits_.maxTotalBytes) +
                         " bytes read from one export");
  }

  std::vector<std::string> list(const std::string& relativeDir, bool wantDirs) const {
    std::vector<std::string> names;
    std::optional<std::string> rel = model::normalizeRelativePath(relativeDir);
    if (!rel) return names;
    std::error_code ec;
    fs::directory_iterator it(fs::path(root_) / *rel, ec);
    for (; !ec && it != fs::directory_iterator(); it.increment(ec)) {
      std::error_code typeError;
      const bool isDir = it->is_directory(typeError);
      const bool isFile = it->is_regular_file(typeError);
      std::string name = it->path().filename().string();
      // Only names the queries reach again: not "a\b" (read as a/b), nor "C:x" at the root.
      const std::string path = model::joinPath(*rel, name);
      if (model::normalizeRelativePath(path) != path) continue;
      if (wantDirs ? isDir : isFile) names.push_back(std::move(name));
    }
    std::sort(names.begin(), names.end());
    return names;
  }

  std::string root_;
  LoadLimits limits_;
  uint64_t totalRead_ = 0;
};

}  // namespace

Result<std::unique_ptr<ExportSource>> openDirectory(const std::string& root,
                                                    const LoadLimits& limits) {
  std::error_code ec;
  if (!fs::is_directory(root, ec)) {
    return makeError(ErrorCode::Io, root, 0, ec ? "cannot open folder: " + ec.message() : "not a folder");
  }
  return std::unique_ptr<ExportSource>(std::make_unique<DirectorySource>(root, limits));
}

}  // namespace hrt::io
