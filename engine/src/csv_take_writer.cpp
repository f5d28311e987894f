#include "engine/io/csv_take_writer.h"

#include <string>

#include "engine/io/atomic_file.h"
#include "take_text_numbers.h"
#include "take_text_rows.h"

namespace engine {

namespace {

// RFC 4180 quoting for a header field that needs it.
std::string csvField(const std::string& text) {
  const bool needs_quotes = text.find_first_of(",\"") != std::string::npos || text.front() == ' ' ||
                            text.back() == ' ' || text.front() == '#';
  if (!needs_quotes) return text;
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

} // namespace

Status writeTakeCsv(const std::filesystem::path& path, const Take& take) {
  const std::string file = path.string();
  auto fail = [&](const std::string& message) { return Status::failure(file, message); };
  const int64_t markers = take.markerCount();
  if (const std::string problem = detail::takeRowsProblem(take); !problem.empty()) return fail(problem);
  for (int64_t m = 0; m < markers; ++m) {
    if (take.labels[m].empty()) return fail("marker " + std::to_string(m) + " has an empty label");
    if (take.labels[m].find_first_of("\r\n") != std::string::npos)
      return fail("marker " + std::to_string(m) + " label '" + take.labels[m] + "' contains a line break");
  }

  return writeFileAtomically(path, [&](std::ostream& stream) -> std::string {
    std::string text;
    text.reserve(size_t(1) << 20);
    // the header comes first (spreadsheets and pandas read it as the column names); frames are numbered from 0
    text += "frame,time";
    for (int64_t m = 0; m < markers; ++m)
      for (const char* axis : {".x", ".y", ".z"}) {
        text += ',';
        text += csvField(take.labels[m] + axis);
      }
    text += '\n';
    if (const std::string problem = detail::writeTakeRows(stream, text, take, ',', 12, 0); !problem.empty())
      return problem;
    // the time column gives the rate from 2 frames on; a shorter take keeps its rate in a comment after the rows
    if (take.frameCount() >= 2) return std::string();
    std::string rate = "# rate=";
    detail::appendShortest(rate, take.rate);
    rate += '\n';
    stream.write(rate.data(), static_cast<std::streamsize>(rate.size()));
    return stream ? std::string() : std::string("write failed (disk full?)");
  });
}

} // namespace engine
