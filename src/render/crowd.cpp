#include "hrt/crowd.hpp"

#include <algorithm>

namespace hrt {

Crowd::Crowd(const ClipPose& prototype, const DrawSettings& settings, size_t count, unsigned maxThreads)
    : poses_(count, prototype), data_(count) {
  builders_.push_back(std::make_unique<DrawDataBuilder>(prototype, settings));
  // Every builder computes the same weights; copying the first saves recomputing them.
  for (unsigned t = 1; t < std::max(1u, maxThreads); ++t) builders_.push_back(std::make_unique<DrawDataBuilder>(*builders_[0]));
}

void Crowd::update(ThreadPool& pool, std::span<const double> frames) {
  const size_t n = std::min(frames.size(), poses_.size());
  auto work = [&](size_t begin, size_t end, unsigned thread) {
    DrawDataBuilder& builder = *builders_[thread];
    for (size_t i = begin; i < end; ++i) {
      poses_[i].evaluate(frames[i]);
      builder.build(poses_[i], data_[i]);
    }
  };
  if (pool.size() > builders_.size()) {
    work(0, n, 0);   // a pool larger than promised: no builder per thread, so one thread does it all
    return;
  }
  pool.parallelFor(n, work);
}

}  // namespace hrt
