#include "binary/input_kind.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "binary/format.hpp"

namespace hrt::binary {

InputKind kindOfBytes(std::span<const std::byte> head) {
  if (head.size() >= sizeof kMagic && std::memcmp(head.data(), kMagic, sizeof kMagic) == 0) return InputKind::Compiled;
  if (head.size() >= 4 && (std::memcmp(head.data(), "PK\x03\x04", 4) == 0 || std::memcmp(head.data(), "PK\x05\x06", 4) == 0)) {
    return InputKind::Archive;
  }
  return InputKind::Other;
}

InputKind kindOfPath(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return InputKind::Other;
  if (S_ISDIR(st.st_mode)) return InputKind::Folder;
  if (!S_ISREG(st.st_mode)) return InputKind::Other;
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return InputKind::Other;
  std::byte head[sizeof kMagic] = {};
  ssize_t n;
  do {
    n = ::read(fd, head, sizeof head);
  } while (n < 0 && errno == EINTR);
  ::close(fd);
  return n > 0 ? kindOfBytes(std::span<const std::byte>(head, static_cast<size_t>(n))) : InputKind::Other;
}

InputKind kindOfReader(ByteReader& reader) {
  std::byte head[sizeof kMagic] = {};
  const size_t n = static_cast<size_t>(std::min<uint64_t>(reader.size(), sizeof head));
  if (!reader.read(0, std::span<std::byte>(head, n))) return InputKind::Other;
  return kindOfBytes(std::span<const std::byte>(head, n));
}

std::string exportRefusal(InputKind kind, std::string_view api) {
  const char* what = kind == InputKind::Folder ? "an export folder" : "a .tbg (ZIP) archive, an export";
  return std::string("is ") + what + ", not a compiled .hrt: the runtime opens .hrt files only; load exports with " +
         std::string(api) + " or convert them with `hrt convert`";
}

}  // namespace hrt::binary
