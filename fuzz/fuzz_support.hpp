// Shared pieces of the libFuzzer targets (fuzz/README.md): tight limits, an in-memory export,
// the project container format of fuzz_project_xml, and a walk that evaluates every clip of a
// project the way a game would.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "hrt/error.hpp"
#include "hrt/limits.hpp"
#include "hrt/project.hpp"
#include "io/export_source.hpp"

namespace hrt::fuzz {

// Keeps a computed value alive (a volatile store), so the work behind it is not optimised away.
void keep(double value);

// Limits far below the defaults, so that the fuzzer spends its time on structure rather than on
// huge (but legitimately bounded) inputs.
LoadLimits fuzzLimits();

// The input as text (the readers take std::string_view).
inline std::string_view asText(const uint8_t* data, size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// An export held in memory: export-relative path → bytes. Paths are normalised as every
// ExportSource does (io/relative_path.hpp); a path that could escape the export is not added.
// Reads count against limits.maxFileBytes and limits.maxTotalBytes, as the real sources do.
class MemorySource final : public io::ExportSource {
 public:
  explicit MemorySource(const LoadLimits& limits, std::string description = "<memory>")
      : limits_(limits), description_(std::move(description)) {}

  void add(std::string_view path, std::string bytes);
  const std::map<std::string, std::string>& files() const { return files_; }

  Result<std::string> read(const std::string& relativePath) override;
  bool exists(const std::string& relativePath) const override;
  std::vector<std::string> listFiles(const std::string& relativeDir) const override;
  std::vector<std::string> listDirs(const std::string& relativeDir) const override;
  const std::string& description() const override { return description_; }

 private:
  LoadLimits limits_;
  std::string description_;
  std::map<std::string, std::string> files_;
  uint64_t totalRead_ = 0;
};

// The container format of fuzz_project_xml: the files of one export, one after another.
//
//   <stage.xml bytes>
//   --8<--
//   <skeleton.xml bytes>
//   --8<--
//   <animation.xml bytes>
//   --8<--
//   <drawingAnimation.xml bytes>
//   --8<--
//   <spriteSheets.xml bytes>
//   --8<-- sprites/demo/hd/a.png
//   <bytes of that file>
//
// A line that starts with "--8<--" ends a section (the '\n' before it belongs to the separator),
// so n separators make n + 1 sections, some possibly empty.
// Sections without a name take the next of the five export files above, in that order; a
// separator with text after "--8<--" (spaces trimmed) names the file of the section after it
// instead, which is how sheet PNGs, loose sprites and their .png.sprite crop files get in. Fewer
// than five unnamed sections leave the remaining files absent: without spriteSheets.xml the
// loader reads the loose sprites/ layout, as for a real export. A later section of the same name
// replaces an earlier one.
inline constexpr std::string_view kSeparator = "--8<--";
void splitContainer(std::string_view input, MemorySource& out);

// True when a '<' stands inside a quoted attribute value: not XML, though pugixml reads it, and
// a load naming its clips may then read the file differently (xml/left_out_elements.hpp).
bool quotesALessThan(std::string_view text);

// Evaluates every clip of `project`: each at frames 0, 1, 2.5 and its length, at every
// resolution its sheets have and with each skin group set to its first skin; builds the draw
// list, the bone weights and the skinned meshes of deformed drawings, locators and channel
// values; builds draw data frame after frame and traps where it differs from a fresh build;
// evaluates every curve. Total work is capped (clips beyond the budget are skipped) so a
// small input cannot time out by repeating a huge skeleton in many plays. Returns a checksum of
// what it read, so nothing is optimised away.
double exerciseProject(const Project& project);

// Checks what must hold for any verified or freshly compiled project: its image verifies with
// `limits` (those it was compiled or opened with), and so does the image of its arrays unpacked
// and packed again; with `sameBytes` (a project packed by packProject) that image must also be
// byte for byte the same. Aborts (a fuzzer crash) when it does not.
void checkImageRoundTrip(const Project& project, const LoadLimits& limits, bool sameBytes);

}  // namespace hrt::fuzz
