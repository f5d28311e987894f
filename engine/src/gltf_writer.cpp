#include "engine/export/gltf_writer.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <system_error>
#include <unistd.h>

#include "engine/io/atomic_file.h"
#include "engine/io/file_transaction.h"
#include "gltf_model.h"

namespace engine {
namespace {

namespace fs = std::filesystem;

std::string lowerExtension(const fs::path& path) {
  std::string ext = path.extension().string();
  for (auto& c : ext)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

// "" when the rig and the weights fit together, else what is wrong.
std::string mismatch(const RegionRig& rig, const TakeWeights& weights, double metres_per_unit) {
  const Mesh& mesh = rig.rig.neutral;
  if (mesh.vertexCount() == 0 || mesh.faceCount() == 0) return "the rig has no triangles: nothing to export";
  if (mesh.FUV.rows() != mesh.F.rows() || mesh.UV.rows() == 0) return "the rig's neutral mesh has no UVs";
  if (rig.rig.shapeCount() == 0) return "the rig has no shapes: nothing to animate";
  if (rig.regionCount() == 0 || rig.region_weights.rows() != mesh.vertexCount() ||
      rig.region_weights.cols() != rig.regionCount())
    return "the region weights are " + std::to_string(rig.region_weights.rows()) + " by " +
           std::to_string(rig.region_weights.cols()) + ", expected " + std::to_string(mesh.vertexCount()) + " by " +
           std::to_string(rig.regionCount());
  if (!(metres_per_unit > 0.0) || !std::isfinite(metres_per_unit))
    return "metres per unit " + std::to_string(metres_per_unit) + " is not a positive number";
  if (weights.shapeCount() != rig.rig.shapeCount())
    return "the weights have " + std::to_string(weights.shapeCount()) + " shapes, the rig has " +
           std::to_string(rig.rig.shapeCount());
  for (int i = 0; i < weights.shapeCount(); ++i)
    if (weights.shape_names[static_cast<size_t>(i)] != rig.rig.shapes[static_cast<size_t>(i)].name)
      return "shape " + std::to_string(i) + " is \"" + weights.shape_names[static_cast<size_t>(i)] +
             "\" in the weights but \"" + rig.rig.shapes[static_cast<size_t>(i)].name + "\" in the rig";
  if (weights.region_names != rig.region_names)
    return "the weights have " + std::to_string(weights.regionCount()) + " regions that do not match the rig's " +
           std::to_string(rig.regionCount()) + " (solve and export with the same mode and masks)";
  if (weights.W.rows() != static_cast<Eigen::Index>(weights.regionCount()) * weights.shapeCount())
    return "the weights have " + std::to_string(weights.W.rows()) +
           " rows, expected #regions * #shapes = " + std::to_string(weights.regionCount() * weights.shapeCount());
  if (weights.frameCount() == 0) return "the take has no frames: nothing to animate";
  if (!(weights.rate > 0.0) || !std::isfinite(weights.rate))
    return "frame rate " + std::to_string(weights.rate) + " is not a positive number";
  for (int j = 0; j < weights.frameCount(); ++j)
    for (Eigen::Index r = 0; r < weights.W.rows(); ++r)
      if (!std::isfinite(weights.W(r, j)))
        return "the weight of " + weights.shape_names[static_cast<size_t>(r % weights.shapeCount())] + "." +
               weights.region_names[static_cast<size_t>(r / weights.shapeCount())] + " at frame " + std::to_string(j) +
               " is not finite";
  if (!mesh.V.allFinite()) return "the neutral mesh has a position that is not finite";
  return "";
}

// The .bin's name as a glTF URI: RFC 3986 unreserved characters stay, every other byte is percent-encoded.
std::string uriOf(const std::string& file_name) {
  std::string uri;
  for (const unsigned char c : file_name) {
    if (std::isalnum(c) || c == '-' || c == '.' || c == '_' || c == '~') {
      uri += static_cast<char>(c);
    } else {
      char escaped[4];
      std::snprintf(escaped, sizeof escaped, "%%%02X", c);
      uri += escaped;
    }
  }
  return uri;
}

std::uintmax_t fileSize(const fs::path& path) {
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(path, ec);
  return ec ? 0 : size;
}

Status writeGlb(const fs::path& path, const tinygltf::Model& model) {
  return writeFileAtomically(
      path,
      [&](std::ostream& out) {
        tinygltf::TinyGLTF gltf;
        return gltf.WriteGltfSceneToStream(&model, out, false, true)
                   ? std::string()
                   : std::string("tinygltf could not write the model");
      },
      true);
}

// JSON plus "<stem>.bin", written as one FileTransaction: a failure or a kill leaves the previous pair or the new one.
Status writeGltfWithBin(const fs::path& path, tinygltf::Model& model) {
  fs::path bin = path;
  bin.replace_extension(".bin");
  // tinygltf's stream writer embeds buffers as base64: serialize without the data, then point the buffer at the .bin
  std::vector<unsigned char> data = std::move(model.buffers[0].data);
  model.buffers[0].data.clear();
  std::ostringstream text;
  tinygltf::TinyGLTF gltf;
  const bool serialized = gltf.WriteGltfSceneToStream(&model, text, false, false);
  model.buffers[0].data = std::move(data);
  if (!serialized) return Status::failure(path.string(), "tinygltf could not write the model");
  nlohmann::json document = nlohmann::json::parse(text.str(), nullptr, false);
  if (document.is_discarded() || !document.contains("buffers"))
    return Status::failure(path.string(), "tinygltf wrote JSON that does not parse");
  document["buffers"][0] = {{"byteLength", model.buffers[0].data.size()}, {"uri", uriOf(bin.filename().string())}};

  // the .gltf and its .bin are one set: committed together (FileTransaction), old pair or new pair after any failure
  // like every single-file writer, the folder must exist (the transaction would create it)
  std::error_code ec;
  if (!fs::is_directory(path.parent_path().empty() ? fs::path(".") : path.parent_path(), ec))
    return Status::failure(path.string(), "cannot open for writing: No such file or directory");
  FileTransaction tx;
  if (Status s = tx.begin(path.parent_path()); !s) return s;
  const std::vector<unsigned char>& bytes = model.buffers[0].data;
  if (Status s = writeFileAtomically(
          tx.stage(bin),
          [&](std::ostream& out) {
            out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
            return std::string();
          },
          true);
      !s)
    return Status::failure(bin.string(), s.message);
  if (Status s = writeFileAtomically(tx.stage(path),
                                     [&](std::ostream& out) {
                                       out << document.dump(1) << '\n';
                                       return std::string();
                                     });
      !s)
    return Status::failure(path.string(), s.message);
  if (Status s = tx.commit(); !s) return s;
  return Status::success();
}

} // namespace

Status writeGltf(const fs::path& path, const RegionRig& rig, const TakeWeights& weights,
                 const GltfExportOptions& options, GltfExportInfo* info) {
  const std::string ext = lowerExtension(path);
  if (ext != ".glb" && ext != ".gltf")
    return Status::failure(path.string(), "unsupported glTF extension \"" + ext + "\" (expected .glb or .gltf)");
  if (const std::string problem = mismatch(rig, weights, options.metres_per_unit); !problem.empty())
    return Status::failure(path.string(), problem);

  tinygltf::Model model;
  GltfExportInfo written;
  gltfModel(rig, weights, options.metres_per_unit, model, written);
  if (written.targets == 0)
    return Status::failure(path.string(), "every morph target is zero (the region weights and shape deltas never "
                                          "overlap): nothing to animate");
  // GLB lengths are 32-bit; the JSON is small next to the buffer, 64 MiB is a generous allowance for it
  if (ext == ".glb" && model.buffers[0].data.size() > std::numeric_limits<std::uint32_t>::max() - (64u << 20))
    return Status::failure(path.string(), "the binary data (" + std::to_string(model.buffers[0].data.size()) +
                                              " bytes) is too large for a .glb (4 GiB); write a .gltf instead");

  if (ext == ".glb") {
    if (Status s = writeGlb(path, model); !s) return s;
    written.bytes = fileSize(path);
  } else {
    if (Status s = writeGltfWithBin(path, model); !s) return s;
    fs::path bin = path;
    bin.replace_extension(".bin");
    written.bytes = fileSize(path) + fileSize(bin);
  }
  if (info) *info = std::move(written);
  return Status::success();
}

} // namespace engine
