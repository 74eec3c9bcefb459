#include "sketch/distance_transform.hpp"

#include <algorithm>

namespace bs {

DistanceTransform distance_transform(std::span<const uint8_t> inside, int w, int h,
                                     bool want_features) {
  DistanceTransform dt;
  distance_transform(inside, w, h, want_features, dt);
  return dt;
}

void distance_transform(std::span<const uint8_t> inside, int w, int h, bool want_features,
                        DistanceTransform& dt) {
  dt.w = dt.h = 0;
  dt.sq.clear();
  dt.feature.clear();
  if (w <= 0 || h <= 0 || inside.size() < std::size_t(w) * std::size_t(h)) return;
  dt.w = w;
  dt.h = h;
  const std::size_t n = std::size_t(w) * std::size_t(h);
  constexpr int32_t kInf = DistanceTransform::kInfiniteSq;
  constexpr int32_t kFar = std::numeric_limits<int32_t>::max() / 4;

  // Pass 1 (vertical distance to the nearest outside cell of the column, and its row)
  // is written straight into the outputs; pass 2 copies each row out before
  // overwriting it, so no other grid-sized buffer is needed (fresh memory costs page
  // faults, a large share of the time at these sizes).
  dt.sq.resize(n);
  if (want_features) dt.feature.resize(n);
  int32_t* up = dt.sq.data();
  int32_t* row = want_features ? dt.feature.data() : nullptr;
  {
    std::vector<int32_t> dist(static_cast<std::size_t>(w), kFar), near(static_cast<std::size_t>(w), -1);
    for (int j = 0; j < h; ++j) {
      const uint8_t* in = &inside[std::size_t(j) * w];
      for (int i = 0; i < w; ++i) {
        if (!in[i]) {
          dist[i] = 0;
          near[i] = j;
        } else if (dist[i] < kFar) {
          ++dist[i];
        }
      }
      std::copy(dist.begin(), dist.end(), up + std::ptrdiff_t(j) * w);
      if (want_features) std::copy(near.begin(), near.end(), row + std::ptrdiff_t(j) * w);
    }
    std::fill(dist.begin(), dist.end(), kFar);
    std::fill(near.begin(), near.end(), -1);
    for (int j = h - 1; j >= 0; --j) {
      const uint8_t* in = &inside[std::size_t(j) * w];
      int32_t* u = up + std::size_t(j) * w;
      for (int i = 0; i < w; ++i) {
        if (!in[i]) {
          dist[i] = 0;
          near[i] = j;
        } else if (dist[i] < kFar) {
          ++dist[i];
        }
        // Ties go to the upper (smaller row) feature, which the forward sweep stored.
        if (dist[i] < u[i]) {
          u[i] = dist[i];
          if (want_features) row[std::size_t(j) * w + i] = near[i];
        }
      }
    }
    for (std::size_t k = 0; k < n; ++k) up[k] = up[k] >= kFar ? kInf : up[k] * up[k];
  }

  // Pass 2: lower envelope along each row of parabolas y = (x - q)^2 + f(q).
  std::vector<int32_t> f(static_cast<std::size_t>(w)), near_row(want_features ? std::size_t(w) : 0);
  std::vector<int32_t> v(static_cast<std::size_t>(w));
  // Envelope boundary z[k] between parabola v[k-1] and v[k], as the fraction zn/zd (zd > 0).
  std::vector<int64_t> zn(static_cast<std::size_t>(w)), zd(static_cast<std::size_t>(w));
  for (int j = 0; j < h; ++j) {
    int32_t* out = up + std::size_t(j) * w;
    std::copy(out, out + w, f.begin());
    if (want_features) std::copy(row + std::size_t(j) * w, row + std::size_t(j + 1) * w, near_row.begin());
    int k = -1;
    for (int q = 0; q < w; ++q) {
      if (f[q] == kInf) continue;  // no feature in this column: never on the envelope
      const int64_t hq = int64_t(f[q]) + int64_t(q) * q;
      int64_t sn = 0, sd = 1;
      while (k >= 0) {
        const int64_t p = v[k];
        sn = hq - (int64_t(f[p]) + p * p);
        sd = 2 * (int64_t(q) - p);
        // Pop v[k] while the new parabola overtakes it before it became the minimum.
        if (k > 0 && sn * zd[k] <= zn[k] * sd) {
          --k;
          continue;
        }
        break;
      }
      ++k;
      v[k] = q;
      zn[k] = sn;
      zd[k] = sd;
    }
    if (k < 0) {  // no outside cell in the whole grid
      std::fill(out, out + w, kInf);
      if (want_features) std::fill(row + std::size_t(j) * w, row + std::size_t(j + 1) * w, -1);
      continue;
    }
    int m = 0;
    for (int q = 0; q < w; ++q) {
      while (m < k && zn[m + 1] < int64_t(q) * zd[m + 1]) ++m;
      const int64_t dx = int64_t(q) - v[m];
      out[q] = int32_t(dx * dx + f[v[m]]);
      if (want_features) row[std::size_t(j) * w + q] = near_row[v[m]] * w + v[m];
    }
  }
}

}  // namespace bs
