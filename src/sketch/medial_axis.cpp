#include "sketch/medial_axis.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstdlib>

namespace bs {

namespace {

std::array<bool, 256> make_simple_table() {
  std::array<bool, 256> table{};
  for (int m = 0; m < 256; ++m) {
    // Components among the 8 neighbours only (the centre is what is being removed).
    auto components = [&](bool fg, bool eight, bool only_touching_4) {
      int label[8];
      std::fill(std::begin(label), std::end(label), -1);
      int count = 0;
      for (int s = 0; s < 8; ++s) {
        if ((((m >> s) & 1) != 0) != fg || label[s] >= 0) continue;
        bool touches = false;
        int stack[8], top = 0;
        stack[top++] = s;
        label[s] = count;
        while (top > 0) {
          const int a = stack[--top];
          if ((a & 1) == 0) touches = true;  // even bits are the 4-neighbours of the centre
          for (int b = 0; b < 8; ++b) {
            if ((((m >> b) & 1) != 0) != fg || label[b] >= 0) continue;
            const int dx = std::abs(kNeighbourOffsets[a][0] - kNeighbourOffsets[b][0]);
            const int dy = std::abs(kNeighbourOffsets[a][1] - kNeighbourOffsets[b][1]);
            const bool adjacent = eight ? std::max(dx, dy) == 1 : dx + dy == 1;
            if (!adjacent) continue;
            label[b] = count;
            stack[top++] = b;
          }
        }
        // A background pocket not 4-adjacent to the centre does not count (labels only
        // mark cells as visited, so reusing the id is harmless).
        if (!only_touching_4 || touches) ++count;
      }
      return count;
    };
    table[m] = components(true, true, false) == 1 && components(false, false, true) == 1;
  }
  return table;
}

struct Scratch {
  std::vector<uint8_t> set, anchor, queued;
  std::vector<int32_t> start, order, level, recheck;
};

const std::array<bool, 256>& simple_table() {
  static const std::array<bool, 256> table = make_simple_table();
  return table;
}

}  // namespace

bool is_simple_point(uint8_t neighbours) { return simple_table()[neighbours]; }

std::optional<std::vector<uint8_t>> medial_axis(std::span<const uint8_t> inside, int w, int h,
                                                const DistanceTransform& dt,
                                                const MedialAxisSettings& settings) {
  std::vector<uint8_t> out;
  if (!medial_axis(inside, w, h, dt, settings, out)) return std::nullopt;
  return out;
}

bool medial_axis(std::span<const uint8_t> inside, int w, int h, const DistanceTransform& dt,
                 const MedialAxisSettings& settings, std::vector<uint8_t>& out) {
  const JobControl& control = settings.control;
  out.clear();
  if (control.cancelled()) return false;
  if (w <= 0 || h <= 0 || inside.size() < std::size_t(w) * h || dt.w != w || dt.h != h ||
      dt.feature.size() != std::size_t(w) * h)
    return true;
  out.assign(std::size_t(w) * h, 0);
  // Scratch kept per thread between calls: fresh memory costs page faults.
  thread_local Scratch scratch;

  // Padded copy so neighbour reads never leave the buffer.
  const int W = w + 2, H = h + 2;
  std::vector<uint8_t>& set = scratch.set;
  std::vector<uint8_t>& anchor = scratch.anchor;
  set.assign(std::size_t(W) * H, 0);
  anchor.assign(std::size_t(W) * H, 0);
  auto pad = [&](int i, int j) { return std::size_t(j + 1) * W + std::size_t(i + 1); };
  std::size_t count = 0;
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i)
      if (inside[std::size_t(j) * w + i]) {
        set[pad(i, j)] = 1;
        ++count;
      }
  if (count == 0) return true;

  std::ptrdiff_t off[8];
  for (int k = 0; k < 8; ++k) off[k] = std::ptrdiff_t(kNeighbourOffsets[k][1]) * W + kNeighbourOffsets[k][0];

  // Anchors.
  const float gap = std::max(settings.ridge_gap, 0.0f);
  const double gap2 = double(gap) * gap;
  auto feature_xy = [&](std::size_t k, int& fx, int& fy) {
    const int32_t f = dt.feature[k];
    fx = f % w;
    fy = f / w;
  };
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const std::size_t k = std::size_t(j) * w + i;
      if (!inside[k] || dt.feature[k] < 0) continue;
      const std::size_t pk = pad(i, j);
      if (dt.sq[k] == 1) {
        for (int a = 0; a < 4; ++a)
          if (!set[pk + off[a]] && !set[pk - off[a]]) anchor[pk] = 1;
      }
      int fx, fy;
      feature_xy(k, fx, fy);
      // Right and down neighbours; each pair is examined once and marks both cells.
      const int ni[2] = {i + 1, i}, nj[2] = {j, j + 1};
      for (int t = 0; t < 2; ++t) {
        if (ni[t] >= w || nj[t] >= h) continue;
        const std::size_t q = std::size_t(nj[t]) * w + ni[t];
        if (!inside[q] || dt.feature[q] < 0) continue;
        int gx, gy;
        feature_xy(q, gx, gy);
        const double d2 = double(fx - gx) * (fx - gx) + double(fy - gy) * (fy - gy);
        const double r2 = double(std::max(dt.sq[k], dt.sq[q]));
        if (d2 > std::max(2.0, gap2 * r2)) {
          anchor[pk] = 1;
          anchor[pad(ni[t], nj[t])] = 1;
        }
      }
    }
  if (control.cancelled()) return false;

  // Order inside cells by squared distance (counting sort; ties by index: deterministic).
  int32_t max_sq = 0;
  for (std::size_t k = 0; k < inside.size() && k < std::size_t(w) * h; ++k)
    if (inside[k] && dt.sq[k] != DistanceTransform::kInfiniteSq) max_sq = std::max(max_sq, dt.sq[k]);
  auto key = [&](std::size_t k) {
    return dt.sq[k] == DistanceTransform::kInfiniteSq ? max_sq + 1 : dt.sq[k];
  };
  std::vector<int32_t>& start = scratch.start;
  start.assign(std::size_t(max_sq) + 3, 0);
  for (std::size_t k = 0; k < std::size_t(w) * h; ++k)
    if (inside[k]) ++start[std::size_t(key(k)) + 1];
  for (std::size_t b = 1; b < start.size(); ++b) start[b] += start[b - 1];
  std::vector<int32_t>& order = scratch.order;
  std::vector<int32_t>& level = scratch.level;
  order.resize(count);
  level.assign(std::size_t(W) * H, 0);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const std::size_t k = std::size_t(j) * w + i;
      if (!inside[k]) continue;
      order[std::size_t(start[std::size_t(key(k))]++)] = int32_t(pad(i, j));
      level[pad(i, j)] = key(k);
    }

  const auto& simple = simple_table();
  auto mask = [&](std::size_t p) {
    unsigned m = 0;
    for (int b = 0; b < 8; ++b) m |= unsigned(set[p + off[b]] != 0) << b;
    return uint8_t(m);
  };
  std::vector<uint8_t>& queued = scratch.queued;
  std::vector<int32_t>& recheck = scratch.recheck;
  queued.assign(std::size_t(W) * H, 0);
  recheck.clear();
  int32_t current = 0;
  auto try_remove = [&](std::size_t p) {
    if (!set[p]) return;
    const uint8_t m = mask(p);
    if (!simple[m]) return;
    if (anchor[p] && std::popcount(unsigned(m)) <= 1) return;
    set[p] = 0;
    for (int b = 0; b < 8; ++b) {
      const std::size_t q = p + off[b];
      if (set[q] && !queued[q] && level[q] <= current) {
        queued[q] = 1;
        recheck.push_back(int32_t(q));
      }
    }
  };
  // Neighbours deeper than the current level are re-examined in their turn anyway; the
  // recheck stack serves those at or below it, whose simplicity a removal may change.
  for (std::size_t n = 0; n < order.size(); ++n) {
    if ((n & 4095) == 4095 && control.cancelled()) return false;
    current = level[std::size_t(order[n])];
    try_remove(std::size_t(order[n]));
    while (!recheck.empty()) {
      const std::size_t q = std::size_t(recheck.back());
      recheck.pop_back();
      queued[q] = 0;
      try_remove(q);
    }
  }

  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) out[std::size_t(j) * w + i] = set[pad(i, j)];
  return true;
}

}  // namespace bs
