// Container fills reach every branch at the exemplar's density (issue 8, item 3): Y, T,
// trident and S-shaped vessels painted through the editor's brush in one pass, in several
// passes and with a branch from another view; four or eight cells dabbed in the trunk or
// in an arm; the fill tool's tap and fill.run. Everything measured comes from what the
// test painted, not from the service's own notions:
//   - a branch is one of the centre lines the test painted its strokes along, placed in
//     3D on the plane of the part its pass made (the camera ray of each point);
//   - a cell's centre and bounding radius are those of its dab (its two view points on its
//     part's plane; the brush radius rule of edit/tools/brush_tool.hpp, plus half the dab);
//   - density = cells (exemplar and clones) per unit area of painted vessel: those whose
//     centre lies within the vessel's painted half-width of a branch's centre line, over a
//     window of it clear of junctions (kJunctionClear half-widths) and tips (kTipClear)
//     and, in the exemplar's branch, outside the exemplar's slice (the person's drawing),
//     per window length x painted width. The exemplar's own: its cells over the slice they
//     span along their branch (n cells in a row of spacing s span (n - 1) s; the slice is
//     n s long, centred on them) x painted width.
// Tolerances:
//   - density per branch within kDensityLo..kDensityHi of the exemplar's (the 0.7 to
//     1.4);
//   - inside: each clone's centre has value > iso, and 64 points of its sphere at
//     kSphereCheck of its radius do (the synthesis checks 26 at 1.05 x the radius;
//     between them a sphere against a curved wall can poke out by a few percent);
//   - interpenetration: r_a + r_b - |c_a - c_b| <= overlap_tolerance (0.1) x min radius,
//     + 1e-4 for rounding (the person's own cells may touch each other).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "core/job_pool.hpp"
#include "derive/fill_service.hpp"
#include "derive/geometry_service.hpp"
#include "edit/editor.hpp"
#include "edit/region_brush.hpp"
#include "edit/tools/fill_tool.hpp"
#include "implicit/scalis_kernel.hpp"

namespace bs {
namespace {

constexpr float kAspect = 1.6f;
constexpr double kDensityLo = 0.7, kDensityHi = 1.4;
constexpr float kSphereCheck = 0.95f;
constexpr float kOverlapTol = 0.1f;
constexpr float kJunctionClear = 2.0f, kTipClear = 1.0f;  // x painted half-width
// Vessel strokes (unless a container says otherwise): three strokes of the brush side by
// side, kStrokeGap apart, at pressure kVesselPressure; the painted half-width is the outer
// strokes' offset + the brush radius.
constexpr int kStrokes = 3;
constexpr float kStrokeGap = 0.025f, kVesselPressure = 0.9f;
// A branch painted in a later pass starts kLeadIn back inside the vessel.
constexpr float kLeadIn = 0.08f;
// Cells: dabs kDabLength view widths long at pressure kCellPressure.
constexpr float kCellPressure = 0.0f, kDabLength = 0.002f;

float brush_radius(float pressure) {  // view heights
  return RegionBrush::kDefaultBaseRadius * RegionBrush::pressure_scale(pressure);
}

// Sketch coordinates: view heights from the view's centre, x to the right, y down.
glm::vec2 to_view(glm::vec2 s) { return {0.5f + s.x / kAspect, 0.5f + s.y}; }

struct Branch {
  std::vector<glm::vec2> axis;  // sketch coordinates
  int pass = 0;                 // strokes of one pass are committed together
  bool side_view = false;       // painted after orbiting the camera
  bool junction_start = false, junction_end = false;
};

struct Container {
  std::string name;
  std::vector<Branch> branches;
  int strokes = kStrokes;
  float gap = kStrokeGap, pressure = kVesselPressure;
  float half_width() const { return 0.5f * float(strokes - 1) * gap + brush_radius(pressure); }  // view heights
};

std::vector<glm::vec2> polyline(std::initializer_list<glm::vec2> pts) { return std::vector<glm::vec2>(pts); }

// The same polyline shifted by d along its left normal (averaged at inner vertices).
std::vector<glm::vec2> offset(const std::vector<glm::vec2>& pl, float d) {
  std::vector<glm::vec2> out;
  for (std::size_t i = 0; i < pl.size(); ++i) {
    glm::vec2 t(0.0f);
    if (i > 0) t += glm::normalize(pl[i] - pl[i - 1]);
    if (i + 1 < pl.size()) t += glm::normalize(pl[i + 1] - pl[i]);
    t = glm::normalize(t);
    out.push_back(pl[i] + d * glm::vec2(-t.y, t.x));
  }
  return out;
}

// Dense samples (every 0.005 sketch units) of a polyline.
std::vector<glm::vec2> dense(const std::vector<glm::vec2>& pl) {
  std::vector<glm::vec2> out;
  for (std::size_t i = 0; i + 1 < pl.size(); ++i) {
    const int n = std::max(1, int(std::ceil(glm::length(pl[i + 1] - pl[i]) / 0.005f)));
    for (int k = 0; k < n; ++k) out.push_back(pl[i] + (pl[i + 1] - pl[i]) * (float(k) / float(n)));
  }
  out.push_back(pl.back());
  return out;
}

// The containers, in sketch coordinates. The first branch is the trunk (the tap lands on
// it); branches ending at a junction say so (their windows keep clear of it).
Container y_shape() {
  return {"Y",
          {{polyline({{-0.62f, 0.0f}, {-0.02f, 0.0f}}), 0, false, false, true},
           {polyline({{-0.02f, 0.0f}, {0.55f, -0.34f}}), 1, false, true, false},
           {polyline({{-0.02f, 0.0f}, {0.55f, 0.34f}}), 2, false, true, false}}};
}
Container t_shape() {
  return {"T",
          {{polyline({{0.0f, 0.42f}, {0.0f, -0.2f}}), 0, false, false, true},
           {polyline({{0.0f, -0.2f}, {-0.62f, -0.2f}}), 1, false, true, false},
           {polyline({{0.0f, -0.2f}, {0.62f, -0.2f}}), 2, false, true, false}}};
}
Container trident() {
  return {"trident",
          {{polyline({{-0.66f, 0.0f}, {-0.15f, 0.0f}}), 0, false, false, true},
           {polyline({{-0.15f, 0.0f}, {-0.15f, -0.3f}, {0.6f, -0.3f}}), 1, false, true, false},
           {polyline({{-0.15f, 0.0f}, {0.6f, 0.0f}}), 1, false, true, false},
           {polyline({{-0.15f, 0.0f}, {-0.15f, 0.3f}, {0.6f, 0.3f}}), 2, false, true, false}}};
}
// One full sine period: an S lying on its side, in three consecutive sections.
Container s_shape() {
  std::vector<glm::vec2> pts;
  for (int i = 0; i <= 36; ++i) {
    const float u = -0.64f + 1.28f * float(i) / 36.0f;
    pts.push_back({u, -0.26f * std::sin(3.14159265f * u / 0.64f)});
  }
  Container c{"S", {}};
  for (int s = 0; s < 3; ++s)
    c.branches.push_back({std::vector<glm::vec2>(pts.begin() + 12 * s, pts.begin() + 12 * s + 13), s, false,
                          s > 0, s < 2});
  return c;
}

enum class Passes { one, several, side_view };
const char* passes_name(Passes p) { return p == Passes::one ? "one pass" : p == Passes::several ? "passes" : "side view"; }

// Where the exemplar goes and how its cells sit across the branch.
enum class Pattern { centre, alternating, one_side, two_rows };
const char* pattern_name(Pattern p) {
  switch (p) {
    case Pattern::centre: return "centre row";
    case Pattern::alternating: return "alternating";
    case Pattern::one_side: return "one side";
    default: return "two rows";
  }
}

struct CellInfo {
  std::uint32_t id = 0;
  glm::vec3 centre{0.0f};
  float radius = 0.0f;
  std::size_t branch = 0;
  float arc = 0.0f;  // along its branch
};

struct BranchWorld {
  std::vector<glm::vec3> axis;
  float half_width = 0.0f;  // world
  float length = 0.0f;
  Branch source;
  // Distance of p to the axis, and the arc position of its foot.
  float distance(glm::vec3 p, float* arc) const {
    float best = 1e30f, at = 0.0f, run = 0.0f;
    for (std::size_t i = 0; i + 1 < axis.size(); ++i) {
      const glm::vec3 a = axis[i], d = axis[i + 1] - axis[i];
      const float len = glm::length(d);
      const float t = std::clamp(glm::dot(p - a, d) / (len * len), 0.0f, 1.0f);
      const float dist = glm::length(p - (a + t * d));
      if (dist < best) {
        best = dist;
        at = run + t * len;
      }
      run += len;
    }
    if (arc) *arc = at;
    return best;
  }
  float window_start() const { return (source.junction_start ? kJunctionClear : kTipClear) * half_width; }
  float window_end() const { return length - (source.junction_end ? kJunctionClear : kTipClear) * half_width; }
};

// The point of the plane (origin, normal) under a view position.
glm::vec3 on_plane(const Camera& cam, glm::vec2 view, glm::vec3 origin, glm::vec3 normal) {
  const Ray r = cam.ray_through(view);
  const float t = glm::dot(origin - r.origin, normal) / glm::dot(r.direction, normal);
  return r.origin + t * r.direction;
}

void pen_stroke(Editor& ed, const std::vector<glm::vec2>& view_pts, float pressure) {
  for (std::size_t i = 0; i < view_pts.size(); ++i) {
    PointerEvent e;
    e.id = 0;
    e.source = PointerSource::pen;
    e.phase = i == 0 ? PointerPhase::down : i + 1 == view_pts.size() ? PointerPhase::up : PointerPhase::move;
    e.pos = view_pts[i];
    e.pressure = pressure;
    ed.apply(e);
  }
}

bool act(Editor& ed, const char* name, const char* value = "") { return ed.apply(ActionEvent{name, value, 0}); }

void run_steps(Editor& ed, double& now, double seconds) {
  for (int i = 0; i < int(std::lround(seconds * 60)); ++i) {
    ed.step(now, 1.0 / 60);
    now += 1.0 / 60;
  }
}

// A quarter of a view width: an eighth of a turn about the vertical.
constexpr const char* kSideOrbit = "0.25 0";
constexpr const char* kSideOrbitBack = "-0.25 0";

struct Exemplar {
  std::size_t branch = 0;
  float at = 0.45f;  // fraction of the branch's length where the first cell sits
  Pattern pattern = Pattern::centre;
  float pressure = kCellPressure;  // of the dabs: their size
};

// A container painted, cells dabbed in it, the fill tool's tap, fill.run: what came out.
struct Filled {
  std::unique_ptr<Editor> ed = std::make_unique<Editor>();
  std::uint32_t vessel = 0;
  std::vector<BranchWorld> branches;
  std::vector<CellInfo> cells;
  int cells_per_row = 4, rows = 1;
  float cell_spacing = 0.0f;  // sketch units

  const FillGeometry& fill() const { return ed->fill_geometry().at(0); }
  const CellInfo* cell(std::uint32_t id) const {
    for (const CellInfo& c : cells)
      if (c.id == id) return &c;
    return nullptr;
  }
};

Filled paint_and_fill(const Container& shape, Passes passes, const Exemplar& ex) {
  Filled f;
  Editor& ed = *f.ed;
  ed.set_view_aspect(kAspect);
  double now = 0.0;
  act(ed, "tool.brush");
  act(ed, "shape.category", "vessel");
  int last_pass = 0;
  for (const Branch& b : shape.branches) last_pass = std::max(last_pass, b.pass);
  const int pass_count = passes == Passes::one ? 1 : last_pass + 1;
  // The exemplar (painted before a branch from another view: see paint_cells).
  auto paint_cells = [&] {
    // The exemplar: cells along the branch's centre line from `at`, as the pattern says.
    act(ed, "shape.category", "red_cell");
    const Branch& eb = shape.branches[ex.branch];
    const std::vector<glm::vec2> axis = dense(eb.axis);
    std::vector<float> arcs{0.0f};
    for (std::size_t i = 1; i < axis.size(); ++i) arcs.push_back(arcs.back() + glm::length(axis[i] - axis[i - 1]));
    auto along = [&](float a, float lateral) {
      std::size_t i = 1;
      while (i + 1 < axis.size() && arcs[i] < a) ++i;
      const float t = (a - arcs[i - 1]) / (arcs[i] - arcs[i - 1]);
      const glm::vec2 d = glm::normalize(axis[i] - axis[i - 1]);
      return axis[i - 1] + t * (axis[i] - axis[i - 1]) + lateral * glm::vec2(-d.y, d.x);
    };
    const float r_cell = brush_radius(ex.pressure);
    f.cell_spacing = 3.4f * r_cell;
    std::vector<float> laterals;
    switch (ex.pattern) {
      case Pattern::centre: laterals = {0, 0, 0, 0}; break;
      case Pattern::alternating: laterals = {-0.9f * r_cell, 0.9f * r_cell, -0.9f * r_cell, 0.9f * r_cell}; break;
      case Pattern::one_side: laterals.assign(4, 0.45f * shape.half_width()); break;
      case Pattern::two_rows: laterals = {-0.45f * shape.half_width(), 0.45f * shape.half_width()}; f.rows = 2; break;
    }
    const float start = ex.at * arcs.back();
    std::vector<glm::vec2> dabs;
    if (ex.pattern == Pattern::two_rows) {
      for (int k = 0; k < f.cells_per_row; ++k)
        for (float lat : laterals) dabs.push_back(along(start + float(k) * f.cell_spacing, lat));
    } else {
      for (int k = 0; k < f.cells_per_row; ++k) dabs.push_back(along(start + float(k) * f.cell_spacing, laterals[std::size_t(k)]));
    }
    const Camera cam = ed.camera();
    for (glm::vec2 d : dabs) {
      const glm::vec2 a = to_view(d), b = a + glm::vec2(kDabLength, 0.0f);
      pen_stroke(ed, {a, b}, ex.pressure);
      run_steps(ed, now, 0.8);
      const Shape& cell = ed.document().shapes.back();
      const PlaneFrame& plane = cell.parts.front().frame;
      CellInfo ci;
      ci.id = cell.id;
      ci.centre = on_plane(cam, 0.5f * (a + b), plane.origin, plane.normal());
      const float wpvh = cam.world_per_view_height(glm::dot(plane.origin - cam.eye(), cam.forward()));
      ci.radius = (r_cell + 0.5f * kDabLength * kAspect) * wpvh;
      f.cells.push_back(ci);
    }
  };
  for (int pass = 0; pass < pass_count; ++pass) {
    const bool side = passes == Passes::side_view && pass == last_pass;
    if (side) paint_cells();
    act(ed, "shape.category", "vessel");
    // From another view a branch starts where its junction appears in that view.
    const Camera front = ed.camera();
    if (side) act(ed, "camera.orbit", kSideOrbit);
    const Camera cam = ed.camera();
    std::vector<std::size_t> painted;
    std::vector<std::vector<glm::vec2>> views;  // per painted branch: its axis in the view
    for (std::size_t i = 0; i < shape.branches.size(); ++i) {
      const Branch& b = shape.branches[i];
      if (passes != Passes::one && b.pass != pass) continue;
      glm::vec2 shift(0.0f);
      if (side) {
        const PlaneFrame& first = ed.document().shapes.front().parts.front().frame;
        const glm::vec3 start = on_plane(front, to_view(b.axis.front()), first.origin, first.normal());
        shift = glm::vec2(cam.project(start)) - to_view(b.axis.front());
      }
      painted.push_back(i);
      views.emplace_back();
      for (glm::vec2 s : b.axis) views.back().push_back(to_view(s) + shift);
      // A later pass starts over the vessel (a person paints a branch out of it), so that
      // it extends it rather than making a shape of its own.
      std::vector<glm::vec2> strokes = b.axis;
      if (pass > 0)
        strokes.insert(strokes.begin(), b.axis[0] - kLeadIn * glm::normalize(b.axis[1] - b.axis[0]));
      for (int k = 0; k < shape.strokes; ++k) {
        const float off = (float(k) - 0.5f * float(shape.strokes - 1)) * shape.gap;
        std::vector<glm::vec2> view;
        for (glm::vec2 s : dense(offset(strokes, off))) view.push_back(to_view(s) + shift);
        pen_stroke(ed, view, shape.pressure);
      }
    }
    run_steps(ed, now, 1.0);
    EXPECT_EQ(std::count_if(ed.document().shapes.begin(), ed.document().shapes.end(),
                            [](const Shape& v) { return v.category == ShapeCategory::vessel; }),
              1)
        << shape.name << ", pass " << pass << ": extends the vessel";
    const Shape& vessel = ed.document().shapes.front();
    EXPECT_EQ(vessel.parts.size(), std::size_t(pass + 1)) << shape.name << ": a part per pass";
    f.vessel = vessel.id;
    const PlaneFrame& plane = vessel.parts.back().frame;
    for (std::size_t k = 0; k < painted.size(); ++k) {
      const std::size_t i = painted[k];
      BranchWorld w;
      w.source = shape.branches[i];
      w.source.side_view = side;
      for (glm::vec2 v : views[k]) w.axis.push_back(on_plane(cam, v, plane.origin, plane.normal()));
      const float depth = glm::dot(plane.origin - cam.eye(), cam.forward());
      w.half_width = shape.half_width() * cam.world_per_view_height(depth);
      for (std::size_t k = 0; k + 1 < w.axis.size(); ++k) w.length += glm::length(w.axis[k + 1] - w.axis[k]);
      f.branches.resize(std::max(f.branches.size(), i + 1));
      f.branches[i] = w;
    }
    if (side) act(ed, "camera.orbit", kSideOrbitBack);
  }
  if (passes != Passes::side_view) paint_cells();
  // The fill tool's tap on the trunk, away from the exemplar, then Fill.
  act(ed, "tool.fill");
  const glm::vec2 tap = to_view(shape.branches[0].axis.front() + 0.15f * (shape.branches[0].axis.back() - shape.branches[0].axis.front()));
  pen_stroke(ed, {tap, tap}, 0.6f);
  EXPECT_EQ(ed.find_tool<FillTool>()->container(), f.vessel) << shape.name << ": the tap picks the vessel";
  EXPECT_TRUE(act(ed, "fill.run"));
  run_steps(ed, now, 0.2);
  return f;
}

struct Measured {
  std::vector<double> density;  // per branch, cells per unit area
  double exemplar = 0.0;
  int outside = 0, overlapping = 0;
  std::size_t clones = 0;
};

Measured measure(const Filled& f) {
  Measured m;
  const FillGeometry& g = f.fill();
  const Field* field = f.ed->geometry().field(f.vessel);
  EXPECT_NE(field, nullptr);
  if (!field) return m;
  const float iso = float(scalis::kIso);
  std::vector<glm::vec3> dirs;
  for (int i = 0; i < 64; ++i) {
    const float z = 1.0f - 2.0f * (float(i) + 0.5f) / 64.0f;
    const float rr = std::sqrt(std::max(0.0f, 1.0f - z * z)), a = 2.39996323f * float(i);
    dirs.push_back({rr * std::cos(a), rr * std::sin(a), z});
  }
  struct Sphere {
    glm::vec3 c;
    float r;
    bool exemplar;
  };
  std::vector<Sphere> all;
  for (const CellInfo& c : f.cells) all.push_back({c.centre, c.radius, true});
  for (const CloneInstance& ci : g.clones) {
    const CellInfo* src = f.cell(ci.source);
    EXPECT_NE(src, nullptr) << "clone of an unknown source " << ci.source;
    if (!src) continue;
    const glm::vec3 p = glm::vec3(ci.model * glm::vec4(src->centre, 1.0f));
    all.push_back({p, src->radius, false});
    bool out = !(field->value(p) > iso);
    for (const glm::vec3& o : dirs) out = out || !(field->value(p + kSphereCheck * src->radius * o) > iso);
    m.outside += out;
  }
  m.clones = g.clones.size();
  for (std::size_t i = 0; i < all.size(); ++i)
    for (std::size_t j = i + 1; j < all.size(); ++j) {
      if (all[i].exemplar && all[j].exemplar) continue;
      const float pen = all[i].r + all[j].r - glm::length(all[i].c - all[j].c);
      m.overlapping += pen > kOverlapTol * std::min(all[i].r, all[j].r) + 1e-4f;
    }
  // The exemplar's own: n cells in a row of spacing s over a slice n s long, centred on
  // the row, along the branch its first cell is nearest to.
  std::size_t eb = 0;
  float best = 1e30f;
  for (std::size_t b = 0; b < f.branches.size(); ++b) {
    const float d = f.branches[b].distance(f.cells.front().centre, nullptr);
    if (d < best) {
      best = d;
      eb = b;
    }
  }
  float lo = 1e30f, hi = -1e30f;
  for (const CellInfo& c : f.cells) {
    float arc = 0.0f;
    f.branches[eb].distance(c.centre, &arc);
    lo = std::min(lo, arc);
    hi = std::max(hi, arc);
  }
  const float spacing = (hi - lo) / float(f.cells_per_row - 1);
  const float slice_lo = lo - 0.5f * spacing, slice_hi = hi + 0.5f * spacing;
  m.exemplar = double(f.cells.size()) / (double(slice_hi - slice_lo) * 2.0 * f.branches[eb].half_width);
  // Per branch: the cells within the painted half-width of its centre line, in its
  // window, outside the exemplar's slice (that is the person's drawing, not the fill).
  for (std::size_t bi = 0; bi < f.branches.size(); ++bi) {
    const BranchWorld& b = f.branches[bi];
    auto counted = [&](float arc) {
      return arc >= b.window_start() && arc <= b.window_end() && !(bi == eb && arc > slice_lo && arc < slice_hi);
    };
    int n = 0;
    for (const Sphere& s : all) {
      float arc = 0.0f;
      if (b.distance(s.c, &arc) < b.half_width && counted(arc)) ++n;
    }
    double length = double(b.window_end() - b.window_start());
    if (bi == eb) length -= std::max(0.0, double(std::min(slice_hi, b.window_end()) - std::max(slice_lo, b.window_start())));
    m.density.push_back(length > 0 ? n / (length * 2.0 * b.half_width) : 0.0);
  }
  return m;
}

// Every branch within the tolerance of the exemplar's density, every clone inside, none
// overlapping; returns a one-line summary.
std::string check(const Container& shape, Passes passes, const Exemplar& ex) {
  const Filled f = paint_and_fill(shape, passes, ex);
  const FillGeometry& g = f.fill();
  const std::string what = shape.name + ", " + passes_name(passes) + ", " + pattern_name(ex.pattern) +
                           " in branch " + std::to_string(ex.branch);
  EXPECT_TRUE(g.done) << what;
  EXPECT_EQ(g.elements.size(), f.cells.size()) << what << ": " << g.note;
  const Measured m = measure(f);
  EXPECT_EQ(m.outside, 0) << what;
  EXPECT_EQ(m.overlapping, 0) << what;
  std::string line = what + ": " + std::to_string(m.clones) + " clones; density / exemplar's:";
  for (std::size_t b = 0; b < m.density.size(); ++b) {
    const double rel = m.density[b] / m.exemplar;
    EXPECT_GE(rel, kDensityLo) << what << ", branch " << b << "; note: " << g.note;
    EXPECT_LE(rel, kDensityHi) << what << ", branch " << b << "; note: " << g.note;
    char buf[32];
    std::snprintf(buf, sizeof buf, " %.2f", rel);
    line += buf;
  }
  std::printf("%s\n", line.c_str());
  return line;
}

// The exemplars of every check: the trunk (branch 0) and an arm (branch 1), each with the
// four patterns.
void check_all(const Container& shape, std::initializer_list<Passes> passes) {
  for (Passes p : passes)
    for (std::size_t b : {std::size_t(0), std::size_t(1)})
      for (Pattern pat : {Pattern::centre, Pattern::alternating, Pattern::one_side, Pattern::two_rows})
        check(shape, p, {b, 0.45f, pat});
}

// The case of the issue: a Y painted in one pass - each branch two strokes of the brush
// side by side - four cells dabbed along its trunk's middle, the fill tool tapped on the
// trunk, Fill. Before the fill followed the skeleton's relative depth, its rows followed
// the summed field's iso-value, and here reached the trunk (0.86 x the exemplar's
// density) and the upper arm (0.13) but not the lower arm at all.
TEST(FillBranches, TheReportedYGetsCellsInItsLowerArm) {
  Container y = y_shape();
  y.strokes = 2;
  y.gap = 0.062f;
  y.pressure = 1.0f;
  const float arm = 65.0f * 3.14159265f / 180.0f;
  y.branches[1].axis[1] = y.branches[1].axis[0] + 0.66f * glm::vec2(std::cos(arm), -std::sin(arm));
  y.branches[2].axis[1] = y.branches[2].axis[0] + 0.66f * glm::vec2(std::cos(arm), std::sin(arm));
  const Exemplar dabbed{0, 0.35f, Pattern::centre, 0.45f};
  const Filled f = paint_and_fill(y, Passes::one, dabbed);
  ASSERT_EQ(f.ed->document().shapes.front().parts.size(), 1u) << "one pass, one part";
  const Measured m = measure(f);
  ASSERT_EQ(m.density.size(), 3u);
  EXPECT_GT(m.density[2], 0.0) << "the lower arm holds clones; note: " << f.fill().note;
  check(y, Passes::one, dabbed);
}

TEST(FillBranches, YBranchesAtTheExemplarsDensity) {
  check_all(y_shape(), {Passes::one, Passes::several, Passes::side_view});
}

TEST(FillBranches, TBranchesAtTheExemplarsDensity) {
  check_all(t_shape(), {Passes::one, Passes::several, Passes::side_view});
}

TEST(FillBranches, TridentBranchesAtTheExemplarsDensity) {
  check_all(trident(), {Passes::one, Passes::several, Passes::side_view});
}

// No junction: a long curved vessel, in one pass and in three consecutive passes.
// Painted one third at a time, the S's later parts must lie on its axis (each pass in the
// plane through the middle of what it extends): placed at the surface's depth, as they once
// were, the vessel stepped toward the camera by a radius per pass and the cells dabbed
// over its first third in two rows lay half outside it.
TEST(FillBranches, SSectionsAtTheExemplarsDensity) { check_all(s_shape(), {Passes::one, Passes::several}); }

// The painted document's fill, recomputed by a fresh service on pools of 1 and 3 threads:
// the same clones bit for bit (and the editor's own).
TEST(FillBranches, SameClonesOnAnyPool) {
  const Filled f = paint_and_fill(trident(), Passes::side_view, {1, 0.35f, Pattern::two_rows});
  const Document& doc = f.ed->document();
  ASSERT_FALSE(f.fill().clones.empty());
  auto run = [&](unsigned threads) {
    JobPool pool(threads);
    GeometryService geo(pool);
    FillService fill(pool);
    geo.sync(doc.shapes);
    geo.wait_idle();
    geo.collect();
    fill.sync(doc.fills, doc.shapes, geo);
    fill.wait_idle();
    fill.collect();
    return fill.fills().at(0).clones;
  };
  const auto one = run(1), three = run(3);
  auto same = [](const std::vector<CloneInstance>& a, const std::vector<CloneInstance>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
      if (a[i].source != b[i].source || std::memcmp(&a[i].model, &b[i].model, sizeof(glm::mat4)) != 0) return false;
    return true;
  };
  EXPECT_TRUE(same(one, three));
  EXPECT_TRUE(same(one, f.fill().clones));
}

}  // namespace
}  // namespace bs
