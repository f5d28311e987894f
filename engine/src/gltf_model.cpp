#include "gltf_model.h"

#include <algorithm>
#include <cassert>
#include <cstring>
#include <limits>

#include "engine/export/gltf_vertex_split.h"
#include "engine/project/vertex_normals.h"

namespace engine {
namespace {

// [SECTION] Binary sections

// One run of bytes of the buffer, later one bufferView. Sections are concatenated at 4-byte boundaries, which keeps
// every accessor aligned to its component size.
struct Section {
  std::vector<unsigned char> bytes;

  template <typename T>
  size_t append(const T* data, size_t count) {
    const size_t offset = bytes.size();
    bytes.resize(offset + count * sizeof(T));
    std::memcpy(bytes.data() + offset, data, count * sizeof(T));
    return offset;
  }
};

// Appends `section` to buffer 0 as a new bufferView and returns its index (-1 for an empty section, which glTF
// forbids as a bufferView).
int addBufferView(tinygltf::Model& model, const Section& section, int target, size_t stride = 0) {
  if (section.bytes.empty()) return -1;
  std::vector<unsigned char>& data = model.buffers[0].data;
  data.resize((data.size() + 3) / 4 * 4, 0);
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = data.size();
  view.byteLength = section.bytes.size();
  view.byteStride = stride;
  view.target = target;
  data.insert(data.end(), section.bytes.begin(), section.bytes.end());
  model.bufferViews.push_back(std::move(view));
  return static_cast<int>(model.bufferViews.size()) - 1;
}

int addAccessor(tinygltf::Model& model, int view, size_t offset, int component, int type, size_t count,
                std::vector<double> min = {}, std::vector<double> max = {}) {
  tinygltf::Accessor accessor;
  accessor.bufferView = view;
  accessor.byteOffset = offset;
  accessor.componentType = component;
  accessor.type = type;
  accessor.count = count;
  accessor.minValues = std::move(min);
  accessor.maxValues = std::move(max);
  model.accessors.push_back(std::move(accessor));
  return static_cast<int>(model.accessors.size()) - 1;
}

// Per-component min and max of `count` float vectors of size n, as glTF requires them on POSITION accessors (for a
// sparse accessor, over all its values, the implicit zeros included).
void floatBounds(const float* values, size_t count, int n, std::vector<double>& min, std::vector<double>& max) {
  min.assign(static_cast<size_t>(n), std::numeric_limits<double>::infinity());
  max.assign(static_cast<size_t>(n), -std::numeric_limits<double>::infinity());
  for (size_t j = 0; j < count; ++j)
    for (int a = 0; a < n; ++a) {
      const double value = values[j * static_cast<size_t>(n) + static_cast<size_t>(a)];
      min[static_cast<size_t>(a)] = std::min(min[static_cast<size_t>(a)], value);
      max[static_cast<size_t>(a)] = std::max(max[static_cast<size_t>(a)], value);
    }
}

std::string fileStem(const std::string& file, const char* fallback) {
  const std::string stem = std::filesystem::path(file).stem().string();
  return stem.empty() ? fallback : stem;
}

} // namespace

void gltfModel(const RegionRig& rig, const TakeWeights& weights, double metres_per_unit, tinygltf::Model& model,
               GltfExportInfo& info) {
  assert(rig.rig.neutral.faceCount() > 0 && "validated by writeGltf");
  assert(weights.regionCount() == rig.regionCount() && weights.shapeCount() == rig.rig.shapeCount());
  assert(weights.frameCount() > 0 && weights.rate > 0.0);
  const Mesh& mesh = rig.rig.neutral;
  const GltfVertexSplit split = gltfVertexSplit(mesh);
  const size_t G = static_cast<size_t>(split.vertexCount());
  const int regions = rig.regionCount(), shapes = rig.rig.shapeCount(), frames = weights.frameCount();
  info = GltfExportInfo();
  info.vertices = split.vertexCount();
  info.triangles = mesh.faceCount();
  info.frames = frames;

  model = tinygltf::Model();
  model.asset.version = "2.0";
  model.asset.generator = "mocapblend";
  model.buffers.resize(1);
  // about the size of the neutral and every target dense, so that the buffer grows once or twice
  model.buffers[0].data.reserve(G * 32 + G * 12 * static_cast<size_t>(regions * shapes) / 2);

  // [SECTION] The neutral mesh

  tinygltf::Primitive primitive;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  {
    Section indices;
    const size_t corners = static_cast<size_t>(mesh.faceCount()) * 3;
    const bool short_indices = G < 65535; // 65535 is the primitive restart value, which glTF forbids
    if (short_indices) {
      std::vector<std::uint16_t> values(corners);
      for (size_t c = 0; c < corners; ++c)
        values[c] = static_cast<std::uint16_t>(split.F.data()[c]);
      indices.append(values.data(), corners);
    } else {
      std::vector<std::uint32_t> values(corners);
      for (size_t c = 0; c < corners; ++c)
        values[c] = static_cast<std::uint32_t>(split.F.data()[c]);
      indices.append(values.data(), corners);
    }
    const int view = addBufferView(model, indices, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    primitive.indices = addAccessor(
        model, view, 0, short_indices ? TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT : TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT,
        TINYGLTF_TYPE_SCALAR, corners);
  }
  {
    const Mesh::RowsX3f normals = vertexNormals(mesh.V, mesh.F);
    std::vector<float> position(G * 3), normal(G * 3), uv(G * 2);
    for (size_t g = 0; g < G; ++g) {
      const int v = split.position[g], t = split.uv[g];
      for (int a = 0; a < 3; ++a) {
        position[g * 3 + static_cast<size_t>(a)] = static_cast<float>(metres_per_unit * mesh.V(v, a));
        normal[g * 3 + static_cast<size_t>(a)] = normals(v, a);
      }
      uv[g * 2] = mesh.UV(t, 0);
      uv[g * 2 + 1] = 1.0f - mesh.UV(t, 1); // glTF's UV origin is the top-left corner
    }
    std::vector<double> min, max;
    floatBounds(position.data(), G, 3, min, max);
    Section s_position, s_normal, s_uv;
    s_position.append(position.data(), position.size());
    s_normal.append(normal.data(), normal.size());
    s_uv.append(uv.data(), uv.size());
    primitive.attributes["POSITION"] =
        addAccessor(model, addBufferView(model, s_position, TINYGLTF_TARGET_ARRAY_BUFFER), 0,
                    TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, G, min, max);
    primitive.attributes["NORMAL"] = addAccessor(model, addBufferView(model, s_normal, TINYGLTF_TARGET_ARRAY_BUFFER), 0,
                                                 TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, G);
    primitive.attributes["TEXCOORD_0"] = addAccessor(model, addBufferView(model, s_uv, TINYGLTF_TARGET_ARRAY_BUFFER), 0,
                                                     TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC2, G);
  }

  // [SECTION] Morph targets

  // Every target's deltas are computed once; the accessors are added after the sections are placed in the buffer.
  struct Target {
    int row = 0; // row of weights.W: region * #shapes + shape
    bool sparse = false;
    size_t offset = 0; // byte offset in the dense section, or of the indices / values in the sparse sections
    size_t touched = 0;
    std::vector<double> min, max;
  };
  std::vector<Target> targets;
  Section dense, sparse_indices, sparse_values;
  const bool short_sparse_indices = G <= 65536;
  std::vector<float> delta(G * 3);
  std::vector<std::uint32_t> touched;
  std::vector<float> touched_values;
  for (int k = 0; k < regions; ++k)
    for (int i = 0; i < shapes; ++i) {
      if (!weights.solves(k, i)) { // the region did not solve it (region influence): its weight is 0 throughout
        ++info.unsolved_targets;
        continue;
      }
      const Mesh::RowsX3f& shape_delta = rig.rig.shapes[static_cast<size_t>(i)].delta;
      touched.clear();
      for (size_t g = 0; g < G; ++g) {
        const int v = split.position[g];
        const double scale = metres_per_unit * static_cast<double>(rig.region_weights(v, k));
        bool moves = false;
        for (int a = 0; a < 3; ++a) {
          const float value = static_cast<float>(scale * shape_delta(v, a));
          delta[g * 3 + static_cast<size_t>(a)] = value;
          moves = moves || value != 0.0f;
        }
        if (moves) touched.push_back(static_cast<std::uint32_t>(g));
      }
      if (touched.empty()) {
        ++info.zero_targets;
        continue;
      }
      Target target;
      target.row = k * shapes + i;
      target.touched = touched.size();
      target.sparse = touched.size() * 3 < G;                  // under a third of the vertices
      floatBounds(delta.data(), G, 3, target.min, target.max); // the zeros of sparse targets included
      if (target.sparse) {
        touched_values.resize(touched.size() * 3);
        for (size_t j = 0; j < touched.size(); ++j)
          for (int a = 0; a < 3; ++a)
            touched_values[j * 3 + static_cast<size_t>(a)] = delta[touched[j] * 3 + static_cast<size_t>(a)];
        if (short_sparse_indices) {
          std::vector<std::uint16_t> short_touched(touched.begin(), touched.end());
          target.offset = sparse_indices.append(short_touched.data(), short_touched.size());
          sparse_indices.bytes.resize((sparse_indices.bytes.size() + 3) / 4 * 4, 0);
        } else {
          target.offset = sparse_indices.append(touched.data(), touched.size());
        }
        sparse_values.append(touched_values.data(), touched_values.size());
        ++info.sparse_targets;
      } else {
        target.offset = dense.append(delta.data(), delta.size());
        ++info.dense_targets;
      }
      targets.push_back(std::move(target));
    }
  info.targets = static_cast<int>(targets.size());

  // The dense targets share one view (so it needs a stride); sparse data views carry no target (glTF forbids it).
  const int dense_view = addBufferView(model, dense, TINYGLTF_TARGET_ARRAY_BUFFER, 12);
  const int indices_view = addBufferView(model, sparse_indices, 0);
  const int values_view = addBufferView(model, sparse_values, 0);
  size_t values_offset = 0;
  tinygltf::Value::Array target_names;
  for (const Target& target : targets) {
    const int k = target.row / shapes, i = target.row % shapes;
    const std::string name =
        rig.rig.shapes[static_cast<size_t>(i)].name + "." + rig.region_names[static_cast<size_t>(k)];
    info.target_names.push_back(name);
    target_names.emplace_back(name);
    int accessor = 0;
    if (target.sparse) {
      // no bufferView: the values not listed are zero
      accessor =
          addAccessor(model, -1, 0, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, G, target.min, target.max);
      tinygltf::Accessor& a = model.accessors[static_cast<size_t>(accessor)];
      a.sparse.isSparse = true;
      a.sparse.count = static_cast<int>(target.touched);
      a.sparse.indices.bufferView = indices_view;
      a.sparse.indices.byteOffset = static_cast<int>(target.offset);
      a.sparse.indices.componentType =
          short_sparse_indices ? TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT : TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
      a.sparse.values.bufferView = values_view;
      a.sparse.values.byteOffset = static_cast<int>(values_offset);
      values_offset += target.touched * 12;
    } else {
      accessor = addAccessor(model, dense_view, target.offset, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, G,
                             target.min, target.max);
    }
    primitive.targets.push_back({{"POSITION", accessor}});
  }

  tinygltf::Mesh gltf_mesh;
  gltf_mesh.name = fileStem(weights.project_file, "face");
  gltf_mesh.primitives.push_back(std::move(primitive));
  gltf_mesh.weights.assign(targets.size(), 0.0);
  gltf_mesh.extras = tinygltf::Value(tinygltf::Value::Object{{"targetNames", tinygltf::Value(target_names)}});
  model.meshes.push_back(std::move(gltf_mesh));

  tinygltf::Node node;
  node.name = model.meshes[0].name;
  node.mesh = 0;
  model.nodes.push_back(std::move(node));
  tinygltf::Scene scene;
  scene.name = "Scene";
  scene.nodes = {0};
  model.scenes.push_back(std::move(scene));
  model.defaultScene = 0;

  // [SECTION] The animation

  if (!targets.empty()) {
    std::vector<float> times(static_cast<size_t>(frames));
    for (int j = 0; j < frames; ++j)
      times[static_cast<size_t>(j)] = static_cast<float>(j / weights.rate);
    std::vector<float> keys(static_cast<size_t>(frames) * targets.size());
    for (int j = 0; j < frames; ++j)
      for (size_t t = 0; t < targets.size(); ++t)
        keys[static_cast<size_t>(j) * targets.size() + t] = static_cast<float>(weights.W(targets[t].row, j));
    Section s_times, s_keys;
    s_times.append(times.data(), times.size());
    s_keys.append(keys.data(), keys.size());
    tinygltf::AnimationSampler sampler;
    sampler.input = addAccessor(model, addBufferView(model, s_times, 0), 0, TINYGLTF_COMPONENT_TYPE_FLOAT,
                                TINYGLTF_TYPE_SCALAR, times.size(), {times.front()}, {times.back()});
    sampler.output = addAccessor(model, addBufferView(model, s_keys, 0), 0, TINYGLTF_COMPONENT_TYPE_FLOAT,
                                 TINYGLTF_TYPE_SCALAR, keys.size());
    sampler.interpolation = "LINEAR";
    tinygltf::AnimationChannel channel;
    channel.sampler = 0;
    channel.target_node = 0;
    channel.target_path = "weights";
    tinygltf::Animation animation;
    animation.name = fileStem(weights.take_file, "take");
    animation.samplers.push_back(std::move(sampler));
    animation.channels.push_back(std::move(channel));
    model.animations.push_back(std::move(animation));
  }

  // [SECTION] Metadata

  tinygltf::Value::Array region_names;
  for (const auto& name : rig.region_names)
    region_names.emplace_back(name);
  model.asset.extras =
      tinygltf::Value(tinygltf::Value::Object{{"project", tinygltf::Value(weights.project_file)},
                                              {"take", tinygltf::Value(weights.take_file)},
                                              {"rate", tinygltf::Value(weights.rate)},
                                              {"first_frame", tinygltf::Value(weights.first_frame)},
                                              {"mode", tinygltf::Value(std::string(solveModeName(weights.mode)))},
                                              {"regions", tinygltf::Value(region_names)},
                                              {"metres_per_unit", tinygltf::Value(metres_per_unit)}});
  model.buffers[0].data.resize((model.buffers[0].data.size() + 3) / 4 * 4, 0);
}

} // namespace engine
