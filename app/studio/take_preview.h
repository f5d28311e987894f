#pragma once
// TakePreview: takes read on a worker thread (a BackgroundJob) for the Basis panel, which shows a pose's frame of a
// take that the timeline does not play (usually the training take) and checks pose frames against the take's length.
// Used from the UI thread only: a finished read is collected into the table by the next call.
#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "background_job.h"
#include "engine/core/status.h"
#include "engine/io/take.h"

namespace studio {

class TakePreview {
public:
  // Starts reading `path` unless it is read, being read or failed already. One read runs at a time: a request
  // while another read runs is ignored (the panel asks again next frame).
  void request(const std::filesystem::path& path);
  // The take, once read; nullptr while reading or after a failure.
  const engine::Take* get(const std::filesystem::path& path);
  // The read's failure, naming the file (ok while reading, when read, or never requested).
  engine::Status status(const std::filesystem::path& path);
  bool loading() const { return job_.running(); }
  // Blocks (on a condition variable) until the running read is done.
  void wait();
  // Forgets every take (another project was opened); a read still running is dropped.
  void clear();

private:
  struct Read {
    std::filesystem::path path;
    engine::Status status;
    std::unique_ptr<engine::Take> take; // null on failure
  };
  struct Entry {
    std::unique_ptr<engine::Take> take; // null until read, or on failure
    engine::Status status;
    bool done = false;
  };
  // Moves a finished read into entries_.
  void collect();

  BackgroundJob<Read> job_;
  std::map<std::filesystem::path, Entry> entries_;
};

} // namespace studio
