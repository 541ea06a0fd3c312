// Plain descriptions of the five export files, as read (xml/ layer output). No names are resolved
// here and no semantics beyond the XML are applied: compile/ does that. Every element keeps the
// 1-based line it came from so later errors can point at it. Attribute defaults are the SDK's
// (reference-behaviour.md §2, §7, §8): a missing numeric attribute takes the default given here.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace hrt::xml {

// ---- stage.xml ------------------------------------------------------------------------------

struct PlayDoc {            // <play> in a <stage>, or <prop> in a <props>
  std::string name;         // may be empty
  std::string skeleton, animation, drawingAnimation;
  std::optional<double> framerate;      // play@framerate (version 1+)
  std::optional<double> markerLength;   // play@markerLength
  uint32_t line = 0;
};

struct SoundDoc {
  std::string name;         // file name in audio/
  double time = 1;          // frame; default 1
  uint32_t line = 0;
};

struct AnchorDoc {
  std::string node, play;
  uint32_t line = 0;
};

struct MetaDoc {
  std::string name, value, node, play;   // node/play empty for clip-level metadata
  uint32_t line = 0;
};

struct SkinDoc {
  int32_t id = 0;
  std::string name;
  uint32_t line = 0;
};

struct GroupDoc {
  int32_t id = 0;
  std::string name;
  uint32_t line = 0;
};

struct StageNodeDoc {       // stage-level <node groupId skinId="0,1" name drwId>
  std::string name;
  int32_t groupId = 0;
  std::vector<int32_t> skinIds;
  int32_t drwId = -1;
  uint32_t line = 0;
};

enum class ClipKind : uint8_t { Stage, Props };

struct ClipDoc {            // a <stage> or a <props>
  ClipKind kind = ClipKind::Stage;
  std::string name;
  std::vector<PlayDoc> plays;   // <play> (stage) or <prop> (props)
  std::vector<SoundDoc> sounds;
  std::vector<AnchorDoc> anchors;
  std::vector<MetaDoc> metas;
  std::vector<SkinDoc> skins;
  std::vector<GroupDoc> groups;
  std::vector<StageNodeDoc> nodes;
  std::optional<double> unitWidth, unitHeight, resolutionWidth, resolutionHeight;
  uint32_t line = 0;
};

struct StageFile {
  std::string file;         // path as given to the reader, used in messages
  int32_t version = 0;      // root @version, 0 when absent
  std::vector<ClipDoc> clips;   // in file order, stages and props interleaved as written
};

// ---- skeleton.xml ---------------------------------------------------------------------------

struct SkeletonNodeDoc {
  std::string tag;          // element name as written: peg, read, bone, cutter, kinematic, ...
  std::optional<std::string> id;
  std::string name;
  std::optional<bool> visible;   // read@visible (version 1+)
  uint32_t line = 0;
};

struct LinkDoc {
  std::string in, out;
  std::optional<int32_t> port;
  uint32_t line = 0;
};

struct SkeletonDoc {
  std::string name;
  std::vector<SkeletonNodeDoc> nodes;
  std::vector<LinkDoc> links;
  uint32_t line = 0;
};

struct SkeletonFile {
  std::string file;
  int32_t version = 0;
  std::optional<std::string> tgsPath;   // skeletons@tgspath
  std::vector<SkeletonDoc> skeletons;
};

// ---- animation.xml --------------------------------------------------------------------------

struct AttrLinkDoc {
  std::string node, attr;
  std::optional<std::string> timedValue;
  std::optional<double> value;   // constant value=
  uint32_t line = 0;
};

enum class CurveKind : uint8_t { Bezier, Linear, Catmull, Pivot };

struct CurvePointDoc {      // union of the four point kinds; unused fields keep their defaults
  double x = 0, y = 0, z = 0;
  double lx = 0, ly = 0, rx = 0, ry = 0;   // bezier handles
  bool constSeg = false;                   // bezier: true only for the exact string "true"
  double tension = 0, continuity = 0, bias = 0;   // catmull
  double lockedInTime = -1;                // catmull; default -1
  double start = -1;                       // pivot; default -1
  uint32_t line = 0;
};

struct TimedValueDoc {
  CurveKind kind = CurveKind::Bezier;
  std::string name;
  double scaleX = 1, scaleY = 1, scaleZ = 1;   // catmull only
  std::vector<CurvePointDoc> points;           // file order, never sorted
  uint32_t line = 0;
};

// <attrlinks> and <timedvalues> blocks in file order: the SDK binds a timed link only when its
// <timedvalues> comes after the <attrlinks> that named it, and each <attrlinks> starts afresh.
struct AnimationSection {
  enum class Kind : uint8_t { AttrLinks, TimedValues } kind = Kind::AttrLinks;
  std::vector<AttrLinkDoc> attrLinks;
  std::vector<TimedValueDoc> timedValues;
  uint32_t line = 0;
};

struct AnimationDoc {
  std::string name;
  std::vector<AnimationSection> sections;
  uint32_t line = 0;
};

struct AnimationFile {
  std::string file;
  int32_t version = 0;
  std::vector<AnimationDoc> animations;
};

// ---- drawingAnimation.xml -------------------------------------------------------------------

struct DrwDoc {
  std::string name;         // sprite name
  double frame = 1;
  double repeat = 1;
  std::optional<int32_t> skinId;
  uint32_t line = 0;
};

struct DrawingDoc {
  std::string node, name;
  std::optional<int32_t> drwId;
  std::vector<DrwDoc> drws;
  uint32_t line = 0;
};

struct DrawingAnimationDoc {
  std::string name;
  std::optional<std::string> spriteSheet;   // required by the SDK; absent = animation ignored
  std::vector<DrawingDoc> drawings;
  uint32_t line = 0;
};

struct DrawingAnimationFile {
  std::string file;
  int32_t version = 0;
  std::vector<DrawingAnimationDoc> drawingAnimations;
};

// ---- spriteSheets.xml (or the loose sprites/ layout, packed) --------------------------------

struct SpriteDoc {
  std::string name;
  int32_t x = 0, y = 0, w = 0, h = 0;   // rect in the sheet, pixels from the top-left
  bool rectValid = false;                // rect was exactly four integers (else the SDK drops it)
  double offsetX = 0, offsetY = 0, scaleX = 1, scaleY = 1, angleDegrees = 0;
  // Loose-sprite layout only: the PNG this sprite is copied from when the sheet is assembled,
  // and the top-left of the copied w×h region inside that PNG.
  std::string sourceImage;
  int32_t sourceX = 0, sourceY = 0;
  uint32_t line = 0;
  std::string file;         // file the sprite came from (spriteSheets.xml or a .png.sprite)
};

struct SpriteSheetDoc {
  std::string name, resolution;
  std::string filename;     // sheet PNG relative to the export root; empty for packed sheets
  std::optional<int32_t> width, height;   // spritesheet@width/height, or the packed size
  bool packed = false;      // assembled from loose sprites at load
  std::vector<SpriteDoc> sprites;
  uint32_t line = 0;
};

struct SpriteSheetFile {
  std::string file;
  std::vector<SpriteSheetDoc> sheets;   // file order (the first of a name is the fallback)
};

}  // namespace hrt::xml
