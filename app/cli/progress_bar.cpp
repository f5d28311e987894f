#include "progress_bar.h"

#include <cstdio>
#include <unistd.h>

namespace cli {

ProgressBar::ProgressBar(std::string label)
    : label_(std::move(label)), start_(std::chrono::steady_clock::now()), terminal_(::isatty(2) == 1) {}

ProgressBar::~ProgressBar() {
  if (shown_) std::fputs("\n", stderr);
}

void ProgressBar::update(double fraction) {
  if (!terminal_) return;
  // short runs stay quiet: only show once a second has passed
  if (!shown_ && std::chrono::steady_clock::now() - start_ < std::chrono::seconds(1)) return;
  const int permille = static_cast<int>(fraction * 1000.0);
  if (permille == last_permille_) return;
  last_permille_ = permille;
  shown_ = true;
  constexpr int kWidth = 40;
  const int filled = static_cast<int>(fraction * kWidth);
  std::string bar(static_cast<size_t>(filled), '#');
  bar.resize(kWidth, '.');
  std::fprintf(stderr, "\r%s [%s] %5.1f%%", label_.c_str(), bar.c_str(), fraction * 100.0);
  std::fflush(stderr);
}

} // namespace cli
