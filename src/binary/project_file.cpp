#include "binary/project_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "binary/format.hpp"
#include "binary/project_image.hpp"
#include "io/atomic_write.hpp"

namespace hrt::binary {

namespace {

Error fileError(const std::string& path, const std::string& what) {
  return Error{Location{path, 0, -1}, what + ": " + std::strerror(errno)};
}

}  // namespace

bool isProjectFile(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return false;
  char magic[sizeof kMagic] = {};
  const ssize_t n = ::read(fd, magic, sizeof magic);
  ::close(fd);
  return n == static_cast<ssize_t>(sizeof magic) && std::memcmp(magic, kMagic, sizeof kMagic) == 0;
}

FormatVersion projectFileVersion(const std::string& path) {
  FormatVersion v;
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return v;
  FileHeader h{};
  if (::read(fd, &h, sizeof h) == static_cast<ssize_t>(sizeof h) && std::memcmp(h.magic, kMagic, sizeof kMagic) == 0) {
    v = {h.major, h.minor};
  }
  ::close(fd);
  return v;
}

Status writeProjectFile(const Project& project, const std::string& path) {
  const Image image = imageOf(project);
  return io::writeFileAtomically(path, std::string_view(reinterpret_cast<const char*>(image.bytes.get()), image.size));
}

Result<Project> readProjectFile(const std::string& path, const LoadLimits& limits) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return fileError(path, "cannot open");
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    return Error{Location{path, 0, -1}, "not a regular file"};
  }
  const auto size = static_cast<size_t>(st.st_size);
  if (size > limits.maxTotalBytes) {
    ::close(fd);
    return Error{Location{path, 0, -1}, "file of " + std::to_string(size) + " bytes exceeds the limit of " +
                                            std::to_string(limits.maxTotalBytes)};
  }
  // One read into an aligned buffer: on the virtual machines games are built and tested on, the
  // page faults of a mapping cost more than copying a file of this size (docs/performance.md).
  Image image;
  image.size = size;
  std::shared_ptr<std::byte> buffer = allocateImage(size);
  size_t done = 0;
  while (done < size) {
    const ssize_t n = ::read(fd, buffer.get() + done, size - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      ::close(fd);
      return fileError(path, "cannot read");
    }
    done += static_cast<size_t>(n);
  }
  image.bytes = buffer;
  ::close(fd);
  Result<Project> project = openImage(image, path, limits);
  if (!project) return project;
  Project p = std::move(project.value());
  if (!p.textureRoot.empty()) {
    p.origin = (std::filesystem::path(path).parent_path() / std::string(p.textureRoot)).lexically_normal().string();
  }
  return p;
}

ProjectData unpackProject(const Project& project) {
  ProjectData d;
  d.strings = std::string(project.strings);
#define HRT_UNPACK(T, name, id) d.name.assign(project.name.begin(), project.name.end());
  HRT_PROJECT_ARRAYS(HRT_UNPACK)
#undef HRT_UNPACK
  d.textureRoot = std::string(project.textureRoot);
  return d;
}

}  // namespace hrt::binary
