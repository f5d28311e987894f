#include "take_line_reader.h"

#include <cstring>

#include "engine/io/input_file.h"

namespace engine::detail {

bool TakeLineReader::open(const std::filesystem::path& path) {
  // stat first: a folder gets a clear message, and a FIFO named .trc/.csv is never opened (it would block)
  const InputFile input = inputFile(path);
  if (!input.error.empty()) {
    error_ = "cannot read: " + input.error;
    return false;
  }
  file_size_ = input.size;
  in_.open(path, std::ios::binary);
  if (!in_) {
    error_ = "cannot open for reading: " + systemReason();
    return false;
  }
  return true;
}

// Moves the unread tail to the front and appends more of the file, doubling the buffer for very long lines.
bool TakeLineReader::fill() {
  if (at_end_) return false;
  if (begin_ > 0) {
    std::memmove(buffer_.data(), buffer_.data() + begin_, end_ - begin_);
    end_ -= begin_;
    begin_ = 0;
  }
  if (end_ == buffer_.size()) buffer_.resize(buffer_.size() * 2);
  in_.read(buffer_.data() + end_, static_cast<std::streamsize>(buffer_.size() - end_));
  const std::streamsize got = in_.gcount();
  if (in_.bad()) {
    error_ = "read error";
    at_end_ = true;
    return false;
  }
  end_ += static_cast<size_t>(got);
  if (got == 0 || in_.eof()) at_end_ = true;
  return got > 0;
}

bool TakeLineReader::next(std::string_view& line) {
  size_t scanned = begin_;
  while (true) {
    const void* hit = std::memchr(buffer_.data() + scanned, '\n', end_ - scanned);
    if (hit != nullptr) {
      const size_t stop = static_cast<size_t>(static_cast<const char*>(hit) - buffer_.data());
      size_t length = stop - begin_;
      if (length > 0 && buffer_[begin_ + length - 1] == '\r') --length;
      line = std::string_view(buffer_.data() + begin_, length);
      begin_ = stop + 1;
      ++line_number_;
      return true;
    }
    const size_t unread = end_ - begin_;
    if (!fill()) {
      if (end_ == begin_) return false;
      // The last line has no newline.
      size_t length = end_ - begin_;
      if (buffer_[begin_ + length - 1] == '\r') --length;
      line = std::string_view(buffer_.data() + begin_, length);
      begin_ = end_;
      ++line_number_;
      return true;
    }
    scanned = begin_ + unread; // fill() moved the unread bytes to the front
  }
}

} // namespace engine::detail
