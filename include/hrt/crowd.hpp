// Many instances of one clip, each at its own frame, evaluated and turned into draw data in
// parallel: the clip's ClipData (plan, bone weights, skin plans) is shared by every instance and
// builder, every instance owns its pose and its draw data, and each thread has its own
// DrawDataBuilder scratch.
#pragma once

#include <memory>
#include <span>
#include <vector>

#include "hrt/export.hpp"
#include "hrt/evaluate.hpp"
#include "hrt/render.hpp"
#include "hrt/thread_pool.hpp"

namespace hrt {

class HRT_API Crowd {
 public:
  // `count` copies of `prototype` (configured: resolution, skins), for pools of up to `maxThreads`.
  Crowd(const ClipPose& prototype, const DrawSettings& settings, size_t count, unsigned maxThreads);

  size_t size() const { return poses_.size(); }
  // Evaluates instance i at frames[i] and builds its draw data on `pool`'s threads, which take
  // instances in small chunks as they come free (the results do not depend on which one does).
  // A pool larger than maxThreads works on maxThreads of its threads. Allocates nothing once
  // every instance's draw data has grown.
  void update(ThreadPool& pool, std::span<const double> frames);

  const ClipPose& pose(size_t i) const { return poses_[i]; }
  const DrawData& drawData(size_t i) const { return data_[i]; }

 private:
  std::vector<ClipPose> poses_;
  std::vector<DrawData> data_;
  std::vector<std::unique_ptr<DrawDataBuilder>> builders_;   // one per thread
};

}  // namespace hrt
