#pragma once
// The inputs the fuzz targets feed to the engine's readers, shared by the libFuzzer targets (fuzz_<kind>.cpp) and
// by the regression test that replays tests/fuzz/regressions/<kind>/* in the normal test suite.
// The readers take paths (they stat the file and bound their allocations by its size), so each input is written to
// a file of the kind's extension in a per-process scratch folder first.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "engine/io/c3d_reader.h"
#include "engine/io/csv_take_reader.h"
#include "engine/io/mask_png_reader.h"
#include "engine/io/obj_mesh_reader.h"
#include "engine/io/take.h"
#include "engine/io/trc_reader.h"
#include "engine/project/mesh.h"
#include "engine/project/project.h"

namespace fuzz {

// The kinds of input, named as the fuzz targets and the regression folders are: c3d, trc, csv, obj, png, project.
inline const char* const kKinds[] = {"c3d", "trc", "csv", "obj", "png", "project"};

inline std::string extensionOf(const std::string& kind) {
  return kind == "png" ? ".png" : kind == "project" ? ".json" : "." + kind;
}

// Writes `data` to the scratch file for `kind` and returns its path.
inline std::filesystem::path scratchFile(const std::string& kind, const uint8_t* data, size_t size) {
  static const std::filesystem::path dir = [] {
    const char* shm = "/dev/shm";
    std::filesystem::path base = std::filesystem::is_directory(shm) ? shm : std::filesystem::temp_directory_path();
    std::filesystem::path d = base / ("mocapblend-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  const std::filesystem::path file = dir / ("input" + extensionOf(kind));
  std::ofstream(file, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return file;
}

// Runs the reader of `kind` on the bytes. Any result is fine; a crash, leak, hang or sanitizer report is not.
// @return 0 (libFuzzer's convention)
inline int readOne(const std::string& kind, const uint8_t* data, size_t size) {
  const std::filesystem::path file = scratchFile(kind, data, size);
  if (kind == "c3d") {
    engine::Take take;
    (void)engine::readC3d(file, take);
  } else if (kind == "trc") {
    engine::Take take;
    (void)engine::readTrc(file, take);
  } else if (kind == "csv") {
    engine::Take take;
    (void)engine::readTakeCsv(file, take);
  } else if (kind == "obj") {
    engine::Mesh mesh;
    (void)engine::readObjMesh(file, mesh);
  } else if (kind == "png") {
    engine::MaskPng png;
    int width = 0, height = 0;
    (void)engine::readMaskPngSize(file, width, height);
    (void)engine::readMaskPng(file, png);
  } else if (kind == "project") {
    engine::Project project;
    if (engine::readProject(file, project).ok()) (void)engine::projectProblems(file);
  }
  return 0;
}

} // namespace fuzz
