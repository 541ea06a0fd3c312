// The compiled .hrt file: a header, a table of sections, then each section's elements, every
// section aligned to 16 bytes. Little-endian, element layouts as in include/hrt/project.hpp
// (their sizes are asserted there). See docs/binary-format.md.
#pragma once

#include <cstdint>

#include "hrt/project.hpp"

namespace hrt::binary {

inline constexpr char kMagic[8] = {'H', 'R', 'T', 'P', 'R', 'O', 'J', 0x1A};
inline constexpr uint16_t kMajorVersion = 1;   // a reader refuses any other major version
inline constexpr uint16_t kMinorVersion = 1;   // later minors only add sections
// 1.1: loose sprites placed by their pivot (reference §8.1); 1.0 files with packed sheets are refused.
inline constexpr uint16_t kFirstMinorWithPivotPlacement = 1;
inline constexpr uint32_t kEndianTag = 0x01020304;
inline constexpr uint32_t kSectionAlignment = 16;

inline constexpr uint32_t kStringsSection = 0;
// Section ids of the model's arrays (HRT_PROJECT_ARRAYS): Section::nodes, Section::curves, ...
enum class Section : uint32_t {
#define HRT_SECTION_ENUM(T, name, id) name = id,
  HRT_PROJECT_ARRAYS(HRT_SECTION_ENUM)
#undef HRT_SECTION_ENUM
};
inline constexpr uint32_t kTextureRootSection = 100;

struct FileHeader {
  char magic[8];
  uint16_t major;
  uint16_t minor;
  uint32_t endianTag;
  uint32_t headerSize;     // sizeof(FileHeader)
  uint32_t sectionCount;
  uint64_t fileSize;
  uint64_t sectionTableOffset;
  uint32_t flags;
  uint32_t reserved[5];
};
static_assert(sizeof(FileHeader) == 64);

struct SectionEntry {
  uint32_t id;
  uint32_t elementSize;
  uint64_t offset;
  uint64_t count;
};
static_assert(sizeof(SectionEntry) == 24);

}  // namespace hrt::binary
