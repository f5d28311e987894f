#include "engine/io/csv_take_reader.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <new>
#include <string>
#include <vector>

#include "take_labels.h"
#include "take_line_reader.h"
#include "take_split.h"
#include "take_text_numbers.h"

namespace engine {

namespace {

struct HeaderField {
  std::string text;
  size_t column = 0; // 1-based
};

// Splits a header line at commas outside quotes; "" inside quotes is a quote. False on an unclosed quote.
bool splitHeader(std::string_view line, std::vector<HeaderField>& fields) {
  fields.clear();
  HeaderField field{std::string(), 1};
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        field.text += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        field.text += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.push_back(std::move(field));
      field = HeaderField{std::string(), i + 2};
    } else {
      field.text += c;
    }
  }
  fields.push_back(std::move(field));
  return !quoted;
}

bool isComment(std::string_view line) {
  const std::string_view t = detail::trimBlanks(line);
  return !t.empty() && t.front() == '#';
}

// Reads a "# rate=<Hz>" comment into `rate` (other comments are ignored). False on a rate that is not a positive
// number, with `error` set.
bool readRateComment(std::string_view line, int64_t line_number, double& rate, std::string& error) {
  const std::string_view body = detail::trimBlanks(detail::trimBlanks(line).substr(1));
  if (body.substr(0, 5) != "rate=") return true;
  const std::string_view value = body.substr(5);
  // zero, negative, denormal (1e-320 gives an infinite end time) and absurd rates are all refused
  if (!detail::parseDouble(value, rate) || !std::isfinite(rate) || !usableTakeRate(rate)) {
    error = "line " + std::to_string(line_number) + ": '# rate=' is " + detail::shownText(value) +
            ", expected frames per second between 0.001 and 1000000";
    return false;
  }
  return true;
}

// The rate from the time column's first and last of `rows` evenly spaced times. Times are written rounded (12
// significant digits), so a rate within 1e-10 of a multiple of 1e-6 Hz (60, 59.94, 23.976) is taken as that multiple.
double rateFromTimes(int64_t rows, double first_time, double last_time) {
  const double rate = double(rows - 1) / (last_time - first_time);
  const double snapped = std::round(rate * 1e6) / 1e6;
  return std::abs(snapped - rate) <= 1e-10 * rate ? snapped : rate;
}

} // namespace

Status readTakeCsv(const std::filesystem::path& path, Take& out) {
  const std::string file = path.string();
  auto fail = [&](const std::string& message) { return Status::failure(file, message); };
  detail::TakeLineReader reader;
  if (!reader.open(path)) return fail(reader.error());
  if (reader.fileSize() == 0) return fail("the file is empty (0 bytes)");

  // [SECTION] Comments and header
  std::string_view line;
  double comment_rate = 0.0;
  bool have_header = false;
  while (reader.next(line)) {
    if (isComment(line)) {
      if (std::string error; !readRateComment(line, reader.lineNumber(), comment_rate, error)) return fail(error);
      continue;
    }
    if (detail::trimBlanks(line).empty()) continue;
    have_header = true;
    break;
  }
  if (!reader.error().empty()) return fail(reader.error());
  if (!have_header) return fail("no header line 'frame,time,<marker>.x,...' in the file");
  const int64_t header_line = reader.lineNumber();
  const std::string where_header = "line " + std::to_string(header_line);
  std::vector<HeaderField> header;
  if (!splitHeader(line, header)) return fail(where_header + ": the header has an unclosed quote");
  for (HeaderField& h : header)
    h.text = std::string(detail::trimBlanks(h.text));
  if (header.size() < 2 || header[0].text != "frame" || header[1].text != "time")
    return fail(where_header + ": expected the header to start with 'frame,time', found " + detail::shownText(line));
  if ((header.size() - 2) % 3 != 0)
    return fail(where_header + ": the header has " + std::to_string(header.size() - 2) +
                " columns after frame,time; expected 3 per marker (<marker>.x,<marker>.y,<marker>.z)");
  const int64_t markers = static_cast<int64_t>(header.size() - 2) / 3;
  Take take;
  static const char* kSuffix[] = {".x", ".y", ".z"};
  for (int64_t m = 0; m < markers; ++m) {
    const std::string& x = header[2 + 3 * m].text;
    const std::string name = x.size() > 2 ? x.substr(0, x.size() - 2) : std::string();
    for (int k = 0; k < 3; ++k) {
      const HeaderField& h = header[2 + 3 * m + k];
      if (h.text != name + kSuffix[k] || name.empty())
        return fail(where_header + ", column " + std::to_string(h.column) + ": expected '" +
                    (name.empty() ? std::string("<marker>") : name) + kSuffix[k] + "', found " +
                    detail::shownText(h.text));
    }
    take.labels.push_back(name);
  }
  detail::fixLabels(take.labels);

  // [SECTION] Rows: counted first, so that positions are allocated once at their final size
  int64_t row_count = 0;
  {
    detail::TakeLineReader counter;
    if (!counter.open(path)) return fail(counter.error());
    std::string_view l;
    while (counter.lineNumber() < header_line && counter.next(l)) {
    }
    while (counter.next(l))
      if (!detail::trimBlanks(l).empty() && !isComment(l)) ++row_count;
  }
  const int64_t rows_per_frame = 3 * markers;
  try {
    take.positions.resize(rows_per_frame, row_count);
  } catch (const std::bad_alloc&) {
    return fail("out of memory for " + std::to_string(row_count) + " frames of " + std::to_string(markers) +
                " markers");
  }
  constexpr float kNan = std::numeric_limits<float>::quiet_NaN();
  std::vector<std::string_view> fields;
  auto at = [&](std::string_view field) {
    return "line " + std::to_string(reader.lineNumber()) + ", column " + std::to_string(field.data() - line.data() + 1);
  };
  int64_t row = 0;
  double first_time = 0.0;
  double last_time = 0.0;
  while (row < row_count && reader.next(line)) {
    if (detail::trimBlanks(line).empty()) continue;
    if (isComment(line)) {
      if (std::string error; !readRateComment(line, reader.lineNumber(), comment_rate, error)) return fail(error);
      continue;
    }
    detail::splitFields(line, ',', fields);
    if (static_cast<int64_t>(fields.size()) != 2 + rows_per_frame)
      return fail("line " + std::to_string(reader.lineNumber()) + ": " + std::to_string(fields.size()) +
                  " fields, but the header has " + std::to_string(2 + rows_per_frame));
    int64_t frame = 0;
    if (!detail::parseInteger(fields[0], frame))
      return fail(at(fields[0]) + ": frame is " + detail::shownText(fields[0]) + ", expected an integer");
    double time = 0.0;
    if (!detail::parseDouble(fields[1], time) || !std::isfinite(time))
      return fail(at(fields[1]) + ": time is " + detail::shownText(fields[1]) + ", expected a number");
    if (row == 0) {
      if (frame < INT32_MIN || frame > INT32_MAX)
        return fail(at(fields[0]) + ": frame " + std::to_string(frame) +
                    " is out of range (a take's frame numbers fit in 32 bits)");
      take.first_frame = static_cast<int>(frame);
      first_time = time;
    }
    last_time = time;
    float* column = take.positions.data() + row * rows_per_frame;
    for (int64_t m = 0; m < markers; ++m) {
      float xyz[3];
      bool present = true;
      for (int k = 0; k < 3; ++k) {
        const std::string_view text = detail::trimBlanks(fields[2 + 3 * m + k]);
        if (text.empty()) {
          present = false;
          continue;
        }
        if (!detail::parseFloat(text, xyz[k]) || std::isinf(xyz[k]))
          return fail(at(fields[2 + 3 * m + k]) + ": " + take.labels[m] + kSuffix[k] + " is " +
                      detail::shownText(text) + ", expected a number or an empty field");
        if (std::isnan(xyz[k])) present = false;
      }
      for (int k = 0; k < 3; ++k)
        column[3 * m + k] = present ? xyz[k] : kNan;
    }
    ++row;
  }
  // only blank lines and comments follow the last row (a short take's "# rate=" among them)
  while (row == row_count && reader.next(line))
    if (isComment(line))
      if (std::string error; !readRateComment(line, reader.lineNumber(), comment_rate, error)) return fail(error);
  if (!reader.error().empty()) return fail(reader.error());
  if (row != row_count) return fail("the file changed while it was read");

  // [SECTION] Rate
  if (comment_rate > 0.0) {
    take.rate = comment_rate;
  } else if (row_count >= 2 && last_time > first_time) {
    take.rate = rateFromTimes(row_count, first_time, last_time);
    if (!usableTakeRate(take.rate))
      return fail("the time column gives a rate of " + std::to_string(take.rate) + " frames per second (from " +
                  std::to_string(row_count) + " rows over " + std::to_string(last_time - first_time) +
                  " s), outside 0.001 to 1000000; add a '# rate=' comment");
  } else {
    return fail("no frame rate: no '# rate=' comment and the time column of " + std::to_string(row_count) +
                " row(s) cannot give one");
  }
  out = std::move(take);
  return Status::success();
}

} // namespace engine
