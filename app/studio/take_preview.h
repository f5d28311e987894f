#pragma once
// TakePreview: takes read on a worker thread for the Basis panel, which shows a pose's frame of a take that the
// timeline does not play (usually the training take) and checks pose frames against the take's length.
#include <atomic>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <thread>

#include "engine/core/status.h"
#include "engine/io/take.h"

namespace studio {

class TakePreview {
public:
  TakePreview() = default;
  ~TakePreview() { wait(); }
  TakePreview(const TakePreview&) = delete;
  TakePreview& operator=(const TakePreview&) = delete;

  // Starts reading `path` unless it is read, being read or failed already. One read runs at a time: a request
  // while another read runs is ignored (the panel asks again next frame).
  void request(const std::filesystem::path& path);
  // The take, once read; nullptr while reading or after a failure.
  const engine::Take* get(const std::filesystem::path& path);
  // The read's failure ("" while reading, when read, or never requested).
  std::string error(const std::filesystem::path& path);
  bool loading() const { return running_.load(); }
  // Waits for the running read.
  void wait();
  // Forgets every take (another project was opened).
  void clear();

private:
  struct Entry {
    std::unique_ptr<engine::Take> take; // null until read, or on failure
    engine::Status status;
    bool done = false;
  };
  std::thread worker_;
  std::atomic<bool> running_{false};
  std::mutex mutex_;
  std::map<std::filesystem::path, Entry> entries_;
};

} // namespace studio
