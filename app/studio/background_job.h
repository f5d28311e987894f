#pragma once
// BackgroundJob<Result, State>: the studio's one worker type. start() runs a function on a worker thread so the UI
// never waits for it; the UI polls running() and progress(), takes the result once with takeResult(), and may cancel()
// (the function sees Context::cancelled() and its result is dropped) or wait() on a condition variable (no sleeps).
// When the function returns, the worker wakes the UI loop, which may be sleeping in glfwWaitEvents (ui_wake.h).
// `State` is what the worker keeps from one run to the next (a job's caches): only the running function touches it,
// through Context::state(), and start() waits for the previous run before the next one sees it.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>

#include "ui_wake.h"

namespace studio {

// The State of a job that keeps nothing between runs.
struct NoJobState {};

template <class Result, class State = NoJobState>
class BackgroundJob {
public:
  // What the running function sees of its job.
  class Context {
  public:
    void setProgress(double fraction) { job_.progress_ = fraction; }
    bool cancelled() const { return job_.cancel_.load(); }
    // The worker's state, kept between runs (no other thread touches it while the function runs).
    State& state() { return job_.state_; }

  private:
    friend class BackgroundJob;
    explicit Context(BackgroundJob& job) : job_(job) {}
    BackgroundJob& job_;
  };
  using Work = std::function<Result(Context&)>;

  BackgroundJob() = default;
  ~BackgroundJob() { wait(); }
  BackgroundJob(const BackgroundJob&) = delete;
  BackgroundJob& operator=(const BackgroundJob&) = delete;

  // Runs `work` on a worker thread, progress starting at `initial_progress`.
  // @return false (nothing started) while a run is still going
  bool start(Work work, double initial_progress = 0.0) {
    if (running_) return false;
    if (worker_.joinable()) worker_.join(); // the last run is over: its state is ours until the next one starts
    cancel_ = false;
    progress_ = initial_progress;
    running_ = true;
    worker_ = std::thread([this, work = std::move(work)] {
      Context context(*this);
      Result result = work(context);
      progress_ = 1.0;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (!cancel_) result_ = std::move(result);
        running_ = false;
      }
      done_.notify_all();
      wakeUi();
    });
    return true;
  }
  // Cancels a running function, waits for it, then starts `work` (always starts).
  void restart(Work work, double initial_progress = 0.0) {
    cancel();
    wait();
    start(std::move(work), initial_progress);
  }

  bool running() const { return running_.load(); }
  double progress() const { return progress_.load(); }
  // Asks the running function to stop; whatever it returns is dropped, and so is a finished result not taken yet.
  void cancel() {
    std::lock_guard<std::mutex> lock(mutex_);
    cancel_ = true;
    result_.reset();
  }
  // Blocks until no run is going or `seconds` passed. @return true if none runs
  bool wait(double seconds = 1e9) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      done_.wait_for(lock, std::chrono::duration<double>(seconds), [this] { return !running_.load(); });
    }
    if (!running_ && worker_.joinable()) worker_.join();
    return !running_;
  }
  // Moves the finished result out, once. @return false if none is ready
  bool takeResult(Result& out) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!result_) return false;
    out = std::move(*result_);
    result_.reset();
    return true;
  }

private:
  std::thread worker_;
  std::atomic<bool> running_{false};
  std::atomic<bool> cancel_{false};
  std::atomic<double> progress_{0.0};
  std::mutex mutex_;
  std::condition_variable done_;
  std::optional<Result> result_;
  State state_; // the worker's (see Context::state)
};

} // namespace studio
