// Replays every input the fuzzers found (tests/fuzz/regressions/<kind>/*) through the reader of its kind, as the
// fuzz target does: each must give a Status, not a crash (under the ASan build: no sanitizer report either).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "../fuzz/fuzz_input.h"

namespace {

namespace fs = std::filesystem;

TEST(FuzzRegressions, EveryFoundInputReadsWithoutCrashing) {
  const fs::path root = fs::path(MOCAPBLEND_SOURCE_DIR) / "tests" / "fuzz" / "regressions";
  int replayed = 0;
  for (const char* kind : fuzz::kKinds) {
    std::error_code ec;
    for (fs::directory_iterator it(root / kind, ec), end; !ec && it != end; it.increment(ec)) {
      if (!it->is_regular_file()) continue;
      std::ifstream in(it->path(), std::ios::binary);
      const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      SCOPED_TRACE(it->path().string());
      EXPECT_EQ(fuzz::readOne(kind, bytes.data(), bytes.size()), 0);
      ++replayed;
    }
  }
  RecordProperty("replayed", replayed);
}

} // namespace
