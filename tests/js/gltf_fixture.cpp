// Writes the glTF files that the JS checks read (the Khronos validator and three.js), with the engine's own expected
// positions beside them: LocalizedBlend at a few frames, and halfway between two frames (LINEAR keys).
//
//   gltf_fixture OUT_DIR SOURCE_DIR SHARED_DATA
//
// writes OUT_DIR/sample.glb, sample.gltf (+ sample.bin): the bundled sample, solved by the real retarget (and the
// same as sample_global.* for the global solve, whose targets are partly dense); and, when
// SHARED_DATA/ict-facekit exists, ict.glb: the ICT rig with 25 shapes, 4 soft quadrant regions and a synthetic
// 2-second take. Each <name>.expected.json says what the checks compare (see three_playback.mjs).
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/export/gltf_vertex_split.h"
#include "engine/export/gltf_writer.h"
#include "engine/mask/mask_image.h"
#include "engine/mask/vertex_region_weights.h"
#include "engine/project/project.h"
#include "engine/solve/localized_blend.h"
#include "engine/solve/region_rig.h"
#include "engine/solve/retarget.h"
#include "engine/solve/take_weights.h"
#include "ict_fixture.h"

namespace {

namespace fs = std::filesystem;

bool fail(const std::string& what) {
  std::fprintf(stderr, "gltf_fixture: %s\n", what.c_str());
  return false;
}

// Writes <name>.expected.json and <name>.expected.bin: for each (frame, mix) the engine's positions
// (1 - mix) * blend(w_frame) + mix * blend(w_frame+1) (the blend is linear in w, so this is the blend of the LINEAR
// interpolated weights), per glTF vertex, in metres, float64.
bool writeExpected(const fs::path& dir, const std::string& name, const std::vector<std::string>& files,
                   const engine::RegionRig& rig, const engine::TakeWeights& weights, const engine::GltfExportInfo& info,
                   double metres_per_unit) {
  const engine::GltfVertexSplit split = engine::gltfVertexSplit(rig.rig.neutral);
  engine::LocalizedBlend blend(rig.rig, rig.region_weights, 0);
  const int frames = weights.frameCount();
  const std::vector<std::pair<int, double>> samples = {
      {0, 0.0}, {frames / 3, 0.0}, {frames / 2, 0.5}, {(2 * frames) / 3, 0.0}, {frames - 1, 0.0}};
  auto positionsAt = [&](int frame) {
    Eigen::MatrixXf w(weights.regionCount(), weights.shapeCount());
    for (int k = 0; k < weights.regionCount(); ++k)
      for (int i = 0; i < weights.shapeCount(); ++i)
        w(k, i) = static_cast<float>(weights.weight(k, i, frame));
    engine::Mesh::RowsX3f out(rig.rig.vertexCount(), 3);
    blend.evaluate(w, out);
    return out;
  };
  std::vector<double> values;
  nlohmann::json list = nlohmann::json::array();
  for (const auto& [frame, mix] : samples) {
    const engine::Mesh::RowsX3f a = positionsAt(frame);
    const engine::Mesh::RowsX3f b = mix > 0.0 ? positionsAt(std::min(frame + 1, frames - 1)) : a;
    for (int g = 0; g < split.vertexCount(); ++g)
      for (int c = 0; c < 3; ++c) {
        const int v = split.position[static_cast<size_t>(g)];
        values.push_back(metres_per_unit * ((1.0 - mix) * a(v, c) + mix * b(v, c)));
      }
    list.push_back({{"frame", frame}, {"mix", mix}});
  }
  const auto& V = rig.rig.neutral.V;
  const double head_size = metres_per_unit * (V.colwise().maxCoeff() - V.colwise().minCoeff()).cast<double>().norm();
  const nlohmann::json document = {{"files", files},
                                   {"vertices", split.vertexCount()},
                                   {"head_size_m", head_size},
                                   {"frames", frames},
                                   {"rate", weights.rate},
                                   {"target_names", info.target_names},
                                   {"sparse_targets", info.sparse_targets},
                                   {"dense_targets", info.dense_targets},
                                   {"samples", list},
                                   {"positions", name + ".expected.bin"}};
  std::ofstream(dir / (name + ".expected.bin"), std::ios::binary)
      .write(reinterpret_cast<const char*>(values.data()),
             static_cast<std::streamsize>(values.size() * sizeof(double)));
  std::ofstream(dir / (name + ".expected.json")) << document.dump(1) << '\n';
  std::printf(
      "gltf_fixture: %s: %d vertices, %d targets (%d sparse, %d dense, %d zero skipped), %d frames, %ju bytes\n",
      name.c_str(), info.vertices, info.targets, info.sparse_targets, info.dense_targets, info.zero_targets,
      info.frames, info.bytes);
  return true;
}

// The sample solved in `mode`; the global solve's targets (r = 1 everywhere) include dense ones.
bool writeSample(const fs::path& dir, const fs::path& source, engine::SolveMode mode, const std::string& name) {
  engine::Project project;
  if (auto s = engine::readProject(source / "assets" / "sample" / "project.json", project); !s) return fail(s.text());
  engine::TakeCache cache;
  engine::RetargetSetup setup;
  engine::RetargetOverrides overrides;
  overrides.mode = mode;
  if (auto s = engine::prepareRetarget(project, overrides, cache, setup); !s) return fail(s.text());
  engine::Status status;
  const engine::Take* take = cache.get(project.takes.front(), status);
  if (!take) return fail(status.text());
  engine::TakeWeights weights;
  if (auto s = engine::solveTakeWeights(setup, project, *take, project.takes.front().string(), weights); !s)
    return fail(s.text());
  engine::RegionRig rig;
  if (auto s = engine::loadRegionRig(project, setup.mode, rig); !s) return fail(s.text());
  engine::GltfExportInfo info, gltf_info;
  if (auto s = engine::writeGltf(dir / (name + ".glb"), rig, weights, {}, &info); !s) return fail(s.text());
  if (auto s = engine::writeGltf(dir / (name + ".gltf"), rig, weights, {}, &gltf_info); !s) return fail(s.text());
  return writeExpected(dir, name, {name + ".glb", name + ".gltf"}, rig, weights, info, 0.01);
}

bool writeIct(const fs::path& dir, const fs::path& ict) {
  const engine::RigDescription description = test_support::ictRigDescription(ict);
  engine::RegionRig rig;
  if (auto s = engine::loadRig(description, rig.rig); !s) return fail(s.text());
  const int regions = static_cast<int>(test_support::kIctQuadrants.size());
  const engine::MaskImage masks = test_support::ictQuadrantMasks(512);
  rig.region_names.assign(test_support::kIctQuadrants.begin(), test_support::kIctQuadrants.end());
  rig.region_weights =
      engine::vertexRegionWeights(engine::vertexMaskSampling(rig.rig.neutral, rig.rig.paintable_faces), masks);

  engine::TakeWeights weights;
  weights.take_file = "synthetic-ict.c3d";
  weights.rate = 120.0;
  weights.region_names = rig.region_names;
  for (const auto& s : rig.rig.shapes)
    weights.shape_names.push_back(s.name);
  const int frames = 240, rows = regions * rig.rig.shapeCount();
  weights.W.resize(rows, frames);
  for (int j = 0; j < frames; ++j)
    for (int r = 0; r < rows; ++r)
      weights.W(r, j) = std::max(0.0, std::sin(0.03 * j * (1 + r % 7) + r));
  engine::GltfExportInfo info;
  if (auto s = engine::writeGltf(dir / "ict.glb", rig, weights, {}, &info); !s) return fail(s.text());
  return writeExpected(dir, "ict", {"ict.glb"}, rig, weights, info, 0.01);
}

} // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: gltf_fixture OUT_DIR SOURCE_DIR SHARED_DATA\n");
    return 2;
  }
  const fs::path dir = argv[1], source = argv[2], ict = fs::path(argv[3]) / "ict-facekit";
  fs::create_directories(dir);
  for (const char* stem : {"sample", "sample_global", "ict"})
    for (const char* ext : {".glb", ".gltf", ".bin", ".expected.json", ".expected.bin"})
      fs::remove(dir / (std::string(stem) + ext));
  if (!writeSample(dir, source, engine::SolveMode::localized, "sample") ||
      !writeSample(dir, source, engine::SolveMode::global, "sample_global"))
    return 1;
  if (fs::exists(ict / "generic_neutral_mesh.obj")) {
    if (!writeIct(dir, ict)) return 1;
  } else {
    std::printf("gltf_fixture: %s not found: the ICT checks will skip\n", ict.string().c_str());
  }
  return 0;
}
