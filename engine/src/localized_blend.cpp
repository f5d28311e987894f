#include "engine/solve/localized_blend.h"

#include <algorithm>
#include <cassert>

#include "engine/core/thread_pool.h"
#include "engine/project/rig.h"

namespace engine {

LocalizedBlend::LocalizedBlend(const Rig& rig, const Eigen::MatrixXf& region_weights, int thread_count)
    : vertex_count_(rig.vertexCount()), shape_count_(rig.shapeCount()),
      region_count_(static_cast<int>(region_weights.cols())), block_count_((rig.vertexCount() + kBlock - 1) / kBlock),
      pool_(std::make_unique<ThreadPool>(thread_count)) {
  assert(region_weights.rows() == rig.vertexCount() && region_weights.cols() >= 1 && "r must be #V by #K, #K >= 1");
  const size_t blocks = static_cast<size_t>(block_count_);
  deltas_.assign(blocks * shape_count_ * 3 * kBlock, 0.0f);
  neutral_.assign(blocks * 3 * kBlock, 0.0f);
  for (int v = 0; v < vertex_count_; ++v) {
    const size_t b = static_cast<size_t>(v / kBlock), j = static_cast<size_t>(v % kBlock);
    for (int a = 0; a < 3; ++a)
      neutral_[(b * 3 + a) * kBlock + j] = rig.neutral.V(v, a);
    for (int i = 0; i < shape_count_; ++i) {
      assert(rig.shapes[static_cast<size_t>(i)].delta.rows() == vertex_count_ && "delta must be #V by 3");
      for (int a = 0; a < 3; ++a)
        deltas_[((b * shape_count_ + i) * 3 + a) * kBlock + j] = rig.shapes[static_cast<size_t>(i)].delta(v, a);
    }
  }
  weights_.assign(static_cast<size_t>(shape_count_) * region_count_, 0.0f);
  setRegionWeights(region_weights);
}

LocalizedBlend::~LocalizedBlend() = default;

void LocalizedBlend::setRegionWeights(const Eigen::MatrixXf& region_weights) {
  assert(region_weights.rows() == vertex_count_ && region_weights.cols() == region_count_ && "r must be #V by #K");
  regions_.assign(static_cast<size_t>(block_count_) * region_count_ * kBlock, 0.0f);
  for (int k = 0; k < region_count_; ++k)
    for (int v = 0; v < vertex_count_; ++v)
      regions_[(static_cast<size_t>(v / kBlock) * region_count_ + k) * kBlock + v % kBlock] = region_weights(v, k);
}

void LocalizedBlend::evaluateBlock(int block, float* out) const {
  const size_t b = static_cast<size_t>(block);
  const float* r = regions_.data() + b * region_count_ * kBlock;
  const float* d = deltas_.data() + b * shape_count_ * 3 * kBlock;
  const float* n = neutral_.data() + b * 3 * kBlock;
  alignas(64) float x[kBlock], y[kBlock], z[kBlock], c[kBlock];
  std::copy(n, n + kBlock, x);
  std::copy(n + kBlock, n + 2 * kBlock, y);
  std::copy(n + 2 * kBlock, n + 3 * kBlock, z);
  for (int i = 0; i < shape_count_; ++i) {
    // c_j = sum_k r_k(j) w_k(i): the effective coefficient of shape i at each vertex of the block.
    const float* wi = weights_.data() + static_cast<size_t>(i) * region_count_;
    for (int j = 0; j < kBlock; ++j)
      c[j] = wi[0] * r[j];
    for (int k = 1; k < region_count_; ++k) {
      const float wk = wi[k];
      const float* rk = r + static_cast<size_t>(k) * kBlock;
      for (int j = 0; j < kBlock; ++j)
        c[j] += wk * rk[j];
    }
    const float* dx = d + static_cast<size_t>(i) * 3 * kBlock;
    const float* dy = dx + kBlock;
    const float* dz = dy + kBlock;
    for (int j = 0; j < kBlock; ++j) {
      x[j] += c[j] * dx[j];
      y[j] += c[j] * dy[j];
      z[j] += c[j] * dz[j];
    }
  }
  // Interleave into the caller's x y z layout, skipping the padding of the last block.
  const int count = std::min(kBlock, vertex_count_ - block * kBlock);
  float* o = out + static_cast<size_t>(block) * kBlock * 3;
  for (int j = 0; j < count; ++j) {
    o[3 * j + 0] = x[j];
    o[3 * j + 1] = y[j];
    o[3 * j + 2] = z[j];
  }
}

void LocalizedBlend::evaluate(const Eigen::Ref<const Eigen::MatrixXf>& w, std::span<float> out) {
  assert(w.rows() == region_count_ && w.cols() == shape_count_ && "w must be #K by #S");
  assert(out.size() == static_cast<size_t>(vertex_count_) * 3 && "out must hold 3 * #V floats");
  for (int i = 0; i < shape_count_; ++i)
    for (int k = 0; k < region_count_; ++k)
      weights_[static_cast<size_t>(i) * region_count_ + k] = w(k, i);
  // A few blocks per task: enough tasks to balance two cores, few enough that handing them out is cheap.
  constexpr int kBlocksPerTask = 8;
  const int tasks = (block_count_ + kBlocksPerTask - 1) / kBlocksPerTask;
  float* data = out.data();
  pool_->run(tasks, [&](int task) {
    const int end = std::min(block_count_, (task + 1) * kBlocksPerTask);
    for (int block = task * kBlocksPerTask; block < end; ++block)
      evaluateBlock(block, data);
  });
}

void LocalizedBlend::evaluate(const Eigen::Ref<const Eigen::MatrixXf>& w, Mesh::RowsX3f& out) {
  assert(out.rows() == vertex_count_ && "out must be #V by 3");
  evaluate(w, std::span<float>(out.data(), static_cast<size_t>(out.size())));
}

} // namespace engine
