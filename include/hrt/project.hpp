// The compiled project: everything an export holds, resolved once, in flat arrays of plain structs
// linked by indices, plus one string table. Immutable after loading and safe to read from many
// threads. Identical whether it came from XML or (later) from a compiled file: every element type
// is trivially copyable so the whole model can be written to disk as it is.
#pragma once

#include "hrt/export.hpp"

#include <atomic>
#include <bit>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace hrt {

using Index = uint32_t;
inline constexpr Index kNoIndex = 0xFFFFFFFFu;

struct StringRef {
  uint32_t offset = 0;
  uint32_t size = 0;
};

// A contiguous run [first, first + count) in one of the Project's arrays.
struct Range {
  Index first = 0;
  uint32_t count = 0;
  Index end() const { return first + count; }
};

// ---- curves (animation.xml timed values) ----------------------------------------------------

enum class CurveKind : uint8_t { Bezier, Linear, Catmull, Pivot };

struct BezierPoint {
  float x, y, lx, ly, rx, ry;
  uint32_t constSeg;   // 1: hold y until the next key
};

struct LinearPoint {
  float x, y;
};

struct PivotPoint {
  float x, y, z, start;
};

// Catmull (Kochanek–Bartels) path point in Harmony field units, with what does not depend on the
// frame precomputed (reference §3.4): tangents and cumulative arc length in the (1, .75, 2) metric.
struct CatmullPoint {
  double x, y, z;
  double lockedInTime;
  double inTangent[3];
  double outTangent[3];
  double distance;     // cumulative arc length up to this point
};

struct Curve {
  StringRef name;      // timed value name
  Range points;        // into the array of its kind
  CurveKind kind;
  uint8_t pad[3] = {};
  float scale[3] = {1, 1, 1};   // catmull scaleX/Y/Z, applied after evaluation
};

// ---- channels (attrlinks) -------------------------------------------------------------------

enum class Channel : uint8_t {
  X, Y, Z, XYZ, Velocity, ScaleX, ScaleY, ScaleXY, RotationZ, Skew, Pivot,   // animated part
  RestOffsetX, RestOffsetY, RestLength, RestRotation,                          // bone rest
  DeformOffsetX, DeformOffsetY, DeformLength, DeformRotation,                  // bone deform
  Opacity,
  Count
};
inline constexpr int kChannelCount = static_cast<int>(Channel::Count);

// The value of a channel a node does not animate: 1 for scales and opacity, else 0.
inline constexpr double channelDefault(Channel c) {
  return c == Channel::ScaleX || c == Channel::ScaleY || c == Channel::ScaleXY || c == Channel::Opacity ? 1.0 : 0.0;
}

// One channel of one node: a constant or a curve (curve == kNoIndex means constant).
struct ChannelRef {
  Index curve = kNoIndex;
  float constant = 0;
};

// The channels of one node, in one animation: bit c of `present` says channel c exists, and the
// present channels' refs are stored in channel order from `firstRef` in Project::channelRefs.
struct ChannelSet {
  Index firstRef = 0;
  uint32_t present = 0;
  uint8_t hasTransform = 0;   // any channel X … Pivot (the animated part applies)
  uint8_t hasDeform = 0;      // any rest/deform channel (the bone part applies)
  uint8_t pad[2] = {};

  bool has(Channel c) const { return (present >> static_cast<int>(c)) & 1u; }
  uint32_t count() const { return static_cast<uint32_t>(std::popcount(present)); }
  // Index in Project::channelRefs of a present channel.
  Index ref(Channel c) const {
    const uint32_t below = present & ((1u << static_cast<int>(c)) - 1u);
    return firstRef + static_cast<Index>(std::popcount(below));
  }
};

// ---- skeletons (skeleton.xml) ---------------------------------------------------------------

enum class NodeKind : uint8_t { Peg, Read, Bone, Cutter, InverseCutter, Matte, Deform, DeformRoot };

// A node of a skeleton tree. Nodes are in build order: depth-first pre-order where a node is
// followed by its effect's matte subtree and then by its children in <link> order. Parents always
// come before children, so world matrices are one forward pass.
struct SkeletonNode {
  StringRef name;
  Index parent = kNoIndex;       // transform parent; kNoIndex = the implicit identity root.
                                 // A matte subtree's root has the effect node's parent.
  Index matte = kNoIndex;        // cutter / inverseCutter / deform: its matte (or deformRoot) node
  Index effectOwner = kNoIndex;  // nodes inside a matte subtree: the effect node it belongs to
  Index subtreeEnd = 0;          // one past the last node built beneath this one
  uint32_t depth = 0;
  NodeKind kind = NodeKind::Peg;
  uint8_t inMatte = 0;           // inside a matte or deformRoot subtree (never drawn itself)
  uint8_t declared = 1;          // 0: created by a <link> naming an undeclared id
  uint8_t pad = 0;
};

struct Skeleton {
  StringRef name;
  Range nodes;
};

// ---- drawings (drawingAnimation.xml) --------------------------------------------------------

// One exposure: sprite `spriteKey` (see SheetGroup) is shown for frame in [frame, frame+repeat).
struct Exposure {
  float frame;
  float repeat;
  Index spriteKey;
  int32_t skinId;            // -1 when the export has no skins
  float weightFrame;         // first frame this node draws this sprite (bone weights, §10)
};

// ---- sprite sheets (spriteSheets.xml or packed loose sprites) -------------------------------

// A 2×3 affine matrix for column vectors: (x, y) ↦ (a·x + c·y + tx, b·x + d·y + ty).
struct Affine {
  double a = 1, b = 0, c = 0, d = 1, tx = 0, ty = 0;
};

struct Sprite {
  StringRef name;
  int32_t x, y, w, h;        // rect in the sheet image, pixels from its top-left
  double offsetX, offsetY, scaleX, scaleY, angleDegrees;
  Affine local;              // SpriteLocal = R(−angle°) · S(scaleX, scaleY) · T(offsetX, offsetY)
  StringRef sourceImage;     // packed loose sprites: the PNG it is copied from
  int32_t sourceX, sourceY;
};

struct Sheet {               // one resolution of a named sprite sheet
  StringRef resolution;
  StringRef filename;        // relative to the export root; empty for packed sheets
  int32_t width = 0, height = 0;
  uint32_t packed = 0;
  Range spriteOfKey;         // into Project::spriteSlots: sprite index (or kNoIndex) per key
  Range image;               // embedded PNG bytes in Project::imageBytes (count 0: not embedded)
};

// All resolutions of one sheet name. Sprite names used anywhere with this sheet get a key;
// each resolution maps keys to its own sprites.
struct SheetGroup {
  StringRef name;
  Range sheets;              // file order; the first one is the fallback resolution
  uint32_t keyCount = 0;
};

// ---- stage.xml ------------------------------------------------------------------------------

// A skeleton bound to one animation and one drawing animation: what a <play> evaluates.
struct Binding {
  Index skeleton = kNoIndex;
  Index animation = kNoIndex;          // kNoIndex: no animation (all channels default)
  Index drawingAnimation = kNoIndex;
  Index sheetGroup = kNoIndex;         // kNoIndex: no sheet (nothing is drawn)
  Index channelSetOfNode = 0;          // into Project::nodeChannelSets, one per skeleton node
  Index drawingOfNode = 0;             // into Project::nodeDrawings, one per skeleton node
};

struct Play {
  StringRef name;
  Index binding;
  Index groupOfNode = 0;     // into Project::nodeGroups, one per skeleton node (skins, §9)
  float framerate = 0;       // play@framerate, 0 when absent
  float markerLength = 0;
};

struct Sound {
  StringRef name;            // file name
  StringRef path;            // "audio/<name>"
  float time;
};

struct Anchor {
  StringRef node;
  StringRef play;
};

struct Meta {
  StringRef name, value, node, play;
};

struct Skin {
  int32_t id;
  StringRef name;
};

struct Group {
  int32_t id;
  StringRef name;
};

enum class ClipKind : uint8_t { Stage, Props };

struct Clip {
  StringRef name;
  ClipKind kind = ClipKind::Stage;
  uint8_t pad[3] = {};
  Range plays, sounds, anchors, metas, skins, groups;
  float length = 0;          // max over exposures of frame + repeat − 1 (reference §1)
  float framerate = 0;       // of the first play that has one; 0 when none does
  float unitWidth = 0, unitHeight = 0, resolutionWidth = 0, resolutionHeight = 0;
};

struct Animation {
  StringRef name;
  Range curves;              // timed values in file order
};

struct DrawingAnimation {
  StringRef name;
  Index sheetGroup = kNoIndex;
};

// A read-only view of `count` elements that live in the Project's storage.
template <class T>
class Array {
 public:
  Array() = default;
  Array(const T* data, size_t count) : data_(data), size_(count) {}
  const T& operator[](size_t i) const { return data_[i]; }
  const T* data() const { return data_; }
  size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  const T* begin() const { return data_; }
  const T* end() const { return data_ + size_; }
  std::span<const T> span() const { return {data_, size_}; }

 private:
  const T* data_ = nullptr;
  size_t size_ = 0;
};

// Every array of the model, once: the Project's members, the builder's vectors, the sections of
// the compiled file and its verifier all come from this list. X(type, name, sectionId).
#define HRT_PROJECT_ARRAYS(X)                 \
  X(Clip, clips, 1)                           \
  X(Play, plays, 2)                           \
  X(Sound, sounds, 3)                         \
  X(Anchor, anchors, 4)                       \
  X(Meta, metas, 5)                           \
  X(Skin, skins, 6)                           \
  X(Group, groups, 7)                         \
  X(Skeleton, skeletons, 8)                   \
  X(SkeletonNode, nodes, 9)                   \
  X(Animation, animations, 10)                \
  X(Curve, curves, 11)                        \
  X(BezierPoint, bezierPoints, 12)            \
  X(LinearPoint, linearPoints, 13)            \
  X(PivotPoint, pivotPoints, 14)              \
  X(CatmullPoint, catmullPoints, 15)          \
  X(Binding, bindings, 16)                    \
  X(ChannelSet, channelSets, 17)              \
  X(ChannelRef, channelRefs, 28)              \
  X(Index, nodeChannelSets, 18)               \
  X(Range, nodeDrawings, 19)                  \
  X(Index, nodeGroups, 20)                    \
  X(Exposure, exposures, 21)                  \
  X(DrawingAnimation, drawingAnimations, 22)  \
  X(SheetGroup, sheetGroups, 23)              \
  X(Sheet, sheets, 24)                        \
  X(Sprite, sprites, 25)                      \
  X(Index, spriteSlots, 26)                   \
  X(uint8_t, imageBytes, 27)                  \
  X(Index, spriteTextures, 29)

class ClipDataCache;   // src/model/clip_data_cache.hpp

// Where a Project keeps the data its clips' instances share (ClipData: plans, bone weights, skin
// plans, cues), made on first use; safe to use from many threads. A copy of a Project starts with
// an empty cache of its own (its arrays may be changed afterwards), a move takes the cache along.
class HRT_API ClipDataCacheSlot {
 public:
  ClipDataCacheSlot() = default;
  ClipDataCacheSlot(const ClipDataCacheSlot&) noexcept {}
  ClipDataCacheSlot(ClipDataCacheSlot&& other) noexcept;
  ClipDataCacheSlot& operator=(const ClipDataCacheSlot& other);
  ClipDataCacheSlot& operator=(ClipDataCacheSlot&& other) noexcept;
  ~ClipDataCacheSlot();
  ClipDataCache& get() const;

 private:
  mutable std::atomic<ClipDataCache*> cache_{nullptr};
};

// The compiled project. Its arrays are views into one immutable buffer (`storage`), laid out as
// the compiled .hrt file is, whether the project was compiled from XML or opened from a file.
// Copies share the buffer.
struct HRT_API Project {
  std::string_view strings;   // string table; StringRef points into it
#define HRT_DECLARE_ARRAY(T, name, id) Array<T> name;
  HRT_PROJECT_ARRAYS(HRT_DECLARE_ARRAY)
#undef HRT_DECLARE_ARRAY
  std::string_view textureRoot;   // compiled files: the export's location relative to the file
  std::shared_ptr<const void> storage;   // owns what the arrays and strings point into
  std::string origin;   // folder or .tbg the textures are read from; empty when all are embedded
  ClipDataCacheSlot clipData;   // shared per-clip data, built on first use (not part of the model)

  std::string_view str(StringRef s) const { return strings.substr(s.offset, s.size); }
  Index findClip(std::string_view name) const;   // kNoIndex when absent
  // Names by index, "" for an index out of range: a clip's (PlaybackEvent::clip), a sheet's (the
  // sheet group it is a resolution of; a texture page has the name of the sheet it was split from).
  std::string_view clipName(Index clip) const;
  std::string_view sheetName(Index sheet) const;
  // The sheet whose image holds `sprite`'s pixels: `sheet` itself, or one of its pages when the
  // sheet was split for a largest texture side (LoadOptions::maxTextureSide). Draw data names it
  // as each batch's texture.
  Index textureOf(Index sheet, Index sprite) const {
    return sprite < spriteTextures.size() && spriteTextures[sprite] != kNoIndex ? spriteTextures[sprite] : sheet;
  }
  // Every texture the sprites of `sheet` are drawn from: the sheet, then its pages if it has any.
  std::vector<Index> texturesOf(Index sheet) const;
  // The sheet of `group` with this resolution name, else the first (reference §8).
  Index chooseSheet(Index sheetGroup, std::string_view resolution) const;
  // True when some sheet has this resolution name; the empty name (the first of each sheet)
  // always counts as known.
  bool hasResolution(std::string_view resolution) const;
};

// The layouts are part of the compiled file format: any change needs a new major version.
static_assert(sizeof(StringRef) == 8 && sizeof(ChannelRef) == 8 && sizeof(Range) == 8 && sizeof(BezierPoint) == 28 &&
              sizeof(LinearPoint) == 8 && sizeof(PivotPoint) == 16 && sizeof(CatmullPoint) == 88 &&
              sizeof(Curve) == 32 && sizeof(ChannelSet) == 12 && sizeof(SkeletonNode) == 32 &&
              sizeof(Skeleton) == 16 && sizeof(Exposure) == 20 && sizeof(Sprite) == 128 &&
              sizeof(Sheet) == 44 && sizeof(SheetGroup) == 20 && sizeof(Binding) == 24 &&
              sizeof(Play) == 24 && sizeof(Sound) == 20 && sizeof(Anchor) == 16 && sizeof(Meta) == 32 &&
              sizeof(Skin) == 12 && sizeof(Group) == 12 && sizeof(Clip) == 84 && sizeof(Animation) == 16 &&
              sizeof(DrawingAnimation) == 12,
              "compiled-file layout changed");
static_assert(std::is_trivially_copyable_v<ChannelSet> && std::is_trivially_copyable_v<Sprite> &&
              std::is_trivially_copyable_v<SkeletonNode> && std::is_trivially_copyable_v<Curve>);

}  // namespace hrt
