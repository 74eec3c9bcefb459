// FillService (derive/fill_service.hpp): a painted branching vessel filled with clones of
// painted cells, checked against the container's own Field in world coordinates with the
// cells' centres and radii as the test painted them (not as the service derived them).
//
// Tolerances:
//   - inside: each clone's centre has value > iso, and 64 points of its sphere at
//     kSphereCheck = 0.95 of its radius do (the synthesis checks 26 points at 1.05 x the
//     radius; between them a sphere against a curved wall can poke out by a few percent);
//   - interpenetration: r_a + r_b - |c_a - c_b| <= overlap_tolerance (0.1) * min radius,
//     + 1e-4 for float rounding;
//   - density (clones per unit plane area, far from the exemplar) within a factor
//     kDensityLo..kDensityHi of the exemplar's;
//   - orientation: elongated clones in the branches lie along the branch (mean |cos| of
//     their turned long axis with the branch direction >= 0.8).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <future>
#include <thread>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "core/job_pool.hpp"
#include "implicit/scalis_kernel.hpp"
#include "derive/fill_service.hpp"
#include "derive/geometry_service.hpp"

namespace bs {
namespace {

constexpr float kSphereCheck = 0.95f;
constexpr double kDensityLo = 0.7, kDensityHi = 1.4;  // issue 8: every branch at the exemplar's density
constexpr float kOverlapTol = 0.1f;  // ContainerSettings::overlap_tolerance's default
constexpr std::uint32_t kVessel = 1;

// The Y vessel in the default plane (world z = 0; plane (u, v) = world (x, -y)): a trunk
// from (-12, 0) to the junction (0, 0), branches to (9, +-7), all of radius 2.
const glm::vec2 kBranchDir[2] = {glm::normalize(glm::vec2(9, 7)), glm::normalize(glm::vec2(9, -7))};

Shape vessel(float length_scale = 1.0f) {
  Shape s;
  s.id = kVessel;
  s.category = ShapeCategory::vessel;
  ShapePart p;
  const float k = length_scale;
  const std::vector<glm::vec2> trunk{{-12 * k, 0}, {0, 0}}, up{{0, 0}, {9 * k, 7 * k}}, down{{0, 0}, {9 * k, -7 * k}};
  p.region.add_stroke(trunk, {}, 2.0f, 0.0f);
  p.region.add_stroke(up, {}, 2.0f, 0.0f);
  p.region.add_stroke(down, {}, 2.0f, 0.0f);
  s.parts.push_back(p);
  s.revision = 1;
  return s;
}

// A painted cell: a dot (half_length 0) or a short band along `dir`, in a plane parallel
// to the vessel's at depth z. What the test knows of it: its centre and bounding radius.
struct Cell {
  std::uint32_t id;
  glm::vec2 uv;
  float z;
  float r;
  float half_length = 0.0f;
  glm::vec2 dir{1, 0};
  glm::vec3 world_centre() const { return {uv.x, -uv.y, z}; }
  float bound() const { return half_length + r; }
  glm::vec3 world_axis() const { return glm::normalize(glm::vec3(dir.x, -dir.y, 0.0f)); }
};

Shape cell_shape(const Cell& c) {
  Shape s;
  s.id = c.id;
  s.category = ShapeCategory::red_cell;
  ShapePart p;
  p.frame.origin = {0.0f, 0.0f, c.z};
  if (c.half_length > 0) {
    const std::vector<glm::vec2> pts{c.uv - c.half_length * c.dir, c.uv + c.half_length * c.dir};
    p.region.add_stroke(pts, {}, c.r, 0.0f);
  } else {
    p.region.add_stamp({c.uv, c.r, false});
  }
  s.parts.push_back(p);
  s.revision = 1;
  return s;
}

// Six cells in a slice of the trunk u in [-9.5, -7.5]: three rows, two per row, the
// outer rows elongated along the trunk and at depths +-0.3, the middle row round.
std::vector<Cell> exemplar_cells() {
  return {{10, {-9.0f, 0.9f}, 0.3f, 0.25f, 0.2f},    {11, {-8.0f, 0.92f}, -0.25f, 0.25f, 0.2f},
          {12, {-9.02f, 0.0f}, 0.0f, 0.35f},         {13, {-8.0f, 0.02f}, 0.05f, 0.35f},
          {14, {-8.98f, -0.9f}, -0.3f, 0.25f, 0.2f}, {15, {-8.02f, -0.88f}, 0.25f, 0.25f, 0.2f}};
}
constexpr double kExemplarPerLength = 6.0 / 2.0;  // cells per unit length of tube

struct Doc {
  std::vector<Shape> shapes;
  std::vector<Cell> cells;
  std::vector<ContainerFill> fills;
};

// The exemplar cells as shapes, and one fill of the vessel listing them.
void add_exemplar_and_fill(Doc& d, std::uint64_t seed) {
  d.cells = exemplar_cells();
  ContainerFill f;
  f.id = 1;
  f.container = kVessel;
  f.seed = seed;
  f.revision = 1;
  for (const Cell& c : d.cells) {
    d.shapes.push_back(cell_shape(c));
    f.elements.push_back(c.id);
  }
  d.fills.push_back(f);
}

Doc case_study(std::uint64_t seed = 1) {
  Doc d;
  d.shapes.push_back(vessel());
  add_exemplar_and_fill(d, seed);
  return d;
}

const Cell* find_cell(const Doc& d, std::uint32_t id) {
  for (const Cell& c : d.cells)
    if (c.id == id) return &c;
  return nullptr;
}

glm::vec3 apply(const glm::mat4& m, glm::vec3 p) { return glm::vec3(m * glm::vec4(p, 1.0f)); }

std::vector<glm::vec3> fibonacci_sphere(int n) {
  std::vector<glm::vec3> out;
  for (int i = 0; i < n; ++i) {
    const float z = 1.0f - 2.0f * (float(i) + 0.5f) / float(n);
    const float rr = std::sqrt(std::max(0.0f, 1.0f - z * z)), a = 2.39996323f * float(i);
    out.push_back({rr * std::cos(a), rr * std::sin(a), z});
  }
  return out;
}

// Runs a fresh geometry + fill service over `d` to completion.
struct Pipeline {
  JobPool pool;
  GeometryService geo;
  FillService fill;
  explicit Pipeline(unsigned threads = 1) : pool(threads), geo(pool), fill(pool) {}
  const FillGeometry& go(const Doc& d) {
    geo.sync(d.shapes);
    fill.sync(d.fills, d.shapes, geo);
    fill.wait_idle();
    fill.collect();
    EXPECT_FALSE(fill.busy());
    EXPECT_FLOAT_EQ(fill.progress(), 1.0f);
    EXPECT_EQ(fill.fills().size(), d.fills.size());
    return fill.fills().front();
  }
};

bool same_clones(const std::vector<CloneInstance>& a, const std::vector<CloneInstance>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].source != b[i].source || a[i].cluster != b[i].cluster ||
        std::memcmp(&a[i].model, &b[i].model, sizeof(glm::mat4)) != 0)
      return false;
  return true;
}

TEST(FillService, ClonesFillEveryBranchInsideAndApart) {
  const Doc d = case_study();
  Pipeline run;
  const FillGeometry& g = run.go(d);
  ASSERT_TRUE(g.done);
  EXPECT_EQ(g.id, 1u);
  EXPECT_EQ(g.revision, 1u);
  EXPECT_EQ(g.elements.size(), 6u) << g.note;
  ASSERT_GT(g.clones.size(), 30u) << g.note;
  const Field& field = *run.geo.field(kVessel);
  const float iso = float(scalis::kIso);
  const auto dirs = fibonacci_sphere(64);

  struct Sphere {
    glm::vec3 c;
    float r;
    bool element;
  };
  std::vector<Sphere> all;
  for (const Cell& c : d.cells) all.push_back({c.world_centre(), c.bound(), true});
  int outside = 0, bad_rotation = 0;
  int trunk_end = 0, branch_end[2] = {0, 0};
  int trunk_slice = 0, branch_slice[2] = {0, 0};
  double along[2] = {0, 0};
  int along_n[2] = {0, 0};
  for (const CloneInstance& ci : g.clones) {
    const Cell* c = find_cell(d, ci.source);
    ASSERT_NE(c, nullptr) << "clone of unknown source " << ci.source;
    const glm::vec3 p = apply(ci.model, c->world_centre());
    all.push_back({p, c->bound(), false});
    if (!(field.value(p) > iso)) ++outside;
    for (const glm::vec3& o : dirs)
      if (!(field.value(p + kSphereCheck * c->bound() * o) > iso)) {
        ++outside;
        break;
      }
    // A rigid turn about the plane normal (world z here): z axis fixed, det +1.
    const glm::mat3 rot(ci.model);
    const glm::vec3 ez = rot * glm::vec3(0, 0, 1);
    if (glm::length(ez - glm::vec3(0, 0, 1)) > 1e-4f || std::abs(glm::determinant(rot) - 1.0f) > 1e-4f) ++bad_rotation;
    const glm::vec2 uv(p.x, -p.y);
    trunk_end += uv.x < -10.0f ? 1 : 0;
    trunk_slice += (uv.x > -6.0f && uv.x < -3.0f) ? 1 : 0;
    for (int b = 0; b < 2; ++b) {
      const float t = glm::dot(uv, kBranchDir[b]);
      const float lat = std::abs(kBranchDir[b].x * uv.y - kBranchDir[b].y * uv.x);
      if (lat > 2.5f) continue;
      branch_end[b] += t > 8.0f ? 1 : 0;
      if (t > 4.0f && t < 7.0f) {
        ++branch_slice[b];
        if (c->half_length > 0) {
          const glm::vec3 axis = rot * c->world_axis();
          along[b] += std::abs(glm::dot(glm::vec2(axis.x, -axis.y), kBranchDir[b]));
          ++along_n[b];
        }
      }
    }
  }
  EXPECT_EQ(outside, 0);
  EXPECT_EQ(bad_rotation, 0);
  // Every branch reached, out to its end.
  EXPECT_GE(trunk_end, 4);
  EXPECT_GE(branch_end[0], 4);
  EXPECT_GE(branch_end[1], 4);
  // Density per unit length of tube (the tube has the exemplar's width everywhere, so per
  // unit length is per unit plane area up to the same factor) in slices of length 3.
  const double dens[3] = {trunk_slice / 3.0, branch_slice[0] / 3.0, branch_slice[1] / 3.0};
  for (double x : dens) {
    EXPECT_GE(x, kDensityLo * kExemplarPerLength) << x;
    EXPECT_LE(x, kDensityHi * kExemplarPerLength) << x;
  }
  for (int b = 0; b < 2; ++b) {
    ASSERT_GT(along_n[b], 0);
    EXPECT_GE(along[b] / along_n[b], 0.8) << "branch " << b << " n " << along_n[b];
  }
  // No interpenetration beyond the tolerance (the person's own cells may touch each other).
  int pen = 0;
  for (std::size_t i = 0; i < all.size(); ++i)
    for (std::size_t j = i + 1; j < all.size(); ++j) {
      if (all[i].element && all[j].element) continue;
      const float p = all[i].r + all[j].r - glm::length(all[i].c - all[j].c);
      if (p > kOverlapTol * std::min(all[i].r, all[j].r) + 1e-4f) ++pen;
    }
  EXPECT_EQ(pen, 0);
  std::printf("fill: %zu clones; per unit length trunk %.2f, branches %.2f %.2f (exemplar %.2f); note '%s'\n",
              g.clones.size(), dens[0], dens[1], dens[2], kExemplarPerLength, g.note.c_str());
}

TEST(FillService, SameDocumentSameClonesOnAnyPool) {
  const Doc d = case_study(7);
  Pipeline a(1), b(4);
  const FillGeometry& ga = a.go(d);
  const FillGeometry& gb = b.go(d);
  ASSERT_FALSE(ga.clones.empty());
  EXPECT_TRUE(same_clones(ga.clones, gb.clones));
  // And the seed matters (so the comparison above could fail).
  const Doc e = case_study(8);
  Pipeline c(1);
  EXPECT_FALSE(same_clones(ga.clones, c.go(e).clones));
}

TEST(FillService, SupersedingEditCancelsAndMatchesAFreshRun) {
  Doc d = case_study(3);
  Doc d2 = d;
  d2.fills[0].seed = 4;
  d2.fills[0].revision = 2;
  Pipeline fresh;
  const std::vector<CloneInstance> want = fresh.go(d2).clones;
  ASSERT_FALSE(want.empty());

  // Queued: both revisions wait behind a held worker; only the newer one runs.
  {
    Pipeline r;
    r.geo.sync(d.shapes);
    r.geo.wait_idle();
    std::promise<void> release;
    std::shared_future<void> gate = release.get_future().share();
    r.pool.submit([gate] { gate.wait(); });
    r.fill.sync(d.fills, d.shapes, r.geo);
    r.fill.sync(d2.fills, d2.shapes, r.geo);
    EXPECT_TRUE(r.fill.busy());
    EXPECT_LT(r.fill.progress(), 1.0f);
    release.set_value();
    r.fill.wait_idle();
    r.fill.collect();
    EXPECT_EQ(r.fill.jobs_started(), 1u);
    EXPECT_EQ(r.fill.fills().front().revision, 2u);
    EXPECT_TRUE(same_clones(r.fill.fills().front().clones, want));
  }
  // Running: the edit arrives once the first clones have streamed in.
  {
    Pipeline r;
    r.geo.sync(d.shapes);
    r.geo.wait_idle();
    r.fill.sync(d.fills, d.shapes, r.geo);
    bool streamed = false;
    for (int i = 0; i < 4000 && !streamed; ++i) {
      r.fill.collect();
      streamed = !r.fill.fills().front().clones.empty() || r.fill.fills().front().done;
      if (!streamed) std::this_thread::sleep_for(std::chrono::microseconds(250));
    }
    EXPECT_TRUE(streamed);
    r.fill.sync(d2.fills, d2.shapes, r.geo);
    EXPECT_EQ(r.fill.fills().front().revision, 2u);
    EXPECT_TRUE(r.fill.fills().front().clones.empty());  // cleared at once, refilled by the new job
    r.fill.wait_idle();
    r.fill.collect();
    EXPECT_TRUE(r.fill.fills().front().done);
    EXPECT_EQ(r.fill.jobs_started(), 2u);
    EXPECT_TRUE(same_clones(r.fill.fills().front().clones, want));
  }
  // An edit of an element shape (same fill revision) restarts too.
  {
    Pipeline r;
    r.go(d);
    const std::uint64_t before = r.fill.jobs_started();
    Doc d3 = d;
    d3.shapes[1].revision = 2;  // same stamps: same clones, but a new job
    r.geo.sync(d3.shapes);
    r.fill.sync(d3.fills, d3.shapes, r.geo);
    r.fill.wait_idle();
    r.fill.collect();
    EXPECT_EQ(r.fill.jobs_started(), before + 1);
    // Unchanged input: no job.
    r.fill.sync(d3.fills, d3.shapes, r.geo);
    r.fill.wait_idle();
    EXPECT_EQ(r.fill.jobs_started(), before + 1);
    EXPECT_TRUE(r.fill.fills().front().done);
  }
}

TEST(FillService, DeletedContainerGivesNoClonesAndANote) {
  Doc d = case_study();
  Pipeline r;
  ASSERT_FALSE(r.go(d).clones.empty());
  d.shapes.erase(d.shapes.begin());  // the vessel
  const FillGeometry& g = r.go(d);
  EXPECT_TRUE(g.done);
  EXPECT_TRUE(g.clones.empty());
  EXPECT_NE(g.note.find("container"), std::string::npos) << g.note;
  // No elements at all.
  Doc e = case_study();
  e.fills[0].elements.clear();
  Pipeline r2;
  const FillGeometry& g2 = r2.go(e);
  EXPECT_TRUE(g2.done);
  EXPECT_TRUE(g2.clones.empty());
  EXPECT_FALSE(g2.note.empty());
  // Fills removed from the document drop their results.
  r2.fill.sync({}, e.shapes, r2.geo);
  EXPECT_TRUE(r2.fill.fills().empty());
  EXPECT_FALSE(r2.fill.collect());
}

TEST(FillService, ElementOutsideTheContainerIsSkippedWithANote) {
  Doc d = case_study();
  const Cell stray{20, {-6.0f, 9.0f}, 0.0f, 0.35f};  // 9 above the trunk's axis
  d.shapes.push_back(cell_shape(stray));
  d.fills[0].elements.push_back(stray.id);
  d.fills[0].elements.push_back(999);  // no such shape
  Pipeline r;
  const FillGeometry& g = r.go(d);
  EXPECT_EQ(g.elements.size(), 6u);
  EXPECT_EQ(std::count(g.elements.begin(), g.elements.end(), 20u), 0);
  EXPECT_NE(g.note.find("20 is not inside"), std::string::npos) << g.note;
  EXPECT_NE(g.note.find("999"), std::string::npos) << g.note;
  EXPECT_GT(g.clones.size(), 30u);
  for (const CloneInstance& c : g.clones) EXPECT_NE(c.source, 20u);
}

TEST(FillService, NonFiniteInputNeverCrashes) {
  Doc d = case_study();
  // NaN stamps (BrushRegion drops them) and a part in a NaN plane.
  Shape bad = cell_shape({30, {-5.0f, 0.0f}, 0.0f, 0.3f});
  bad.parts[0].region.add_stamp({{NAN, 1.0f}, 0.3f, false});
  bad.parts[0].region.add_stamp({{1.0f, 1.0f}, NAN, false});
  ShapePart nan_part = bad.parts[0];
  nan_part.frame.origin = {NAN, 0.0f, 0.0f};
  bad.parts.push_back(nan_part);
  d.shapes.push_back(bad);
  d.fills[0].elements.push_back(30);
  Shape all_nan;
  all_nan.id = 31;
  all_nan.revision = 1;
  ShapePart p;
  p.frame.x_axis = {NAN, NAN, NAN};
  p.region.add_stamp({{-6.0f, 0.0f}, 0.3f, false});
  all_nan.parts.push_back(p);
  d.shapes.push_back(all_nan);
  d.fills[0].elements.push_back(31);
  Pipeline r;
  const FillGeometry& g = r.go(d);
  EXPECT_TRUE(g.done);
  EXPECT_GT(g.clones.size(), 30u);
  for (const CloneInstance& c : g.clones)
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) EXPECT_TRUE(std::isfinite(c.model[i][j]));
  // A container whose plane is NaN: a note, no clones.
  Doc e = case_study();
  e.shapes[0].parts[0].frame.y_axis = {NAN, 0.0f, 0.0f};
  Pipeline r2;
  const FillGeometry& g2 = r2.go(e);
  EXPECT_TRUE(g2.done);
  EXPECT_TRUE(g2.clones.empty());
  EXPECT_FALSE(g2.note.empty());
}

// A vessel with 3x longer branches: far from the exemplar the density holds (the seed
// grid follows the cells' size, not the container's).
TEST(FillService, LongVesselKeepsTheDensity) {
  Doc d = case_study();
  d.shapes[0] = vessel(3.0f);
  Pipeline r;
  const FillGeometry& g = r.go(d);
  int trunk = 0, branch[2] = {0, 0};
  for (const CloneInstance& ci : g.clones) {
    const glm::vec3 p = apply(ci.model, find_cell(d, ci.source)->world_centre());
    const glm::vec2 uv(p.x, -p.y);
    trunk += (uv.x > -30.0f && uv.x < -15.0f) ? 1 : 0;
    for (int b = 0; b < 2; ++b) {
      const float t = glm::dot(uv, kBranchDir[b]);
      const float lat = std::abs(kBranchDir[b].x * uv.y - kBranchDir[b].y * uv.x);
      branch[b] += (lat < 2.5f && t > 10.0f && t < 28.0f) ? 1 : 0;
    }
  }
  const double dens[3] = {trunk / 15.0, branch[0] / 18.0, branch[1] / 18.0};
  for (double x : dens) {
    EXPECT_GE(x, kDensityLo * kExemplarPerLength) << x;
    EXPECT_LE(x, kDensityHi * kExemplarPerLength) << x;
  }
  std::printf("long vessel: %zu clones; per unit length trunk %.2f, branches %.2f %.2f\n", g.clones.size(), dens[0],
              dens[1], dens[2]);
}

// Not a test of speed (never asserted): prints the case-study fill's wall time, and that of
// a vessel with 3x longer branches.
TEST(FillService, CaseStudyTiming) {
  for (float scale : {1.0f, 3.0f}) {
  Doc d = case_study();
  d.shapes[0] = vessel(scale);
  JobPool pool(1);
  GeometryService geo(pool);
  geo.sync(d.shapes);
  geo.wait_idle();
  FillService fill(pool);
  std::printf("vessel length x%.0f:\n", double(scale));
  for (int rep = 0; rep < 3; ++rep) {
    Doc e = d;
    e.fills[0].revision = std::uint64_t(rep) + 2;
    const auto t0 = std::chrono::steady_clock::now();
    fill.sync(e.fills, e.shapes, geo);
    fill.wait_idle();
    fill.collect();
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    std::printf("  case-study fill: %.1f ms, %zu clones\n", ms, fill.fills().front().clones.size());
  }
  }
}

// Several skeleton planes: a horizontal band (-12, 0)..(12, 0) of radius 2 painted in the
// front plane, plus a branch painted from a camera orbited kOrbitDeg about the vertical
// axis through the origin: plane (u, v) -> world u * (cos a, 0, -sin a) + v * (0, -1, 0),
// stroke (0, 0)..(9, 9), radius 2, so it goes down and away in depth, out of the front
// plane. The cells are the trunk's exemplar (in the band only). With `second_in_front`
// the branch is painted in the front plane instead (one skeleton plane).
constexpr float kOrbitDeg = 75.0f;
Doc two_plane_doc(std::uint64_t seed = 1, bool second_in_front = false) {
  Doc d;
  Shape s;
  s.id = kVessel;
  s.category = ShapeCategory::vessel;
  ShapePart band;
  band.region.add_stroke(std::vector<glm::vec2>{{-12, 0}, {12, 0}}, {}, 2.0f, 0.0f);
  s.parts.push_back(band);
  ShapePart branch;
  if (!second_in_front) {
    const float a = (kOrbitDeg * 3.14159265f / 180.0f);
    branch.frame.x_axis = {std::cos(a), 0.0f, -std::sin(a)};
    branch.frame.y_axis = {0.0f, -1.0f, 0.0f};
  }
  branch.region.add_stroke(std::vector<glm::vec2>{{0, 0}, {9, 9}}, {}, 2.0f, 0.0f);
  s.parts.push_back(branch);
  s.revision = 1;
  d.shapes.push_back(s);
  add_exemplar_and_fill(d, seed);
  return d;
}

TEST(FillService, BranchInAnotherPlaneIsFilledInsideAndApart) {
  const Doc d = two_plane_doc();
  Pipeline run;
  const FillGeometry& g = run.go(d);
  ASSERT_TRUE(g.done);
  EXPECT_EQ(g.elements.size(), 6u) << g.note;
  const Field& field = *run.geo.field(kVessel);
  const float iso = float(scalis::kIso);
  const auto dirs = fibonacci_sphere(64);
  const float a = (kOrbitDeg * 3.14159265f / 180.0f);
  const glm::vec3 bx{std::cos(a), 0.0f, -std::sin(a)}, by{0.0f, -1.0f, 0.0f};
  const glm::vec3 tip = 9.0f * bx + 9.0f * by;
  const float len = glm::length(tip);
  const glm::vec3 axis = tip / len;
  struct Sphere {
    glm::vec3 c;
    float r;
    bool element;
  };
  std::vector<Sphere> all;
  for (const Cell& c : d.cells) all.push_back({c.world_centre(), c.bound(), true});
  int outside = 0, bad_rotation = 0, far_half = 0, band_far = 0;
  const glm::vec3 n2 = glm::normalize(glm::cross(by, bx));
  for (const CloneInstance& ci : g.clones) {
    const Cell* c = find_cell(d, ci.source);
    ASSERT_NE(c, nullptr);
    const glm::vec3 p = apply(ci.model, c->world_centre());
    all.push_back({p, c->bound(), false});
    if (!(field.value(p) > iso)) ++outside;
    for (const glm::vec3& o : dirs)
      if (!(field.value(p + kSphereCheck * c->bound() * o) > iso)) {
        ++outside;
        break;
      }
    // Rigid (det +1); a clone in the branch's far half has the branch normal as its z.
    const glm::mat3 rot(ci.model);
    if (std::abs(glm::determinant(rot) - 1.0f) > 1e-4f) ++bad_rotation;
    const float t = glm::dot(p, axis);
    const float lat = glm::length(p - t * axis);
    if (t > 0.5f * len && t < len && lat < 2.5f) {
      ++far_half;
      if (std::abs(std::abs(glm::dot(rot * glm::vec3(0, 0, 1), n2)) - 1.0f) > 1e-3f) ++bad_rotation;
    }
    band_far += (std::abs(p.z) < 2.5f && std::abs(p.y) < 2.5f && p.x > 5.0f) ? 1 : 0;
  }
  EXPECT_EQ(outside, 0);
  EXPECT_EQ(bad_rotation, 0);
  // The far half of the branch (length ~6.4, out of the front plane by up to 8.7) gets
  // cells at about the exemplar's density per unit length (the band still gets its own).
  EXPECT_GE(far_half, int(kDensityLo * kExemplarPerLength * 0.5 * len)) << g.note;
  EXPECT_GE(band_far, 8) << g.note;
  int pen = 0;
  for (std::size_t i = 0; i < all.size(); ++i)
    for (std::size_t j = i + 1; j < all.size(); ++j) {
      if (all[i].element && all[j].element) continue;
      const float p = all[i].r + all[j].r - glm::length(all[i].c - all[j].c);
      if (p > kOverlapTol * std::min(all[i].r, all[j].r) + 1e-4f) ++pen;
    }
  EXPECT_EQ(pen, 0);
  EXPECT_NE(g.note.find("plane of part 1"), std::string::npos) << g.note;
  std::printf("two planes: %zu clones, %d in the branch's far half; note '%s'\n", g.clones.size(), far_half,
              g.note.c_str());
}

TEST(FillService, SeveralPlanesSameClonesOnAnyPool) {
  const Doc d = two_plane_doc(5);
  Pipeline a(1), b(3);
  const FillGeometry& ga = a.go(d);
  const FillGeometry& gb = b.go(d);
  ASSERT_FALSE(ga.clones.empty());
  EXPECT_TRUE(same_clones(ga.clones, gb.clones));
  EXPECT_EQ(ga.note, gb.note);
}

TEST(FillService, CoplanarPartsAreFilledOnce) {
  // The branch painted in the front plane: one skeleton plane, no second run.
  const Doc d = two_plane_doc(1, true);
  Pipeline run;
  const FillGeometry& g = run.go(d);
  ASSERT_TRUE(g.done);
  EXPECT_FALSE(g.clones.empty());
  EXPECT_EQ(g.note.find("plane of part"), std::string::npos) << g.note;
}

}  // namespace
}  // namespace bs
