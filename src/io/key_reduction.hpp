#pragma once
// Keyframe reduction of a sampled animation curve: the fewest-ish keys whose linear
// interpolation (what a glTF viewer plays between keys) stays within `tolerance` of EVERY
// sample, not only of the ones next to a dropped key.
//
// Algorithm: Ramer-Douglas-Peucker in time. Start from the first and the last sample as
// keys; for each span between two keys, find the sample the span's interpolation misses
// most; if that miss is over the tolerance, make it a key and split the span there. The
// error is measured at the sample's own time (never as a distance to the chord in space),
// since a viewer plays the curve by time. Cost O(n log n) for a wandering curve, O(n) for
// a straight or still one; the result depends only on the samples (deterministic).
//
//   count        samples 0 .. count - 1 (a curve of 0 or 1 sample gives them all as keys)
//   miss(a, b, k) how far the interpolation between samples a and b, at sample k's time
//                (a < k < b), is from sample k; the caller picks the measure (a distance
//                in scene units, an angle)
//   tolerance    the largest miss allowed (>= 0; NaN is taken as 0: every change kept)
//
// Returns the indices of the kept samples, ascending, always the first and the last.
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

namespace bs {

template <class Miss>
std::vector<std::size_t> reduce_keys(std::size_t count, Miss&& miss, double tolerance) {
  std::vector<std::size_t> keys;
  if (count <= 2) {
    for (std::size_t i = 0; i < count; ++i) keys.push_back(i);
    return keys;
  }
  if (!(tolerance >= 0.0)) tolerance = 0.0;
  std::vector<bool> keep(count, false);
  keep.front() = keep.back() = true;
  std::vector<std::pair<std::size_t, std::size_t>> spans{{0, count - 1}};  // explicit stack
  while (!spans.empty()) {
    const auto [a, b] = spans.back();
    spans.pop_back();
    std::size_t worst = a;
    double worst_miss = tolerance;
    for (std::size_t k = a + 1; k < b; ++k) {
      const double m = miss(a, b, k);
      // A NaN miss (a non-finite sample) counts as over the tolerance: kept, not smoothed.
      if (m > worst_miss || std::isnan(m)) {
        worst = k;
        worst_miss = std::isnan(m) ? INFINITY : m;
      }
    }
    if (worst == a) continue;
    keep[worst] = true;
    spans.push_back({a, worst});
    spans.push_back({worst, b});
  }
  for (std::size_t i = 0; i < count; ++i)
    if (keep[i]) keys.push_back(i);
  return keys;
}

}  // namespace bs
