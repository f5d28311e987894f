// Clean localized curves on real captures (docs/RESULTS.md): the AnimFace takes on the ICT rig with quadrant masks,
// set up from scratch with the CLI. Each region solves only the shapes that act in it (the weight on the others is 0
// and they are marked unsolved in the JSON), the localized fit is no worse than the global one, and the default
// regularization takes out most of the frame-to-frame jitter.
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <vector>

#include "animface_project.h"
#include "cli_run.h"
#include "shared_data.h"
#include "temp_dir.h"

namespace {

using test_support::mocapblend;
using test_support::quoted;
using test_support::sharedData;
using test_support::TempDir;

// median over frames of the largest frame-to-frame change of any curve
double jitter(const nlohmann::json& weights) {
  const auto& curves = weights["curves"];
  const size_t frames = curves[0]["values"].size();
  std::vector<double> change;
  for (size_t f = 1; f < frames; ++f) {
    double largest = 0.0;
    for (const auto& c : curves)
      largest = std::max(largest, std::abs(c["values"][f].get<double>() - c["values"][f - 1].get<double>()));
    change.push_back(largest);
  }
  std::nth_element(change.begin(), change.begin() + static_cast<long>(change.size() / 2), change.end());
  return change[change.size() / 2];
}

TEST(CliAnimFaceCurves, RegionsSolveOnlyTheirShapesAndTheCurvesAreClean) {
  MOCAPBLEND_REQUIRE_SHARED_DATA(sharedData("animface-facial-mocap/trc/EyebrowsMoCap.trc"));
  MOCAPBLEND_REQUIRE_SHARED_DATA(sharedData("ict-facekit/generic_neutral_mesh.obj"));
  TempDir dir;
  const std::string problem = test_support::writeAnimFaceProject(
      dir / "animface", sharedData(""), [&](const std::string& args) { return mocapblend(args, dir).code; });
  ASSERT_EQ(problem, "");
  const auto project = dir / "animface/project.json";

  // info prints the influence table, with the excluded pairs marked
  auto run = mocapblend("info " + quoted(project), dir);
  EXPECT_EQ(run.code, 0) << run.out;
  EXPECT_NE(run.out.find("region influence"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("relative to each region's data term"), std::string::npos) << run.out;

  for (const std::string take : {"EyebrowsMoCap", "JawMoCap"}) {
    const auto trc = sharedData(("animface-facial-mocap/trc/" + take + ".trc").c_str());
    const auto solve = [&](const std::string& name, const std::string& options) {
      const auto out = dir / (take + "_" + name + ".json");
      const auto r = mocapblend(
          "retarget " + quoted(project) + " --take " + quoted(trc) + " " + options + " --out " + quoted(out), dir);
      EXPECT_EQ(r.code, 0) << r.err;
      EXPECT_NE(r.out.find(take + ".trc: fit "), std::string::npos) << r.out;
      return nlohmann::json::parse(test_support::readText(out));
    };
    const auto localized = solve("localized", "");
    const auto before = solve("before", "--min-influence 0 --smoothing 0");
    const auto global = solve("global", "--mode global");

    // the unsolved pairs exist, read 0 in every frame; so the weight on shapes below the threshold is 0 <= 2%
    int unsolved = 0;
    for (const auto& c : localized["curves"]) {
      if (c.value("solved", true)) continue;
      ++unsolved;
      for (const auto& v : c["values"])
        ASSERT_EQ(v.get<double>(), 0.0) << c["name"];
    }
    EXPECT_GT(unsolved, 10) << take;
    // the same pairs carried a large share of the weight without region influence
    const size_t frames = before["curves"][0]["values"].size();
    double share_sum = 0.0;
    for (size_t f = 0; f < frames; ++f) {
      double total = 0.0, below = 0.0;
      for (size_t c = 0; c < before["curves"].size(); ++c) {
        const double w = before["curves"][c]["values"][f].get<double>();
        total += w;
        if (!localized["curves"][c].value("solved", true)) below += w;
      }
      share_sum += total > 0.0 ? below / total : 0.0;
    }
    EXPECT_GT(share_sum / static_cast<double>(frames * 4), 0.1) << take; // four regions

    // the localized marker residual is no worse than global's
    const double fit_localized = localized["summary"]["mean_fit_rms_mm"],
                 fit_global = global["summary"]["mean_fit_rms_mm"];
    EXPECT_LE(fit_localized, fit_global) << take;
    EXPECT_EQ(localized["summary"]["region_fit_rms_mm"].size(), 4u);
    // and the defaults take a good part of the jitter out of the plain localized solve (about half on these takes)
    EXPECT_LT(jitter(localized), 0.7 * jitter(before)) << take;
  }
}

} // namespace
