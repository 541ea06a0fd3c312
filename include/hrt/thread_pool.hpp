// A small fixed pool of worker threads for data-parallel loops (a crowd of clip instances): the
// calling thread takes part, work is split into one contiguous chunk per thread, and a loop
// allocates nothing.
#pragma once

#include "hrt/export.hpp"

#include <condition_variable>
#include <cstddef>
#include <mutex>
#include <thread>
#include <type_traits>
#include <vector>

namespace hrt {

class HRT_API ThreadPool {
 public:
  // `threads` ≥ 1 counts the calling thread: ThreadPool(1) starts no thread at all.
  explicit ThreadPool(unsigned threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  unsigned size() const { return static_cast<unsigned>(workers_.size()) + 1; }

  // Calls body(begin, end, thread) for the chunks of [0, count), thread in [0, size()); returns when
  // every chunk is done. Chunk t is [t·count/size, (t+1)·count/size): which thread computes which
  // items is fixed, so results never depend on timing. Not reentrant.
  template <class Body>
  void parallelFor(size_t count, Body&& body) {
    using Fn = std::remove_reference_t<Body>;
    run(count, [](void* ctx, size_t b, size_t e, unsigned t) { (*static_cast<Fn*>(ctx))(b, e, t); },
        const_cast<void*>(static_cast<const void*>(&body)));
  }

 private:
  using Job = void (*)(void*, size_t, size_t, unsigned);
  void run(size_t count, Job job, void* context);
  void workerLoop(unsigned index);
  void chunk(unsigned index);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_, done_;
  Job job_ = nullptr;
  void* context_ = nullptr;
  size_t count_ = 0;
  unsigned long generation_ = 0;
  unsigned pending_ = 0;
  bool stop_ = false;
};

}  // namespace hrt
