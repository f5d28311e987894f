#include "engine/weights_csv_writer.h"

#include <charconv>

#include "engine/atomic_file.h"

namespace engine {

Status writeWeightsCsv(const std::filesystem::path& path, const TakeWeights& weights) {
  return writeFileAtomically(path, [&](std::ostream& stream) -> std::string {
    std::string line = "frame,time";
    for (const auto& region : weights.region_names)
      for (const auto& shape : weights.shape_names)
        line += "," + region + "/" + shape;
    stream << line << '\n';
    // exactly retargetToCsv()'s digits (to_chars shortest round trip; -0 stays "-0" there too)
    char buffer[64];
    const auto appendNumber = [&](std::string& out, double value) {
      const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
      out.append(buffer, result.ptr);
    };
    for (int j = 0; j < weights.frameCount(); ++j) {
      line = std::to_string(j);
      line.push_back(',');
      appendNumber(line, j / weights.rate);
      for (Eigen::Index r = 0; r < weights.W.rows(); ++r) {
        line.push_back(',');
        appendNumber(line, weights.W(r, j));
      }
      line.push_back('\n');
      stream << line;
      if (!stream) return writeFailure();
    }
    return "";
  });
}

} // namespace engine
