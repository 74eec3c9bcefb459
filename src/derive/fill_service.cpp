#include "derive/fill_service.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <set>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "core/log.hpp"
#include "implicit/field.hpp"
#include "implicit/scalis_kernel.hpp"
#include "mesh/tri_mesh.hpp"
#include "derive/geometry_service.hpp"
#include "derive/shape_geometry.hpp"
#include "derive/container_cross_section.hpp"
#include "synth/container_distribution.hpp"

namespace bs {

namespace {

constexpr std::uint64_t kMissing = std::numeric_limits<std::uint64_t>::max();
constexpr float kRoundRatio = 0.8f;  // minor / major principal moment above this: round

bool finite3(glm::vec3 p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

// The container's skeleton-plane frame: (x, y) in the painted plane, z along its normal.
// Orthonormalised defensively (PlaneFrame promises it, a corrupt document might not).
struct Frame {
  glm::vec3 origin{0.0f}, x{1, 0, 0}, y{0, 1, 0}, n{0, 0, 1};

  glm::vec3 to_world(glm::vec3 p) const { return origin + p.x * x + p.y * y + p.z * n; }
  glm::vec3 to_local(glm::vec3 w) const {
    const glm::vec3 d = w - origin;
    return {glm::dot(d, x), glm::dot(d, y), glm::dot(d, n)};
  }
  glm::vec3 dir_to_local(glm::vec3 v) const { return {glm::dot(v, x), glm::dot(v, y), glm::dot(v, n)}; }
};

std::optional<Frame> make_frame(const PlaneFrame& pf) {
  if (!finite3(pf.origin) || !finite3(pf.x_axis) || !finite3(pf.y_axis)) return std::nullopt;
  const float lx = glm::length(pf.x_axis);
  if (!(lx > 1e-6f)) return std::nullopt;
  Frame f;
  f.origin = pf.origin;
  f.x = pf.x_axis / lx;
  glm::vec3 y = pf.y_axis - glm::dot(pf.y_axis, f.x) * f.x;
  const float ly = glm::length(y);
  if (!(ly > 1e-6f) || !std::isfinite(ly)) return std::nullopt;
  f.y = y / ly;
  f.n = glm::normalize(glm::cross(f.y, f.x));  // PlaneFrame::normal(): toward the painter
  return f;
}

// The in-plane main axis of second moments (cxx, cyy, cxy), in radians; 0 when the minor
// moment is above kRoundRatio of the major (a round cell has no direction).
float principal_direction(double cxx, double cyy, double cxy) {
  const double tr = cxx + cyy, det = cxx * cyy - cxy * cxy;
  const double disc = std::sqrt(std::max(0.0, 0.25 * tr * tr - det));
  const double l1 = 0.5 * tr + disc, l2 = 0.5 * tr - disc;
  return (l1 > 0 && l2 < kRoundRatio * l1) ? float(0.5 * std::atan2(2.0 * cxy, cxx - cyy)) : 0.0f;
}

struct ElementInfo {
  glm::vec3 centre{0.0f};  // container frame
  float radius = 0.0f;
  float orientation = 0.0f;
};

// Centre, bounding radius and in-plane orientation from the element's paint stamps (see
// the header for why the stamps). std::nullopt when no finite paint stamp is left.
std::optional<ElementInfo> describe_element(const Shape& s, const Frame& frame) {
  struct Ball {
    glm::vec3 c;
    float r;
  };
  std::vector<Ball> balls;
  for (const ShapePart& part : s.parts) {
    if (!finite3(part.frame.origin) || !finite3(part.frame.x_axis) || !finite3(part.frame.y_axis)) continue;
    for (const BrushStamp& st : part.region.stamps()) {
      if (st.erase || !(st.radius > 0.0f) || !std::isfinite(st.radius)) continue;
      const glm::vec3 c = frame.to_local(part.frame.to_world(st.center));
      if (finite3(c)) balls.push_back({c, st.radius});
    }
  }
  if (balls.empty()) return std::nullopt;
  glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
  for (const Ball& b : balls) {
    lo = glm::min(lo, b.c - glm::vec3(b.r));
    hi = glm::max(hi, b.c + glm::vec3(b.r));
  }
  ElementInfo e;
  e.centre = 0.5f * (lo + hi);
  // Second moments of the discs in the plane (weights r^2 ~ area).
  double w = 0, mx = 0, my = 0;
  for (const Ball& b : balls) {
    e.radius = std::max(e.radius, glm::length(b.c - e.centre) + b.r);
    const double wi = double(b.r) * b.r;
    w += wi;
    mx += wi * b.c.x;
    my += wi * b.c.y;
  }
  mx /= w;
  my /= w;
  double cxx = 0, cyy = 0, cxy = 0;
  for (const Ball& b : balls) {
    const double wi = double(b.r) * b.r, dx = b.c.x - mx, dy = b.c.y - my, own = 0.25 * wi;
    cxx += wi * (dx * dx + own);
    cyy += wi * (dy * dy + own);
    cxy += wi * dx * dy;
  }
  e.orientation = principal_direction(cxx, cyy, cxy);
  if (!finite3(e.centre) || !std::isfinite(e.radius) || !(e.radius > 0) || !std::isfinite(e.orientation))
    return std::nullopt;
  return e;
}

// The same from an imported shape's mesh (no stamps: a glTF asset), its vertices in the
// container frame: centre of their box, the farthest vertex as radius, the principal
// axis of the vertices projected into the plane.
std::optional<ElementInfo> describe_mesh_element(const TriMesh& mesh, const Frame& frame) {
  glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
  std::vector<glm::vec3> local;
  local.reserve(mesh.positions.size());
  for (const glm::vec3& p : mesh.positions) {
    const glm::vec3 c = frame.to_local(p);
    if (!finite3(c)) continue;
    local.push_back(c);
    lo = glm::min(lo, c);
    hi = glm::max(hi, c);
  }
  if (local.empty()) return std::nullopt;
  ElementInfo e;
  e.centre = 0.5f * (lo + hi);
  double mx = 0, my = 0;
  for (const glm::vec3& c : local) {
    e.radius = std::max(e.radius, glm::length(c - e.centre));
    mx += c.x;
    my += c.y;
  }
  mx /= double(local.size());
  my /= double(local.size());
  double cxx = 0, cyy = 0, cxy = 0;
  for (const glm::vec3& c : local) {
    const double dx = c.x - mx, dy = c.y - my;
    cxx += dx * dx;
    cyy += dy * dy;
    cxy += dx * dy;
  }
  e.orientation = principal_direction(cxx, cyy, cxy);
  if (!finite3(e.centre) || !std::isfinite(e.radius) || !(e.radius > 0) || !std::isfinite(e.orientation))
    return std::nullopt;
  return e;
}

synth::FieldView make_view(const Field& field, const Frame& frame) {
  synth::FieldView v;
  // Captured by pointer: the job owns the Field copy and outlives the view.
  v.value = [f = &field, frame](glm::vec3 p) { return f->value(frame.to_world(p)); };
  v.gradient = [f = &field, frame](glm::vec3 p) { return frame.dir_to_local(f->gradient(frame.to_world(p))); };
  v.iso = float(scalis::kIso);
  const AABB b = field.bounds();
  glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
  for (int k = 0; k < 8; ++k) {
    const glm::vec3 corner{(k & 1) ? b.max.x : b.min.x, (k & 2) ? b.max.y : b.min.y, (k & 4) ? b.max.z : b.min.z};
    const glm::vec3 l = frame.to_local(corner);
    lo = glm::min(lo, l);
    hi = glm::max(hi, l);
  }
  v.bounds_min = lo;
  v.bounds_max = hi;
  return v;
}

// In-plane rotation by `angle` in the frame, as a world rotation (the frame may be
// left-handed, so build it as M Rz M^T rather than from an axis and a sign).
glm::mat4 frame_rotation(const Frame& f, float angle) {
  const float c = std::cos(angle), s = std::sin(angle);
  const glm::vec3 rx = c * f.x + s * f.y;   // image of the frame's x axis
  const glm::vec3 ry = -s * f.x + c * f.y;  // image of its y axis
  // R = [rx ry n] [x y n]^T
  glm::mat3 m(0.0f);
  for (int col = 0; col < 3; ++col)
    for (int row = 0; row < 3; ++row) m[col][row] = rx[row] * f.x[col] + ry[row] * f.y[col] + f.n[row] * f.n[col];
  return glm::mat4(m);
}

// The synthesis' mark grid has grid_resolution cells on the longer side of the bounds, and
// its walks stop on cells another walk marked (one cell around each walk): with a cell
// much larger than the elements, the walks of neighbouring rows, or of a row's two sides
// (at least two element radii apart), stop each other and a branch fills at half density.
// So the cell follows the elements' size: kGridCellPerRadius x their mean radius, within
// [96, kMaxGridResolution] cells (the cap bounds the grid's memory, one int per node and
// row).
constexpr float kGridCellPerRadius = 0.5f;
constexpr int kMaxGridResolution = 384;

int grid_resolution_for(const synth::FieldView& v, const std::vector<synth::ContainerElement>& elements) {
  double r = 0;
  for (const auto& e : elements) r += e.radius;
  r /= double(std::max<std::size_t>(1, elements.size()));
  const double side = std::max(v.bounds_max.x - v.bounds_min.x, v.bounds_max.y - v.bounds_min.y);
  if (!(r > 0) || !std::isfinite(side)) return 96;
  return int(std::clamp(std::ceil(side / (kGridCellPerRadius * r)), 96.0, double(kMaxGridResolution)));
}

// Rotation taking the element's frame `from` to the clone's frame `to`, turned by `angle`
// about `to`'s normal: R = [x' y' n']_to Rz(angle) [x y n]_from^T. Both frames are built
// by make_frame with the same handedness, so R is proper (no mirror). For from == to this
// is frame_rotation, which the first plane keeps using (bit-for-bit results).
glm::mat4 frames_rotation(const Frame& from, const Frame& to, float angle) {
  const float c = std::cos(angle), s = std::sin(angle);
  const glm::vec3 rx = c * to.x + s * to.y;
  const glm::vec3 ry = -s * to.x + c * to.y;
  glm::mat3 m(0.0f);
  for (int col = 0; col < 3; ++col)
    for (int row = 0; row < 3; ++row)
      m[col][row] = rx[row] * from.x[col] + ry[row] * from.y[col] + to.n[row] * from.n[col];
  return glm::mat4(m);
}

// Whether two part planes count as the same skeleton plane: normals within kSamePlaneDeg
// (either sign) and origins within kSamePlaneOffset x the elements' mean radius along the
// normal.
constexpr float kSamePlaneDeg = 10.0f;
constexpr float kSamePlaneOffset = 0.25f;

bool same_plane(const Frame& a, const Frame& b, float mean_radius) {
  const float cosang = std::abs(glm::dot(a.n, b.n));
  if (cosang < std::cos(glm::radians(kSamePlaneDeg))) return false;
  return std::abs(glm::dot(b.origin - a.origin, a.n)) <= kSamePlaneOffset * mean_radius;
}

// A later plane's run (see the header, "Runs").
struct PlaneRun {
  std::size_t part = 0;
  Frame frame;
  glm::vec3 lo{0.0f}, hi{0.0f};  // the part's support boxes, in `frame`
  std::uint64_t seed = 1;
};

// The container's painted skeletons, world space, each segment with the run of its part's
// plane (see the header, "Skeleton"): a point belongs to the run of the segment nearest to
// it relative to its radius.
class PaintedBranches {
public:
  void add(const PartGeometry& part, int run) {
    const Skeleton2D& sk = part.skeleton;
    if (part.points.size() != sk.points.size() || sk.radii.size() != sk.points.size()) return;
    std::vector<char> used(sk.points.size(), 0);
    for (const auto& [a, b] : sk.segments) {
      if (a >= sk.points.size() || b >= sk.points.size()) continue;
      used[a] = used[b] = 1;
      m_segments.push_back({part.points[a], part.points[b], sk.radii[a], sk.radii[b], run});
    }
    for (std::size_t i = 0; i < sk.points.size(); ++i)
      if (!used[i]) m_segments.push_back({part.points[i], part.points[i], sk.radii[i], sk.radii[i], run});
  }
  bool empty() const { return m_segments.empty(); }
  // The run of the segment nearest to world point p relative to its radius (-1: none).
  int run_at(glm::vec3 p) const {
    float best = std::numeric_limits<float>::infinity();
    int run = -1;
    for (const Segment& s : m_segments) {
      const glm::vec3 d = s.b - s.a;
      const float len2 = glm::dot(d, d);
      const float t = len2 > 0.0f ? std::clamp(glm::dot(p - s.a, d) / len2, 0.0f, 1.0f) : 0.0f;
      const float r = s.ra + t * (s.rb - s.ra);
      const float rel = glm::length(p - (s.a + t * d)) / r;
      if (r > 0.0f && rel < best) {
        best = rel;
        run = s.run;
      }
    }
    return run;
  }

private:
  struct Segment {
    glm::vec3 a, b;
    float ra, rb;
    int run;
  };
  std::vector<Segment> m_segments;
};

struct JobInput {
  Field field;
  Frame frame;
  std::vector<synth::ContainerElement> elements;  // shape_id = index here
  std::vector<std::uint32_t> element_ids;
  std::vector<ElementInfo> info;
  std::uint64_t seed = 1;
  std::vector<PlaneRun> later;  // further runs' planes, in part order
  PaintedBranches painted;      // with several runs: which run fills a point
  float thin_radius = 0.0f;     // of the container's painted skeletons (10th percentile)
};

// Every run's cross-section skeleton as synth::SkeletonSegment list in `frame`, each
// with its run. Vertex ids: the point index, offset by the points of the runs before; a
// point used by no segment (a round blob) is a segment of length 0.
std::vector<synth::SkeletonSegment> skeleton_in(const std::vector<Skeleton2D>& skeletons,
                                                const std::vector<Frame>& frames, const Frame& frame) {
  std::vector<synth::SkeletonSegment> out;
  int base = 0;
  for (std::size_t r = 0; r < skeletons.size(); ++r) {
    const Skeleton2D& sk = skeletons[r];
    const Frame& f = frames[r];
    const glm::vec3 n = frame.dir_to_local(f.n);
    std::vector<char> used(sk.points.size(), 0);
    auto add = [&](std::uint32_t a, std::uint32_t b) {
      synth::SkeletonSegment s;
      s.a = frame.to_local(f.to_world({sk.points[a].x, sk.points[a].y, 0.0f}));
      s.b = frame.to_local(f.to_world({sk.points[b].x, sk.points[b].y, 0.0f}));
      s.ra = sk.radii[a];
      s.rb = sk.radii[b];
      s.normal = n;
      s.va = base + int(a);
      s.vb = base + int(b);
      s.run = int(r);
      out.push_back(s);
    };
    if (sk.radii.size() == sk.points.size()) {
      for (const auto& [a, b] : sk.segments) {
        if (a >= sk.points.size() || b >= sk.points.size()) continue;
        used[a] = used[b] = 1;
        add(a, b);
      }
      for (std::uint32_t i = 0; i < sk.points.size(); ++i)
        if (!used[i]) add(i, i);
    }
    base += int(sk.points.size());
  }
  return out;
}

// The FieldView of a later plane: the container's field in the run's frame, bounds
// restricted to the part.
synth::FieldView make_later_view(const Field& field, const PlaneRun& run) {
  synth::FieldView v = make_view(field, run.frame);
  v.bounds_min = run.lo;
  v.bounds_max = run.hi;
  return v;
}

// The cross-section raster needs this many cells across the container's thin radius (as
// the painted regions' own, derive/shape_geometry.hpp), not as many as the mark grid has
// across an element: it is field evaluations, one per cell.
constexpr float kSectionCellsPerRadius = 8.0f;

// Every run's FieldView (run 0 first, then `later` in order): the field in the run's
// frame, the cross-section skeleton of every run's plane in that frame (raster cell: the
// run's mark-grid cell, or 1/kSectionCellsPerRadius of the container's thin radius when
// coarser), and which run fills a point (see the header, "Skeleton"). std::nullopt when
// cancelled.
std::optional<std::vector<synth::FieldView>> run_views(const JobInput& input, const JobControl& job) {
  std::vector<Frame> frames{input.frame};
  std::vector<synth::FieldView> views{make_view(input.field, input.frame)};
  for (const PlaneRun& run : input.later) {
    frames.push_back(run.frame);
    views.push_back(make_later_view(input.field, run));
  }
  std::vector<Skeleton2D> sections;
  for (std::size_t r = 0; r < frames.size(); ++r) {
    const synth::FieldView& v = views[r];
    const float side = std::max(v.bounds_max.x - v.bounds_min.x, v.bounds_max.y - v.bounds_min.y);
    const CrossSectionFrame plane{frames[r].origin, frames[r].x, frames[r].y};
    const float mark_cell = side / float(grid_resolution_for(v, input.elements));
    auto sk = cross_section_skeleton(input.field, plane, v.bounds_min, v.bounds_max,
                                     std::max(mark_cell, input.thin_radius / kSectionCellsPerRadius), job);
    if (!sk) return std::nullopt;
    sections.push_back(std::move(*sk));
  }
  for (std::size_t r = 0; r < frames.size(); ++r) {
    views[r].skeleton = skeleton_in(sections, frames, frames[r]);
    views[r].run = int(r);
    if (!input.later.empty() && !input.painted.empty())
      views[r].run_at = [painted = &input.painted, frame = frames[r]](glm::vec3 p) {
        return painted->run_at(frame.to_world(p));
      };
  }
  return views;
}

// World spheres already placed (exemplar elements, accepted clones), hashed on a cubic
// grid of cell >= the largest diameter so that a query looks at 27 cells.
class SphereSet {
public:
  explicit SphereSet(float cell) : m_cell(std::max(cell, 1e-6f)) {}
  void add(glm::vec3 c, float r) { m_cells[key(c)].push_back({c, r}); }
  bool overlaps(glm::vec3 c, float r, float tolerance) const {
    const auto k = cell_of(c);
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          auto it = m_cells.find(pack(k[0] + dx, k[1] + dy, k[2] + dz));
          if (it == m_cells.end()) continue;
          for (const Ball& b : it->second)
            if ((r + b.r) - glm::length(c - b.c) > tolerance * std::min(r, b.r)) return true;
        }
    return false;
  }

private:
  struct Ball {
    glm::vec3 c;
    float r;
  };
  std::array<std::int64_t, 3> cell_of(glm::vec3 c) const {
    return {std::int64_t(std::floor(c.x / m_cell)), std::int64_t(std::floor(c.y / m_cell)),
            std::int64_t(std::floor(c.z / m_cell))};
  }
  static std::uint64_t pack(std::int64_t x, std::int64_t y, std::int64_t z) {
    auto u = [](std::int64_t v) { return std::uint64_t(v) & 0x1FFFFF; };
    return u(x) | (u(y) << 21) | (u(z) << 42);
  }
  std::uint64_t key(glm::vec3 c) const {
    const auto k = cell_of(c);
    return pack(k[0], k[1], k[2]);
  }
  float m_cell;
  std::map<std::uint64_t, std::vector<Ball>> m_cells;
};

}  // namespace

FillService::FillService(JobPool& pool) : m_jobs(pool) {}

FillService::~FillService() = default;

void FillService::sync(const std::vector<ContainerFill>& fills, const std::vector<Shape>& shapes,
                       const GeometryService& geometry, const ImportedMeshes& imported) {
  std::map<std::uint32_t, const Shape*> by_id;
  for (const Shape& s : shapes) by_id.emplace(s.id, &s);
  auto shape_key = [&](std::uint32_t id, std::vector<std::uint64_t>& key) {
    auto it = by_id.find(id);
    key.push_back(id);
    key.push_back(it == by_id.end() ? kMissing : it->second->revision);
    const Field* f = geometry.field(id);
    key.push_back(f && f->has_positive() ? 1 : 0);
  };

  std::vector<FillGeometry> next;
  std::set<std::uint32_t> seen;
  for (const ContainerFill& fill : fills) {
    if (!seen.insert(fill.id).second) {
      log::warn("fill: duplicate fill id " + std::to_string(fill.id) + " ignored");
      continue;
    }
    std::vector<std::uint64_t> key{fill.revision, fill.seed};
    shape_key(fill.container, key);
    key.push_back(fill.elements.size());
    for (std::uint32_t el : fill.elements) shape_key(el, key);

    auto old = std::find_if(m_fills.begin(), m_fills.end(), [&](const FillGeometry& g) { return g.id == fill.id; });
    auto [eit, fresh] = m_entries.try_emplace(fill.id);
    Entry& e = eit->second;
    if (!fresh && e.key == key && old != m_fills.end()) {
      next.push_back(std::move(*old));
      continue;
    }
    // New input: whatever ran for the old one is superseded, below, by the new job
    // (m_jobs.submit) or dropped when there is nothing to run.
    e.key = std::move(key);
    FillGeometry g;
    g.id = fill.id;
    g.revision = fill.revision;

    auto give_up = [&](std::string why) {
      m_jobs.drop(fill.id);
      g.done = true;
      g.note += why;
      next.push_back(std::move(g));
    };
    auto cit = by_id.find(fill.container);
    const Field* cfield = geometry.field(fill.container);
    if (cit == by_id.end()) {
      give_up("container shape " + std::to_string(fill.container) + " not found: nothing to fill. ");
      continue;
    }
    if (!cfield || !cfield->has_positive() || cit->second->parts.empty()) {
      give_up("container shape " + std::to_string(fill.container) + " has no painted field: nothing to fill. ");
      continue;
    }
    const std::optional<Frame> frame = make_frame(cit->second->parts.front().frame);
    if (!frame) {
      give_up("container's first painted part has a degenerate plane: nothing to fill. ");
      continue;
    }
    auto input = std::make_shared<JobInput>();
    input->frame = *frame;
    input->seed = fill.seed;
    if (const ShapeField* sf = geometry.shape_field(fill.container)) {
      std::vector<float> radii;
      for (const PartGeometry& pg : sf->parts) radii.insert(radii.end(), pg.skeleton.radii.begin(), pg.skeleton.radii.end());
      std::erase_if(radii, [](float r) { return !(r > 0.0f) || !std::isfinite(r); });
      if (!radii.empty()) {
        const auto k = radii.begin() + std::ptrdiff_t(radii.size() / 10);
        std::nth_element(radii.begin(), k, radii.end());
        input->thin_radius = *k;
      }
    }
    input->field = *cfield;  // the job's own copy (see header)
    const synth::FieldView view = make_view(input->field, *frame);
    std::set<std::uint32_t> used;
    for (std::uint32_t el : fill.elements) {
      if (el == fill.container || !used.insert(el).second) continue;
      auto sit = by_id.find(el);
      const Field* ef = geometry.field(el);
      std::optional<ElementInfo> info;
      if (sit != by_id.end() && ef && ef->has_positive()) {
        info = describe_element(*sit->second, *frame);
      } else if (sit != by_id.end() && !sit->second->asset.empty() && imported) {
        if (const TriMesh* m = imported(el)) info = describe_mesh_element(*m, *frame);
      }
      if (!info) {
        g.note += "element shape " + std::to_string(el) + " missing, or without a painted field or mesh: skipped. ";
        continue;
      }
      const float v = view.value(info->centre);
      if (!(std::isfinite(v) && v > view.iso)) {
        g.note += "element shape " + std::to_string(el) + " is not inside the container: skipped. ";
        continue;
      }
      synth::ContainerElement ce;
      ce.position = info->centre;
      ce.radius = info->radius;
      ce.orientation = info->orientation;
      ce.shape_id = int(input->elements.size());
      input->elements.push_back(ce);
      input->element_ids.push_back(el);
      input->info.push_back(*info);
    }
    g.elements = input->element_ids;
    if (input->elements.empty()) {
      give_up("no exemplar element inside the container: nothing to fill. ");
      continue;
    }

    // Further skeleton planes (see the header, "Runs"), and which run each part's painted
    // branches belong to.
    const Shape& cshape = *cit->second;
    if (cshape.parts.size() > 1) {
      const ShapeField* sf = geometry.shape_field(fill.container);
      if (!sf || sf->parts.size() != cshape.parts.size()) {
        g.note += "container's part geometry unavailable: only its first plane filled. ";
      } else {
        float rmean = 0.0f;
        for (const auto& el : input->elements) rmean += el.radius;
        rmean /= float(input->elements.size());
        std::vector<Frame> filled{*frame};
        for (std::size_t k = 0; k < cshape.parts.size(); ++k) {
          const PartGeometry& pg = sf->parts[k];
          if (pg.primitive_count == 0 || pg.bounds.empty()) continue;
          if (k == 0) {
            input->painted.add(pg, 0);
            continue;
          }
          const std::optional<Frame> fk = make_frame(cshape.parts[k].frame);
          if (!fk) {
            g.note += "part " + std::to_string(k) + " of the container has a degenerate plane: not filled. ";
            continue;
          }
          auto same = std::find_if(filled.begin(), filled.end(), [&](const Frame& f) { return same_plane(f, *fk, rmean); });
          if (same != filled.end()) {
            input->painted.add(pg, int(same - filled.begin()));
            continue;
          }
          PlaneRun run;
          run.part = k;
          run.frame = *fk;
          run.lo = glm::vec3(std::numeric_limits<float>::max());
          run.hi = glm::vec3(-std::numeric_limits<float>::max());
          for (int c = 0; c < 8; ++c) {
            const AABB& b = pg.bounds;
            const glm::vec3 corner{(c & 1) ? b.max.x : b.min.x, (c & 2) ? b.max.y : b.min.y, (c & 4) ? b.max.z : b.min.z};
            const glm::vec3 l = fk->to_local(corner);
            run.lo = glm::min(run.lo, l);
            run.hi = glm::max(run.hi, l);
          }
          if (!finite3(run.lo) || !finite3(run.hi)) continue;
          run.seed = fill.seed + 0x9E3779B97F4A7C15ull * std::uint64_t(k);
          input->painted.add(pg, int(filled.size()));  // filled[i] is run i's plane
          filled.push_back(*fk);
          input->later.push_back(run);
        }
      }
    }
    auto job = [input](JobRun<FillResult>& job_run) {
      // Every run's FieldView, skeleton and plane test included (nullopt: cancelled).
      auto views = run_views(*input, job_run.control());
      if (!views) return;
      const synth::FieldView& view = views->front();
      std::size_t overlapping = 0;
      const float runs = float(1 + input->later.size());
      // World spheres placed so far, for the later planes' runs (only kept when there are).
      const bool several = !input->later.empty();
      float rmax = 0.0f;
      for (const ElementInfo& el : input->info) rmax = std::max(rmax, el.radius);
      SphereSet placed(2.0f * rmax);
      if (several)
        for (const ElementInfo& el : input->info) placed.add(input->frame.to_world(el.centre), el.radius);
      synth::ContainerSettings st;
      st.seed = input->seed;
      st.plane_z = 0.0f;
      st.grid_resolution = grid_resolution_for(view, input->elements);
      st.job = job_run.control();
      st.job.progress = [&job_run, runs](float f) { job_run.control().report(f / runs); };
      st.on_clone = [&](const synth::ContainerClone& c) {
        if (c.from_exemplar) return;  // the person's own sub-shape, drawn as itself
        if (c.shape_id < 0 || std::size_t(c.shape_id) >= input->info.size()) return;
        const ElementInfo& el = input->info[std::size_t(c.shape_id)];
        CloneInstance ci;
        ci.source = input->element_ids[std::size_t(c.shape_id)];
        ci.cluster = c.cluster;
        const glm::mat4 to = glm::translate(glm::mat4(1.0f), input->frame.to_world(c.position));
        const glm::mat4 from = glm::translate(glm::mat4(1.0f), -input->frame.to_world(el.centre));
        ci.model = to * frame_rotation(input->frame, c.orientation - el.orientation) * from;
        if (several) placed.add(input->frame.to_world(c.position), c.radius);
        job_run.publish([&](FillResult& r) { r.pending.push_back(ci); });
      };
      auto result = synth::distribute_in_container(view, input->elements, st);
      if (!result) return;  // cancelled: a newer job owns the slot
      std::string note = result->note;
      // Further skeleton planes, in part order (see the header, "Several planes").
      for (std::size_t r = 0; r < input->later.size(); ++r) {
        const PlaneRun& run = input->later[r];
        const synth::FieldView& lview = (*views)[r + 1];
        std::size_t placed_here = 0;
        synth::ContainerSettings ls;
        ls.seed = run.seed;
        ls.plane_z = 0.0f;
        ls.grid_resolution = grid_resolution_for(lview, input->elements);
        ls.job = job_run.control();
        ls.job.progress = [&job_run, runs, r](float f) { job_run.control().report((float(r + 1) + f) / runs); };
        // The first plane's analysis, as it is: the exemplar's iso-line clusters (values,
        // spacing, angles to the iso-line, depths about their plane) walked on this
        // plane's iso-lines of the same field.
        ls.analysis = &result->analysis;
        ls.on_clone = [&](const synth::ContainerClone& c) {
          if (c.from_exemplar) return;
          if (c.shape_id < 0 || std::size_t(c.shape_id) >= input->info.size()) return;
          const glm::vec3 w = run.frame.to_world(c.position);
          if (placed.overlaps(w, c.radius, ls.overlap_tolerance)) {
            ++overlapping;
            return;
          }
          placed.add(w, c.radius);
          ++placed_here;
          const ElementInfo& el = input->info[std::size_t(c.shape_id)];
          CloneInstance ci;
          ci.source = input->element_ids[std::size_t(c.shape_id)];
          ci.cluster = c.cluster;
          const glm::mat4 to = glm::translate(glm::mat4(1.0f), w);
          const glm::mat4 from = glm::translate(glm::mat4(1.0f), -input->frame.to_world(el.centre));
          ci.model = to * frames_rotation(input->frame, run.frame, c.orientation - el.orientation) * from;
          job_run.publish([&](FillResult& fr) { fr.pending.push_back(ci); });
        };
        auto lres = synth::distribute_in_container(lview, input->elements, ls);
        if (!lres) return;
        note += "plane of part " + std::to_string(run.part) + ": " + std::to_string(placed_here) + " clone(s). ";
        if (!lres->note.empty()) note += "plane of part " + std::to_string(run.part) + ": " + lres->note;
      }
      if (overlapping)
        note += std::to_string(overlapping) + " clone(s) of a later plane overlapping one already placed dropped. ";
      job_run.publish([&](FillResult& fr) {
        fr.finished = true;
        fr.note = std::move(note);
      });
    };
    next.push_back(std::move(g));
    m_jobs.submit(fill.id, std::move(job));  // supersedes the fill's previous job
  }
  // Fills no longer listed.
  for (auto it = m_entries.begin(); it != m_entries.end();) {
    if (seen.count(it->first)) {
      ++it;
      continue;
    }
    m_jobs.drop(it->first);
    it = m_entries.erase(it);
  }
  m_fills = std::move(next);
}

bool FillService::collect() {
  bool changed = false;
  for (FillGeometry& g : m_fills) {
    if (g.done) continue;
    m_jobs.take(g.id, [&](FillResult& r) {
      if (!r.pending.empty()) {
        if (g.clones.empty())
          g.clones = std::move(r.pending);
        else
          g.clones.insert(g.clones.end(), r.pending.begin(), r.pending.end());
        r.pending.clear();
        changed = true;
      }
      if (r.finished) {
        g.done = true;
        g.note += r.note;
        changed = true;
      }
    });
  }
  return changed;
}

void FillService::wait_idle() { m_jobs.wait_idle(); }

bool FillService::busy() const { return m_jobs.busy(); }

float FillService::progress() const { return m_jobs.progress(); }

std::uint64_t FillService::jobs_started() const { return m_jobs.jobs_run(); }

}  // namespace bs
