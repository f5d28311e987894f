#pragma once
// Shared helpers for the take reader/writer tests (C3D, TRC, CSV): temporary folders, synthetic takes, byte files.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <unistd.h>
#include <vector>

#include "engine/io/take.h"

namespace take_test {

namespace fs = std::filesystem;

// A fresh temporary folder per test, removed at the end.
class TempDir {
public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() / ("mocapblend_takeio_" + std::string(info->test_suite_name()) + "_" +
                                         std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  fs::path operator/(const std::string& name) const { return path_ / name; }
  const fs::path& path() const { return path_; }

private:
  fs::path path_;
};

inline std::vector<unsigned char> readBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<unsigned char>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline void writeBytes(const fs::path& path, const std::vector<unsigned char>& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

inline void writeText(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
}

inline std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Missing samples (marker x frame pairs) of `take`.
inline int64_t missingSamples(const engine::Take& take) {
  int64_t missing = 0;
  for (int f = 0; f < take.frameCount(); ++f)
    for (int m = 0; m < take.markerCount(); ++m)
      missing += take.present(f, m) ? 0 : 1;
  return missing;
}

// A take with smooth, non-trivial float coordinates (fractions that are not short decimals, negative values, a
// wide range of magnitudes) and a deterministic pattern of missing samples: every 7th (frame + 3*marker) sample
// and all of marker 1 in frames 10..19.
inline engine::Take syntheticTake(int markers, int frames, double rate = 120.0, int first_frame = 1,
                                  uint32_t seed = 7) {
  engine::Take take;
  take.rate = rate;
  take.first_frame = first_frame;
  for (int m = 0; m < markers; ++m)
    take.labels.push_back("Marker_" + std::to_string(m) + (m % 3 == 0 ? ":L" : ""));
  take.positions.resize(3 * markers, frames);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> jitter(-1.0f, 1.0f);
  for (int f = 0; f < frames; ++f) {
    for (int m = 0; m < markers; ++m) {
      const bool missing = (f + 3 * m) % 7 == 0 || (m == 1 && f >= 10 && f < 20);
      for (int k = 0; k < 3; ++k) {
        const float base = 150.0f * std::sin(0.01f * f + 0.7f * m + 1.3f * k) + 400.0f * (k - 1);
        take.positions(3 * m + k, f) = missing ? engine::Take::kMissing : base + jitter(rng) / 3.0f;
      }
    }
  }
  return take;
}

// Positions equal bit for bit, NaN matching NaN; reports the first difference.
inline ::testing::AssertionResult sameBits(const engine::Take& expected, const engine::Take& actual) {
  if (expected.positions.rows() != actual.positions.rows() || expected.positions.cols() != actual.positions.cols())
    return ::testing::AssertionFailure() << "size " << actual.positions.rows() << "x" << actual.positions.cols()
                                         << ", expected " << expected.positions.rows() << "x"
                                         << expected.positions.cols();
  for (Eigen::Index f = 0; f < expected.positions.cols(); ++f) {
    for (Eigen::Index r = 0; r < expected.positions.rows(); ++r) {
      const float a = expected.positions(r, f);
      const float b = actual.positions(r, f);
      if (std::isnan(a) && std::isnan(b)) continue;
      uint32_t bits_a = 0;
      uint32_t bits_b = 0;
      std::memcpy(&bits_a, &a, 4);
      std::memcpy(&bits_b, &b, 4);
      if (bits_a != bits_b)
        return ::testing::AssertionFailure() << "row " << r << " frame " << f << ": " << b << ", expected " << a;
    }
  }
  return ::testing::AssertionSuccess();
}

} // namespace take_test
