#include "hrt/thread_pool.hpp"

namespace hrt {

ThreadPool::ThreadPool(unsigned threads) {
#if defined(__EMSCRIPTEN__) && !defined(__EMSCRIPTEN_PTHREADS__)
  // WebAssembly without threads (the web build, docs/web.md): std::thread cannot start, so the
  // pool is the calling thread alone and parallelFor runs every chunk on it.
  threads = 1;
#endif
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
  const size_t n = size();
  const size_t begin = count_ * index / n, end = count_ * (index + 1) / n;
  if (begin < end) job_(context_, begin, end, index);
}

void ThreadPool::run(size_t count, Job job, void* context) {
  if (workers_.empty()) {
    if (count > 0) job(context, 0, count, 0);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job_ = job;
    context_ = context;
    count_ = count;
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
