#pragma once
// The weight CSV: `frame,time,<region>/<shape>,...`, one row per take frame (0-based frame index, time = index /
// rate), shortest round-trip digits (std::to_chars; -0 stays "-0"). One writer for both paths: retargetToCsv()
// streams a take's chunks through it, writeWeightsCsv() writes a solve held in memory (`batch`), byte for byte alike.
#include <Eigen/Core>
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "engine/core/status.h"
#include "engine/solve/take_weights.h"

namespace engine {

class WeightsCsvStream {
public:
  // Writes the header line.
  WeightsCsvStream(std::ostream& out, const std::vector<std::string>& region_names,
                   const std::vector<std::string>& shape_names, double rate);
  // Appends one row per column of W, frames first, first + 1, ...: W is (#regions*#shapes) by count, region-major.
  // @return false when the stream has failed
  bool write(int first, const Eigen::MatrixXd& W);

private:
  void append(double value);
  std::ostream& out_;
  double rate_;
  std::string line_;
};

// Writes a whole solve, atomically.
// @return ok, or a failure naming `path` (write error); on failure the old file is untouched.
Status writeWeightsCsv(const std::filesystem::path& path, const TakeWeights& weights);

} // namespace engine
