#include "take_text_rows.h"

#include <cmath>

#include "engine/io/atomic_file.h"
#include "take_text_numbers.h"

namespace engine::detail {

std::string takeRowsProblem(const Take& take) {
  const int64_t markers = take.markerCount();
  if (take.positions.rows() != 3 * markers)
    return "the take has " + std::to_string(markers) + " labels but " + std::to_string(take.positions.rows()) +
           " position rows (expected 3 per marker)";
  if (!(std::isfinite(take.rate) && take.rate > 0.0))
    return "the take's rate " + std::to_string(take.rate) + " Hz is not a positive finite number";
  return "";
}

void appendTakeRow(std::string& text, const Take& take, int64_t frame, char separator, int time_digits,
                   int64_t first_number) {
  const int64_t markers = take.markerCount();
  appendInteger(text, first_number + frame);
  text += separator;
  appendGeneral(text, double(frame) / take.rate, time_digits);
  const float* column = take.positions.data() + frame * 3 * markers;
  for (int64_t m = 0; m < markers; ++m) {
    const float* xyz = column + 3 * m;
    if (std::isnan(xyz[0]) || std::isnan(xyz[1]) || std::isnan(xyz[2])) {
      text.append(3, separator);
      continue;
    }
    for (int k = 0; k < 3; ++k) {
      text += separator;
      appendFloat9(text, xyz[k]);
    }
  }
  text += '\n';
}

std::string writeTakeRows(std::ostream& stream, std::string& text, const Take& take, char separator, int time_digits,
                          int64_t first_number) {
  constexpr size_t kFlushBytes = size_t(1) << 20;
  for (int64_t f = 0; f < take.frameCount(); ++f) {
    appendTakeRow(text, take, f, separator, time_digits, first_number);
    if (text.size() >= kFlushBytes) {
      stream.write(text.data(), static_cast<std::streamsize>(text.size()));
      text.clear();
      if (!stream) return writeFailure() + " (at frame " + std::to_string(f) + ")";
    }
  }
  stream.write(text.data(), static_cast<std::streamsize>(text.size()));
  return stream ? std::string() : writeFailure();
}

} // namespace engine::detail
