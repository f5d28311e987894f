// retargetTargets: solving a take from the targets frameTargets() stabilized once gives retargetTake()'s weights and
// summary bit for bit: on the bundled sample's takes (both regions layouts), and on a take whose frames cannot all be
// stabilized or lack markers, across the 512-frame chunk boundary.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "engine/project/project.h"
#include "engine/solve/frame_targets.h"
#include "engine/solve/retarget.h"
#include "written_sample.h"

namespace {

using test_support::WrittenSample;

struct Solved {
  engine::Status status;
  Eigen::MatrixXd W;
  engine::RetargetSummary summary;
};

engine::WeightSink collect(Eigen::MatrixXd& W) {
  return [&W](int first, const Eigen::MatrixXd& chunk) {
    if (W.cols() < first + chunk.cols()) W.conservativeResize(chunk.rows(), first + chunk.cols());
    W.middleCols(first, chunk.cols()) = chunk;
    return engine::Status::success();
  };
}

Solved streamed(const engine::RetargetSetup& setup, const engine::Take& take) {
  Solved out;
  out.status = engine::retargetTake(setup, take, "take.c3d", collect(out.W), &out.summary);
  return out;
}

Solved fromTargets(const engine::RetargetSetup& setup, const engine::Take& take) {
  Solved out;
  engine::FrameTargets targets;
  out.status = engine::frameTargets(setup, take, "take.c3d", targets);
  if (out.status) out.status = engine::retargetTargets(setup, targets, "take.c3d", collect(out.W), &out.summary);
  return out;
}

template <class T>
bool sameBits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

// Every weight and every field of the summary, to the bit (NaNs included).
void expectIdentical(const Solved& a, const Solved& b, const std::string& what) {
  SCOPED_TRACE(what);
  ASSERT_EQ(a.status.ok(), b.status.ok()) << a.status.text() << " / " << b.status.text();
  EXPECT_EQ(a.status.text(), b.status.text());
  ASSERT_EQ(a.W.rows(), b.W.rows());
  ASSERT_EQ(a.W.cols(), b.W.cols());
  // memcmp must not get the null data() of an empty matrix (a refused solve), even for 0 bytes (UBSan).
  // (braces: EXPECT_EQ is an if/else of its own, -Wdangling-else under -Werror)
  if (a.W.size() > 0) {
    EXPECT_EQ(std::memcmp(a.W.data(), b.W.data(), static_cast<size_t>(a.W.size()) * sizeof(double)), 0);
  }
  const engine::RetargetSummary &x = a.summary, &y = b.summary;
  EXPECT_EQ(x.frames, y.frames);
  EXPECT_EQ(x.unsolved_frames, y.unsolved_frames);
  EXPECT_EQ(x.too_few_head_frames, y.too_few_head_frames);
  EXPECT_EQ(x.collinear_head_frames, y.collinear_head_frames);
  EXPECT_EQ(x.iteration_limit_solves, y.iteration_limit_solves);
  EXPECT_EQ(std::memcmp(&x.mean_fit_rms, &y.mean_fit_rms, sizeof(double)), 0);
  EXPECT_TRUE(sameBits(x.region_fit_rms, y.region_fit_rms));
  EXPECT_EQ(x.region_fit_frames, y.region_fit_frames);
  EXPECT_EQ(x.unsolved_frame_indices, y.unsolved_frame_indices);
  EXPECT_TRUE(sameBits(x.head_rms, y.head_rms));
}

// Face marker q of frame f, missing (all three coordinates), as the readers store an occlusion.
void occlude(engine::Take& take, int frame, int marker) {
  take.positions.block<3, 1>(3 * marker, frame).setConstant(engine::Take::kMissing);
}

int column(const engine::Take& take, const std::string& label) {
  const int index = take.markerIndex(label);
  EXPECT_GE(index, 0) << label;
  return index;
}

/* The performance take, stretched past one chunk and broken on purpose (frames 0-based):

     frame    0      3       20     30..40      50       509..515      700..
              |      |       |      |           |        |             |
     head     1 vis  ok      line   ok          ok       1 visible     ok
     face     ok     ok      ok     6 missing   x only   ok            every other frame: marker 0 missing

   Frame 0 cannot be stabilized (the leading frames repeat the neutral), 20's visible head markers are collinear, 50
   has a face marker with a finite x but no y, z (present, but a non-finite target: the solver refuses the frame),
   and 509-515 straddle the first chunk's end. */
engine::Take brokenTake(const engine::Take& performance, const engine::Project& project) {
  engine::Take take = performance;
  const int frames = performance.frameCount();
  take.positions.resize(Eigen::NoChange, 2 * frames);
  take.positions << performance.positions, performance.positions.rowwise().reverse();
  std::vector<int> head, face;
  for (const std::string& name : project.head_markers)
    head.push_back(column(take, name));
  for (const std::string& name : project.face_markers)
    face.push_back(column(take, name));
  for (const int f : {0, 509, 510, 511, 512, 513, 514, 515})
    for (size_t h = 1; h < head.size(); ++h)
      occlude(take, f, head[h]);
  for (size_t h = 0; h < head.size(); ++h) // on one line through the first head marker
    take.positions.block<3, 1>(3 * head[h], 20) =
        take.position(20, head[0]) + static_cast<float>(h) * Eigen::Vector3f(10.0f, 5.0f, 2.0f);
  for (int f = 30; f <= 40; ++f)
    for (int q = 0; q < 6; ++q)
      occlude(take, f, face[static_cast<size_t>(q)]);
  take.positions.block<2, 1>(3 * face[7] + 1, 50).setConstant(engine::Take::kMissing);
  for (int f = 700; f < take.frameCount(); f += 2)
    occlude(take, f, face[0]);
  return take;
}

TEST(RetargetTargets, EqualsRetargetTakeOnTheSamplesTakes) {
  WrittenSample s;
  engine::RetargetOverrides global;
  global.mode = engine::SolveMode::global;
  std::vector<std::filesystem::path> takes = s.project.takes;
  takes.push_back(s.project.basis_neutral.take);
  for (const engine::RetargetOverrides& overrides : {engine::RetargetOverrides{}, global}) {
    const engine::RetargetSetup setup = s.setup(overrides);
    for (const std::filesystem::path& path : takes) {
      const engine::Take& take = s.take(path);
      const Solved a = streamed(setup, take), b = fromTargets(setup, take);
      ASSERT_TRUE(a.status.ok()) << a.status.text();
      EXPECT_EQ(a.summary.frames, take.frameCount());
      expectIdentical(a, b, path.filename().string() + (overrides.mode ? " global" : " localized"));
    }
  }
}

TEST(RetargetTargets, EqualsRetargetTakeWhereFramesCannotBeStabilizedOrLackMarkers) {
  WrittenSample s;
  const engine::RetargetSetup setup = s.setup();
  const engine::Take take = brokenTake(s.take(s.project.takes.front()), s.project);
  ASSERT_GT(take.frameCount(), 1024) << "three chunks";
  const Solved a = streamed(setup, take), b = fromTargets(setup, take);
  ASSERT_TRUE(a.status.ok()) << a.status.text();
  // the take is as broken as drawn: 0 and 509-515 too few head markers, 20 collinear, 50 refused by the solver
  EXPECT_EQ(a.summary.too_few_head_frames, 8);
  EXPECT_EQ(a.summary.collinear_head_frames, 1);
  EXPECT_EQ(a.summary.unsolved_frames, 10);
  EXPECT_TRUE(std::isnan(a.summary.head_rms[0]));
  EXPECT_EQ(a.W.col(0), Eigen::VectorXd::Zero(a.W.rows())) << "a leading unsolved frame is the neutral";
  expectIdentical(a, b, "broken take");

  // Without head markers nothing is stabilized: no head RMS, every frame aligned as it is.
  s.project.head_markers.clear();
  const engine::RetargetSetup unstabilized = s.setup();
  const Solved c = streamed(unstabilized, take), d = fromTargets(unstabilized, take);
  ASSERT_TRUE(c.status.ok()) << c.status.text();
  EXPECT_TRUE(c.summary.head_rms.empty());
  expectIdentical(c, d, "no head markers");
}

TEST(RetargetTargets, RefusesWhatRetargetTakeRefuses) {
  WrittenSample s;
  const engine::RetargetSetup setup = s.setup();
  engine::Take take = s.take(s.project.takes.front());
  // a marker the take lacks entirely: the same error, naming the take, from frameTargets
  engine::Take renamed = take;
  renamed.labels[static_cast<size_t>(column(renamed, s.project.face_markers[3]))] = "elsewhere";
  expectIdentical(streamed(setup, renamed), fromTargets(setup, renamed), "missing marker");
  EXPECT_NE(fromTargets(setup, renamed).status.text().find("take.c3d"), std::string::npos);
  // no frame rate
  take.rate = 0.0;
  expectIdentical(streamed(setup, take), fromTargets(setup, take), "no rate");
  // a sink that stops: its Status as it is, naming the output it could not write, from both solves
  take.rate = 60.0;
  engine::FrameTargets targets;
  ASSERT_TRUE(engine::frameTargets(setup, take, "take.c3d", targets).ok());
  const auto stop = [](int, const Eigen::MatrixXd&) { return engine::Status::failure("weights.csv", "disk full"); };
  EXPECT_EQ(engine::retargetTargets(setup, targets, "take.c3d", stop).text(), "weights.csv: disk full");
  EXPECT_EQ(engine::retargetTake(setup, take, "take.c3d", stop).text(), "weights.csv: disk full");
}

TEST(RetargetTargets, TargetsOfAnotherSetUpAreAnErrorNamingTheTake) {
  WrittenSample s;
  const engine::RetargetSetup setup = s.setup();
  const engine::Take& take = s.take(s.project.takes.front());
  engine::FrameTargets targets;
  ASSERT_TRUE(engine::frameTargets(setup, take, "take.c3d", targets).ok());
  engine::RetargetSetup fewer = setup;
  fewer.face_markers.pop_back();
  fewer.S.conservativeResize(fewer.S.rows() - 3, Eigen::NoChange);
  fewer.A.conservativeResize(fewer.A.rows() - 1, Eigen::NoChange);
  Eigen::MatrixXd W;
  const engine::Status status = engine::retargetTargets(fewer, targets, "take.c3d", collect(W));
  EXPECT_FALSE(status.ok());
  EXPECT_EQ(status.file, "take.c3d");
  EXPECT_NE(status.message.find("do not fit the solve set-up"), std::string::npos) << status.message;
  // stabilized targets for a set-up without stabilization (or the other way round) do not fit either
  engine::RetargetSetup unstabilized = setup;
  unstabilized.stabilizer = engine::HeadStabilizer();
  EXPECT_FALSE(engine::retargetTargets(unstabilized, targets, "take.c3d", collect(W)).ok());
}

TEST(FrameTargets, ReportsProgressAndStopsWhenCancelled) {
  WrittenSample s;
  const engine::RetargetSetup setup = s.setup();
  const engine::Take& take = s.take(s.project.takes.front());
  ASSERT_GT(take.frameCount(), 512);
  std::vector<double> fractions;
  engine::FrameTargets targets;
  ASSERT_TRUE(engine::frameTargets(setup, take, "take.c3d", targets, [&](double f) { fractions.push_back(f); }).ok());
  ASSERT_EQ(fractions.size(), 2u) << "every 512 frames";
  EXPECT_EQ(fractions.back(), 1.0);
  int asked = 0;
  const engine::Status cancelled =
      engine::frameTargets(setup, take, "take.c3d", targets, {}, [&] { return ++asked > 1; });
  EXPECT_EQ(cancelled.text(), "take.c3d: cancelled");
  EXPECT_EQ(asked, 2) << "asked before each chunk, stopped before the second";
}

} // namespace
