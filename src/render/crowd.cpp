#include "hrt/crowd.hpp"

#include <algorithm>

namespace hrt {

Crowd::Crowd(const ClipPose& prototype, const DrawSettings& settings, size_t count, unsigned maxThreads)
    : poses_(count, prototype), data_(count) {
  builders_.push_back(std::make_unique<DrawDataBuilder>(prototype, settings));
  // Builders share the clip's ClipData (weights, skin plans); each has scratch space of its own.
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
    // A pool larger than promised: as many slices as there are builders, spread over the pool's
    // threads (each slice, and so each builder, on one thread), rather than one thread for all.
    const size_t slices = builders_.size();
    pool.parallelFor(slices, [&](size_t first, size_t last, unsigned) {
      for (size_t k = first; k < last; ++k) work(k * n / slices, (k + 1) * n / slices, static_cast<unsigned>(k));
    });
    return;
  }
  pool.parallelFor(n, work);
}

}  // namespace hrt
