#include "binary/project_file.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>

#include "binary/file_reader.hpp"
#include "binary/format.hpp"
#include "binary/input_kind.hpp"
#include "binary/project_image.hpp"
#include "hrt/open.hpp"

namespace hrt::binary {

bool isProjectFile(const std::string& path) { return kindOfPath(path) == InputKind::Compiled; }

namespace {

// Pieces small enough for any reader's buffer and for a size_t on 32-bit targets.
constexpr uint64_t kReadPiece = 1u << 20;

}  // namespace

Status readAll(ByteReader& reader, std::span<std::byte> out, const std::string& name) {
  for (uint64_t at = 0; at < out.size(); at += kReadPiece) {
    const size_t piece = static_cast<size_t>(std::min<uint64_t>(kReadPiece, out.size() - at));
    Status read = reader.read(at, out.subspan(static_cast<size_t>(at), piece));
    if (!read) {
      Error e = read.error();
      if (e.where.file.empty()) e.where.file = name;
      if (e.where.offset < 0) e.where.offset = static_cast<int64_t>(at);
      e.message = "cannot read " + std::to_string(piece) + " of its " + std::to_string(out.size()) +
                  " bytes: " + e.message;
      return e;
    }
  }
  return {};
}

Result<Project> readProject(ByteReader& reader, const std::string& name, const LoadLimits& limits) {
  const uint64_t size = reader.size();
  if (size > limits.maxTotalBytes) {
    return Error{ErrorCode::Limit, Location{name, 0, -1}, "file of " + std::to_string(size) + " bytes exceeds the limit of " +
                                            std::to_string(limits.maxTotalBytes)};
  }
  if (size > SIZE_MAX) return Error{ErrorCode::Limit, Location{name, 0, -1}, "file of " + std::to_string(size) + " bytes is too large to address"};
  // One buffer: on the virtual machines games are built and tested on, the page faults of a
  // mapping cost more than copying a file of this size (docs/performance.md).
  Image image;
  image.size = static_cast<size_t>(size);
  std::shared_ptr<std::byte> buffer = allocateImage(image.size);
  if (Status s = readAll(reader, std::span<std::byte>(buffer.get(), image.size), name); !s) return s.error();
  image.bytes = buffer;
  return openImage(image, name, limits);
}

Result<Project> readProjectFile(const std::string& path, const LoadLimits& limits) {
  Result<std::unique_ptr<ByteReader>> reader = openFileReader(path);
  if (!reader) return reader.error();
  Result<Project> project = readProject(**reader, path, limits);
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

namespace hrt {

FormatVersion compiledFormatVersion() { return {binary::kMajorVersion, binary::kMinorVersion}; }

std::optional<FormatVersion> compiledFileVersion(const std::string& path) {
  Result<std::unique_ptr<ByteReader>> reader = binary::openFileReader(path);
  binary::FileHeader h{};
  if (!reader || (*reader)->size() < sizeof h || !(*reader)->read(0, std::as_writable_bytes(std::span(&h, 1))) ||
      std::memcmp(h.magic, binary::kMagic, sizeof binary::kMagic) != 0) {
    return std::nullopt;
  }
  return FormatVersion{h.major, h.minor};
}

}  // namespace hrt
