#include "take_preview.h"

#include <utility>

#include "engine/io/take_io.h"

namespace studio {

void TakePreview::request(const std::filesystem::path& path) {
  collect();
  if (path.empty() || job_.running() || entries_.count(path) != 0) return;
  entries_[path] = Entry{};
  job_.start([path](BackgroundJob<Read>::Context&) {
    Read read;
    read.path = path;
    read.take = std::make_unique<engine::Take>();
    read.status = engine::readTake(path, *read.take);
    if (!read.status) read.take.reset();
    return read;
  });
}

void TakePreview::collect() {
  Read read;
  if (!job_.takeResult(read)) return;
  Entry& entry = entries_[read.path];
  entry.status = std::move(read.status);
  entry.take = std::move(read.take);
  entry.done = true;
}

const engine::Take* TakePreview::get(const std::filesystem::path& path) {
  collect();
  const auto it = entries_.find(path);
  return it != entries_.end() && it->second.done ? it->second.take.get() : nullptr;
}

engine::Status TakePreview::status(const std::filesystem::path& path) {
  collect();
  const auto it = entries_.find(path);
  return it != entries_.end() && it->second.done ? it->second.status : engine::Status::success();
}

void TakePreview::wait() {
  job_.wait();
  collect();
}

void TakePreview::clear() {
  job_.cancel();
  job_.wait();
  entries_.clear();
}

} // namespace studio
