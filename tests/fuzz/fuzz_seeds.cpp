// mocapblend_fuzz_seeds OUT: writes the fuzzers' seed corpora, OUT/<kind>/*, with the project's own writers (a tiny
// take as C3D in both byte orders and int16, TRC and CSV; a small OBJ; 16-bit mask PNGs; project files). Nothing
// is taken from ../shared/data.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/io/c3d_writer.h"
#include "engine/io/csv_take_writer.h"
#include "engine/io/mask_png_writer.h"
#include "engine/io/take.h"
#include "engine/io/trc_writer.h"
#include "engine/mask/mask_image.h"
#include "engine/project/project.h"
#include "engine/sample/sample_project.h"

namespace fs = std::filesystem;

namespace {

int failures = 0;

void check(const engine::Status& s) {
  if (!s) {
    std::fprintf(stderr, "mocapblend_fuzz_seeds: %s\n", s.text().c_str());
    ++failures;
  }
}

void text(const fs::path& p, const std::string& t) {
  std::ofstream(p, std::ios::binary) << t;
}

// 3 markers over 6 frames at 60 fps, one sample missing.
engine::Take tinyTake() {
  engine::Take take;
  take.labels = {"Sub:NoseTip", "LeftBrow", "RightBrow"};
  take.rate = 60.0;
  take.first_frame = 1;
  take.positions.resize(9, 6);
  for (int f = 0; f < 6; ++f)
    for (int r = 0; r < 9; ++r)
      take.positions(r, f) = static_cast<float>(10.0 * r + std::sin(0.5 * f));
  take.positions.block<3, 1>(3, 2).setConstant(engine::Take::kMissing);
  return take;
}

} // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: mocapblend_fuzz_seeds OUT\n");
    return 2;
  }
  const fs::path out = argv[1];
  for (const char* kind : {"c3d", "trc", "csv", "obj", "png", "project"})
    fs::create_directories(out / kind);
  const engine::Take take = tinyTake();

  check(engine::writeC3d(out / "c3d" / "float_intel.c3d", take));
  engine::C3dWriteOptions options;
  options.float_storage = false;
  check(engine::writeC3d(out / "c3d" / "int16_intel.c3d", take, options));
  options.processor = engine::C3dProcessor::kMips;
  options.float_storage = true;
  check(engine::writeC3d(out / "c3d" / "float_mips.c3d", take, options));
  options.processor = engine::C3dProcessor::kDec;
  check(engine::writeC3d(out / "c3d" / "float_dec.c3d", take, options));
  check(engine::writeTrc(out / "trc" / "tiny.trc", take));
  check(engine::writeTakeCsv(out / "csv" / "tiny.csv", take));

  // a UV-mapped quad split into two triangles, with a material for the paintable faces
  text(out / "obj" / "quad.obj", "mtllib none.mtl\no head\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                                 "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\nusemtl M_Face\n"
                                 "f 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n");
  text(out / "obj" / "polygon.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 1.5 0\nvt 0 0\nvt 1 0\nvt 1 1\n"
                                    "vt 0 1\nvt 0.5 1\ng a\nf 1/1 2/2 3/3 5/5 4/4\ng b\nf -1/-1 -2/-2 -3/-3\n");

  engine::MaskImage mask(8, 8, 2);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) {
      mask.data[static_cast<size_t>(y * 8 + x)] = static_cast<float>(x) / 7.0f;      // region 0
      mask.data[static_cast<size_t>(64 + y * 8 + x)] = static_cast<float>(y) / 7.0f; // region 1
    }
  check(engine::writeMaskPng16(out / "png" / "gradient_x.png", mask, 0));
  check(engine::writeMaskPng16(out / "png" / "gradient_y.png", mask, 1));

  // the bundled sample's project.json (written into a scratch folder, only the JSON kept) and a minimal one
  const fs::path sample = out / "sample-scratch";
  check(engine::writeSampleProject(sample, nullptr));
  std::error_code ec;
  fs::copy_file(sample / "project.json", out / "project" / "sample.json", fs::copy_options::overwrite_existing, ec);
  if (ec) ++failures;
  fs::remove_all(sample, ec);
  text(out / "project" / "minimal.json",
       "{\"format\": \"mocapblend-project\", \"version\": 1, \"rig\": {\"neutral\": \"n.obj\", \"shapes\": "
       "[{\"name\": \"a\", \"mesh\": [\"a.obj\"]}]}, \"markers\": {\"face\": [\"m\"], \"head\": [], \"uv\": "
       "{\"m\": [0.5, 0.5]}}, \"masks\": [{\"region\": \"r\", \"path\": \"m.png\"}], \"takes\": [\"t.c3d\"], "
       "\"solver\": {\"mode\": \"localized\", \"damping\": 0.01}}\n");
  return failures == 0 ? 0 : 1;
}
