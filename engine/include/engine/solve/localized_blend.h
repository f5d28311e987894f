#pragma once
// LocalizedBlend: blendshape evaluation where each painted region has its own shape weights.
#include <Eigen/Core>
#include <memory>
#include <span>
#include <vector>

#include "engine/project/mesh.h"

namespace engine {

struct Rig;
class ThreadPool;

// Evaluates, for every vertex v,
//
//   position(v) = neutral(v) + sum_k r_k(v) sum_i w_k(i) delta_i(v)
//
// with r_k(v) the vertex region weights (vertexRegionWeights()), w_k(i) the weight of shape i in region k and
// delta_i the rig's shape deltas. Per vertex it first forms the effective shape coefficients
// c_i(v) = sum_k r_k(v) w_k(i), then sums c_i(v) delta_i(v): about #V * #S * (#K + 6) flops.
//
// Set-up (constructor, setRegionWeights) packs the deltas and region weights into blocks of kBlock vertices, laid out
// so the per-frame loops run over contiguous floats (vectorized) and blocks go to a persistent thread pool.
// evaluate() does not allocate.
class LocalizedBlend {
public:
  static constexpr int kBlock = 64; // vertices per block

  // @param[in] rig             neutral (#V vertices) and #S shapes with #V by 3 deltas
  // @param[in] region_weights  #V by #K, r(v, k) = r_k(v), #K >= 1 (rows normally sum to 1)
  // @param[in] thread_count    threads for evaluate(), >= 0; 0 = all cores
  LocalizedBlend(const Rig& rig, const Eigen::MatrixXf& region_weights, int thread_count = 0);
  ~LocalizedBlend();
  LocalizedBlend(const LocalizedBlend&) = delete;
  LocalizedBlend& operator=(const LocalizedBlend&) = delete;

  int vertexCount() const { return vertex_count_; }
  int shapeCount() const { return shape_count_; }
  int regionCount() const { return region_count_; }

  // Replaces r_k(v) (after the masks were painted). Same #V by #K size as in the constructor.
  void setRegionWeights(const Eigen::MatrixXf& region_weights);

  // Evaluates the blend for one frame. Not reentrant: one evaluate() at a time per LocalizedBlend.
  // @param[in]  w    #K by #S, w(k, i) = weight of shape i in region k (any values; usually in [0, 1])
  // @param[out] out  3 * #V floats, x0 y0 z0 x1 ... (the layout of Mesh::RowsX3f); written completely
  void evaluate(const Eigen::Ref<const Eigen::MatrixXf>& w, std::span<float> out);
  // Same, into a #V by 3 matrix that the caller has already sized (no allocation).
  void evaluate(const Eigen::Ref<const Eigen::MatrixXf>& w, Mesh::RowsX3f& out);

private:
  void evaluateBlock(int block, float* out) const;

  int vertex_count_ = 0, shape_count_ = 0, region_count_ = 0, block_count_ = 0;
  // Per block b: [shape i][axis a][kBlock] deltas, zero-padded past #V.
  std::vector<float> deltas_;
  // Per block b: [axis a][kBlock] neutral positions.
  std::vector<float> neutral_;
  // Per block b: [region k][kBlock] region weights.
  std::vector<float> regions_;
  // #S by #K, row i = (w_0(i), ..., w_{K-1}(i)); filled by evaluate() before the blocks run.
  std::vector<float> weights_;
  std::unique_ptr<ThreadPool> pool_;
};

} // namespace engine
