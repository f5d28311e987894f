#include "engine/io/c3d_writer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "c3d_codec.h"
#include "engine/io/atomic_file.h"

namespace engine {

namespace {

using detail::kC3dBlockBytes;

constexpr int kLabelsPerParameter = 255; // a dimension is one byte

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", value);
  return text;
}

// [SECTION] Parameter section

// Appends groups and parameters in the C3D entry format: int8 name length, int8 id (-group / +group of the
// parameter), name, int16 offset to the next entry, content. The last entry gets offset 0.
class ParameterSection {
public:
  explicit ParameterSection(C3dProcessor processor) : processor_(processor) {}

  void group(int id, const std::string& name) {
    begin(-id, name);
    bytes_.push_back(0); // no description
  }
  void int16s(int group_id, const std::string& name, const std::vector<uint16_t>& values, bool scalar) {
    std::vector<unsigned char> data(values.size() * 2);
    for (size_t i = 0; i < values.size(); ++i)
      detail::c3dStoreU16(&data[2 * i], values[i], processor_);
    parameter(group_id, name, 2, scalar ? std::vector<int>{} : std::vector<int>{int(values.size())}, data);
  }
  void float1(int group_id, const std::string& name, float value) {
    std::vector<unsigned char> data(4);
    detail::c3dStoreFloat(data.data(), value, processor_);
    parameter(group_id, name, 4, {}, data);
  }
  // Strings padded with spaces to one common length (at least 1: zero-length strings trip up some readers).
  void strings(int group_id, const std::string& name, const std::vector<std::string>& values, bool scalar) {
    size_t length = 1;
    for (const std::string& v : values)
      length = std::max(length, v.size());
    std::vector<unsigned char> data;
    for (const std::string& v : values) {
      data.insert(data.end(), v.begin(), v.end());
      data.insert(data.end(), length - v.size(), ' ');
    }
    parameter(group_id, name, -1,
              scalar ? std::vector<int>{int(length)} : std::vector<int>{int(length), int(values.size())}, data);
  }

  // The section padded to whole blocks, its 4-byte header filled in.
  std::vector<unsigned char> finish() {
    if (last_offset_ != std::string::npos) detail::c3dStoreU16(&bytes_[last_offset_], 0, processor_);
    bytes_.push_back(0); // end marker for readers that ignore the zero offset
    const size_t blocks = (bytes_.size() + kC3dBlockBytes - 1) / kC3dBlockBytes;
    bytes_.resize(blocks * kC3dBlockBytes, 0);
    bytes_[0] = 1;
    bytes_[1] = 0x50;
    bytes_[2] = static_cast<unsigned char>(std::min<size_t>(blocks, 255));
    bytes_[3] = static_cast<unsigned char>(processor_);
    return std::move(bytes_);
  }
  size_t blocks() const { return (bytes_.size() + 1 + kC3dBlockBytes - 1) / kC3dBlockBytes; }

  // Offset of the data of the most recent parameter (to patch DATA_START once the section size is known).
  size_t lastDataOffset() const { return last_data_; }
  void patchU16(size_t offset, uint16_t value) { detail::c3dStoreU16(&bytes_[offset], value, processor_); }

private:
  void begin(int id, const std::string& name) {
    closePrevious();
    bytes_.push_back(static_cast<unsigned char>(name.size()));
    bytes_.push_back(static_cast<unsigned char>(static_cast<int8_t>(id)));
    bytes_.insert(bytes_.end(), name.begin(), name.end());
    last_offset_ = bytes_.size();
    bytes_.push_back(0);
    bytes_.push_back(0);
  }
  void parameter(int group_id, const std::string& name, int type, const std::vector<int>& dims,
                 const std::vector<unsigned char>& data) {
    begin(group_id, name);
    bytes_.push_back(static_cast<unsigned char>(static_cast<int8_t>(type)));
    bytes_.push_back(static_cast<unsigned char>(dims.size()));
    for (int d : dims)
      bytes_.push_back(static_cast<unsigned char>(d));
    last_data_ = bytes_.size();
    bytes_.insert(bytes_.end(), data.begin(), data.end());
    bytes_.push_back(0); // no description
  }
  // The offset word counts from itself to the next entry.
  void closePrevious() {
    if (last_offset_ == std::string::npos) return;
    detail::c3dStoreU16(&bytes_[last_offset_], static_cast<uint16_t>(bytes_.size() - last_offset_), processor_);
  }

  C3dProcessor processor_;
  std::vector<unsigned char> bytes_ = std::vector<unsigned char>(4, 0);
  size_t last_offset_ = std::string::npos;
  size_t last_data_ = 0;
};

std::vector<uint16_t> splitWords(int64_t value) {
  return {static_cast<uint16_t>(value & 0xFFFF), static_cast<uint16_t>((value >> 16) & 0xFFFF)};
}

// [SECTION] Validation

Status validate(const std::string& file, const Take& take, const C3dWriteOptions& options) {
  auto fail = [&](const std::string& message) { return Status::failure(file, message); };
  const int64_t markers = take.markerCount();
  if (take.positions.rows() != 3 * markers)
    return fail("the take has " + std::to_string(markers) + " labels but " + std::to_string(take.positions.rows()) +
                " position rows (expected 3 per marker)");
  if (markers > 65535) return fail("the take has " + std::to_string(markers) + " markers; C3D holds at most 65535");
  if (take.frameCount() == 0) return fail("the take has no frames; a C3D file needs at least one");
  if (!(std::isfinite(take.rate) && take.rate > 0.0 && take.rate < 1e30))
    return fail("the take's rate " + number(take.rate) + " Hz is not a positive finite number");
  if (take.first_frame < 0)
    return fail("the take's first frame is " + std::to_string(take.first_frame) + "; C3D frame numbers are >= 0");
  if (int64_t(take.first_frame) + take.frameCount() - 1 > std::numeric_limits<uint32_t>::max())
    return fail("the take's last frame does not fit the 32-bit TRIAL:ACTUAL_END_FIELD");
  for (int64_t m = 0; m < markers; ++m)
    if (take.labels[m].size() > 255)
      return fail("marker " + std::to_string(m) + " label is " + std::to_string(take.labels[m].size()) +
                  " bytes; C3D labels hold at most 255");
  if (!options.float_storage && !(std::isfinite(options.int_scale) && options.int_scale > 0.0f))
    return fail("int16 storage needs a positive scale, got " + number(options.int_scale));

  const double scale = options.int_scale;
  const double limit = options.processor == C3dProcessor::kDec ? detail::kC3dDecFloatMax : 3.4e38;
  static const char* kAxis[] = {"x", "y", "z"};
  for (int64_t f = 0; f < take.frameCount(); ++f) {
    const float* column = take.positions.data() + f * 3 * markers;
    for (int64_t m = 0; m < markers; ++m) {
      const float* p = column + 3 * m;
      if (std::isnan(p[0]) || std::isnan(p[1]) || std::isnan(p[2])) continue; // missing
      for (int k = 0; k < 3; ++k) {
        const bool storable = std::isfinite(p[k]) && std::abs(p[k]) < limit;
        const bool fits = options.float_storage || std::abs(std::nearbyint(double(p[k]) / scale)) <= 32767.0;
        if (storable && fits) continue;
        // Only now build the message: this loop visits every sample of hour-long takes.
        const std::string where = "marker '" + take.labels[m] + "' (index " + std::to_string(m) + ") frame " +
                                  std::to_string(f) + ": " + kAxis[k] + " = " + number(p[k]) + " mm";
        if (!storable)
          return fail(where + " cannot be stored as a " + std::string(c3dProcessorName(options.processor)) + " float");
        return fail(where + " does not fit int16 storage with scale " + number(scale) + " (at most +-" +
                    number(32767.0 * scale) + " mm)");
      }
    }
  }
  return Status::success();
}

} // namespace

Status writeC3d(const std::filesystem::path& path, const Take& take, const C3dWriteOptions& options) {
  const std::string file = path.string();
  if (Status status = validate(file, take, options); !status) return status;

  const C3dProcessor processor = options.processor;
  const int64_t markers = take.markerCount();
  const int64_t frames = take.frameCount();
  const int64_t first = take.first_frame;
  const int64_t last = first + frames - 1;
  const float scale = options.float_storage ? -1.0f : options.int_scale;
  const float rate = static_cast<float>(take.rate);

  // [SECTION] Parameters
  enum Group { kPoint = 1, kAnalog = 2, kTrial = 3 };
  ParameterSection section(processor);
  section.group(kPoint, "POINT");
  section.int16s(kPoint, "USED", {static_cast<uint16_t>(markers)}, true);
  if (frames <= 32767)
    section.int16s(kPoint, "FRAMES", {static_cast<uint16_t>(frames)}, true);
  else
    section.float1(kPoint, "FRAMES", static_cast<float>(frames)); // long takes: the convention is a float
  section.float1(kPoint, "SCALE", scale);
  section.float1(kPoint, "RATE", rate);
  section.int16s(kPoint, "DATA_START", {0}, true);
  const size_t data_start_at = section.lastDataOffset();
  section.strings(kPoint, "UNITS", {"mm"}, true);
  for (int64_t begin = 0, part = 1; begin < markers || part == 1; begin += kLabelsPerParameter, ++part) {
    const int64_t end = std::min<int64_t>(markers, begin + kLabelsPerParameter);
    const std::vector<std::string> labels(take.labels.begin() + begin, take.labels.begin() + end);
    const std::string suffix = part == 1 ? "" : std::to_string(part);
    section.strings(kPoint, "LABELS" + suffix, labels, false);
    section.strings(kPoint, "DESCRIPTIONS" + suffix, std::vector<std::string>(labels.size()), false);
  }
  section.group(kAnalog, "ANALOG");
  section.int16s(kAnalog, "USED", {0}, true);
  section.float1(kAnalog, "RATE", rate);
  section.group(kTrial, "TRIAL");
  section.int16s(kTrial, "ACTUAL_START_FIELD", splitWords(first), false);
  section.int16s(kTrial, "ACTUAL_END_FIELD", splitWords(last), false);
  const size_t parameter_blocks = section.blocks();
  if (parameter_blocks > 255)
    return Status::failure(file, "the parameter section would need " + std::to_string(parameter_blocks) +
                                     " blocks (too many or too long labels); C3D allows 255");
  const int data_block = 2 + static_cast<int>(parameter_blocks);
  section.patchU16(data_start_at, static_cast<uint16_t>(data_block));
  const std::vector<unsigned char> parameter_bytes = section.finish();

  // [SECTION] Header
  std::vector<unsigned char> header(kC3dBlockBytes, 0);
  auto word = [&](int index, uint16_t value) { detail::c3dStoreU16(&header[2 * (index - 1)], value, processor); };
  header[0] = 2; // parameter section at block 2
  header[1] = 0x50;
  word(2, static_cast<uint16_t>(markers));
  word(3, 0); // analog samples per frame
  word(4, static_cast<uint16_t>(std::min<int64_t>(first, 65535)));
  word(5, static_cast<uint16_t>(std::min<int64_t>(last, 65535))); // 65535: see TRIAL:ACTUAL_END_FIELD
  word(6, 0);                                                     // maximum interpolation gap
  detail::c3dStoreFloat(&header[12], scale, processor);
  word(9, static_cast<uint16_t>(data_block));
  word(10, 1); // analog samples per channel per frame
  detail::c3dStoreFloat(&header[20], rate, processor);
  word(150, 12345); // event labels are 4 characters long

  // [SECTION] Data
  const bool float_storage = options.float_storage;
  const double int_scale = options.int_scale;
  const int64_t word_bytes = float_storage ? 4 : 2;
  const int64_t frame_bytes = 4 * markers * word_bytes;
  return writeFileAtomically(
      path,
      [&](std::ostream& stream) -> std::string {
        stream.write(reinterpret_cast<const char*>(header.data()), kC3dBlockBytes);
        stream.write(reinterpret_cast<const char*>(parameter_bytes.data()),
                     static_cast<std::streamsize>(parameter_bytes.size()));
        const int64_t chunk_frames = std::max<int64_t>(1, (int64_t(4) << 20) / std::max<int64_t>(1, frame_bytes));
        std::vector<unsigned char> buffer;
        for (int64_t f0 = 0; f0 < frames && frame_bytes > 0; f0 += chunk_frames) {
          const int64_t n = std::min(chunk_frames, frames - f0);
          buffer.assign(static_cast<size_t>(n * frame_bytes), 0);
          unsigned char* p = buffer.data();
          for (int64_t f = f0; f < f0 + n; ++f) {
            const float* column = take.positions.data() + f * 3 * markers;
            for (int64_t m = 0; m < markers; ++m, p += 4 * word_bytes) {
              const float* xyz = column + 3 * m;
              const bool missing = std::isnan(xyz[0]) || std::isnan(xyz[1]) || std::isnan(xyz[2]);
              if (float_storage) {
                for (int k = 0; k < 3; ++k)
                  detail::c3dStoreFloat(p + 4 * k, missing ? 0.0f : xyz[k], processor);
                detail::c3dStoreFloat(p + 12, missing ? -1.0f : 0.0f, processor);
              } else {
                for (int k = 0; k < 3; ++k) {
                  const double counts = missing ? 0.0 : std::nearbyint(double(xyz[k]) / int_scale);
                  detail::c3dStoreI16(p + 2 * k, static_cast<int16_t>(counts), processor);
                }
                detail::c3dStoreI16(p + 6, missing ? int16_t(-1) : int16_t(0), processor);
              }
            }
          }
          stream.write(reinterpret_cast<const char*>(buffer.data()), static_cast<std::streamsize>(buffer.size()));
          if (!stream) return writeFailure() + " (in frame " + std::to_string(f0) + ")";
        }
        // Pad the data to whole blocks, as most writers do.
        const int64_t data_bytes = frames * frame_bytes;
        const int64_t padding = (kC3dBlockBytes - data_bytes % kC3dBlockBytes) % kC3dBlockBytes;
        const std::vector<char> zeros(static_cast<size_t>(padding), 0);
        stream.write(zeros.data(), static_cast<std::streamsize>(zeros.size()));
        return std::string();
      },
      /*binary=*/true);
}

} // namespace engine
