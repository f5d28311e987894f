// readTakeCsv / writeTakeCsv: exact round trips, the written layout, rate from the time column or "# rate=", and
// errors with line and column.
#include <gtest/gtest.h>

#include <string>

#include "engine/io/c3d_reader.h"
#include "engine/io/csv_take_reader.h"
#include "engine/io/csv_take_writer.h"
#include "shared_data.h"
#include "test_take_io_helpers.h"

namespace {

namespace fs = std::filesystem;
using engine::Take;
using take_test::TempDir;

Take readOk(const fs::path& path) {
  Take take;
  const engine::Status status = engine::readTakeCsv(path, take);
  EXPECT_TRUE(status.ok()) << status.text();
  return take;
}

engine::Status readText(const TempDir& dir, const std::string& text) {
  take_test::writeText(dir / "t.csv", text);
  Take take;
  take.labels = {"untouched"};
  const engine::Status status = engine::readTakeCsv(dir / "t.csv", take);
  if (!status.ok()) {
    EXPECT_EQ(take.labels, std::vector<std::string>{"untouched"});
  }
  return status;
}

TEST(CsvTake, GeneratedTakeRoundTripsExactly) {
  TempDir dir;
  for (const double rate : {120.0, 59.94}) {
    SCOPED_TRACE(rate);
    const Take take = take_test::syntheticTake(7, 400, rate, -3);
    ASSERT_TRUE(engine::writeTakeCsv(dir / "take.csv", take).ok());
    const Take back = readOk(dir / "take.csv");
    EXPECT_EQ(back.labels, take.labels);
    EXPECT_EQ(back.rate, take.rate); // from the time column
    EXPECT_EQ(back.first_frame, 0);  // rows are numbered from 0, whatever the take's own first frame number
    EXPECT_TRUE(take_test::sameBits(take, back));
  }
}

TEST(CsvTake, WrittenLayout) {
  TempDir dir;
  Take take = take_test::syntheticTake(2, 2, 100.0, 5);
  take.labels = {"Nose", "Chin"};
  take.positions.col(1) << 1.5f, -2.0f, 3.25f, 0.1f, 1e-7f, 123456.78f;
  ASSERT_TRUE(engine::writeTakeCsv(dir / "layout.csv", take).ok());
  // Frame 0 of marker 0 is missing in the synthetic take.
  const std::string text = take_test::readText(dir / "layout.csv");
  // the header first (no rate line: the time column gives the rate), frames from 0
  const std::string expected_start = "frame,time,Nose.x,Nose.y,Nose.z,Chin.x,Chin.y,Chin.z\n0,0,,,,";
  EXPECT_EQ(text.substr(0, expected_start.size()), expected_start) << text;
  EXPECT_NE(text.find("\n1,0.01,1.5,-2,3.25,0.100000001,1.00000001e-07,123456.781\n"), std::string::npos) << text;
  EXPECT_EQ(text.find('#'), std::string::npos) << text;
}

TEST(CsvTake, OneFrameTakeKeepsItsRateInACommentAfterTheRows) {
  TempDir dir;
  const Take take = take_test::syntheticTake(2, 1, 59.94, 3);
  ASSERT_TRUE(engine::writeTakeCsv(dir / "one.csv", take).ok());
  const std::string text = take_test::readText(dir / "one.csv");
  EXPECT_EQ(text.rfind("frame,time,", 0), 0u) << text;
  EXPECT_NE(text.find("\n# rate=59.94\n"), std::string::npos) << text;
  const Take back = readOk(dir / "one.csv");
  EXPECT_EQ(back.rate, 59.94);
  EXPECT_EQ(back.frameCount(), 1);
  EXPECT_TRUE(take_test::sameBits(take, back));
}

TEST(CsvTake, OldFilesWithARateLineAndFramesFromOneStillRead) {
  // what convert wrote before: "# rate=" first, frames numbered from the C3D's first frame (1); the rate line wins
  TempDir dir;
  take_test::writeText(dir / "old.csv", "# rate=60\n"
                                        "frame,time,A.x,A.y,A.z\n"
                                        "1,0,1,2,3\n"
                                        "2,0.0166666666667,4,5,6\n"
                                        "3,0.0333333333333,7,8,9\n");
  const Take take = readOk(dir / "old.csv");
  EXPECT_EQ(take.frameCount(), 3);
  EXPECT_EQ(take.rate, 60.0);
  EXPECT_EQ(take.first_frame, 1);
  EXPECT_EQ(take.position(0, 0), Eigen::Vector3f(1, 2, 3)); // frame 0 is the first row
  // the same rows without the rate line: the rounded time column gives exactly 60
  take_test::writeText(dir / "bare.csv", "frame,time,A.x,A.y,A.z\n"
                                         "1,0,1,2,3\n"
                                         "2,0.0166666666667,4,5,6\n"
                                         "3,0.0333333333333,7,8,9\n");
  EXPECT_EQ(readOk(dir / "bare.csv").rate, 60.0);
}

TEST(CsvTake, LabelsWithCommasAndQuotesRoundTrip) {
  TempDir dir;
  Take take = take_test::syntheticTake(3, 4);
  take.labels = {"a,b", "say \"hi\"", "#hash"};
  ASSERT_TRUE(engine::writeTakeCsv(dir / "q.csv", take).ok());
  const Take back = readOk(dir / "q.csv");
  EXPECT_EQ(back.labels, take.labels);
  EXPECT_TRUE(take_test::sameBits(take, back));
}

TEST(CsvTake, RateFromTheTimeColumnWithoutComment) {
  TempDir dir;
  take_test::writeText(dir / "r.csv", "frame,time,A.x,A.y,A.z\r\n"
                                      "1,0.00,1,2,3\r\n"
                                      "2,0.01,,,\r\n"
                                      "\r\n"
                                      "3,0.02,4,,6\r\n");
  const Take take = readOk(dir / "r.csv");
  EXPECT_EQ(take.frameCount(), 3);
  EXPECT_NEAR(take.rate, 100.0, 1e-9);
  EXPECT_EQ(take.first_frame, 1);
  EXPECT_TRUE(take.present(0, 0));
  EXPECT_FALSE(take.present(1, 0));
  EXPECT_FALSE(take.present(2, 0)); // one empty coordinate makes the whole sample missing
  EXPECT_TRUE(take.position(2, 0).array().isNaN().all());
}

TEST(CsvTake, Errors) {
  TempDir dir;
  auto expectError = [&](const std::string& text, const std::string& part) {
    const engine::Status status = readText(dir, text);
    EXPECT_FALSE(status.ok()) << part;
    EXPECT_EQ(status.file, (dir / "t.csv").string());
    EXPECT_NE(status.message.find(part), std::string::npos) << status.message;
  };
  expectError("", "the file is empty (0 bytes)");
  expectError("# only a comment\n", "no header line");
  expectError("frame,t,A.x,A.y,A.z\n", "line 1: expected the header to start with 'frame,time'");
  expectError("frame,time,A.x,A.y\n", "the header has 2 columns after frame,time; expected 3 per marker");
  expectError("frame,time,A.x,A.y,B.z\n", "line 1, column 20: expected 'A.z', found 'B.z'");
  expectError("frame,time,\"A.x,A.y,A.z\n", "unclosed quote");
  expectError("# rate=fast\nframe,time,A.x,A.y,A.z\n", "line 1: '# rate=' is 'fast'");
  expectError("# rate=10\nframe,time,A.x,A.y,A.z\n1,0,1,2,3\n2,0.1,1,2\n", "line 4: 4 fields, but the header has 5");
  expectError("# rate=10\nframe,time,A.x,A.y,A.z\n1,0,1,2,3\n2,0.1,1,2x,3\n",
              "line 4, column 9: A.y is '2x', expected a number");
  expectError("# rate=10\nframe,time,A.x,A.y,A.z\n1.5,0,1,2,3\n", "line 3, column 1: frame is '1.5'");
  expectError("frame,time,A.x,A.y,A.z\n1,0,1,2,3\n", "no frame rate");
  expectError("frame,time,A.x,A.y,A.z\n0,0,1,2,3\n# rate=-5\n", "line 3: '# rate=' is '-5'");
}

TEST(CsvTake, RealC3dThroughCsv) {
  const fs::path vicon = test_support::sharedData("ezc3d-testfiles/Vicon.c3d");
  MOCAPBLEND_REQUIRE_SHARED_DATA(vicon);
  TempDir dir;
  Take take;
  ASSERT_TRUE(engine::readC3d(vicon, take).ok());
  ASSERT_TRUE(engine::writeTakeCsv(dir / "vicon.csv", take).ok());
  const Take back = readOk(dir / "vicon.csv");
  EXPECT_EQ(back.labels, take.labels);
  EXPECT_EQ(back.rate, take.rate);
  EXPECT_EQ(back.first_frame, 0);
  EXPECT_TRUE(take_test::sameBits(take, back));
}

} // namespace
