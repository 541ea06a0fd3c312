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
  // Chunks taken in turn: on a machine shared with other work one thread is often held back, and
  // with one fixed half each the other would wait for it. Every builder holds the same weights
  // (copies of the first) and keeps nothing between instances, so which thread builds an
  // instance does not change its draw data. About 16 chunks per thread keep the shared counter cold.
  const size_t grain = std::max<size_t>(4, n / (16 * size_t{pool.size()}));
  pool.parallelForDynamic(n, grain, work);
}

}  // namespace hrt
