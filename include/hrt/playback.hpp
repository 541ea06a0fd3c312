// playback/: clips played in a game. A ClipInstance plays stage clips of one shared, immutable
// Project at a frame rate, reports what happened during each update (sounds, markers, clip
// started / looped / ended), carries props on anchors, chooses skins and crossfades between clips.
// Each instance holds only its own state; any number of them can share one Project, and
// different instances may be updated from different threads at the same time.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "hrt/export.hpp"
#include "hrt/error.hpp"
#include "hrt/evaluate.hpp"
#include "hrt/project.hpp"
#include "hrt/render.hpp"
#include "hrt/timeline.hpp"

namespace hrt {

using PropId = Index;

struct DrawingHit {
  Index poseIndex = kNoIndex;   // in pose(), or in propPose(prop) when prop != kNoIndex
  Index node = kNoIndex;        // skeleton node (Project::nodes)
  PropId prop = kNoIndex;
};

class HRT_API ClipInstance {
 public:
  // The instance shares ownership of `project`: it stays alive as long as the instance does. A
  // null project is an empty one (no clips: play and the other calls naming a clip say so).
  explicit ClipInstance(std::shared_ptr<const Project> project);
  ~ClipInstance();
  ClipInstance(ClipInstance&&) noexcept;
  ClipInstance& operator=(ClipInstance&&) noexcept;

  const Project& project() const { return *project_; }
  const std::shared_ptr<const Project>& sharedProject() const { return project_; }
  // A clip's name by index (PlaybackEvent::clip), "" for an index out of range.
  std::string_view clipName(Index clip) const { return project_->clipName(clip); }

  // Builds now what playing `clip` with the current looks (resolution, skins, draw settings) needs
  // — the clip's shared ClipData (plan, bone weights, skin plans, cues) and this instance's state
  // for it — so that a later play, queue or crossfade does no more than a frame's work. Optional:
  // everything is otherwise built on first use. Errors: an unknown clip, a props clip.
  Status prepare(std::string_view clip);

  // ---- playing ------------------------------------------------------------------------------
  // Starts a stage clip now (the queue is cleared). Errors: unknown clip, a props clip, bad range.
  Status play(std::string_view clip, const PlayOptions& options = {});
  Status play(Index clip, const PlayOptions& options = {});
  // Plays `clip` once the current one (and everything queued before) ends.
  Status queue(std::string_view clip, const PlayOptions& options = {});
  void clearQueue();
  // Blends from what plays now to `clip` over `seconds`: both clips keep their own time while
  // the fade lasts (see ClipPose::evaluateBlended for the rule). Needs clips of the same skeletons.
  // `seconds` ≤ 0 (or nothing playing yet) is a cut, as play; NaN and ±∞ are errors.
  Status crossfade(std::string_view clip, double seconds, const PlayOptions& options = {});
  // Jumps to `frame` within the current pass's range; fires no events. NaN and ±∞ are ignored.
  void seek(double frame);
  // Multiplies time: clamped to 0 … 1e6; NaN keeps the speed.
  void setSpeed(double speed);
  void setPaused(bool paused);
  bool paused() const { return paused_; }
  // Frame rate of clips whose options and export name none (default 24). Not positive or not
  // finite: ignored.
  void setDefaultFrameRate(double framesPerSecond);

  // Advances time by `seconds` (NaN, ±∞ and negative count as 0), evaluates the frame and returns
  // the events of this step in the order they happened. The span stays valid until the next call
  // of any non-const member.
  std::span<const PlaybackEvent> update(double seconds);

  Index clip() const;          // the clip shown (the crossfade target while fading), or kNoIndex
  double frame() const;        // the frame shown
  double frameRate() const;    // of the current clip
  bool playing() const;        // false before play and once a finite clip has ended
  bool crossfading() const { return fade_.active; }
  const ClipPose& pose() const;   // the current frame; requires clip() != kNoIndex

  // User markers: a Marker event with `id` whenever the playhead reaches `frame` of `clip`.
  // A frame that is not finite or a clip index out of range adds nothing.
  void addMarker(Index clip, double frame, uint32_t id);
  void clearMarkers();

  // ---- looks --------------------------------------------------------------------------------
  // Sprite-sheet resolution of every clip (reference §8: that name where a sheet has it, else
  // that sheet's first; "" is the first of every sheet, the default). Error: a name no sheet of
  // the project has; the resolution in use then stays.
  Status setResolution(std::string_view resolution);
  // Shows skin `skin` in skin group `group` (names from stage.xml), in every clip that has that
  // group, props included. An empty skin name shows every skin again (the reference's way).
  Status setSkin(std::string_view group, std::string_view skin);
  void setDrawSettings(const DrawSettings& settings);

  // Draw data of the current frame, props spliced in under their anchors. Built on first use
  // after an update and kept until the next one.
  const DrawData& drawData();

  // ---- anchors, locators, props, metadata ---------------------------------------------------
  // World position, rotation and scale of the first node so named (reference §9).
  Locator locator(std::string_view node) const;
  std::span<const Anchor> anchors() const;   // of the current clip
  std::span<const Meta> metadata() const;    // of the current clip
  // Value of the current clip's metadata entry `name` (of `node` when given), or "" when absent.
  std::string_view metaValue(std::string_view name, std::string_view node = {}) const;

  // Attaches prop `prop` (a <prop> name) of props clip `propsClip` to the first node named
  // `anchorNode` that has drawings, in play `parentPlay` (any play when empty). The prop is drawn
  // just under its anchor's drawing, transformed by the anchor's matrix, and shows frame 1 until
  // playProp gives it time of its own. It follows the anchor into other clips that have one.
  Result<PropId> attachProp(std::string_view propsClip, std::string_view prop, std::string_view anchorNode,
                            std::string_view parentPlay = {});
  Status playProp(PropId prop, const PlayOptions& options);
  Status detachProp(PropId prop);
  // The prop's evaluated pose (world matrices include the anchor's), or null when it is not
  // attached or its anchor is missing from the current clip.
  const ClipPose* propPose(PropId prop) const;

  // ---- queries (reference §15's CalculateBoundingBox / ConvexHull / Polygons) ---------------
  Bounds bounds();                                          // of the current draw data
  void convexHull(std::vector<Vec2>& out);                  // counter-clockwise
  void outlinePolygons(std::vector<std::vector<Vec2>>& out);   // union of what is drawn
  // The drawing in front at world point (x, y), by its triangles (masks are not considered).
  // False when nothing is drawn there.
  bool drawingAt(double x, double y, DrawingHit& hit);

  // Bytes this instance holds (its poses, timelines and tables; render buffers excluded).
  size_t memoryBytes() const;

 private:
  struct Slot;        // one clip's pose, draw-data builder and cues, made on first use
  struct Prop;
  struct Playing {    // a clip playing on its own timeline
    Slot* slot = nullptr;
    Timeline timeline;
  };
  struct Queued {
    Index clip;
    PlayOptions options;
  };
  struct Fade {
    bool active = false;
    double elapsed = 0, duration = 0;
    Playing from;
  };

  Result<Slot*> slotFor(Index clip);
  Status start(Playing& playing, Index clip, const PlayOptions& options);
  double framesPerSecond(const Clip& clip, const PlayOptions& options) const;
  void configure(Slot& slot) const;
  void evaluate();
  void updateProps(double seconds);
  void resolveAnchor(Prop& prop);
  void placeProp(Prop& prop);
  void rebuildCues(Slot& slot) const;
  void prepareDrawing(Slot& slot);
  void sortEvents();

  std::shared_ptr<const Project> project_;
  std::vector<std::unique_ptr<Slot>> slots_;
  std::vector<std::unique_ptr<Prop>> props_;   // by PropId; null once detached
  std::vector<Prop*> propOrder_;               // attached props by place in the draw list
  Playing current_;
  Fade fade_;
  std::vector<Queued> queue_;
  std::vector<PlaybackEvent> events_;
  struct Marker {
    Index clip;
    double frame;
    uint32_t id;
  };
  std::vector<Marker> markers_;
  std::string resolution_;
  std::vector<std::pair<std::string, std::string>> skins_;   // group name → skin name
  DrawSettings drawSettings_;
  DrawData drawData_;
  bool drawDataReady_ = false;
  bool paused_ = false;
  double defaultFrameRate_ = 24;
};

// The file of a sound (Project::sounds) on disk: the export folder's audio/<name>, or "" when
// the export is an archive or compiled file with no folder beside it (or `sound` is out of range).
// A view into a table the project builds once, on first use (thread-safe): valid as long as the
// project, and free of allocation from the second call on.
HRT_API std::string_view soundFilePath(const Project& project, Index sound);


}  // namespace hrt
