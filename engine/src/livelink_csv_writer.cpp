#include "engine/export/livelink_csv_writer.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>

#include "engine/export/arkit_shapes.h"
#include "engine/io/atomic_file.h"
#include "number_text.h"

namespace engine {

std::string liveLinkTimecode(double seconds) {
  // count in thousandths of a 60 fps frame so that rounding carries into frames, seconds, minutes and hours
  const long long ticks = std::llround(std::max(seconds, 0.0) * 60.0 * 1000.0);
  const long long frames = ticks / 1000, total_seconds = frames / 60;
  char text[32];
  std::snprintf(text, sizeof(text), "%02lld:%02lld:%02lld:%02lld.%03lld", (total_seconds / 3600) % 24,
                (total_seconds / 60) % 60, total_seconds % 60, frames % 60, ticks % 1000);
  return text;
}

Status writeLiveLinkCsv(const std::filesystem::path& path, const TakeWeights& weights, const LiveLinkMapping& mapping) {
  const auto& shapes = arkitShapes();
  assert(mapping.columns.size() == shapes.size() && "one mapping column per ARKit shape");
  return writeFileAtomically(path, [&](std::ostream& stream) -> std::string {
    std::string line = "Timecode,BlendShapeCount";
    for (const auto& s : shapes)
      line += "," + s.name;
    for (const auto& r : liveLinkRotationColumns())
      line += "," + r;
    stream << line << '\n';
    const std::string count = std::to_string(shapes.size() + liveLinkRotationColumns().size());
    std::string zeros;
    for (size_t r = 0; r < liveLinkRotationColumns().size(); ++r)
      zeros += ",0";
    for (int j = 0; j < weights.frameCount(); ++j) {
      line = liveLinkTimecode(j / weights.rate) + "," + count;
      for (const auto& column : mapping.columns) {
        double value = 0.0;
        for (const auto& [row, coefficient] : column.terms)
          value += coefficient * weights.W(row, j);
        line.push_back(',');
        appendNumber(line, value, true);
      }
      line += zeros;
      line.push_back('\n');
      stream << line;
      if (!stream) return writeFailure();
    }
    return "";
  });
}

} // namespace engine
