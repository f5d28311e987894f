#pragma once
// A progress bar on stderr for runs longer than about a second, and only when stderr is a terminal.
#include <chrono>
#include <string>

namespace cli {

class ProgressBar {
public:
  explicit ProgressBar(std::string label);
  ~ProgressBar();
  // @param[in] fraction  0..1 done
  void update(double fraction);

private:
  std::string label_;
  std::chrono::steady_clock::time_point start_;
  bool terminal_ = false;
  bool shown_ = false;
  int last_permille_ = -1;
};

} // namespace cli
