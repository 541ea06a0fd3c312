#include "binary/project_image.hpp"

#include <cstdlib>
#include <cstring>
#include <vector>

#include "binary/format.hpp"
#include "binary/verify_model.hpp"

namespace hrt::binary {

namespace {

size_t alignUp(size_t n) { return (n + kSectionAlignment - 1) / kSectionAlignment * kSectionAlignment; }

struct SectionData {
  uint32_t id;
  uint32_t elementSize;
  const void* data;
  size_t count;
};

std::vector<SectionData> sectionsOf(const ProjectData& d) {
  std::vector<SectionData> s;
  s.push_back({kStringsSection, 1, d.strings.data(), d.strings.size()});
#define HRT_SECTION(T, name, id) s.push_back({id, sizeof(T), d.name.data(), d.name.size()});
  HRT_PROJECT_ARRAYS(HRT_SECTION)
#undef HRT_SECTION
  s.push_back({kTextureRootSection, 1, d.textureRoot.data(), d.textureRoot.size()});
  return s;
}

// A section's element count as a size_t. The file stores 64-bit counts; openImage has checked
// that every section lies inside the image, whose size is a size_t, so on 32-bit targets
// (WebAssembly) the count fits too and the cast loses nothing.
size_t countOf(const SectionEntry& e) { return static_cast<size_t>(e.count); }

// Points the Project's arrays at the sections of a verified image.
Project view(const Image& image, const std::vector<SectionEntry>& table) {
  Project p;
  const std::byte* base = image.bytes.get();
  auto find = [&](uint32_t id) -> const SectionEntry* {
    for (const SectionEntry& e : table) {
      if (e.id == id) return &e;
    }
    return nullptr;
  };
  if (const SectionEntry* e = find(kStringsSection)) {
    p.strings = std::string_view(reinterpret_cast<const char*>(base + e->offset), countOf(*e));
  }
  if (const SectionEntry* e = find(kTextureRootSection)) {
    p.textureRoot = std::string_view(reinterpret_cast<const char*>(base + e->offset), countOf(*e));
  }
#define HRT_VIEW(T, name, id)                                                              \
  if (const SectionEntry* e = find(id)) {                                                  \
    p.name = Array<T>(reinterpret_cast<const T*>(base + e->offset), countOf(*e));        \
  }
  HRT_PROJECT_ARRAYS(HRT_VIEW)
#undef HRT_VIEW
  p.storage = image.bytes;
  return p;
}

Error at(ErrorCode code, const std::string& file, uint64_t offset, std::string message) {
  return Error{code, Location{file, 0, static_cast<int64_t>(offset)}, std::move(message)};
}

}  // namespace

std::shared_ptr<std::byte> allocateImage(size_t size) {
  const size_t rounded = alignUp(std::max<size_t>(size, 1));
  auto* bytes = static_cast<std::byte*>(std::aligned_alloc(64, (rounded + 63) / 64 * 64));
  if (!bytes) throw std::bad_alloc();
  std::memset(bytes, 0, rounded);
  return std::shared_ptr<std::byte>(bytes, [](std::byte* b) { std::free(b); });
}

Project packProject(const ProjectData& data) {
  const std::vector<SectionData> sections = sectionsOf(data);
  const size_t tableOffset = sizeof(FileHeader);
  size_t offset = alignUp(tableOffset + sections.size() * sizeof(SectionEntry));
  std::vector<SectionEntry> table;
  for (const SectionData& s : sections) {
    table.push_back({s.id, s.elementSize, offset, s.count});
    offset = alignUp(offset + s.count * s.elementSize);
  }
  std::shared_ptr<std::byte> bytes = allocateImage(offset);
  FileHeader header{};
  std::memcpy(header.magic, kMagic, sizeof kMagic);
  header.major = kMajorVersion;
  header.minor = kMinorVersion;
  header.endianTag = kEndianTag;
  header.headerSize = sizeof(FileHeader);
  header.sectionCount = static_cast<uint32_t>(table.size());
  header.fileSize = offset;
  header.sectionTableOffset = tableOffset;
  std::memcpy(bytes.get(), &header, sizeof header);
  std::memcpy(bytes.get() + tableOffset, table.data(), table.size() * sizeof(SectionEntry));
  for (size_t i = 0; i < sections.size(); ++i) {
    if (sections[i].count) {
      std::memcpy(bytes.get() + table[i].offset, sections[i].data, sections[i].count * sections[i].elementSize);
    }
  }
  return view(Image{bytes, offset}, table);
}

Image imageOf(const Project& project) {
  auto bytes = std::static_pointer_cast<const std::byte>(project.storage);
  FileHeader header;
  std::memcpy(&header, bytes.get(), sizeof header);
  return Image{bytes, static_cast<size_t>(header.fileSize)};
}

Result<Project> openImage(Image image, const std::string& file, const LoadLimits& limits) {
  const std::byte* base = image.bytes.get();
  if (image.size < sizeof(FileHeader)) {
    return at(ErrorCode::Corrupt, file, image.size, "file is " + std::to_string(image.size) + " bytes, shorter than the " +
                                    std::to_string(sizeof(FileHeader)) + "-byte header");
  }
  FileHeader h;
  std::memcpy(&h, base, sizeof h);
  if (std::memcmp(h.magic, kMagic, sizeof kMagic) != 0) return at(ErrorCode::Unsupported, file, 0, "not a compiled hrt project (bad magic)");
  if (h.endianTag != kEndianTag) {
    return at(ErrorCode::Unsupported, file, 12, "compiled for another byte order (endianness tag " + std::to_string(h.endianTag) + ")");
  }
  if (h.major != kMajorVersion) {
    return at(ErrorCode::Unsupported, file, 8, "format version " + std::to_string(h.major) + "." + std::to_string(h.minor) +
                           " is not readable by this hrt, which reads version " + std::to_string(kMajorVersion) +
                           ".x (up to " + std::to_string(kMajorVersion) + "." + std::to_string(kMinorVersion) +
                           ")" + (h.major > kMajorVersion ? ": the file was written by a newer hrt" : ""));
  }
  if (h.headerSize != sizeof(FileHeader)) return at(ErrorCode::Corrupt, file, 16, "unexpected header size " + std::to_string(h.headerSize));
  if (h.fileSize != image.size) {
    return at(ErrorCode::Corrupt, file, 24, "header says the file is " + std::to_string(h.fileSize) + " bytes but it is " +
                            std::to_string(image.size) + " (truncated or padded)");
  }
  if (h.sectionCount > 4096) return at(ErrorCode::Corrupt, file, 20, "too many sections (" + std::to_string(h.sectionCount) + ")");
  if (h.sectionTableOffset < sizeof(FileHeader) || h.sectionTableOffset % 8 != 0 ||
      h.sectionTableOffset > image.size ||
      uint64_t{h.sectionCount} * sizeof(SectionEntry) > image.size - h.sectionTableOffset) {
    return at(ErrorCode::Corrupt, file, 32, "section table lies outside the file");
  }
  std::vector<SectionEntry> table(h.sectionCount);
  if (!table.empty()) std::memcpy(table.data(), base + h.sectionTableOffset, table.size() * sizeof(SectionEntry));
  std::vector<SectionEntry> known;
  for (uint32_t i = 0; i < h.sectionCount; ++i) {
    const SectionEntry& e = table[i];
    const uint64_t entryOffset = h.sectionTableOffset + uint64_t{i} * sizeof(SectionEntry);
    uint32_t expectedSize = 0;
    if (e.id == kStringsSection || e.id == kTextureRootSection) expectedSize = 1;
#define HRT_SIZE(T, name, sid) \
    if (e.id == sid) expectedSize = sizeof(T);
    HRT_PROJECT_ARRAYS(HRT_SIZE)
#undef HRT_SIZE
    if (expectedSize == 0) continue;   // a section of a later minor version: not needed here
    for (const SectionEntry& k : known) {
      if (k.id == e.id) return at(ErrorCode::Corrupt, file, entryOffset, "section " + std::to_string(e.id) + " appears twice");
    }
    if (e.elementSize != expectedSize) {
      return at(ErrorCode::Corrupt, file, entryOffset, "section " + std::to_string(e.id) + " has " + std::to_string(e.elementSize) +
                                       "-byte elements, expected " + std::to_string(expectedSize));
    }
    if (e.count > limits.maxFileBytes || e.offset % kSectionAlignment != 0 || e.offset < sizeof(FileHeader) ||
        e.offset > image.size || e.count > (image.size - e.offset) / e.elementSize) {
      return at(ErrorCode::Corrupt, file, entryOffset, "section " + std::to_string(e.id) + " (offset " + std::to_string(e.offset) +
                                       ", " + std::to_string(e.count) + " elements) lies outside the file");
    }
    known.push_back(e);
  }
  Project project = view(image, known);
  Status s = verifyModel(project, file, [&](uint32_t id) -> uint64_t {
    for (const SectionEntry& k : known) {
      if (k.id == id) return k.offset;
    }
    return 0;
  }, limits);
  if (!s) return s.error();
  // Before 1.1, loose sprites (packed sheets) were placed at +centre instead of −pivot (reference
  // §8.1): such a file draws every part off by twice its pivot, so it is refused, not drawn wrong.
  if (h.minor < kFirstMinorWithPivotPlacement) {
    for (const Sheet& sheet : project.sheets) {
      if (sheet.packed) {
        return at(ErrorCode::Unsupported, file, 10, "format version 1." + std::to_string(h.minor) +
                                " placed loose sprites wrongly (hrt before format 1.1): convert the export again");
      }
    }
  }
  return project;
}

}  // namespace hrt::binary
