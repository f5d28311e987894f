#pragma once
// ThreadPool: a small persistent pool for per-frame work (the localized blend), so that a frame does not pay for
// creating threads. The calling thread works too; run() returns when every task is done.
#include <atomic>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace engine {

class ThreadPool {
public:
  // Starts `thread_count - 1` worker threads (the caller of run() is the last one).
  // @param[in] thread_count  total threads that run tasks, >= 1; 0 means std::thread::hardware_concurrency()
  explicit ThreadPool(int thread_count = 0);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  // Threads that run tasks, including the caller of run().
  int threadCount() const { return static_cast<int>(workers_.size()) + 1; }

  // Calls task(i) once for every i in [0, task_count), spread over the threads, and waits for all of them.
  // Tasks must not throw and must not call run() on the same pool. Not reentrant: one run() at a time.
  // Does not allocate.
  void run(int task_count, const std::function<void(int)>& task);

private:
  void workerLoop();
  void drain();

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable done_;
  const std::function<void(int)>* task_ = nullptr;
  int task_count_ = 0;
  std::atomic<int> next_{0};
  int busy_ = 0;            // workers still inside the current generation
  unsigned generation_ = 0; // bumped by run() to wake the workers
  bool stop_ = false;
};

} // namespace engine
