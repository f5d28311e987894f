#pragma once
// Key reduction: dropping the keys of a uniformly sampled curve that linear interpolation between the kept keys
// reproduces to within a tolerance (the `--tolerance X` of the .anim and .json exports).
#include <vector>

namespace engine {

// How many keys an export kept, out of how many it had (one per frame per curve).
struct KeyCount {
  long kept = 0;
  long total = 0;
  // kept / total (1 for an empty export).
  double ratio() const { return total > 0 ? static_cast<double>(kept) / static_cast<double>(total) : 1.0; }
};

// The keys to keep of the curve y(j) = values[j], j = 0..n-1 (one key per frame), so that the piecewise linear
// curve through the kept keys (j, values[j]) differs from every dropped sample by at most `tolerance`:
//
//   for every dropped j between kept keys a < j < b:  |values[a] + (values[b] - values[a]) (j - a) / (b - a) -
//   values[j]|
//                                                     <= tolerance
//
// The first and the last key are always kept. Greedy: from each kept key, the next kept key is the farthest one that
// satisfies the bound for every sample in between (a feasible-slope cone finds the candidates in O(n), each is then
// checked directly). The check leaves a margin of a few ulps below `tolerance` (and requires an exact fit at
// tolerance 0), so any other way of evaluating the interpolation in double precision also stays within it.
//
// @param[in] values     the curve's samples, one per frame; finite
// @param[in] tolerance  >= 0, in the curve's units (weights: 0.001 is a tenth of a percent of a full shape)
// @return ascending indices into `values`, including 0 and n-1 (empty for an empty curve)
std::vector<int> reduceKeys(const std::vector<double>& values, double tolerance);

} // namespace engine
