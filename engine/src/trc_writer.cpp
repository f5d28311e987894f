#include "engine/io/trc_writer.h"

#include <string>

#include "engine/io/atomic_file.h"
#include "take_text_numbers.h"
#include "take_text_rows.h"

namespace engine {

Status writeTrc(const std::filesystem::path& path, const Take& take) {
  const std::string file = path.string();
  auto fail = [&](const std::string& message) { return Status::failure(file, message); };
  const int64_t markers = take.markerCount();
  const int64_t frames = take.frameCount();
  if (const std::string problem = detail::takeRowsProblem(take); !problem.empty()) return fail(problem);
  for (int64_t m = 0; m < markers; ++m) {
    const std::string& label = take.labels[m];
    const std::string where = "marker " + std::to_string(m) + " label '" + label + "'";
    if (label.empty()) return fail("marker " + std::to_string(m) + " has an empty label");
    if (label.find_first_of("\t\r\n") != std::string::npos)
      return fail(where + " contains a tab or a line break, which TRC cannot hold");
    if (label.front() == ' ' || label.back() == ' ')
      return fail(where + " starts or ends with a space, which TRC readers trim");
  }

  return writeFileAtomically(path, [&](std::ostream& stream) -> std::string {
    std::string text;
    text.reserve(size_t(1) << 20);
    // [SECTION] Header
    std::string rate;
    detail::appendShortest(rate, take.rate);
    text += "PathFileType\t4\t(X/Y/Z)\t" + path.filename().string() + "\n";
    text += "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\tOrigNumFrames\n";
    text += rate + "\t" + rate + "\t" + std::to_string(frames) + "\t" + std::to_string(markers) + "\tmm\t" + rate +
            "\t" + std::to_string(take.first_frame) + "\t" + std::to_string(frames) + "\n";
    text += "Frame#\tTime";
    for (int64_t m = 0; m < markers; ++m)
      text += "\t" + take.labels[m] + (m + 1 < markers ? "\t\t" : "");
    text += "\n\t";
    for (int64_t m = 1; m <= markers; ++m) {
      const std::string i = std::to_string(m);
      text += "\tX" + i + "\tY" + i + "\tZ" + i;
    }
    text += "\n\n";

    return detail::writeTakeRows(stream, text, take, '\t', 10, take.first_frame);
  });
}

} // namespace engine
