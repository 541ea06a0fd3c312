#include "hrt/thread_pool.hpp"

#include <algorithm>

namespace hrt {

ThreadPool::ThreadPool(unsigned threads) {
  for (unsigned i = 1; i < threads; ++i) workers_.emplace_back([this, i] { workerLoop(i); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  start_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void ThreadPool::chunk(unsigned index) {
  if (grain_ > 0) {
    for (;;) {
      const size_t begin = next_.fetch_add(grain_, std::memory_order_relaxed);
      if (begin >= count_) return;
      job_(context_, begin, std::min(count_, begin + grain_), index);
    }
  }
  const size_t n = size();
  const size_t begin = count_ * index / n, end = count_ * (index + 1) / n;
  if (begin < end) job_(context_, begin, end, index);
}

void ThreadPool::run(size_t count, size_t grain, Job job, void* context) {
  if (workers_.empty()) {
    const size_t step = grain > 0 ? grain : count;
    for (size_t begin = 0; begin < count; begin += step) job(context, begin, std::min(count, begin + step), 0);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job_ = job;
    context_ = context;
    count_ = count;
    grain_ = grain;
    next_.store(0, std::memory_order_relaxed);   // published to the workers by the mutex
    pending_ = static_cast<unsigned>(workers_.size());
    ++generation_;
  }
  start_.notify_all();
  chunk(0);
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [this] { return pending_ == 0; });
}

void ThreadPool::workerLoop(unsigned index) {
  unsigned long seen = 0;
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      start_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
    }
    chunk(index);   // job_, context_ and count_ stay put until every chunk has reported back
    bool last;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      last = --pending_ == 0;
    }
    if (last) done_.notify_one();
  }
}

}  // namespace hrt
