#include "hrt/crowd.hpp"

#include <algorithm>
#include <atomic>

namespace hrt {

Crowd::Crowd(const ClipPose& prototype, const DrawSettings& settings, size_t count, unsigned maxThreads)
    : poses_(count, prototype), data_(count) {
  builders_.push_back(std::make_unique<DrawDataBuilder>(prototype, settings));
  // Builders share the clip's ClipData (weights, skin plans); each has scratch space of its own.
  for (unsigned t = 1; t < std::max(1u, maxThreads); ++t) builders_.push_back(std::make_unique<DrawDataBuilder>(*builders_[0]));
}

void Crowd::update(ThreadPool& pool, std::span<const double> frames) {
  const size_t n = std::min(frames.size(), poses_.size());
  const size_t workers = std::min<size_t>(pool.size(), builders_.size());
  // Threads take instances in small chunks as they come free, so a thread the system slows down
  // takes fewer rather than holding the others up at the end. Any builder can build any instance:
  // a builder's scratch is sized for the clip's largest draw from the start. What an instance gets
  // does not depend on which thread built it.
  const size_t chunk = std::clamp<size_t>(n / (workers * 32), 1, 32);
  std::atomic<size_t> next{0};
  pool.parallelFor(workers, [&](size_t first, size_t last, unsigned) {
    for (size_t w = first; w < last; ++w) {
      DrawDataBuilder& builder = *builders_[w];
      for (size_t begin; (begin = next.fetch_add(chunk, std::memory_order_relaxed)) < n;) {
        for (size_t i = begin; i < std::min(n, begin + chunk); ++i) {
          poses_[i].evaluate(frames[i]);
          builder.build(poses_[i], data_[i]);
        }
      }
    }
  });
}

}  // namespace hrt
