// A Project's ClipData: what instances of a clip share because it depends only on the clip and a
// few settings (resolution, skins, mesh step), never on the frame or the instance — the evaluation
// plan (eval/), the bone weights (eval/), the skin plans (render/) and the sound cues (playback/).
// Each layer stores its own part here, built the first time an instance needs it (or ahead of time,
// ClipInstance::prepare) and shared from then on, as spine-cpp shares SkeletonData.
//
// Thread-safety: any number of threads may ask for parts at the same time. The table is guarded by
// a mutex held only to find or add an entry; each entry is built once (std::call_once) outside it,
// so a thread building one clip's plan never waits for another clip's, and callers asking for the
// entry being built wait for that one build. Parts are immutable once built and handed out as
// shared_ptr: they outlive the cache (and the Project) for as long as an instance holds them.
// A lookup of a part that exists allocates nothing.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <map>
#include <memory>
#include <mutex>
#include <span>
#include <utility>
#include <vector>

#include "hrt/project.hpp"

namespace hrt {

enum class ClipPart : uint8_t {
  Plan,         // eval::ClipPlan, per clip
  Weights,      // eval::WeightTable, per clip, sheets, skins and step
  DrawPlans,    // render::DrawPlans (skin plans, buffer bounds), likewise
  SoundCues,    // std::vector<Cue>, per clip
  SoundPaths,   // playback's table of sound file paths, per project (clip 0)
};

class ClipDataCache {
 public:
  using Key = std::initializer_list<std::span<const uint32_t>>;

  // The part of `clip` for the settings `key` (concatenated spans), made by `build()` — a
  // shared_ptr<const T> — the first time it is asked for.
  template <class T, class Build>
  std::shared_ptr<const T> get(ClipPart part, Index clip, Key key, Build&& build) {
    Entry& e = entry(part, clip, key);
    std::call_once(e.once, [&] { e.value = std::shared_ptr<const void>(build()); });
    return std::static_pointer_cast<const T>(e.value);
  }

  // Entries held (for tests and memory reports).
  size_t size() const;

 private:
  struct Entry {
    std::vector<uint32_t> key;
    std::once_flag once;
    std::shared_ptr<const void> value;
  };
  Entry& entry(ClipPart part, Index clip, Key key);

  mutable std::mutex mutex_;
  std::map<std::pair<ClipPart, Index>, std::vector<std::unique_ptr<Entry>>> entries_;
};

}  // namespace hrt
