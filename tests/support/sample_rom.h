#pragma once
// SampleRom: the sample project in a temporary folder with its rig loaded, and synthetic range-of-motion takes made
// from the sample rig whose holds are known (an actor larger than the rig, per-shape amplitudes 0.7-1.3, head motion,
// noise, the shapes in shuffled order). Shared by the engine's suggest-basis tests and the studio's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "engine/io/trc_writer.h"
#include "engine/project/project.h"
#include "engine/project/rig.h"
#include "engine/sample/sample_head.h"
#include "engine/sample/sample_markers.h"
#include "engine/sample/sample_project.h"
#include "engine/sample/synthetic_take.h"
#include "temp_dir.h"

namespace test_support {

struct Hold {
  int first = 0, last = 0;
};

// The sample project written to a temporary folder, with its rig loaded and its markers' vertices.
struct SampleRom {
  TempDir dir;
  engine::Project project;
  engine::Rig rig;
  std::vector<engine::SyntheticMarker> markers;

  SampleRom() {
    EXPECT_TRUE(engine::writeSampleProject(dir.path()).ok());
    EXPECT_TRUE(engine::readProject(dir / "project.json", project).ok());
    EXPECT_TRUE(engine::loadRig(project.rig, rig).ok());
    // the sample project's head resolution (sample_project.cpp)
    engine::SampleHeadOptions options;
    options.columns = 96;
    options.rings = 72;
    const engine::SampleHead head = engine::makeSampleHead(options);
    EXPECT_EQ(head.neutral.vertexCount(), rig.vertexCount());
    // The sample's closed lips are two sheets of vertices with the same positions and UVs along the seam: a UV there
    // names either lip. A marker on the seam gets the UV of a point just inside one of its own vertex's triangles
    // (0.1% of the way to the centre), as a real marker on that lip would.
    const engine::Mesh& mesh = head.neutral;
    for (const auto& m : engine::sampleMarkerVertices(head)) {
      markers.push_back({m.name, m.vertex});
      bool on_seam = false;
      for (int v = 0; v < mesh.vertexCount() && !on_seam; ++v)
        on_seam = v != m.vertex && (mesh.V.row(v) - mesh.V.row(m.vertex)).norm() < 1e-5f;
      if (m.rigid || !on_seam) continue;
      for (int f = 0; f < mesh.faceCount(); ++f)
        if (mesh.face_material[f] == 0 && (mesh.F.row(f).array() == m.vertex).any()) {
          Eigen::Vector2d centre = Eigen::Vector2d::Zero();
          for (int c = 0; c < 3; ++c)
            centre += mesh.UV.row(mesh.FUV(f, c)).cast<double>().transpose() / 3.0;
          project.marker_uv[m.name] = 0.999 * m.uv.cast<double>() + 0.001 * centre;
          break;
        }
    }
  }

  // A range-of-motion take: 30 rest frames, then per shape (shuffled) a ramp up, a hold at amplitude 0.7-1.3, a ramp
  // down and rest. Writes it as `name` and returns each shape's hold (inclusive frames within 10% of the amplitude),
  // in rig order.
  std::vector<Hold> writeRom(const std::string& name, double millimetres_per_unit, double noise_mm, unsigned seed) {
    constexpr int kRest = 30, kRamp = 18, kHold = 30, kGap = 12;
    const int shapes = rig.shapeCount();
    std::vector<int> order(shapes);
    for (int i = 0; i < shapes; ++i)
      order[i] = i;
    std::mt19937 random(seed);
    std::shuffle(order.begin(), order.end(), random);
    std::uniform_real_distribution<double> amplitude(0.7, 1.3);
    const int frames = kRest + shapes * (2 * kRamp + kHold + kGap);
    Eigen::MatrixXd weights = Eigen::MatrixXd::Zero(shapes, frames);
    std::vector<Hold> holds(shapes);
    int f = kRest;
    for (int i : order) {
      const double a = amplitude(random);
      for (int k = 0; k < kRamp; ++k) {
        const double s = (k + 1.0) / (kRamp + 1.0), eased = s * s * (3 - 2 * s);
        weights(i, f + k) = a * eased;
        weights(i, f + kRamp + kHold + (kRamp - 1 - k)) = a * eased;
      }
      for (int k = 0; k < kHold; ++k)
        weights(i, f + kRamp + k) = a;
      // the hold: the frames within 10% of the amplitude (the top of each eased ramp is held too)
      holds[i] = {f, f};
      while (weights(i, holds[i].first) < 0.9 * a)
        ++holds[i].first;
      holds[i].last = holds[i].first;
      while (weights(i, holds[i].last + 1) >= 0.9 * a)
        ++holds[i].last;
      f += 2 * kRamp + kHold + kGap;
    }
    std::vector<engine::Mesh::RowsX3f> deltas;
    for (const auto& s : rig.shapes)
      deltas.push_back(s.delta);
    engine::SyntheticTakeSpec spec;
    spec.millimetres_per_unit = millimetres_per_unit;
    spec.noise_mm = noise_mm;
    spec.seed = seed;
    spec.head_motion = engine::wobblingHeadMotion(frames, spec.rate, Eigen::Vector3d(0, -80, -20), 6.0, 15.0);
    const engine::Take take = engine::synthesizeTake(rig.neutral.V, deltas, weights, markers, spec);
    EXPECT_TRUE(engine::writeTrc(dir / name, take).ok());
    return holds;
  }
};

} // namespace test_support
