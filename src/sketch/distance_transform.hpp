#pragma once
// Exact Euclidean distance transform of a binary grid (Felzenszwalb & Huttenlocher 2012,
// "Distance Transforms of Sampled Functions", linear time).
//
// Input:  inside, w x h row-major (inside[j * w + i] != 0 means inside).
// Output: sq[j * w + i] = squared Euclidean distance, in cells, from the centre of an
//         inside cell to the centre of the nearest OUTSIDE cell of the grid (0 for
//         outside cells; kInfiniteSq when the grid has no outside cell at all). Values
//         are integers and exact: every comparison in the lower envelope is done in
//         64-bit integer arithmetic, not in floating point.
//         feature[j * w + i] (only when want_features) = linear index of one nearest
//         outside cell, ties broken deterministically; -1 where sq is kInfiniteSq.
// Pass 1 runs along columns: for a binary input the 1D transform reduces to two sweeps
// (the lower envelope of parabolas with heights 0 or infinity is the nearest-zero
// distance); done row by row over whole rows so the sweeps stay cache friendly.
// Pass 2 runs along rows: the lower envelope of the parabolas (x - q)^2 + f(q).
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

namespace bs {

struct DistanceTransform {
  static constexpr int32_t kInfiniteSq = std::numeric_limits<int32_t>::max();
  int w = 0, h = 0;
  std::vector<int32_t> sq;
  std::vector<int32_t> feature;  // empty unless requested
};

DistanceTransform distance_transform(std::span<const uint8_t> inside, int w, int h,
                                     bool want_features);
// The same into `out`, reusing its buffers (fresh memory costs page faults, which on a
// virtual machine are a large share of the time at these sizes).
void distance_transform(std::span<const uint8_t> inside, int w, int h, bool want_features,
                        DistanceTransform& out);

}  // namespace bs
