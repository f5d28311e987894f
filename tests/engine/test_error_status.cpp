// One error convention: the functions that used to return "" or false-plus-a-string now return an engine::Status,
// and where a file is involved its failure names the file (and, as before, the object and the values).
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <csignal>
#include <filesystem>

#include "engine/export/take_output.h"
#include "engine/io/csv_take_reader.h"
#include "engine/io/csv_take_writer.h"
#include "engine/io/trc_writer.h"
#include "engine/project/project.h"
#include "engine/solve/frame_resolve.h"
#include "engine/solve/retarget.h"
#include "temp_dir.h"
#include "write_leftovers.h"
#include "written_sample.h"

namespace {

using test_support::TempDir;

TEST(ErrorStatus, FaceMarkerUvsNameTheProjectAndTheMarkerWithoutOne) {
  engine::Project project;
  project.file = "/work/faces/project.json";
  project.face_markers = {"F01", "F02", "F03"};
  project.marker_uv = {{"F01", {0.25, 0.5}}, {"F03", {0.75, 0.5}}};
  std::vector<Eigen::Vector2d> uvs;
  const engine::Status status = project.faceMarkerUvs(uvs);
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.file, "/work/faces/project.json");
  EXPECT_EQ(status.text(),
            "/work/faces/project.json: face marker \"F02\" has no UV (run `mocapblend place-markers` first)");
  ASSERT_EQ(uvs.size(), 1u) << "the markers before the first without a UV";
  EXPECT_EQ(uvs[0], Eigen::Vector2d(0.25, 0.5));

  project.marker_uv["F02"] = {0.5, 0.5};
  ASSERT_TRUE(project.faceMarkerUvs(uvs).ok());
  EXPECT_EQ(uvs.size(), 3u);
}

TEST(ErrorStatus, CheckOutputNamesTheOutput) {
  engine::TakeOutputOptions options;
  EXPECT_TRUE(engine::checkOutput("out/take.CSV", options).ok());

  const engine::Status format = engine::checkOutput("out/take.fbx", options);
  EXPECT_EQ(format.file, "out/take.fbx");
  EXPECT_EQ(format.message.rfind("unsupported output format \".fbx\" (expected ", 0), 0u) << format.text();

  options.livelink = true;
  EXPECT_EQ(engine::checkOutput("out/take.json", options).text(), "out/take.json: --livelink needs a .csv output");
  options.livelink = false;
  options.tolerance = 0.01;
  EXPECT_EQ(engine::checkOutput("out/take.glb", options).text(),
            "out/take.glb: --tolerance needs a .anim or .json output");
}

TEST(ErrorStatus, TakeWritersNameTheFileWhenTheRowsDoNotFit) {
  TempDir dir;
  engine::Take take;
  take.labels = {"A", "B"};
  take.rate = 100.0;
  take.positions = Eigen::MatrixXf::Zero(3, 4); // 3 rows for 2 labels
  for (const char* name : {"bad.csv", "bad.trc"}) {
    const auto path = dir / name;
    const engine::Status status =
        std::string(name) == "bad.csv" ? engine::writeTakeCsv(path, take) : engine::writeTrc(path, take);
    EXPECT_EQ(status.file, path.string());
    EXPECT_EQ(status.message, "the take has 2 labels but 3 position rows (expected 3 per marker)");
  }
  take.positions = Eigen::MatrixXf::Zero(6, 4);
  take.rate = 0.0;
  const engine::Status rate = engine::writeTakeCsv(dir / "rate.csv", take);
  EXPECT_EQ(rate.file, (dir / "rate.csv").string());
  EXPECT_NE(rate.message.find("Hz is not a positive finite number"), std::string::npos) << rate.text();
}

TEST(ErrorStatus, CsvRateCommentNamesTheFileAndTheLine) {
  TempDir dir;
  const auto file = dir.write("take.csv", "# rate=0\nframe,time,A.x,A.y,A.z\n0,0,1,2,3\n");
  engine::Take take;
  const engine::Status status = engine::readTakeCsv(file, take);
  EXPECT_EQ(status.file, file.string());
  EXPECT_EQ(status.message.rfind("line 1: '# rate=' is ", 0), 0u) << status.text();
}

TEST(ErrorStatus, FrameResolveHasTheSolversMessageAndNoFile) {
  // 2 markers, 1 shape: S is 6 by 2 (neutral, shape); A is 2 by 1
  Eigen::MatrixXd S = Eigen::MatrixXd::Zero(6, 2);
  S(0, 1) = 1.0;
  engine::FrameResolve resolve;
  ASSERT_TRUE(resolve.setup(S, Eigen::MatrixXd::Ones(2, 1), {}).ok());
  Eigen::MatrixXd A = Eigen::MatrixXd::Ones(2, 1);
  A(1, 0) = -1.0;
  const engine::Status status = resolve.setMarkerWeights(A);
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.file, "");
  EXPECT_NE(status.message.find("marker 1 in region 0"), std::string::npos) << status.message;
  EXPECT_TRUE(resolve.ready()) << "the previous weights stay in use";
}

// While it lives, files this process writes are cut at `bytes` and a write past that fails with EFBIG ("File too
// large") instead of raising SIGXFSZ, as `ulimit -f` does to the CLI in tests/cli/test_cli_hostile.cpp.
class FileSizeLimit {
public:
  explicit FileSizeLimit(rlim_t bytes) {
    previous_handler_ = std::signal(SIGXFSZ, SIG_IGN);
    getrlimit(RLIMIT_FSIZE, &previous_);
    rlimit limited = previous_;
    limited.rlim_cur = bytes;
    EXPECT_EQ(setrlimit(RLIMIT_FSIZE, &limited), 0);
  }
  ~FileSizeLimit() {
    setrlimit(RLIMIT_FSIZE, &previous_);
    std::signal(SIGXFSZ, previous_handler_);
  }
  FileSizeLimit(const FileSizeLimit&) = delete;
  FileSizeLimit& operator=(const FileSizeLimit&) = delete;

private:
  rlimit previous_{};
  void (*previous_handler_)(int) = SIG_DFL;
};

TEST(ErrorStatus, WeightCsvNamesTheOutputWhenARowCannotBeWritten) {
  // the weight sink's failure is a Status that names the output, not the take the rows came from
  test_support::WrittenSample sample;
  const engine::RetargetSetup setup = sample.setup();
  const std::filesystem::path take_file = sample.project.takes.front();
  const engine::Take& take = sample.take(take_file);
  const std::filesystem::path out = sample.dir / "weights.csv";
  engine::Status status;
  double done = 0.0;
  {
    const FileSizeLimit limit(4096); // the header fits, the first chunk of rows does not
    status =
        engine::retargetToCsv(setup, take, take_file.string(), out, nullptr, [&](double fraction) { done = fraction; });
  }
  ASSERT_GT(take.frameCount(), 512) << "more than one chunk of rows";
  EXPECT_EQ(done, 0.0) << "the sink stopped the solve at its first chunk, not the file's close after the last";
  EXPECT_EQ(status.file, out.string());
  EXPECT_EQ(status.message, "write failed: File too large") << status.text();
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_EQ(test_support::writeLeftovers(sample.dir.path()), std::vector<std::string>{});
}

} // namespace
