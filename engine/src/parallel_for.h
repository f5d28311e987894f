#pragma once
// Private: split [0, count) into contiguous ranges and run them on short-lived threads (for set-up work of a few
// milliseconds, where thread start-up does not matter; per-frame work uses ThreadPool instead).
#include <algorithm>
#include <thread>
#include <vector>

namespace engine::detail {

// Calls body(begin, end, worker) on up to hardware_concurrency() threads; the ranges cover [0, count) exactly once.
// `worker` is in [0, workerCount(count)).
inline int workerCount(int count) {
  const int hardware = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return std::max(1, std::min(hardware, count));
}

template <class Body>
void parallelFor(int count, const Body& body) {
  const int workers = workerCount(count);
  if (count <= 0) return;
  if (workers == 1) {
    body(0, count, 0);
    return;
  }
  std::vector<std::thread> threads;
  threads.reserve(static_cast<size_t>(workers - 1));
  for (int w = 1; w < workers; ++w)
    threads.emplace_back([&, w] { body(count * w / workers, count * (w + 1) / workers, w); });
  body(0, count / workers, 0);
  for (std::thread& thread : threads)
    thread.join();
}

} // namespace engine::detail
