#include "engine/core/thread_pool.h"

#include <algorithm>
#include <cassert>

namespace engine {

ThreadPool::ThreadPool(int thread_count) {
  assert(thread_count >= 0 && "thread count must be >= 0");
  if (thread_count == 0) thread_count = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  workers_.reserve(static_cast<size_t>(thread_count - 1));
  for (int t = 1; t < thread_count; ++t)
    workers_.emplace_back([this] { workerLoop(); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread& worker : workers_)
    worker.join();
}

void ThreadPool::drain() {
  // Tasks are handed out one index at a time, so uneven tasks balance themselves.
  for (int i = next_.fetch_add(1, std::memory_order_relaxed); i < task_count_;
       i = next_.fetch_add(1, std::memory_order_relaxed))
    (*task_)(i);
}

void ThreadPool::workerLoop() {
  unsigned seen = 0;
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
    }
    drain();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      --busy_;
    }
    done_.notify_one();
  }
}

void ThreadPool::run(int task_count, const std::function<void(int)>& task) {
  if (task_count <= 0) return;
  if (workers_.empty() || task_count == 1) {
    for (int i = 0; i < task_count; ++i)
      task(i);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    task_ = &task;
    task_count_ = task_count;
    next_.store(0, std::memory_order_relaxed);
    busy_ = static_cast<int>(workers_.size());
    ++generation_;
  }
  wake_.notify_all();
  drain();
  // Wait until every worker has left drain(): only then may task_ and task_count_ change again.
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [&] { return busy_ == 0; });
  task_ = nullptr;
}

} // namespace engine
