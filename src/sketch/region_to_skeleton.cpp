#include "sketch/region_to_skeleton.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "sketch/distance_transform.hpp"
#include "sketch/region_holes.hpp"

namespace bs {

namespace {

// Radii never go below this (a region thinner than a cell still has some thickness).
constexpr float kMinRadiusCells = 0.25f;
// Cells of arclength before a free end that get precise radii before trimming: the end
// cell after thinning is within a cell or two of the cap centre.
constexpr float kPreciseEndCells = 8.0f;
// The first step (in radii) of refine_point's search for a free end's cap centre.
constexpr float kEndSearchRadii = 0.15f;
// A free end's last segment is at least this long (in its radius) after refinement.
constexpr float kMinEndSegmentRadii = 0.5f;

// The painted region as a point test, in the grid's cell-index coordinates (cell (i, j)
// has its centre at (i, j)), with the stamps bucketed so a test reads only nearby ones.
class StampIndex {
public:
  static constexpr int kBucket = 8;  // cells per bucket side

  // `filled`: empty, or w x h, 1 on cells that count as painted whatever the stamps say
  // (holes filled as gaps between strokes, region_holes.hpp).
  StampIndex(const BrushRegion& region, const RegionGrid& grid, const RegionBounds& clip,
             const std::vector<uint8_t>& filled)
      : m_grid(grid), m_clip(clip), m_filled(filled) {
    m_bw = (grid.w + kBucket - 1) / kBucket;
    m_bh = (grid.h + kBucket - 1) / kBucket;
    m_buckets.resize(std::size_t(m_bw) * m_bh);
    const float inv = 1.0f / grid.cell;
    for (const BrushStamp& s : region.stamps()) {
      Disc d{(s.center - grid.origin) * inv - glm::vec2(0.5f), s.radius * inv, s.erase};
      // Range tests and clamps in float: a stamp may lie far outside the grid.
      const float fi0 = std::floor((d.c.x - d.r) / kBucket), fi1 = std::floor((d.c.x + d.r) / kBucket);
      const float fj0 = std::floor((d.c.y - d.r) / kBucket), fj1 = std::floor((d.c.y + d.r) / kBucket);
      if (!(fi0 <= fi1 && fj0 <= fj1) || fi1 < 0.0f || fj1 < 0.0f || fi0 > float(m_bw - 1) ||
          fj0 > float(m_bh - 1))
        continue;
      const int i0 = int(std::max(0.0f, fi0)), i1 = int(std::min(float(m_bw - 1), fi1));
      const int j0 = int(std::max(0.0f, fj0)), j1 = int(std::min(float(m_bh - 1), fj1));
      const uint32_t id = uint32_t(m_discs.size());
      m_discs.push_back(d);
      for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) m_buckets[std::size_t(j) * m_bw + i].push_back(id);
    }
  }

  // Same rule as the raster: the last stamp covering the point decides.
  bool inside(glm::vec2 p) const {
    if (!(p.x >= 0.5f && p.y >= 0.5f && p.x <= float(m_grid.w) - 1.5f && p.y <= float(m_grid.h) - 1.5f))
      return false;
    if (!m_clip.empty()) {
      const glm::vec2 wp = m_grid.origin + (p + glm::vec2(0.5f)) * m_grid.cell;
      if (wp.x < m_clip.lo.x || wp.x > m_clip.hi.x || wp.y < m_clip.lo.y || wp.y > m_clip.hi.y) return false;
    }
    if (!m_filled.empty() && m_filled[std::size_t(std::lround(p.y)) * std::size_t(m_grid.w) + std::size_t(std::lround(p.x))])
      return true;
    const auto& list = m_buckets[std::size_t(int(p.y) / kBucket) * m_bw + std::size_t(int(p.x) / kBucket)];
    for (auto it = list.rbegin(); it != list.rend(); ++it) {
      const Disc& d = m_discs[*it];
      // In double: a stamp far larger than the grid would overflow r * r in float.
      const double vx = double(p.x) - double(d.c.x), vy = double(p.y) - double(d.c.y);
      if (vx * vx + vy * vy <= double(d.r) * double(d.r)) return !d.erase;
    }
    return false;
  }

private:
  struct Disc {
    glm::vec2 c;
    float r;
    bool erase;
  };
  const RegionGrid& m_grid;
  RegionBounds m_clip;
  const std::vector<uint8_t>& m_filled;
  int m_bw = 0, m_bh = 0;
  std::vector<Disc> m_discs;
  std::vector<std::vector<uint32_t>> m_buckets;
};

// Distance from p to the region boundary near the outside cell centre f. The raster
// guarantees that every cell centre nearer than |f - p| is inside, so the boundary is
// about a cell before f. Without the exact region it is estimated grid_offset before f
// (0.25 by default, calibrated on discs and bands). With it, the crossing
// is found by bisection along the ray toward f (fast, used for every skeleton cell), or
// (precise) minimised over a fan of rays around it: the nearest outside cell centre can
// be up to ~27 degrees off the boundary normal, which makes the ray crossing up to a
// cell too long on an oblique edge.
float ray_crossing(const StampIndex& index, glm::vec2 p, glm::vec2 u, float t0) {
  float lo = std::max(0.0f, t0);
  while (lo > 0.0f && !index.inside(p + u * lo)) lo = std::max(0.0f, lo - 1.0f);
  if (!index.inside(p + u * lo)) return -1.0f;
  float hi = lo;
  for (int k = 0; k < 64; ++k) {
    hi += 0.5f;
    if (!index.inside(p + u * hi)) break;
    lo = hi;
  }
  for (int it = 0; it < 10; ++it) {  // to 1/2048 cell
    const float mid = 0.5f * (lo + hi);
    (index.inside(p + u * mid) ? lo : hi) = mid;
  }
  return 0.5f * (lo + hi);
}

float boundary_distance(glm::vec2 p, glm::vec2 f, const StampIndex* index, float grid_offset,
                        bool precise) {
  const float d = glm::length(f - p);
  if (!index || d <= 0.0f) return d - grid_offset;
  const glm::vec2 u = (f - p) / d;
  const float t0 = d - 1.5f;
  const float fast = ray_crossing(*index, p, u, t0);
  if (fast < 0.0f) return d - grid_offset;
  if (!precise) return fast;
  // Two rounds of a parabola through three rays: the crossing distance along a ray at
  // angle phi from the normal of a straight edge is D / cos(phi), nearly a parabola.
  float phi = std::atan2(u.y, u.x);
  float best = fast;
  auto at = [&](float a) {
    const float t = ray_crossing(*index, p, glm::vec2(std::cos(a), std::sin(a)), t0);
    const float v = t < 0.0f ? fast : t;
    best = std::min(best, v);
    return v;
  };
  float centre = fast;
  for (float step : {0.3f, 0.08f}) {
    const float tm = at(phi - step), tp = at(phi + step);
    const float c = (tp + tm - 2.0f * centre) / (2.0f * step * step);
    const float b = (tp - tm) / (2.0f * step);
    float next = phi;
    if (c > 1e-6f) next = phi - std::clamp(b / (2.0f * c), -2.0f * step, 2.0f * step);
    else next = tm < tp ? phi - step : phi + step;
    phi = next;
    centre = at(phi);
  }
  return best;
}

// A point primitive (a blob with no significant branch) or a free end: the skeleton
// cell is up to a cell from the true centre of the maximal disc, so search a sub-cell
// neighbourhood. A point goes where the distance to the boundary D (minimum over 16
// directions) is largest. A free end maximises D + 0.5 * (displacement along the
// outward direction): along the axis before the cap centre D is flat and the term pulls
// outward, beyond it D falls as fast as the end advances, so the optimum is the cap
// centre, where end + D reaches the painted tip. Thinning often stops a few cells short
// of the cap centre (near it the nearest outside cell flips between the sides and the
// cap, so the cells there are no ridge anchors), or a cell or two into a corner of a
// square end, so a free end is searched for over a wider range: a compass search along
// and across the branch, from steps of kEndSearchRadii of its radius down.
void refine_point(const StampIndex& index, glm::vec2& p, float& r, glm::vec2 outward) {
  constexpr int kDirs = 16;
  int first = 0;  // the direction that last limited the distance: tried first
  // Minimum over the directions, or -1 as soon as it cannot exceed `bound`.
  auto distance = [&](glm::vec2 q, float bound) {
    if (!index.inside(q)) return -1.0f;
    float d = 1e30f;
    for (int n = 0; n < kDirs; ++n) {
      const int k = (first + n) % kDirs;
      const float a = float(k) * (6.2831853f / kDirs);
      const float t = ray_crossing(index, q, glm::vec2(std::cos(a), std::sin(a)), r - 2.0f);
      if (t < 0.0f) continue;
      if (t <= bound) {
        first = k;
        return -1.0f;
      }
      d = std::min(d, t);
    }
    return d < 1e30f ? d : -1.0f;
  };
  const glm::vec2 origin = p;
  glm::vec2 best_p = p;
  float best_d = distance(p, -1.0f);
  if (best_d < 0.0f) return;
  float best = best_d;
  if (glm::dot(outward, outward) > 0.0f) {
    // A free end: compass search along and across the branch, from steps of
    // kEndSearchRadii of the radius down to 1/16 cell.
    const glm::vec2 side(-outward.y, outward.x);
    const glm::vec2 dirs[8] = {outward,  -outward, side, -side, glm::normalize(outward + side),
                               glm::normalize(outward - side), glm::normalize(-outward + side),
                               glm::normalize(-outward - side)};
    for (float step = std::max(1.0f, kEndSearchRadii * best_d); step >= 0.0625f;) {
      bool moved = false;
      for (const glm::vec2& d : dirs) {
        const glm::vec2 q = best_p + d * step;
        const float bonus = 0.5f * glm::dot(q - origin, outward);
        const float dq = distance(q, best - bonus);
        if (dq >= 0.0f && dq + bonus > best) {
          best = dq + bonus, best_d = dq, best_p = q;
          moved = true;
        }
      }
      if (!moved) step *= 0.5f;
    }
    p = best_p;
    r = std::max(best_d, kMinRadiusCells);
    return;
  }
  for (float step : {0.4f, 0.1f}) {
    const glm::vec2 c = best_p;
    for (int dj = -2; dj <= 2; ++dj)
      for (int di = -2; di <= 2; ++di) {
        if (di == 0 && dj == 0) continue;
        const glm::vec2 q = c + glm::vec2(float(di), float(dj)) * step;
        const float bonus = 0.5f * glm::dot(q - origin, outward);
        const float d = distance(q, best - bonus);
        if (d >= 0.0f && d + bonus > best) best = d + bonus, best_d = d, best_p = q;
      }
  }
  p = best_p;
  r = std::max(best_d, kMinRadiusCells);
}

// The point about `length` back along the skeleton from its free end v (through
// vertices of degree 2; stops at a junction or the other end).
glm::vec2 along_branch(const Skeleton2D& sk, const std::vector<int>& uses, std::uint32_t v, float length) {
  std::uint32_t prev = v, cur = v;
  float acc = 0.0f;
  for (std::size_t steps = 0; steps <= sk.points.size(); ++steps) {
    std::uint32_t next = cur;
    for (const auto& seg : sk.segments) {
      const std::uint32_t o = seg[0] == cur ? seg[1] : seg[1] == cur ? seg[0] : cur;
      if (o != cur && o != prev) {
        next = o;
        break;
      }
    }
    if (next == cur) break;
    acc += glm::length(sk.points[next] - sk.points[cur]);
    prev = cur;
    cur = next;
    if (acc >= length || uses[cur] != 2) break;
  }
  return sk.points[cur];
}

// After the free ends moved to their cap centres (refine_point), a vertex of degree 2 kept
// by the simplification a cell or two from the end can lie beside or beyond it: the last
// segment would then point anywhere, and the end's cap (which takes that direction)
// with it. Such a vertex closer to a free end than kMinEndSegmentRadii of the end's
// radius goes; the end joins the vertex after it.
void drop_stubs_at_free_ends(Skeleton2D& sk) {
  const std::size_t n = sk.points.size();
  std::vector<std::vector<std::uint32_t>> nb(n);
  for (const auto& seg : sk.segments) {
    if (seg[0] == seg[1]) continue;
    nb[seg[0]].push_back(seg[1]);
    nb[seg[1]].push_back(seg[0]);
  }
  std::vector<char> dropped(n, 0);
  bool any = false;
  for (std::uint32_t v = 0; v < n; ++v) {
    while (nb[v].size() == 1) {
      const std::uint32_t u = nb[v][0];
      if (nb[u].size() != 2 || glm::length(sk.points[u] - sk.points[v]) >= kMinEndSegmentRadii * sk.radii[v]) break;
      const std::uint32_t w = nb[u][0] == v ? nb[u][1] : nb[u][0];
      if (w == v) break;
      dropped[u] = 1;
      any = true;
      nb[u].clear();
      nb[v][0] = w;
      std::replace(nb[w].begin(), nb[w].end(), u, v);
    }
  }
  if (!any) return;
  std::vector<std::uint32_t> index(n, 0);
  Skeleton2D out;
  for (std::uint32_t v = 0; v < n; ++v) {
    if (dropped[v]) continue;
    index[v] = std::uint32_t(out.points.size());
    out.points.push_back(sk.points[v]);
    out.radii.push_back(sk.radii[v]);
  }
  for (std::uint32_t v = 0; v < n; ++v)
    for (std::uint32_t u : nb[v])
      if (v < u) out.segments.push_back({index[v], index[u]});
  out.component_count = sk.component_count;
  sk = std::move(out);
}

std::optional<Skeleton2D> skeletonize(const RegionGrid& grid, const RegionToSkeletonSettings& s,
                                      const StampIndex* index) {
  const JobControl& control = s.control;
  if (control.cancelled()) return std::nullopt;
  Skeleton2D out;
  if (grid.empty() || grid.inside.size() != std::size_t(grid.w) * grid.h || !(grid.cell > 0.0f))
    return out;
  const int w = grid.w, h = grid.h;

  // Buffers kept per thread between calls: on the project's virtual machines fresh memory
  // costs page faults that were a large share of the time at these grid sizes.
  // A progress callback that starts another skeletonisation on this thread gets fresh
  // buffers instead of clobbering these.
  struct Buffers {
    DistanceTransform dt;
    std::vector<uint8_t> axis_cells;
    std::vector<float> radius;
    bool busy = false;
  };
  thread_local Buffers shared;
  Buffers local;
  Buffers& buf = shared.busy ? local : shared;
  buf.busy = true;
  struct Release {
    Buffers& b;
    ~Release() { b.busy = false; }
  } release{buf};
  DistanceTransform& dt = buf.dt;
  std::vector<uint8_t>& axis_cells = buf.axis_cells;
  std::vector<float>& radius = buf.radius;
  distance_transform(grid.inside, w, h, true, dt);
  if (control.cancelled()) return std::nullopt;
  control.report(0.3f);

  MedialAxisSettings ma;
  ma.ridge_gap = s.ridge_gap;
  ma.control = control;
  if (!medial_axis(grid.inside, w, h, dt, ma, axis_cells)) return std::nullopt;
  const std::vector<uint8_t>* axis = &axis_cells;
  control.report(0.7f);

  // Radius per skeleton cell. Where the cell is on a ridge (a neighbour's nearest
  // boundary point is on the far side), the mean of the distances to both sides: it
  // does not depend on where in its cell the true axis runs. Elsewhere (blob centres,
  // junction clusters) the distance to the nearest side.
  const float gap2 = s.ridge_gap * s.ridge_gap;
  auto cell_radius = [&](int i, int j, bool precise) {
    const std::size_t k = std::size_t(j) * w + i;
    const glm::vec2 p{float(i), float(j)};
    const int32_t f = dt.feature[k];
    const glm::vec2 f1{float(f % w), float(f / w)};
    float best = -1.0f;
    glm::vec2 f2(0.0f);
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di) {
        const int ni = i + di, nj = j + dj;
        if ((di == 0 && dj == 0) || ni < 0 || nj < 0 || ni >= w || nj >= h) continue;
        const int32_t g = dt.feature[std::size_t(nj) * w + ni];
        if (!grid.inside[std::size_t(nj) * w + ni] || g < 0) continue;
        const glm::vec2 fg{float(g % w), float(g / w)};
        const float gap = glm::dot(fg - f1, fg - f1);
        if (gap > best) best = gap, f2 = fg;
      }
    const float d1 = boundary_distance(p, f1, index, s.grid_boundary_offset_cells, precise);
    float r;
    // Both sides only when the second feature is really across p (not for the staircase
    // of a 1-cell line, where a neighbour's feature is merely further along).
    if (best > std::max(2.0f, gap2 * float(dt.sq[k])) && glm::dot(f1 - p, f2 - p) < 0.0f) {
      const float d2 = boundary_distance(p, f2, index, s.grid_boundary_offset_cells, precise);
      r = 0.5f * (d1 + d2);
    } else {
      r = d1 + s.one_sided_offset_cells;
    }
    return std::max(r, kMinRadiusCells);
  };
  radius.assign(axis->size(), 0.0f);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const std::size_t k = std::size_t(j) * w + i;
      if ((*axis)[k] && dt.feature[k] >= 0) radius[k] = cell_radius(i, j, false);
    }

  SkeletonGraph graph = build_skeleton_graph(*axis, radius, w, h);
  prune_skeleton_graph(graph, s.graph);
  if (index) {
    // Trimming compares radii along the last cells before a free end to the cell; the
    // fast radii are off by up to ~0.4 cell there, so the cells near free ends get the
    // precise ones first.
    const std::vector<int> deg = graph.degrees();
    for (auto& b : graph.branches) {
      if (!b.alive || b.a == b.b) continue;
      for (int end = 0; end < 2; ++end) {
        if (deg[end == 0 ? b.a : b.b] != 1) continue;
        const std::size_t n = b.points.size();
        float arc = 0.0f;
        for (std::size_t t = 0; t < n; ++t) {
          const std::size_t v = end == 0 ? t : n - 1 - t;
          if (t > 0) arc += glm::length(b.points[v] - b.points[end == 0 ? v - 1 : v + 1]);
          if (arc > kPreciseEndCells) break;
          const int i = int(std::lround(b.points[v].x)), j = int(std::lround(b.points[v].y));
          b.radii[v] = cell_radius(i, j, true);
        }
      }
    }
  }
  trim_skeleton_ends(graph, s.graph);
  if (control.cancelled()) return std::nullopt;
  out = skeleton_from_graph(graph, s.graph);
  // The kept vertices are skeleton cells: give them the precise radius (the smoothed
  // cell radii served pruning and simplification).
  if (index) {
    std::vector<int> uses(out.points.size(), 0);
    for (const auto& seg : out.segments) ++uses[seg[0]], ++uses[seg[1]];
    for (std::size_t v = 0; v < out.points.size(); ++v) {
      if (uses[v] <= 1) {
        // Point primitives and free ends: the thinning's last cell can sit up to a cell
        // off the axis; move it (sub-cell) to where the inscribed disc is largest.
        const int i = int(std::lround(out.points[v].x)), j = int(std::lround(out.points[v].y));
        if (i >= 0 && j >= 0 && i < w && j < h && dt.feature[std::size_t(j) * w + i] >= 0)
          out.radii[v] = cell_radius(i, j, true);
        glm::vec2 outward(0.0f);
        if (uses[v] == 1) {
          // The branch's direction over about one radius: the last segment alone can be a
          // cell or two long, and a tilt in it would walk the end sideways.
          const glm::vec2 from = along_branch(out, uses, std::uint32_t(v), out.radii[v]);
          const glm::vec2 e = out.points[v] - from;
          if (glm::dot(e, e) > 0.0f) outward = glm::normalize(e);
        }
        refine_point(*index, out.points[v], out.radii[v], outward);
        continue;
      }
      const int i = int(std::lround(out.points[v].x)), j = int(std::lround(out.points[v].y));
      if (i < 0 || j < 0 || i >= w || j >= h) continue;
      const std::size_t k = std::size_t(j) * w + i;
      if (grid.inside[k] && dt.feature[k] >= 0) out.radii[v] = cell_radius(i, j, true);
    }
    drop_stubs_at_free_ends(out);
  }

  for (glm::vec2& p : out.points) p = grid.origin + (p + glm::vec2(0.5f)) * grid.cell;
  for (float& r : out.radii) r *= grid.cell;
  control.report(1.0f);
  return out;
}

// The skeletons of the holes (region_holes.hpp), in the grid's units, from the raster
// alone. false when cancelled.
bool hole_skeletons(const RegionGrid& grid, const RegionHoles& holes, const RegionToSkeletonSettings& s,
                    std::vector<Skeleton2D>& out) {
  out.clear();
  RegionToSkeletonSettings hs = s;
  hs.control = JobControl{s.control.cancel_flag, {}};
  for (std::size_t k = 0; k < holes.holes.size(); ++k) {
    auto sk = skeletonize(hole_grid(grid, holes, k), hs, nullptr);
    if (!sk) return false;
    if (!sk->empty()) out.push_back(std::move(*sk));
  }
  return true;
}

}  // namespace

std::optional<Skeleton2D> grid_to_skeleton(const RegionGrid& grid, const RegionToSkeletonSettings& s) {
  RegionHoles holes = find_holes(grid);
  std::optional<Skeleton2D> out;
  if (holes.holes.empty()) {
    out = skeletonize(grid, s, nullptr);
  } else {
    RegionGrid filled = grid;
    fill_narrow_holes(filled, holes, s.min_hole_fraction);
    out = skeletonize(filled, s, nullptr);
    if (out && !out->empty() && !hole_skeletons(filled, holes, s, out->holes)) return std::nullopt;
  }
  return out;
}

std::optional<Skeleton2D> region_to_skeleton(const BrushRegion& region, const RegionToSkeletonSettings& s) {
  if (s.control.cancelled()) return std::nullopt;
  if (region.empty()) return Skeleton2D{};
  thread_local RegionGrid shared_grid;
  thread_local bool grid_busy = false;
  RegionGrid local_grid;
  RegionGrid& grid = grid_busy ? local_grid : shared_grid;  // see skeletonize
  const bool owns = !grid_busy;
  grid_busy = true;
  struct Release {
    bool owns;
    ~Release() {
      if (owns) grid_busy = false;
    }
  } release{owns};
  rasterize_region(region, s.raster, grid);
  if (s.control.cancelled()) return std::nullopt;
  s.control.report(0.1f);
  if (grid.empty()) return Skeleton2D{};
  RegionHoles holes = find_holes(grid);
  const std::vector<uint8_t> filled = fill_narrow_holes(grid, holes, s.min_hole_fraction);
  std::optional<Skeleton2D> out;
  if (!s.exact_radii) {
    out = skeletonize(grid, s, nullptr);
  } else {
    const StampIndex index(region, grid, s.raster.clip, filled);
    out = skeletonize(grid, s, &index);
  }
  if (out && !out->empty() && !hole_skeletons(grid, holes, s, out->holes)) return std::nullopt;
  return out;
}

}  // namespace bs
