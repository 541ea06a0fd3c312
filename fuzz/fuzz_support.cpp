#include "fuzz_support.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <set>

#include "binary/project_file.hpp"
#include "binary/project_image.hpp"
#include "eval/catmull.hpp"
#include "hrt/deform.hpp"
#include "hrt/evaluate.hpp"
#include "hrt/render.hpp"
#include "model/relative_path.hpp"

namespace hrt::fuzz {

namespace {
volatile double gSink;
}  // namespace

void keep(double value) { gSink = value; }

LoadLimits fuzzLimits() {
  LoadLimits l;
  l.maxFileBytes = 1u << 20;
  l.maxTotalBytes = 4u << 20;
  l.maxArchiveEntries = 1000;
  l.maxNodesPerSkeleton = 2000;
  l.maxTreeDepth = 200;
  l.maxPointsPerCurve = 10000;
  l.maxCurves = 20000;
  l.maxStringLength = 256;
  l.maxImageSide = 2048;
  l.maxFrame = 1.0e5;
  return l;
}

// ---- MemorySource ---------------------------------------------------------------------------

void MemorySource::add(std::string_view path, std::string bytes) {
  std::optional<std::string> rel = model::normalizeRelativePath(path);
  if (!rel || rel->empty()) return;
  files_[*rel] = std::move(bytes);
}

Result<std::string> MemorySource::read(const std::string& relativePath) {
  std::optional<std::string> rel = model::normalizeRelativePath(relativePath);
  if (!rel) return makeError(ErrorCode::InvalidArgument, relativePath, 0, "path is absolute or contains '..'; refused");
  auto it = files_.find(*rel);
  if (it == files_.end()) return makeError(ErrorCode::NotFound, *rel, 0, "file not found in " + description_);
  const uint64_t size = it->second.size();
  if (size > limits_.maxFileBytes) return makeError(ErrorCode::Limit, *rel, 0, "file is larger than the limit");
  if (totalRead_ + size > limits_.maxTotalBytes) return makeError(ErrorCode::Limit, *rel, 0, "export is larger than the limit");
  totalRead_ += size;
  return it->second;
}

bool MemorySource::exists(const std::string& relativePath) const {
  std::optional<std::string> rel = model::normalizeRelativePath(relativePath);
  return rel && files_.count(*rel) != 0;
}

std::vector<std::string> MemorySource::listFiles(const std::string& relativeDir) const {
  std::vector<std::string> out;
  std::optional<std::string> dir = model::normalizeRelativePath(relativeDir);
  if (!dir) return out;
  const std::string prefix = dir->empty() ? std::string() : *dir + '/';
  for (auto it = files_.lower_bound(prefix); it != files_.end(); ++it) {
    if (it->first.compare(0, prefix.size(), prefix) != 0) break;
    if (it->first.find('/', prefix.size()) == std::string::npos) out.push_back(it->first.substr(prefix.size()));
  }
  return out;   // the map is in byte order, so the names are sorted
}

std::vector<std::string> MemorySource::listDirs(const std::string& relativeDir) const {
  std::set<std::string> dirs;
  std::optional<std::string> dir = model::normalizeRelativePath(relativeDir);
  if (!dir) return {};
  const std::string prefix = dir->empty() ? std::string() : *dir + '/';
  for (auto it = files_.lower_bound(prefix); it != files_.end(); ++it) {
    if (it->first.compare(0, prefix.size(), prefix) != 0) break;
    const size_t slash = it->first.find('/', prefix.size());
    if (slash != std::string::npos) dirs.insert(it->first.substr(prefix.size(), slash - prefix.size()));
  }
  return {dirs.begin(), dirs.end()};
}

// ---- container ------------------------------------------------------------------------------

void splitContainer(std::string_view input, MemorySource& out) {
  static constexpr std::array<std::string_view, 5> kDefaults = {
      "stage.xml", "skeleton.xml", "animation.xml", "drawingAnimation.xml", "spriteSheets.xml"};
  size_t nextDefault = 0;
  std::string name;   // of the current section; empty: the next default
  size_t start = 0;
  auto emit = [&](size_t end) {
    std::string_view body = input.substr(start, end - start);
    if (!name.empty()) {
      out.add(name, std::string(body));
    } else if (nextDefault < kDefaults.size()) {
      out.add(kDefaults[nextDefault++], std::string(body));
    }
  };
  size_t lineStart = 0;
  while (lineStart <= input.size()) {
    const size_t newline = input.find('\n', lineStart);
    const size_t lineEnd = newline == std::string_view::npos ? input.size() : newline;
    const std::string_view line = input.substr(lineStart, lineEnd - lineStart);
    if (line.substr(0, kSeparator.size()) == kSeparator) {
      emit(std::max(start, lineStart == 0 ? 0 : lineStart - 1));   // consecutive separators: empty section
      std::string_view rest = line.substr(kSeparator.size());
      while (!rest.empty() && (rest.front() == ' ' || rest.front() == '\t')) rest.remove_prefix(1);
      while (!rest.empty() && (rest.back() == ' ' || rest.back() == '\t' || rest.back() == '\r')) rest.remove_suffix(1);
      name = std::string(rest);
      start = newline == std::string_view::npos ? input.size() : newline + 1;
    }
    if (newline == std::string_view::npos) break;
    lineStart = newline + 1;
  }
  emit(input.size());   // the last section, even when empty
}

// ---- evaluation -----------------------------------------------------------------------------

namespace {

constexpr size_t kMaxPoseNodes = 50000;       // pose nodes over all clips evaluated per input
constexpr size_t kMaxMeshWork = 2000000;      // vertices × bones over all skinned meshes
constexpr size_t kMaxCurves = 4000;
constexpr size_t kMaxDrawWork = 20000;        // vertices of the draw-data oracle's frames, per input
constexpr int32_t kDeformStep = 2;

double sumAffine(const Affine& m) { return m.a + m.b + m.c + m.d + m.tx + m.ty; }

double consume(const ClipPose& pose) {
  double sum = 0;
  for (const NodePose& n : pose.nodes()) {
    sum += sumAffine(n.world) + n.z + n.opacity + n.sprite + n.exposure;
  }
  const Project& pr = pose.project();
  for (const DrawItem& d : pose.draws()) {
    sum += sumAffine(d.matrix) + d.z + d.opacity + static_cast<double>(d.mask) + d.play + d.node;
    sum += pr.sprites[d.sprite].w + pr.sheets[d.sheet].width + pr.nodes[d.node].depth;
    if (d.mask != MaskMode::None) {
      sum += sumAffine(d.matteMatrix) + pr.sprites[d.matteSprite].h + pr.nodes[d.matteNode].depth;
    }
    for (Index b : pose.boneIndices().subspan(d.bones.first, d.bones.count)) sum += pose.bones()[b].restLength;
  }
  for (const BonePose& b : pose.bones()) {
    sum += sumAffine(b.restStart) + sumAffine(b.restEnd) + sumAffine(b.deformStart) + sumAffine(b.deformEnd);
    sum += b.restLength + b.deformLength + pr.nodes[b.node].depth;
  }
  return sum;
}

double skinDeformed(const ClipPose& configured, size_t& meshBudget) {
  const Project& pr = configured.project();
  // DeformWeights evaluates the clip once per distinct weight frame: bound that work too.
  size_t deformedExposures = 0;
  for (Index i = 0; i < configured.nodes().size(); ++i) {
    if (configured.isDeformed(i)) deformedExposures += configured.nodeDrawing(i).count;
  }
  if (deformedExposures == 0) return 0;
  if (deformedExposures * configured.nodes().size() > kMaxMeshWork) return 0;
  const DeformWeights weights(configured, kDeformStep);
  ClipPose pose = configured;
  double sum = 0;
  std::vector<Vec2> vertices;
  for (const double frame : {1.0, 2.5}) {
    pose.evaluate(frame);
    for (const DrawItem& d : pose.draws()) {
      if (d.bones.count == 0) continue;
      const Sprite& sprite = pr.sprites[d.sprite];
      const MeshGrid grid = meshGrid(sprite.w, sprite.h, weights.step());
      const size_t count = static_cast<size_t>(grid.cols) * static_cast<size_t>(grid.rows);
      const size_t work = count * d.bones.count;
      if (work > meshBudget) continue;
      meshBudget -= work;
      std::span<const VertexWeight> w = weights.weightsFor(pose, d);
      vertices.assign(count, Vec2{});
      skinVertices(pose, d, grid, w, vertices);
      for (const Vec2& v : vertices) sum += v.x + v.y;
      // Weights computed at this frame, for the same draw (what DeformWeights does internally).
      std::vector<VertexWeight> fresh(count);
      computeWeights(pose, d, grid, fresh);
      for (const VertexWeight& vw : fresh) sum += vw.weight[0] + vw.weight[1];
    }
  }
  return sum;
}

template <class T>
bool sameBytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

// Draw data is compared field by field: padding inside RenderBatch and DrawnItem is not data.
bool sameDrawData(const DrawData& a, const DrawData& b) {
  if (!sameBytes(a.positions, b.positions) || !sameBytes(a.matteCoords, b.matteCoords) ||
      !sameBytes(a.colors, b.colors) || !sameBytes(a.uvs, b.uvs) || !sameBytes(a.indices, b.indices) ||
      a.batches.size() != b.batches.size() || a.items.size() != b.items.size() ||
      a.maskedVertices.first != b.maskedVertices.first || a.maskedVertices.end != b.maskedVertices.end) {
    return false;
  }
  for (size_t i = 0; i < a.batches.size(); ++i) {
    const RenderBatch &x = a.batches[i], &y = b.batches[i];
    if (x.sheet != y.sheet || x.firstIndex != y.firstIndex || x.indexCount != y.indexCount || x.mask != y.mask ||
        x.matteSheet != y.matteSheet || std::memcmp(x.matteRect, y.matteRect, sizeof x.matteRect) != 0) {
      return false;
    }
  }
  for (size_t i = 0; i < a.items.size(); ++i) {
    const DrawnItem &x = a.items[i], &y = b.items[i];
    if (x.poseIndex != y.poseIndex || x.node != y.node || x.firstIndex != y.firstIndex ||
        x.indexCount != y.indexCount || x.prop != y.prop) {
      return false;
    }
  }
  return true;
}

// Draw data built frame after frame over the last must be what a fresh build gives, and a kept
// version must mean unchanged streams (the engine then skips the upload): a failure traps.
double drawOverFresh(const ClipPose& configured) {
  const Project& pr = configured.project();
  constexpr int32_t kStep = 50;
  size_t deformedExposures = 0, largestGrid = 4;
  for (Index i = 0; i < configured.nodes().size(); ++i) {
    if (configured.isDeformed(i)) deformedExposures += configured.nodeDrawing(i).count;
  }
  for (const Sprite& s : pr.sprites) {
    const MeshGrid g = meshGrid(s.w, s.h, kStep);
    largestGrid = std::max(largestGrid, static_cast<size_t>(g.cols) * static_cast<size_t>(g.rows));
  }
  // Kept small: the oracle runs under the fuzzers' instrumentation on every input.
  if (deformedExposures * std::max(largestGrid, configured.nodes().size()) > kMaxDrawWork) return 0;
  size_t vertexBudget = kMaxDrawWork;
  ClipPose pose = configured;
  DrawDataBuilder builder(pose, DrawSettings{kStep, Color{}, false});
  DrawData over, previous;
  double sum = 0;
  for (const double frame : {1.0, 2.5, 1.0}) {
    pose.evaluate(frame);
    size_t vertices = 0;
    for (const DrawItem& d : pose.draws()) {
      const Sprite& s = pr.sprites[d.sprite];
      const MeshGrid g = d.bones.count > 0 ? meshGrid(s.w, s.h, kStep) : MeshGrid{2, 2};
      vertices += static_cast<size_t>(g.cols) * static_cast<size_t>(g.rows);
    }
    if (vertices > vertexBudget) break;
    vertexBudget -= vertices;
    builder.build(pose, over);
    DrawData fresh;
    builder.build(pose, fresh);
    if (!sameDrawData(over, fresh)) __builtin_trap();
    if (over.staticVersion == previous.staticVersion &&
        (!sameBytes(over.uvs, previous.uvs) || !sameBytes(over.indices, previous.indices))) {
      __builtin_trap();
    }
    if (over.colorVersion == previous.colorVersion && !sameBytes(over.colors, previous.colors)) __builtin_trap();
    previous = over;
    for (const VertexPosition& v : over.positions) sum += v.x + v.y;
  }
  return sum;
}

}  // namespace

double exerciseProject(const Project& p) {
  double sum = 0;
  size_t poseBudget = kMaxPoseNodes;
  size_t meshBudget = kMaxMeshWork;
  bool drawn = false;
  for (Index c = 0; c < p.clips.size(); ++c) {
    const Clip& clip = p.clips[c];
    size_t poseNodes = 0;
    std::set<std::string_view> resolutions = {""};
    for (Index k = clip.plays.first; k < clip.plays.end(); ++k) {
      const Binding& b = p.bindings[p.plays[k].binding];
      poseNodes += p.skeletons[b.skeleton].nodes.count;
      if (b.sheetGroup == kNoIndex) continue;
      const SheetGroup& g = p.sheetGroups[b.sheetGroup];
      for (Index s = g.sheets.first; s < g.sheets.end() && resolutions.size() < 4; ++s) {
        resolutions.insert(p.str(p.sheets[s].resolution));
      }
    }
    if (poseNodes > poseBudget) continue;
    poseBudget -= poseNodes;

    ClipPose pose(p, c);
    for (const std::string_view resolution : resolutions) {
      pose.setResolution(resolution);
      for (int skins = 0; skins < 2; ++skins) {
        for (Index g = 0; g < clip.groups.count && g < 4; ++g) {
          const int32_t skin = skins == 0 || clip.skins.count == 0 ? kAllSkins : p.skins[clip.skins.first].id;
          pose.setSkin(g, skin);
        }
        for (const double frame : {0.0, 1.0, 2.5, static_cast<double>(clip.length)}) {
          pose.evaluate(frame);
          sum += consume(pose);
        }
      }
    }
    pose.setResolution("");
    for (Index g = 0; g < clip.groups.count; ++g) pose.setSkin(g, kAllSkins);
    sum += skinDeformed(pose, meshBudget);
    if (!drawn) {   // one clip per input: building draw data costs more than evaluating
      sum += drawOverFresh(pose);
      drawn = true;
    }

    pose.evaluate(1.0);
    for (Index a = clip.anchors.first; a < clip.anchors.end(); ++a) {
      const Locator l = pose.locator(p.str(p.anchors[a].node));
      sum += l.x + l.y + l.z + l.rotationDegrees + l.scaleX + l.scaleY;
      sum += pose.findNode(p.str(p.anchors[a].node));
    }
    for (Index i = 0; i < pose.nodes().size(); ++i) {
      const Locator l = pose.locatorOf(i);
      sum += l.x + l.y + l.valid + pose.playOfPose(i) + pose.skeletonNodeOf(i);
      for (int ch = 0; ch < kChannelCount; ++ch) sum += pose.channelValue(i, static_cast<Channel>(ch));
    }
    for (Index play = 0; play < clip.plays.count; ++play) sum += pose.playNodeOffset(play) + pose.sheetOfPlay(play);
  }
  std::vector<double> distances;
  for (Index curve = 0; curve < p.curves.size() && curve < kMaxCurves; ++curve) {
    // A catmull path looked up in its sample sums (as a clip's plan evaluates it) must give the
    // walk's bits.
    const bool catmull = p.curves[curve].kind == CurveKind::Catmull && p.curves[curve].points.count > 0 &&
                         p.curves[curve].points.count <= 1000;
    if (catmull) {
      distances.clear();
      eval::appendCatmullDistances(p, curve, distances);
    }
    for (const double frame : {0.0, 1.0, 2.5, 1.0e4}) {
      sum += evaluateCurve(p, curve, frame);
      const Vec3 v = evaluateCurve3(p, curve, frame);
      sum += v.x + v.y + v.z;
      if (catmull) {
        for (const double fraction : {frame / 3, 0.5, 1.0}) {
          const Vec3 walked = eval::evaluateCatmull(p, curve, frame, &fraction);
          const Vec3 looked = eval::evaluateCatmull(p, curve, frame, &fraction, distances.data());
          if (std::memcmp(&walked, &looked, sizeof walked) != 0) __builtin_trap();
        }
      }
    }
  }
  return sum;
}

namespace {

Project reopen(const binary::Image& image, const LoadLimits& limits, const char* what) {
  std::shared_ptr<std::byte> copy = binary::allocateImage(image.size);
  std::memcpy(copy.get(), image.bytes.get(), image.size);
  Result<Project> reopened = binary::openImage(binary::Image{copy, image.size}, what, limits);
  if (!reopened) {
    std::fprintf(stderr, "%s does not verify: %s\n", what, reopened.error().toString().c_str());
    std::abort();
  }
  return std::move(reopened.value());
}

}  // namespace

void checkImageRoundTrip(const Project& project, const LoadLimits& limits, bool sameBytes) {
  const binary::Image image = binary::imageOf(project);
  const Project reopened = reopen(image, limits, "the packed project");
  const Project repacked = binary::packProject(binary::unpackProject(reopened));
  const binary::Image again = binary::imageOf(repacked);
  reopen(again, limits, "the unpacked and packed again project");
  if (sameBytes && (again.size != image.size || std::memcmp(again.bytes.get(), image.bytes.get(), image.size) != 0)) {
    std::fprintf(stderr, "unpack + pack changed the image (%zu -> %zu bytes)\n", image.size, again.size);
    std::abort();
  }
}

bool quotesALessThan(std::string_view text) {
  bool inTag = false;
  char quote = 0;
  for (char c : text) {
    if (quote != 0) {
      if (c == '<') return true;
      if (c == quote) quote = 0;
    } else if (c == '<') {
      inTag = true;
    } else if (c == '>') {
      inTag = false;
    } else if (inTag && (c == '"' || c == '\'')) {
      quote = c;
    }
  }
  return false;
}

}  // namespace hrt::fuzz
