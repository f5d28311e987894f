#include "engine/io/trc_reader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <new>
#include <optional>
#include <string>
#include <vector>

#include "take_labels.h"
#include "take_line_reader.h"
#include "take_split.h"
#include "take_text_numbers.h"
#include "take_units.h"

namespace engine {

namespace {

using detail::trimBlanks;

bool equalsIgnoreCase(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
         });
}

} // namespace

Status readTrc(const std::filesystem::path& path, Take& out) {
  const std::string file = path.string();
  auto fail = [&](const std::string& message) { return Status::failure(file, message); };
  detail::TakeLineReader reader;
  if (!reader.open(path)) return fail(reader.error());
  if (reader.fileSize() == 0) return fail("the file is empty (0 bytes)");

  std::string_view line;
  std::vector<std::string_view> fields;
  auto at = [&](std::string_view field) {
    return "line " + std::to_string(reader.lineNumber()) + ", column " + std::to_string(field.data() - line.data() + 1);
  };
  auto header_line = [&](const char* what) -> std::optional<Status> {
    if (reader.next(line)) return std::nullopt;
    if (!reader.error().empty()) return fail(reader.error() + " after line " + std::to_string(reader.lineNumber()));
    return fail("line " + std::to_string(reader.lineNumber() + 1) + ": the file ends inside the header (expected " +
                what + ")");
  };

  // [SECTION] Header
  if (auto status = header_line("'PathFileType 4 (X/Y/Z) ...'")) return *status;
  if (line.substr(0, 3) == "\xEF\xBB\xBF") line.remove_prefix(3); // UTF-8 byte order mark
  if (!equalsIgnoreCase(trimBlanks(line.substr(0, 12)), "PathFileType"))
    return fail("line 1: not a TRC file: expected 'PathFileType', found " + detail::shownText(line));
  if (auto status = header_line("the names DataRate, CameraRate, NumFrames, NumMarkers, Units, ...")) return *status;
  std::vector<std::string> names;
  detail::splitFields(line, '\t', fields);
  for (std::string_view f : fields)
    names.emplace_back(trimBlanks(f));
  if (auto status = header_line("the values of DataRate, CameraRate, NumFrames, NumMarkers, Units, ..."))
    return *status;
  const std::string values_line(line);
  std::vector<std::string_view> values;
  detail::splitFields(values_line, '\t', values);
  auto value_of = [&](std::string_view name) -> std::optional<std::string_view> {
    for (size_t i = 0; i < names.size() && i < values.size(); ++i)
      if (equalsIgnoreCase(names[i], name)) return trimBlanks(values[i]);
    return std::nullopt;
  };
  auto column_of = [&](std::string_view value) {
    return "line 3, column " + std::to_string(value.data() - values_line.data() + 1);
  };

  const std::optional<std::string_view> marker_text = value_of("NumMarkers");
  int64_t marker_count = 0;
  if (!marker_text) return fail("line 2: the header has no NumMarkers value");
  if (!detail::parseInteger(*marker_text, marker_count) || marker_count < 0)
    return fail(column_of(*marker_text) + ": NumMarkers is " + detail::shownText(*marker_text) + ", expected a count");
  // Checked before any arithmetic on it (3 * 6148914691236517206 overflows): every marker takes at least one
  // byte of the file (its name or the tabs of its columns).
  if (uintmax_t(marker_count) > reader.fileSize())
    return fail(column_of(*marker_text) + ": NumMarkers = " + std::to_string(marker_count) +
                " markers cannot fit in this " + std::to_string(reader.fileSize()) + "-byte file (corrupt header)");
  int64_t declared_frames = -1;
  if (const std::optional<std::string_view> frames_text = value_of("NumFrames")) {
    if (!detail::parseInteger(*frames_text, declared_frames) || declared_frames < 0)
      return fail(column_of(*frames_text) + ": NumFrames is " + detail::shownText(*frames_text) + ", expected a count");
    // The shortest row ("1\t0\n") takes 4 bytes.
    if (declared_frames > int64_t(reader.fileSize() / 4) + 1)
      return fail("line 3: NumFrames = " + std::to_string(declared_frames) + " rows cannot fit in this " +
                  std::to_string(reader.fileSize()) + "-byte file (truncated or corrupt header)");
  }
  double rate = 0.0;
  for (const char* name : {"DataRate", "CameraRate"}) {
    const std::optional<std::string_view> text = value_of(name);
    if (text && detail::parseDouble(*text, rate) && usableTakeRate(rate)) break;
    rate = 0.0;
  }
  double factor = 1.0;
  if (const std::optional<std::string_view> units = value_of("Units"))
    factor = detail::millimetresPerUnit(*units).value_or(1.0); // unknown units: taken as mm

  // Marker names sit in columns 3, 6, 9, ... of line 4.
  if (auto status = header_line("the 'Frame# Time <marker names>' line")) return *status;
  detail::splitFields(line, '\t', fields);
  if (fields.empty() || !equalsIgnoreCase(trimBlanks(fields[0]), "Frame#"))
    return fail("line 4: expected 'Frame#' to start the marker-name line, found " + detail::shownText(line));
  const int64_t rows_per_frame = 3 * marker_count;
  const int64_t capacity = declared_frames >= 0 ? declared_frames : 1024;
  // A corrupt NumMarkers must not allocate gigabytes for a small file: real files need far less than 64 bytes of
  // floats per byte of text, even with every sample missing.
  const double wanted_bytes = double(rows_per_frame) * double(std::max<int64_t>(capacity, 1)) * sizeof(float);
  if (wanted_bytes > 64.0 * double(reader.fileSize()) + double(64 << 20))
    return fail("line 3: NumMarkers = " + std::to_string(marker_count) + " and NumFrames = " +
                std::to_string(declared_frames) + " would need " + std::to_string(int64_t(wanted_bytes / 1e6)) +
                " MB for a " + std::to_string(reader.fileSize()) + "-byte file (corrupt header)");
  Take take;
  take.labels.resize(static_cast<size_t>(marker_count));
  for (int64_t m = 0; m < marker_count; ++m) {
    const size_t column = static_cast<size_t>(2 + 3 * m);
    if (column < fields.size()) take.labels[m] = std::string(trimBlanks(fields[column]));
  }
  detail::fixLabels(take.labels);

  // Line 5 holds X1 Y1 Z1 ...; some writers omit it, so a line that starts with a number is already data.
  bool pending_row = false;
  if (reader.next(line)) {
    const std::string_view first = trimBlanks(line);
    pending_row = !first.empty() && (std::isdigit(static_cast<unsigned char>(first[0])) || first[0] == '-');
  }

  // [SECTION] Rows
  try {
    take.positions.resize(rows_per_frame, capacity);
  } catch (const std::bad_alloc&) {
    return fail("out of memory for " + std::to_string(capacity) + " frames of " + std::to_string(marker_count) +
                " markers");
  }
  constexpr float kNan = std::numeric_limits<float>::quiet_NaN();
  static const char* kAxis[] = {"x", "y", "z"};
  int64_t rows = 0;
  double time0 = 0.0;
  double time1 = 0.0;
  while (pending_row || reader.next(line)) {
    pending_row = false;
    if (trimBlanks(line).empty()) continue;
    detail::splitFields(line, '\t', fields);
    int64_t frame = 0;
    if (!detail::parseInteger(fields[0], frame))
      return fail(at(fields[0]) + ": Frame# is " + detail::shownText(fields[0]) + ", expected an integer");
    double time = 0.0;
    if (fields.size() < 2 || !detail::parseDouble(fields[1], time) || !std::isfinite(time))
      return fail((fields.size() < 2 ? "line " + std::to_string(reader.lineNumber()) : at(fields[1])) + ": Time is " +
                  detail::shownText(fields.size() < 2 ? std::string_view() : fields[1]) + ", expected a number");
    if (rows == 0) {
      if (frame < INT32_MIN || frame > INT32_MAX)
        return fail(at(fields[0]) + ": Frame# " + std::to_string(frame) +
                    " is out of range (a take's frame numbers fit in 32 bits)");
      take.first_frame = static_cast<int>(frame);
      time0 = time;
    } else if (rows == 1) {
      time1 = time;
    }
    if (rows == take.positions.cols()) {
      // Rows beyond NumFrames grow the take; bound the growth by the file, as the first allocation is, so that a
      // short row cannot stand for megabytes of missing markers (NumMarkers far above the columns present).
      const double grown_bytes = double(rows_per_frame) * double(std::max<int64_t>(16, 2 * rows)) * sizeof(float);
      if (grown_bytes > 64.0 * double(reader.fileSize()) + double(64 << 20))
        return fail("line " + std::to_string(reader.lineNumber()) + ": " + std::to_string(rows + 1) + " rows of " +
                    std::to_string(marker_count) + " markers (NumMarkers, line 3) would need " +
                    std::to_string(int64_t(grown_bytes / 1e6)) + " MB for a " + std::to_string(reader.fileSize()) +
                    "-byte file (corrupt NumMarkers or NumFrames)");
      try {
        take.positions.conservativeResize(Eigen::NoChange, std::max<int64_t>(16, 2 * rows));
      } catch (const std::bad_alloc&) {
        return fail("out of memory after " + std::to_string(rows) + " frames");
      }
    }
    float* column = take.positions.data() + rows * rows_per_frame;
    for (int64_t m = 0; m < marker_count; ++m) {
      float xyz[3];
      bool present = true;
      for (int k = 0; k < 3; ++k) {
        const size_t index = static_cast<size_t>(2 + 3 * m + k);
        const std::string_view text = index < fields.size() ? trimBlanks(fields[index]) : std::string_view();
        if (text.empty()) {
          present = false; // empty field or dropped trailing field (Gait.trc)
          continue;
        }
        if (!detail::parseFloat(text, xyz[k]) || std::isinf(xyz[k]))
          return fail(at(fields[index]) + ": marker '" + take.labels[m] + "' " + kAxis[k] + " is " +
                      detail::shownText(text) + ", expected a number");
        if (std::isnan(xyz[k])) present = false;
      }
      for (int k = 0; k < 3; ++k)
        column[3 * m + k] = present ? (factor == 1.0 ? xyz[k] : static_cast<float>(xyz[k] * factor)) : kNan;
    }
    ++rows;
  }
  if (!reader.error().empty()) return fail(reader.error() + " after line " + std::to_string(reader.lineNumber()));
  if (declared_frames >= 0 && rows < declared_frames)
    return fail("line " + std::to_string(reader.lineNumber()) + ": the file ends after " + std::to_string(rows) +
                " data rows, but NumFrames is " + std::to_string(declared_frames) + " (truncated file?)");
  if (rows != take.positions.cols()) take.positions.conservativeResize(Eigen::NoChange, rows);

  // [SECTION] Rate
  if (rate == 0.0) {
    if (rows >= 2 && time1 > time0 && usableTakeRate(1.0 / (time1 - time0))) {
      rate = 1.0 / (time1 - time0);
    } else {
      return fail("line 3: no frame rate: DataRate and CameraRate are missing or outside 0.001 to 1000000 frames "
                  "per second, and the Time column cannot give one");
    }
  }
  take.rate = rate;
  out = std::move(take);
  return Status::success();
}

} // namespace engine
