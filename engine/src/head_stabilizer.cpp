#include "engine/solve/head_stabilizer.h"

#include <cassert>
#include <limits>

namespace engine {

Status bindTake(const Take& take, const std::string& file, const std::vector<std::string>& face_markers,
                const std::vector<std::string>& head_markers, TakeBinding& out) {
  auto find = [&](const std::string& name) {
    int index = take.markerIndex(name);
    if (index >= 0) return index;
    // subject-prefixed labels ("Actor:F01"), as Vicon and others write them
    for (int i = 0; i < take.markerCount(); ++i) {
      const std::string& label = take.labels[i];
      const auto colon = label.rfind(':');
      if (colon != std::string::npos && label.compare(colon + 1, std::string::npos, name) == 0) return i;
    }
    return -1;
  };
  TakeBinding binding;
  for (const auto* list : {&face_markers, &head_markers}) {
    for (const std::string& name : *list) {
      const int index = find(name);
      if (index < 0)
        return Status::failure(file, "the take has no marker \"" + name + "\" (it has " +
                                         std::to_string(take.markerCount()) + " markers)");
      (list == &face_markers ? binding.face : binding.head).push_back(index);
    }
  }
  out = std::move(binding);
  return Status::success();
}

StabilizeResult HeadStabilizer::stabilize(const Take& take, const TakeBinding& binding, int frame,
                                          Eigen::Ref<Eigen::VectorXd> t, std::uint8_t* present, int* visible_head,
                                          double* head_rms) const {
  assert(frame >= 0 && frame < take.frameCount() && "frame out of range");
  assert(t.size() == 3 * static_cast<Eigen::Index>(binding.face.size()) && "t must hold the face markers");
  solver::RigidTransform transform;
  StabilizeResult result = StabilizeResult::ok;
  if (head_rms) *head_rms = enabled() ? std::numeric_limits<double>::quiet_NaN() : 0.0;
  if (enabled()) {
    const int head_count = static_cast<int>(binding.head.size());
    Eigen::Matrix3Xd from(3, head_count);
    std::uint8_t head_present[64];
    std::vector<std::uint8_t> head_present_heap;
    std::uint8_t* flags = head_present;
    if (head_count > 64) {
      head_present_heap.resize(head_count);
      flags = head_present_heap.data();
    }
    int visible = 0;
    for (int h = 0; h < head_count; ++h) {
      flags[h] = take.present(frame, binding.head[h]);
      if (flags[h]) {
        from.col(h) = take.position(frame, binding.head[h]).cast<double>();
        ++visible;
      } else {
        from.col(h).setZero();
      }
    }
    if (visible_head) *visible_head = visible;
    if (visible < 3) {
      result = StabilizeResult::too_few_head;
    } else {
      const auto aligned = solver::rigidAlign(from, reference_, flags);
      if (aligned.ok()) {
        transform = aligned.transform;
        if (head_rms) *head_rms = aligned.rms;
      } else
        result = StabilizeResult::degenerate_head;
    }
  } else if (visible_head) {
    *visible_head = 0;
  }
  for (size_t q = 0; q < binding.face.size(); ++q) {
    const int column = binding.face[q];
    present[q] = take.present(frame, column);
    if (present[q])
      t.segment<3>(3 * q) = transform.apply(take.position(frame, column).cast<double>());
    else
      t.segment<3>(3 * q).setConstant(std::numeric_limits<double>::quiet_NaN());
  }
  return result;
}

} // namespace engine
