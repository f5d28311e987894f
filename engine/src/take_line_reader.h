#pragma once
// Private: fast line-by-line reading of big text takes (TRC, CSV) without a per-line allocation.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

namespace engine::detail {

class TakeLineReader {
public:
  // Opens `path`; false (with error() set) when it cannot be opened.
  bool open(const std::filesystem::path& path);
  // The next line without its "\n" or "\r\n"; false at the end of the file or on a read error (see error()).
  // The view stays valid until the next call.
  bool next(std::string_view& line);
  // 1-based number of the line last returned by next().
  int64_t lineNumber() const { return line_number_; }
  // Bytes of the file; valid after open().
  uintmax_t fileSize() const { return file_size_; }
  const std::string& error() const { return error_; }

private:
  bool fill();

  std::ifstream in_;
  std::vector<char> buffer_ = std::vector<char>(size_t(1) << 20);
  size_t begin_ = 0;
  size_t end_ = 0;
  bool at_end_ = false;
  int64_t line_number_ = 0;
  uintmax_t file_size_ = 0;
  std::string error_;
};

} // namespace engine::detail
