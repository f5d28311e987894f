#include "engine/io/c3d_reader.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <new>
#include <optional>

#include "c3d_codec.h"
#include "c3d_parameters.h"
#include "engine/io/input_file.h"
#include "take_labels.h"
#include "take_units.h"

namespace engine {

namespace {

namespace fs = std::filesystem;
using detail::C3dParameters;
using detail::kC3dBlockBytes;

// [SECTION] Layout

// How one frame of the data block is laid out: points x (x, y, z, residual) then the analog words.
struct Layout {
  int64_t points = 0;
  int64_t analog_words = 0;
  bool float_storage = false;
  float scale = 0.0f; // signed point scale (< 0: float storage)
  const char* source = "header";

  int64_t frameBytes() const { return (4 * points + analog_words) * (float_storage ? 4 : 2); }
  bool operator==(const Layout& o) const {
    return points == o.points && analog_words == o.analog_words && float_storage == o.float_storage;
  }
};

std::string hexByte(unsigned value) {
  char text[8];
  std::snprintf(text, sizeof text, "0x%02X", value & 0xFFu);
  return text;
}

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", value);
  return text;
}

bool usableScale(double scale) {
  return std::isfinite(scale) && scale != 0.0;
}
bool usableRate(double rate) {
  return usableTakeRate(rate); // rejects zero, negative, denormal, absurd and non-finite rates
}

// A parameter value usable as a count, a frame or a block number: finite and within [0, limit].
std::optional<int64_t> wholeValue(const std::optional<double>& value, double limit) {
  if (!value || !std::isfinite(*value) || *value < 0.0 || *value > limit) return std::nullopt;
  return static_cast<int64_t>(*value);
}

// [SECTION] Data decoding

// Decodes `frames` frames starting at `data` into `out` (3*points floats per frame). Templated on the processor
// and storage so that the inner loop has no branches but the residual test.
template <C3dProcessor P, bool kFloat>
void decodeFrames(const unsigned char* data, int64_t frames, int64_t points, int64_t frame_bytes, double factor,
                  float* out) {
  constexpr float kNan = std::numeric_limits<float>::quiet_NaN();
  for (int64_t f = 0; f < frames; ++f) {
    const unsigned char* p = data + f * frame_bytes;
    for (int64_t m = 0; m < points; ++m, out += 3) {
      if constexpr (kFloat) {
        const float residual = detail::c3dLoadFloat(p + 12, P);
        if (residual < 0.0f) {
          out[0] = out[1] = out[2] = kNan;
        } else if (factor == 1.0) {
          out[0] = detail::c3dLoadFloat(p, P); // bit-exact: no arithmetic on mm files
          out[1] = detail::c3dLoadFloat(p + 4, P);
          out[2] = detail::c3dLoadFloat(p + 8, P);
        } else {
          // float arithmetic: a huge garbage value overflows to inf, no undefined double-to-float cast
          const float to_mm = static_cast<float>(factor);
          for (int k = 0; k < 3; ++k)
            out[k] = detail::c3dLoadFloat(p + 4 * k, P) * to_mm;
        }
        p += 16;
      } else {
        if (detail::c3dLoadI16(p + 6, P) < 0) {
          out[0] = out[1] = out[2] = kNan;
        } else {
          for (int k = 0; k < 3; ++k)
            out[k] = static_cast<float>(detail::c3dLoadI16(p + 2 * k, P) * factor);
        }
        p += 8;
      }
    }
  }
}

template <C3dProcessor P>
void decodeFrames(bool float_storage, const unsigned char* data, int64_t frames, int64_t points, int64_t frame_bytes,
                  double factor, float* out) {
  if (float_storage)
    decodeFrames<P, true>(data, frames, points, frame_bytes, factor, out);
  else
    decodeFrames<P, false>(data, frames, points, frame_bytes, factor, out);
}

void decodeFrames(C3dProcessor processor, bool float_storage, const unsigned char* data, int64_t frames, int64_t points,
                  int64_t frame_bytes, double factor, float* out) {
  switch (processor) {
  case C3dProcessor::kIntel:
    decodeFrames<C3dProcessor::kIntel>(float_storage, data, frames, points, frame_bytes, factor, out);
    break;
  case C3dProcessor::kDec:
    decodeFrames<C3dProcessor::kDec>(float_storage, data, frames, points, frame_bytes, factor, out);
    break;
  case C3dProcessor::kMips:
    decodeFrames<C3dProcessor::kMips>(float_storage, data, frames, points, frame_bytes, factor, out);
    break;
  }
}

// [SECTION] Labels

// POINT:LABELS, LABELS2, LABELS3, ... concatenated until `count` labels are known; see fixLabels() for the rest.
std::vector<std::string> pointLabels(const C3dParameters& parameters, int64_t count,
                                     std::vector<std::string>& warnings) {
  std::vector<std::string> labels;
  for (int part = 1; static_cast<int64_t>(labels.size()) < count; ++part) {
    const std::string name = part == 1 ? "LABELS" : "LABELS" + std::to_string(part);
    const detail::C3dParameter* p = parameters.find("POINT", name);
    if (p == nullptr) break;
    for (std::string& label : parameters.strings(*p))
      labels.push_back(std::move(label));
  }
  if (static_cast<int64_t>(labels.size()) < count)
    warnings.push_back("POINT:LABELS names " + std::to_string(labels.size()) + " of the " + std::to_string(count) +
                       " points");
  labels.resize(static_cast<size_t>(count));
  const std::string fixes = detail::describeLabelFixes(detail::fixLabels(labels));
  if (!fixes.empty()) warnings.push_back("point labels: " + fixes);
  return labels;
}

} // namespace

Status readC3d(const fs::path& path, Take& out, C3dReadInfo* info_out) {
  const std::string file = path.string();
  auto fail = [&](const std::string& message) { return Status::failure(file, message); };
  C3dReadInfo info;

  // [SECTION] Header
  // stat first: a folder gets a clear message and a FIFO is never opened (it would block)
  const InputFile input = inputFile(path);
  if (!input.error.empty()) return fail("cannot read: " + input.error);
  const uintmax_t file_size = input.size;
  std::ifstream in(path, std::ios::binary);
  if (!in) return fail("cannot open for reading: " + systemReason());
  if (file_size == 0) return fail("the file is empty (0 bytes)");
  if (file_size < kC3dBlockBytes)
    return fail("the file is " + std::to_string(file_size) + " bytes, shorter than the 512-byte C3D header");
  const int64_t size = static_cast<int64_t>(file_size);

  unsigned char header[kC3dBlockBytes];
  if (!in.read(reinterpret_cast<char*>(header), kC3dBlockBytes)) return fail("cannot read the 512-byte header");
  if (header[1] != 0x50) return fail("not a C3D file: header byte 1 is " + hexByte(header[1]) + ", expected 0x50");
  const int parameter_block = header[0];
  if (parameter_block < 2)
    return fail("header byte 0 says the parameter section starts at block " + std::to_string(parameter_block) +
                "; it must be block 2 or later (block 1 is the header)");
  const int64_t parameter_offset = int64_t(parameter_block - 1) * kC3dBlockBytes;
  if (parameter_offset + 4 > size)
    return fail("the header puts the parameter section at byte " + std::to_string(parameter_offset) + " (block " +
                std::to_string(parameter_block) + "), past the end of the " + std::to_string(size) + "-byte file");

  unsigned char section_header[4];
  in.seekg(parameter_offset);
  if (!in.read(reinterpret_cast<char*>(section_header), 4))
    return fail("cannot read the parameter section header at byte " + std::to_string(parameter_offset));
  const int processor_byte = section_header[3];
  C3dProcessor processor;
  if (processor_byte >= 84 && processor_byte <= 86) {
    processor = static_cast<C3dProcessor>(processor_byte);
  } else if (processor_byte >= 1 && processor_byte <= 3) {
    // BTK accepts the bare type number too; so do we, with a warning.
    processor = static_cast<C3dProcessor>(processor_byte + 83);
    info.warnings.push_back("processor type byte is " + std::to_string(processor_byte) + " instead of " +
                            std::to_string(processor_byte + 83) + "; read as " +
                            std::string(c3dProcessorName(processor)));
  } else {
    return fail("unknown processor type " + std::to_string(processor_byte) + " at byte " +
                std::to_string(parameter_offset + 3) + " (expected 84 Intel, 85 DEC or 86 MIPS)");
  }
  info.processor = processor;

  auto word = [&](int index) { return detail::c3dLoadU16(header + 2 * (index - 1), processor); }; // 1-based
  const int64_t header_points = word(2);
  const int64_t header_analog = word(3);
  const int64_t header_first = word(4);
  const int64_t header_last = word(5);
  const float header_scale = detail::c3dLoadFloat(header + 12, processor);
  const int header_data_block = word(9);
  const int64_t header_analog_per_frame = word(10);
  const float header_rate = detail::c3dLoadFloat(header + 20, processor);

  // [SECTION] Parameters
  // The section is walked up to the data block (bad_parameter_section.c3d lets its last entries run into the
  // data; parameterOverflow.c3d runs past its declared block count but stops before the data) and never beyond
  // 256 blocks, the most its block-count byte can declare.
  int64_t section_end = std::min<int64_t>(size, parameter_offset + 256 * int64_t(kC3dBlockBytes));
  if (header_data_block > parameter_block)
    section_end = std::min<int64_t>(section_end, int64_t(header_data_block - 1) * kC3dBlockBytes);
  std::vector<unsigned char> section_bytes(static_cast<size_t>(section_end - parameter_offset));
  in.seekg(parameter_offset);
  if (!in.read(reinterpret_cast<char*>(section_bytes.data()), static_cast<std::streamsize>(section_bytes.size())))
    return fail("cannot read the parameter section at byte " + std::to_string(parameter_offset));
  const C3dParameters parameters =
      C3dParameters::parse(std::move(section_bytes), static_cast<size_t>(parameter_offset), processor, info.warnings);
  if (!parameters.hasGroup("POINT"))
    info.warnings.push_back("the parameter section has no POINT group; points, frames and rate come from the header");

  // [SECTION] Data start
  int64_t data_block = header_data_block;
  if (data_block <= parameter_block) {
    const std::optional<double> parameter_start = parameters.number("POINT", "DATA_START");
    const std::optional<int64_t> start_block = wholeValue(parameter_start, 65535.0);
    if (start_block && *start_block > parameter_block) {
      info.warnings.push_back("header word 9 (data start block) is " + std::to_string(header_data_block) +
                              "; using POINT:DATA_START = " + std::to_string(*start_block));
      data_block = *start_block;
    } else {
      return fail("no valid data start: header word 9 is block " + std::to_string(header_data_block) +
                  " and POINT:DATA_START is " + (parameter_start ? number(*parameter_start) : std::string("missing")) +
                  " (both must come after the parameter section at block " + std::to_string(parameter_block) + ")");
    }
  }
  const int64_t data_offset = (data_block - 1) * kC3dBlockBytes;
  const int64_t available = std::max<int64_t>(0, size - data_offset);
  const bool data_beyond_end = data_offset > size;

  // [SECTION] Frames
  int64_t first_frame = header_first;
  int64_t last_frame = header_last;
  const char* frames_field = "the header's first and last frame (words 4-5)"; // where the count came from

  auto trial_word = [&](const char* name, size_t index) {
    return wholeValue(parameters.number("TRIAL", name, index), 65535.0);
  };
  const std::optional<int64_t> trial_start_low = trial_word("ACTUAL_START_FIELD", 0);
  const std::optional<int64_t> trial_start_high = trial_word("ACTUAL_START_FIELD", 1);
  const std::optional<int64_t> trial_end_low = trial_word("ACTUAL_END_FIELD", 0);
  const std::optional<int64_t> trial_end_high = trial_word("ACTUAL_END_FIELD", 1);
  const int64_t header_count = header_last >= header_first ? header_last - header_first + 1 : 0;
  if (trial_start_low && trial_end_low) {
    // Two 16-bit words, low word first (Vicon); frame numbers beyond 65535 live only here.
    const int64_t start = *trial_start_low + (trial_start_high ? *trial_start_high << 16 : 0);
    const int64_t end = *trial_end_low + (trial_end_high ? *trial_end_high << 16 : 0);
    if (end >= start && (header_last == 65535 || end - start + 1 > header_count)) {
      if (header_last != 65535)
        info.warnings.push_back("TRIAL:ACTUAL_START_FIELD/END_FIELD (" + std::to_string(start) + ".." +
                                std::to_string(end) + ") override the header frames (" + std::to_string(header_first) +
                                ".." + std::to_string(header_last) + ")");
      first_frame = start;
      last_frame = end;
      frames_field = "TRIAL:ACTUAL_START_FIELD/ACTUAL_END_FIELD";
    }
  } else if (header_last == 65535) {
    // POINT:FRAMES is an unsigned int16 or, for long takes, a float.
    const std::optional<int64_t> frames = wholeValue(parameters.number("POINT", "FRAMES"), 2147483647.0);
    if (frames && *frames > header_count) {
      last_frame = first_frame + *frames - 1;
      frames_field = "POINT:FRAMES";
    }
  }
  if (last_frame < first_frame && !(header_first == 0 && header_last == 0))
    return fail("the header's last frame " + std::to_string(last_frame) + " comes before its first frame " +
                std::to_string(first_frame));
  const int64_t declared_frames = last_frame >= first_frame ? last_frame - first_frame + 1 : 0;
  if (declared_frames > std::numeric_limits<int>::max() || first_frame > std::numeric_limits<int>::max())
    return fail("the file declares frames " + std::to_string(first_frame) + ".." + std::to_string(last_frame) +
                ", more than a take can hold");
  info.declared_frames = static_cast<int>(declared_frames);

  // [SECTION] Layout choice
  const std::optional<double> point_scale = parameters.number("POINT", "SCALE");
  const std::optional<int64_t> point_used = wholeValue(parameters.number("POINT", "USED"), 65535.0);
  const std::optional<int64_t> analog_used = wholeValue(parameters.number("ANALOG", "USED"), 65535.0);
  const std::optional<double> point_rate = parameters.number("POINT", "RATE");
  const std::optional<double> analog_rate = parameters.number("ANALOG", "RATE");
  double rate = point_rate && usableRate(*point_rate) ? *point_rate : double(header_rate);
  if (!usableRate(rate))
    return fail("no frame rate: POINT:RATE is " + (point_rate ? number(*point_rate) : std::string("missing")) +
                " and the header rate (words 11-12) is " + number(header_rate));

  const bool header_scale_ok = usableScale(header_scale);
  const bool parameter_scale_ok = point_scale && usableScale(*point_scale);
  if (!header_scale_ok && !parameter_scale_ok)
    return fail("no point scale: the header scale (words 7-8) is " + number(header_scale) + " and POINT:SCALE is " +
                (point_scale ? number(*point_scale) : std::string("missing")));
  Layout from_header;
  from_header.points = header_points;
  from_header.analog_words = header_analog;
  from_header.scale = header_scale_ok ? header_scale : static_cast<float>(*point_scale);
  from_header.float_storage = from_header.scale < 0.0f;
  Layout from_parameters;
  from_parameters.source = "parameters";
  from_parameters.points = point_used ? *point_used : header_points;
  from_parameters.scale = parameter_scale_ok ? static_cast<float>(*point_scale) : header_scale;
  from_parameters.float_storage = from_parameters.scale < 0.0f;
  if (analog_used) {
    // Analog samples per point frame: header word 10, else ANALOG:RATE / POINT:RATE.
    int64_t per_frame = header_analog_per_frame;
    if (per_frame == 0 && analog_rate && usableRate(*analog_rate))
      per_frame = std::clamp<int64_t>(std::llround(std::min(*analog_rate / rate, 65535.0)), 1, 65535);
    from_parameters.analog_words = *analog_used * per_frame;
  } else {
    from_parameters.analog_words = header_analog;
  }
  // Prefer the layout whose size matches the data block (up to the padding of the last block); MotionMonitorC3D.c3d
  // has a wrong analog count in its header, the parameters match its data.
  // Overflow-safe: 65535 analog channels x 65535 samples x 2e9 frames does not fit in int64; a product that
  // overflows saturates, so it is simply "more than the file holds".
  auto need = [&](const Layout& l) {
    int64_t bytes = 0;
    if (__builtin_mul_overflow(l.frameBytes(), declared_frames, &bytes)) return std::numeric_limits<int64_t>::max();
    return bytes;
  };
  auto fits_exactly = [&](const Layout& l) { return need(l) <= available && available - need(l) < kC3dBlockBytes; };
  Layout layout = from_header;
  if (!(from_header == from_parameters)) {
    if (!fits_exactly(from_header) &&
        (fits_exactly(from_parameters) || (need(from_header) > available && need(from_parameters) <= available)))
      layout = from_parameters;
    info.warnings.push_back(
        std::string("header and parameters disagree on the data layout (header: ") + std::to_string(header_points) +
        " points, " + std::to_string(from_header.analog_words) + " analog words per frame, " +
        (from_header.float_storage ? "float" : "int16") + "; parameters: " + std::to_string(from_parameters.points) +
        " points, " + std::to_string(from_parameters.analog_words) + " analog words, " +
        (from_parameters.float_storage ? "float" : "int16") + "); using the " + layout.source + " layout");
  }
  if (header_scale_ok && parameter_scale_ok && layout.float_storage == from_header.float_storage &&
      std::abs(*point_scale - double(header_scale)) > 1e-6 * std::abs(double(header_scale)))
    info.warnings.push_back("the header scale " + number(header_scale) + " differs from POINT:SCALE " +
                            number(*point_scale) + "; using the header's, as BTK does");
  info.float_storage = layout.float_storage;
  info.scale = std::abs(layout.scale);
  info.analog_words_per_frame = static_cast<int>(layout.analog_words);

  // [SECTION] Frames present
  const int64_t frame_bytes = layout.frameBytes();
  int64_t frames = declared_frames;
  // A frame of 0 points and 0 analog words takes no bytes, so the data section cannot bound the count; more
  // frames than the file has bytes is a corrupt count (1 KB claiming 2e9 frames), not an empty take to stream.
  if (frame_bytes == 0 && declared_frames > size)
    return fail(std::string(frames_field) + " declares " + std::to_string(declared_frames) +
                " frames of 0 points and 0 analog words in a " + std::to_string(size) +
                "-byte file (corrupt frame count)");
  if (frame_bytes > 0 && declared_frames > 0 && data_beyond_end)
    return fail("the file is truncated: it ends at byte " + std::to_string(size) +
                ", before the data section that starts at byte " + std::to_string(data_offset) + " (block " +
                std::to_string(data_block) + ")");
  // A short file reads the frames it holds (Optotrak.c3d: 29 of 1149), but a count whose data would be over 1024
  // times the whole file is a corrupt header (1 KB claiming 2e9 frames), reported with the field it came from.
  if (frame_bytes > 0 && need(layout) / 1024 > size)
    return fail(std::string(frames_field) + " declares " + std::to_string(declared_frames) + " frames of " +
                std::to_string(frame_bytes) + " bytes" +
                (need(layout) == std::numeric_limits<int64_t>::max()
                     ? std::string(" (more bytes than 64 bits count)")
                     : " (" + std::to_string(need(layout)) + " bytes)") +
                ", far beyond this " + std::to_string(size) + "-byte file (corrupt frame count or layout)");
  if (frame_bytes > 0 && need(layout) > available) {
    const int64_t whole = available / frame_bytes;
    const int64_t partial = available % frame_bytes;
    bool zero_padding = partial < kC3dBlockBytes;
    if (partial > 0 && zero_padding) {
      // A zero-filled tail shorter than a block is padding, not a cut frame.
      std::vector<char> tail(static_cast<size_t>(partial));
      in.seekg(data_offset + whole * frame_bytes);
      zero_padding =
          bool(in.read(tail.data(), partial)) && std::all_of(tail.begin(), tail.end(), [](char c) { return c == 0; });
    }
    if (partial > 0 && !zero_padding)
      return fail("the data section is truncated: the file ends at byte " + std::to_string(size) + ", inside frame " +
                  std::to_string(whole + 1) + " of " + std::to_string(declared_frames) + " (frames are " +
                  std::to_string(frame_bytes) + " bytes from byte " + std::to_string(data_offset) + ")");
    if (whole == 0)
      return fail("the data section at byte " + std::to_string(data_offset) + " is empty, but the header declares " +
                  std::to_string(declared_frames) + " frames of " + std::to_string(frame_bytes) + " bytes");
    info.warnings.push_back("the data block holds " + std::to_string(whole) + " of the " +
                            std::to_string(declared_frames) + " declared frames; read " + std::to_string(whole));
    frames = whole;
  }

  // [SECTION] Units and labels
  double factor = 1.0;
  if (const detail::C3dParameter* units = parameters.find("POINT", "UNITS")) {
    const std::vector<std::string> values = parameters.strings(*units);
    info.units = values.empty() ? std::string() : values[0];
    if (const std::optional<double> mm = detail::millimetresPerUnit(info.units))
      factor = *mm;
    else
      info.warnings.push_back("unknown POINT:UNITS '" + info.units + "'; assuming mm");
  }
  info.millimetres_per_unit = factor;
  if (!layout.float_storage && double(std::abs(layout.scale)) * factor * 32768.0 > 3.0e38)
    return fail("the point scale " + number(layout.scale) + " is too large for int16 coordinates");
  Take take;
  take.labels = pointLabels(parameters, layout.points, info.warnings);
  take.rate = rate;
  take.first_frame = static_cast<int>(first_frame);

  // [SECTION] Data
  const int64_t rows = 3 * layout.points;
  try {
    take.positions.resize(rows, frames);
  } catch (const std::bad_alloc&) {
    return fail("out of memory for " + std::to_string(frames) + " frames of " + std::to_string(layout.points) +
                " points");
  }
  if (rows > 0 && frames > 0) {
    const double count_factor = layout.float_storage ? factor : double(std::abs(layout.scale)) * factor;
    // Whole frames per read: about 4 MB, so that an hour-long take streams without a file-sized buffer.
    const int64_t chunk_frames = std::max<int64_t>(1, (int64_t(4) << 20) / frame_bytes);
    std::vector<unsigned char> buffer(static_cast<size_t>(std::min(chunk_frames, frames) * frame_bytes));
    in.seekg(data_offset);
    for (int64_t f = 0; f < frames; f += chunk_frames) {
      const int64_t n = std::min(chunk_frames, frames - f);
      if (!in.read(reinterpret_cast<char*>(buffer.data()), static_cast<std::streamsize>(n * frame_bytes)))
        return fail("read error in frame " + std::to_string(f + 1) + " at byte " +
                    std::to_string(data_offset + f * frame_bytes));
      decodeFrames(processor, layout.float_storage, buffer.data(), n, layout.points, frame_bytes, count_factor,
                   take.positions.data() + f * rows);
    }
    // An infinite coordinate (in the file, or a huge one times the unit factor) is an error, not a value to write
    // into a converted file; a NaN in any coordinate makes the whole sample missing.
    for (int64_t f = 0; f < frames; ++f) {
      float* column = take.positions.data() + f * rows;
      for (int64_t m = 0; m < layout.points; ++m) {
        float* xyz = column + 3 * m;
        if (std::isinf(xyz[0]) || std::isinf(xyz[1]) || std::isinf(xyz[2]))
          return fail("point " + std::to_string(m + 1) + " ('" + take.labels[static_cast<size_t>(m)] + "') of frame " +
                      std::to_string(first_frame + f) + " (byte " + std::to_string(data_offset + f * frame_bytes) +
                      ") has an infinite coordinate" +
                      (layout.float_storage && factor != 1.0 ? " after conversion to mm" : std::string()));
        if (std::isnan(xyz[0]) || std::isnan(xyz[1]) || std::isnan(xyz[2]))
          xyz[0] = xyz[1] = xyz[2] = std::numeric_limits<float>::quiet_NaN();
      }
    }
  }

  out = std::move(take);
  if (info_out != nullptr) *info_out = std::move(info);
  return Status::success();
}

} // namespace engine
