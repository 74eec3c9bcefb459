// Fidelity of painted shapes to what was painted, measured on the final mesh: bands of
// constant width (painted back and forth, or in single strokes) stay straight, keep their
// width and end in round caps at the painted end; each arm of a Y and a curved band the
// same; painted holes stay open at their painted size (rings, a plate with two holes, a
// vessel wall with a window). Everything is painted through the real RegionBrush with
// pointer events, as a new user would, in pixels of a 1280 x 800 view.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "implicit/scalis_kernel.hpp"
#include "util/mesh_checks.hpp"
#include "util/shape_test_helpers.hpp"

namespace bs {
namespace {

constexpr float kAspect = 1.6f;
constexpr float kViewH = 800.0f;  // pixels
constexpr float kPi = 3.14159265f;

glm::vec2 px(float x, float y) { return {x / (kViewH * kAspect), y / kViewH}; }
glm::vec2 px(glm::vec2 p) { return px(p.x, p.y); }

// A stroke through pixel points, densely sampled.
std::vector<glm::vec2> px_polyline(const std::vector<glm::vec2>& corners) {
  std::vector<glm::vec2> v;
  for (glm::vec2 c : corners) v.push_back(px(c));
  return test::polyline(v, kAspect, 0.004f);
}

struct Scene {
  Camera cam;
  test::Painter painter{kAspect};
  float world_per_px() const { return cam.world_per_view_height(cam.distance) / kViewH; }
  glm::vec3 world(glm::vec2 p) const {
    const Ray r = cam.ray_through(px(p));
    return r.origin + r.direction * (cam.distance / glm::dot(r.direction, cam.forward()));
  }
  // Brush radius in pixels at full pressure.
  void brush(float radius_px) { painter.tool.set_base_radius(radius_px / kViewH); }
  void stroke(const std::vector<glm::vec2>& corners, float pressure = 1.0f, bool erase = false) {
    painter.stroke(px_polyline(corners), pressure, erase);
  }
  // Commits, places and meshes the region as one new shape.
  TriMesh mesh(ShapeField* field_out) {
    auto region = painter.commit();
    EXPECT_TRUE(region.has_value());
    if (!region) return {};
    std::vector<Shape> shapes;
    Shape& shape = test::apply_placement(shapes, place_region(region->region, kAspect, cam, {}));
    return test::mesh_shape(shape, 0.0f, field_out);
  }
};

// Back-and-forth strokes filling a rectangle (centre c, length L along `dir`, width W,
// pixels), as a person fills a band: rows one brush width apart or less, the pen lifted
// between rows when `lift`, else one zigzag stroke.
void fill_rectangle(Scene& s, glm::vec2 c, glm::vec2 dir, float L, float W, float brush_px, bool lift) {
  s.brush(brush_px);
  const glm::vec2 n(-dir.y, dir.x);
  const int rows = std::max(2, int(std::ceil((W - 2.0f * brush_px) / (1.4f * brush_px))) + 1);
  std::vector<glm::vec2> zig;
  for (int k = 0; k < rows; ++k) {
    const float off = -0.5f * W + brush_px + (W - 2.0f * brush_px) * float(k) / float(rows - 1);
    glm::vec2 a = c + n * off - dir * (0.5f * L - brush_px), b = c + n * off + dir * (0.5f * L - brush_px);
    if (k % 2) std::swap(a, b);
    if (lift) {
      s.stroke({a, b});
    } else {
      zig.push_back(a);
      zig.push_back(b);
    }
  }
  if (!lift) s.stroke(zig);
}

// Points where the mesh's edges cross the plane {x : dot(x - o, nrm) = 0}.
std::vector<glm::vec3> slice(const TriMesh& m, glm::vec3 o, glm::vec3 nrm) {
  std::vector<glm::vec3> out;
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3)
    for (int e = 0; e < 3; ++e) {
      const glm::vec3 a = m.positions[m.indices[t + e]], b = m.positions[m.indices[t + (e + 1) % 3]];
      const float da = glm::dot(a - o, nrm), db = glm::dot(b - o, nrm);
      if ((da < 0.0f) == (db < 0.0f)) continue;
      out.push_back(a + (b - a) * (da / (da - db)));
    }
  return out;
}

// A cross-section of a tube: its half-width in the painting plane, the offset of its
// middle from the expected axis, and its half-depth (normal to the plane).
struct Section {
  float half_width = 0.0f, centre = 0.0f, half_depth = 0.0f;
  bool ok = false;
};

// Across the tube whose axis runs through `at` along `along` (in the plane with normal
// `plane_n`), considering only section points within `reach` of `at` (other arms).
Section section(const TriMesh& m, glm::vec3 at, glm::vec3 along, glm::vec3 plane_n, float reach) {
  const glm::vec3 side = glm::normalize(glm::cross(plane_n, along));
  float lo = 1e30f, hi = -1e30f, dlo = 1e30f, dhi = -1e30f;
  for (const glm::vec3& p : slice(m, at, along)) {
    if (glm::length(p - at) > reach) continue;
    const float v = glm::dot(p - at, side), z = glm::dot(p - at, plane_n);
    lo = std::min(lo, v), hi = std::max(hi, v);
    dlo = std::min(dlo, z), dhi = std::max(dhi, z);
  }
  Section s;
  if (!(hi > lo)) return s;
  s.ok = true;
  s.half_width = 0.5f * (hi - lo);
  s.centre = 0.5f * (hi + lo);
  s.half_depth = 0.5f * (dhi - dlo);
  return s;
}

// What the acceptance asks of a band (or arm) from painted end a to painted end b (the
// tips of the painted region along its axis), radius r (half the painted width), all in
// world units. `free_a`: the a end is a free end (not a junction).
struct BandReport {
  float width_spread = 0.0f;  // (max - min) / mean of the half-width, middle 60 %
  float width_error = 0.0f;   // |mean / r - 1|
  float roundness = 0.0f;     // max |half_depth / half_width - 1|, middle 60 %
  float bend = 0.0f;          // max |centre offset| / r from a + r to b - r
  float reach_b = 0.0f;       // (surface on the axis beyond b - b) / r, on the field, signed
  float reach_a = 0.0f;
  float cap_b = 0.0f;         // max |distance from the cap centre - r| / r over the b cap (field)
  float cap_a = 0.0f;
};

// Distance from `from` (inside) along unit `dir` to where the field crosses the iso-value.
float surface_along(const Field& f, glm::vec3 from, glm::vec3 dir, float max_d) {
  float lo = 0.0f, hi = max_d;
  if (f.value(from) <= float(scalis::kIso)) return 0.0f;
  for (int i = 0; i < 40; ++i) {
    const float mid = 0.5f * (lo + hi);
    (f.value(from + dir * mid) > float(scalis::kIso) ? lo : hi) = mid;
  }
  return 0.5f * (lo + hi);
}

// A cap, on the field (the mesh's vertices sample a cap only where lattice edges cross
// it): from its centre (the painted end less r) along directions 0..90 degrees off the
// outward axis, in the plane and out of it, where the field crosses the iso-value. reach:
// (distance on the axis - r) / r; worst: max |distance - r| / r.
void cap_shape(const Field& f, glm::vec3 centre, glm::vec3 out, float r, glm::vec3 plane_n, float& reach,
               float& worst) {
  const glm::vec3 side = glm::normalize(glm::cross(plane_n, out));
  worst = 0.0f;
  for (int k = 0; k <= 12; ++k) {
    const float ang = 0.5f * kPi * float(k) / 12.0f;
    for (glm::vec3 lateral : {side, -side, plane_n, -plane_n}) {
      const glm::vec3 dir = std::cos(ang) * out + std::sin(ang) * lateral;
      const float d = surface_along(f, centre, dir, 3.0f * r);
      if (k == 0) reach = (d - r) / r;
      worst = std::max(worst, std::abs(d - r) / r);
    }
  }
}

BandReport measure_band(const TriMesh& m, const Field& f, glm::vec3 a, glm::vec3 b, float r, glm::vec3 plane_n,
                        bool free_a) {
  BandReport rep;
  const float L = glm::distance(a, b);
  const glm::vec3 u = (b - a) / L;
  std::vector<float> hw;
  for (int k = 0; k <= 24; ++k) {
    const float t = L * (0.2f + 0.6f * float(k) / 24.0f);
    const Section s = section(m, a + u * t, u, plane_n, 2.5f * r);
    if (!s.ok) {
      rep.width_spread = 1e9f;
      continue;
    }
    hw.push_back(s.half_width);
    rep.roundness = std::max(rep.roundness, std::abs(s.half_depth / s.half_width - 1.0f));
  }
  if (hw.empty()) return rep;
  const auto [mn, mx] = std::minmax_element(hw.begin(), hw.end());
  double mean = 0.0;
  for (float w : hw) mean += w;
  mean /= double(hw.size());
  rep.width_spread = std::max(rep.width_spread, float((*mx - *mn) / mean));
  rep.width_error = float(std::abs(mean / r - 1.0));
  for (float t = free_a ? r : 3.0f * r; t <= L - r; t += 0.25f * r) {
    const Section s = section(m, a + u * t, u, plane_n, 2.5f * r);
    if (s.ok) rep.bend = std::max(rep.bend, std::abs(s.centre) / r);
  }
  cap_shape(f, b - u * r, u, r, plane_n, rep.reach_b, rep.cap_b);
  if (free_a) cap_shape(f, a + u * r, -u, r, plane_n, rep.reach_a, rep.cap_a);
  return rep;
}

void print(const char* what, const BandReport& r) {
  std::printf("%-34s width spread %5.1f%%  error %5.1f%%  roundness %4.1f%%  bend %5.3f r  reach a %+6.3f r "
              "b %+6.3f r  cap a %5.3f b %5.3f\n",
              what, 100.0f * r.width_spread, 100.0f * r.width_error, 100.0f * r.roundness, r.bend, r.reach_a,
              r.reach_b, r.cap_a, r.cap_b);
}

void expect_band(const BandReport& r, const char* what, bool free_a = true) {
  EXPECT_LE(r.width_spread, 0.05f) << what;
  EXPECT_LE(r.width_error, 0.05f) << what;
  EXPECT_LE(r.roundness, 0.05f) << what;
  EXPECT_LE(r.bend, 0.05f) << what;
  EXPECT_LE(std::abs(r.reach_b), 0.07f) << what;
  EXPECT_LE(r.cap_b, 0.07f) << what;
  if (free_a) {
    EXPECT_LE(std::abs(r.reach_a), 0.07f) << what;
    EXPECT_LE(r.cap_a, 0.07f) << what;
  }
}

void expect_closed_genus(const TriMesh& m, long genus, const char* what) {
  ASSERT_FALSE(m.empty()) << what;
  EXPECT_TRUE(test::closed_manifold(m)) << what;
  EXPECT_EQ(test::component_count(m), 1u) << what;
  EXPECT_EQ(test::genus(m), genus) << what;
}

TEST(ShapeFidelity, BandsPaintedBackAndForthStayStraightAndKeepTheirWidth) {
  // The case: about 450 x 110 px; then 2x to 10x the width, horizontal and slanted,
  // one zigzag stroke or one stroke per row.
  struct Case {
    float length, width, angle;
    bool lift;
  };
  const Case cases[] = {{450, 110, 0.0f, false}, {450, 110, 0.0f, true}, {220, 110, 0.0f, false},
                        {330, 110, 0.0f, true},  {660, 110, 0.0f, false}, {900, 90, 0.0f, false},
                        {450, 110, 0.35f, false}, {400, 130, 1.1f, true}, {300, 60, 0.7f, false}};
  for (const Case& c : cases) {
    Scene s;
    const glm::vec2 dir(std::cos(c.angle), std::sin(c.angle)), centre(640.0f, 400.0f);
    fill_rectangle(s, centre, dir, c.length, c.width, 24.0f, c.lift);
    ShapeField sf;
    const TriMesh m = s.mesh(&sf);
    char what[96];
    std::snprintf(what, sizeof what, "band %.0fx%.0f px at %.2f rad%s", c.length, c.width, c.angle,
                  c.lift ? " (rows)" : " (zigzag)");
    expect_closed_genus(m, 0, what);
    const glm::vec3 a = s.world(centre - dir * (0.5f * c.length)), b = s.world(centre + dir * (0.5f * c.length));
    const BandReport r = measure_band(m, sf.field, a, b, 0.5f * c.width * s.world_per_px(), -s.cam.forward(), true);
    print(what, r);
    expect_band(r, what);
  }
}

TEST(ShapeFidelity, SingleStrokesOfConstantWidthStayStraightWithRoundCaps) {
  // Mouse (full pressure) and pen at a constant 0.6: radius = base * (0.25 + 0.75 p).
  for (float len : {100.0f, 200.0f, 500.0f}) {
    for (float angle : {0.0f, 0.45f, 1.5708f}) {
      for (float base : {12.0f, 30.0f}) {
        for (float pressure : {1.0f, 0.6f}) {
          Scene s;
          s.brush(base);
          const float brush = base * RegionBrush::pressure_scale(pressure);
          const glm::vec2 dir(std::cos(angle), std::sin(angle)), centre(640.0f, 400.0f);
          const glm::vec2 p0 = centre - dir * (0.5f * len), p1 = centre + dir * (0.5f * len);
          s.stroke({p0, p1}, pressure);
          ShapeField sf;
          const TriMesh m = s.mesh(&sf);
          char what[96];
          std::snprintf(what, sizeof what, "stroke %.0f px r %.1f at %.2f", len, brush, angle);
          expect_closed_genus(m, 0, what);
          const glm::vec3 a = s.world(p0 - dir * brush), b = s.world(p1 + dir * brush);
          const BandReport r = measure_band(m, sf.field, a, b, brush * s.world_per_px(), -s.cam.forward(), true);
          print(what, r);
          expect_band(r, what);
        }
      }
    }
  }
}

// A Y of constant width: arms from the centre c to tips at angles (pixels), brush r.
void expect_y_arms(Scene& s, glm::vec2 c, const std::vector<glm::vec2>& tips, float brush, const char* label) {
  ShapeField sf;
  const TriMesh m = s.mesh(&sf);
  expect_closed_genus(m, 0, label);
  for (std::size_t k = 0; k < tips.size(); ++k) {
    const glm::vec2 dir = glm::normalize(tips[k] - c);
    const glm::vec3 a = s.world(c), b = s.world(tips[k] + dir * brush);
    const BandReport r = measure_band(m, sf.field, a, b, brush * s.world_per_px(), -s.cam.forward(), false);
    char what[96];
    std::snprintf(what, sizeof what, "%s arm %zu", label, k);
    print(what, r);
    expect_band(r, what, false);
  }
}

TEST(ShapeFidelity, EachArmOfAConstantWidthYIsATubeOfThatWidth) {
  const glm::vec2 c(640.0f, 420.0f);
  const float brush = 22.0f;
  const std::vector<glm::vec2> tips = {{640.0f, 120.0f}, {400.0f, 620.0f}, {880.0f, 620.0f}};
  {  // One pass: down one arm, up to the centre, out along the others, without lifting.
    Scene s;
    s.brush(brush);
    s.stroke({tips[0], c, tips[1], c, tips[2]});
    expect_y_arms(s, c, tips, brush, "Y one pass");
  }
  {  // Three strokes from the centre out.
    Scene s;
    s.brush(brush);
    for (glm::vec2 t : tips) s.stroke({c, t});
    expect_y_arms(s, c, tips, brush, "Y three strokes");
  }
  {  // A lopsided Y with the pen at a constant 0.7, in one pass from one arm's tip.
    Scene s;
    s.brush(30.0f);
    const float r = 30.0f * RegionBrush::pressure_scale(0.7f);
    const std::vector<glm::vec2> lop = {{560.0f, 90.0f}, {330.0f, 560.0f}, {930.0f, 640.0f}};
    s.stroke({lop[1], c, lop[0], c, lop[2]}, 0.7f);
    expect_y_arms(s, c, lop, r, "Y pen one pass");
  }
}

TEST(ShapeFidelity, CurvedBandKeepsItsWidthAlongTheArcAndEndsInRoundCaps) {
  // Arcs of 140 degrees, skeleton radius 19 r down to 6 r: the tube keeps its width and
  // stays on the painted arc (a convolution surface leans toward the concave side, and a
  // chord of the simplified skeleton cuts inside the arc: part_skeleton.hpp).
  struct Case {
    float brush, R;
  };
  for (const Case& k : {Case{16.0f, 300.0f}, Case{28.0f, 300.0f}, Case{28.0f, 170.0f}}) {
    Scene s;
    s.brush(k.brush);
    const glm::vec2 c(640.0f, 600.0f);
    const float R = k.R, a0 = 200.0f * kPi / 180.0f, a1 = 340.0f * kPi / 180.0f;
    std::vector<glm::vec2> arc;
    for (int i = 0; i <= 96; ++i) {
      const float a = a0 + (a1 - a0) * float(i) / 96.0f;
      arc.push_back(c + R * glm::vec2(std::cos(a), std::sin(a)));
    }
    s.stroke(arc);
    ShapeField sf;
    const TriMesh m = s.mesh(&sf);
    char what[96];
    std::snprintf(what, sizeof what, "arc R %.0f px, r %.0f px", R, k.brush);
    expect_closed_genus(m, 0, what);
    const float r = k.brush * s.world_per_px();
    const glm::vec3 pn = -s.cam.forward();
    auto tangent_at = [&](float a) {
      const glm::vec2 p = c + R * glm::vec2(std::cos(a), std::sin(a));
      return glm::normalize(s.world(p + glm::vec2(-std::sin(a), std::cos(a))) - s.world(p));
    };
    std::vector<float> hw;
    float bend = 0.0f, roundness = 0.0f;
    for (int i = 0; i <= 24; ++i) {
      const float a = a0 + (a1 - a0) * (0.2f + 0.6f * float(i) / 24.0f);
      const Section sec = section(m, s.world(c + R * glm::vec2(std::cos(a), std::sin(a))), tangent_at(a), pn, 2.5f * r);
      ASSERT_TRUE(sec.ok) << what;
      hw.push_back(sec.half_width);
      bend = std::max(bend, std::abs(sec.centre) / r);
      roundness = std::max(roundness, std::abs(sec.half_depth / sec.half_width - 1.0f));
    }
    const auto [mn, mx] = std::minmax_element(hw.begin(), hw.end());
    double mean = 0.0;
    for (float w : hw) mean += w;
    mean /= double(hw.size());
    // Caps: at each end of the stroke, along the arc's tangent there.
    float reach0, cap0, reach1, cap1;
    cap_shape(sf.field, s.world(arc.front()), -tangent_at(a0), r, pn, reach0, cap0);
    cap_shape(sf.field, s.world(arc.back()), tangent_at(a1), r, pn, reach1, cap1);
    std::printf("%-24s width spread %.1f%% error %.1f%% roundness %.1f%% off the arc %.3f r; caps reach %+.3f r "
                "%+.3f r, worst %.3f r %.3f r\n",
                what, 100.0 * (*mx - *mn) / mean, 100.0 * std::abs(mean / r - 1.0), 100.0f * roundness, bend, reach0,
                reach1, cap0, cap1);
    EXPECT_LE((*mx - *mn) / mean, 0.05) << what;
    EXPECT_NEAR(mean / r, 1.0, 0.05) << what;
    EXPECT_LE(roundness, 0.05f) << what;
    EXPECT_LE(bend, 0.05f) << what;
    EXPECT_LE(std::abs(reach0), 0.07f) << what;
    EXPECT_LE(std::abs(reach1), 0.07f) << what;
    EXPECT_LE(cap0, 0.07f) << what;
    EXPECT_LE(cap1, 0.07f) << what;
  }
}

}  // namespace
}  // namespace bs


namespace bs {
namespace {

// Circle through pixel points, closed.
std::vector<glm::vec2> px_circle(glm::vec2 c, float radius, int n = 96) {
  std::vector<glm::vec2> pts;
  for (int k = 0; k <= n; ++k) {
    const float a = 2.0f * kPi * float(k) / float(n);
    pts.push_back(c + radius * glm::vec2(std::cos(a), std::sin(a)));
  }
  return pts;
}

// The painted region (view units, last stamp wins), independent of the code under test.
bool painted(const BrushRegion& region, glm::vec2 view_units) {
  const auto& st = region.stamps();
  for (std::size_t i = st.size(); i-- > 0;) {
    const glm::vec2 d = view_units - st[i].center;
    if (glm::dot(d, d) <= st[i].radius * st[i].radius) return !st[i].erase;
  }
  return false;
}

struct HoleReport {
  float worst = 0.0f;  // max over directions of |field radius / painted radius - 1|
  float mean = 0.0f;   // mean of field radius / painted radius
  bool open = true;    // the field is below the iso-value at the hole's centre
};

// A painted hole around pixel point c: in 24 directions, where the painted region begins
// (bisection in the stamps) and where the field rises through the iso-value in the
// painting plane.
HoleReport measure_hole(Scene& s, const BrushRegion& view_region, const Field& f, glm::vec2 c, float max_px) {
  HoleReport rep;
  const float aspect = kAspect;
  auto view_units = [&](glm::vec2 p) { return glm::vec2(p.x / kViewH, p.y / kViewH); };
  (void)aspect;
  const float iso = float(scalis::kIso);
  rep.open = f.value(s.world(c)) < iso;
  int n = 0;
  for (int k = 0; k < 24; ++k) {
    const float a = 2.0f * kPi * float(k) / 24.0f;
    const glm::vec2 d(std::cos(a), std::sin(a));
    auto first = [&](auto&& in) {
      float lo = 0.0f, hi = -1.0f;
      for (float t = 0.5f; t <= max_px; t += 0.5f)
        if (in(c + d * t)) {
          hi = t;
          break;
        } else {
          lo = t;
        }
      if (hi < 0.0f) return -1.0f;
      for (int it = 0; it < 30; ++it) {
        const float m = 0.5f * (lo + hi);
        (in(c + d * m) ? hi : lo) = m;
      }
      return 0.5f * (lo + hi);
    };
    const float rp = first([&](glm::vec2 p) { return painted(view_region, view_units(p)); });
    const float rf = first([&](glm::vec2 p) { return f.value(s.world(p)) > iso; });
    if (rp <= 0.0f) continue;
    const float q = rf < 0.0f ? 0.0f : rf / rp;
    rep.worst = std::max(rep.worst, std::abs(q - 1.0f));
    rep.mean += q;
    ++n;
  }
  if (n) rep.mean /= float(n);
  return rep;
}

// Commits the painter's region into a new shape; its view region, field and mesh.
struct Made {
  BrushRegion view_region;
  ShapeField field;
  TriMesh mesh;
};
Made make(Scene& s) {
  Made m;
  auto region = s.painter.commit();
  EXPECT_TRUE(region.has_value());
  if (!region) return m;
  m.view_region = region->region;
  std::vector<Shape> shapes;
  Shape& shape = test::apply_placement(shapes, place_region(region->region, kAspect, s.cam, {}));
  m.mesh = test::mesh_shape(shape, 0.0f, &m.field);
  return m;
}

void expect_hole(const HoleReport& h, const char* what) {
  std::printf("%-40s hole radius mean %.3f worst %.1f%% %s\n", what, h.mean, 100.0f * h.worst,
              h.open ? "open" : "CLOSED");
  EXPECT_TRUE(h.open) << what;
  EXPECT_LE(h.worst, 0.10f) << what;
}

TEST(ShapeFidelity, RingsKeepTheirPaintedHoles) {
  // The ring: 350 px across, holes from 70 px (radius half the band's half-width:
  // the smallest the acceptance keeps open) and 90 px (about the band's own width) up,
  // painted as concentric circles with the brush at half pressure; and rings of one wide
  // stroke.
  const glm::vec2 c(640.0f, 400.0f);
  for (float hole_d : {70.0f, 90.0f, 120.0f, 170.0f, 230.0f}) {
    Scene s;
    s.brush(24.0f);  // half pressure: 24 * (0.25 + 0.75 / 2) = 15 px
    const float r_brush = 15.0f, inner = 0.5f * hole_d, outer = 175.0f;
    const int rings = int(std::ceil((outer - inner - 2.0f * r_brush) / (1.4f * r_brush))) + 1;
    for (int k = 0; k < rings; ++k) {
      const float rr = inner + r_brush + (outer - inner - 2.0f * r_brush) * float(k) / float(rings - 1);
      s.stroke(px_circle(c, rr), 0.5f);
    }
    Made m = make(s);
    char what[96];
    std::snprintf(what, sizeof what, "ring 350 px, hole %.0f px", hole_d);
    expect_closed_genus(m.mesh, 1, what);
    {  // The band's cross-section, for the record: in-plane half-width and half-depth.
      const float wpp = s.world_per_px(), mid = 0.5f * (inner + outer), half = 0.5f * (outer - inner);
      const Section sec = section(m.mesh, s.world(c + glm::vec2(mid, 0.0f)), glm::vec3(0, 1, 0), -s.cam.forward(),
                                  1.5f * half * wpp);
      std::printf("%-40s band section: half-width %.3f, half-depth %.3f, middle %+.3f (of the painted half-width)\n",
                  what, sec.half_width / (half * wpp), sec.half_depth / (half * wpp), sec.centre / (half * wpp));
    }
    expect_hole(measure_hole(s, m.view_region, m.field.field, c, 200.0f), what);
  }
  for (float brush : {30.0f, 45.0f}) {
    Scene s;
    s.brush(brush);
    s.stroke(px_circle(c, 100.0f));
    Made m = make(s);
    char what[96];
    std::snprintf(what, sizeof what, "ring of one stroke, brush %.0f px", brush);
    expect_closed_genus(m.mesh, 1, what);
    expect_hole(measure_hole(s, m.view_region, m.field.field, c, 150.0f), what);
  }
}

TEST(ShapeFidelity, PlateWithTwoErasedHolesKeepsBoth) {
  Scene s;
  fill_rectangle(s, {640.0f, 400.0f}, {1.0f, 0.0f}, 620.0f, 300.0f, 30.0f, false);
  // Two holes erased with the brush's eraser end: a circle stroke and a dab.
  const glm::vec2 h1(480.0f, 400.0f), h2(790.0f, 380.0f);
  s.brush(24.0f);
  s.stroke(px_circle(h1, 12.0f, 24), 1.0f, true);
  s.brush(45.0f);
  s.stroke({h2, h2 + glm::vec2(1.0f, 0.0f)}, 1.0f, true);
  Made m = make(s);
  expect_closed_genus(m.mesh, 2, "plate");
  expect_hole(measure_hole(s, m.view_region, m.field.field, h1, 200.0f), "plate, hole 1");
  expect_hole(measure_hole(s, m.view_region, m.field.field, h2, 200.0f), "plate, hole 2");
}

TEST(ShapeFidelity, VesselWallWithAWindowKeepsIt) {
  // A vessel seen from the side: a long band 180 px wide, a window erased in its wall.
  Scene s;
  fill_rectangle(s, {640.0f, 400.0f}, {1.0f, 0.0f}, 900.0f, 180.0f, 30.0f, true);
  s.brush(16.0f);
  const glm::vec2 w(600.0f, 400.0f);
  s.stroke({w - glm::vec2(60.0f, 0.0f), w + glm::vec2(60.0f, 0.0f)}, 1.0f, true);
  s.stroke({w + glm::vec2(-60.0f, 14.0f), w + glm::vec2(60.0f, 14.0f)}, 1.0f, true);
  s.stroke({w + glm::vec2(-60.0f, -14.0f), w + glm::vec2(60.0f, -14.0f)}, 1.0f, true);
  Made m = make(s);
  expect_closed_genus(m.mesh, 1, "vessel window");
  expect_hole(measure_hole(s, m.view_region, m.field.field, w, 200.0f), "vessel window");
}

TEST(ShapeFidelity, LongWigglyWindowStaysOpenAlongItsLength) {
  // An erased zigzag slot in a broad plate: a hole whose own skeleton has many vertices
  // (its radius, 26 px, is about 0.4 of the band around it: a meant hole).
  Scene s;
  fill_rectangle(s, {640.0f, 400.0f}, {1.0f, 0.0f}, 760.0f, 360.0f, 36.0f, false);
  s.brush(26.0f);
  std::vector<glm::vec2> zig;
  for (int k = 0; k <= 8; ++k) zig.push_back({400.0f + 60.0f * float(k), k % 2 ? 370.0f : 430.0f});
  s.stroke(zig, 1.0f, true);
  Made m = make(s);
  expect_closed_genus(m.mesh, 1, "wiggly window");
  // Open along its whole length: below the iso-value on the slot's axis, in the plane.
  int closed = 0;
  for (std::size_t k = 0; k + 1 < zig.size(); ++k)
    for (float t = 0.0f; t < 1.0f; t += 0.1f)
      if (!(m.field.field.value(s.world(zig[k] + (zig[k + 1] - zig[k]) * t)) < float(scalis::kIso))) ++closed;
  EXPECT_EQ(closed, 0);
}

}  // namespace
}  // namespace bs
