#include "engine/export/weights_csv_writer.h"

#include <charconv>

#include "engine/io/atomic_file.h"

namespace engine {

WeightsCsvStream::WeightsCsvStream(std::ostream& out, const std::vector<std::string>& region_names,
                                   const std::vector<std::string>& shape_names, double rate)
    : out_(out), rate_(rate) {
  line_ = "frame,time";
  for (const auto& region : region_names)
    for (const auto& shape : shape_names) {
      line_.push_back(',');
      line_ += region;
      line_.push_back('/');
      line_ += shape;
    }
  line_.push_back('\n');
  out_ << line_;
}

void WeightsCsvStream::append(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  line_.push_back(',');
  line_.append(buffer, result.ptr);
}

bool WeightsCsvStream::write(int first, const Eigen::MatrixXd& W) {
  for (Eigen::Index j = 0; j < W.cols(); ++j) {
    const int frame = first + static_cast<int>(j);
    line_ = std::to_string(frame);
    append(frame / rate_);
    for (Eigen::Index r = 0; r < W.rows(); ++r)
      append(W(r, j));
    line_.push_back('\n');
    out_ << line_;
  }
  return static_cast<bool>(out_);
}

Status writeWeightsCsv(const std::filesystem::path& path, const TakeWeights& weights) {
  return writeFileAtomically(path, [&](std::ostream& stream) -> std::string {
    WeightsCsvStream csv(stream, weights.region_names, weights.shape_names, weights.rate);
    return csv.write(0, weights.W) ? "" : writeFailure();
  });
}

} // namespace engine
