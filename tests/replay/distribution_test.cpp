// Distributions end to end, as they are checked from outside: exemplars and containers in
// traces written here (not in the repo) are replayed headless by the app and exported to
// glTF; the synthesized fibres (LINES) and the clones (nodes instancing a cell's mesh)
// read back from the file are measured against their exemplars.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include <glm/geometric.hpp>
#include <tiny_gltf.h>

#include "model/camera.hpp"
#include "edit/editor.hpp"
#include "io/gltf_import.hpp"
#include "replay_util.hpp"
#include "util/field_statistics.hpp"

namespace bs {
namespace {

namespace fs = std::filesystem;
constexpr float kPi = std::numbers::pi_v<float>;

struct Segment {
  glm::vec3 a, b;  // scene units (micrometres)
};

// The vertices of every primitive of `mode` (LINES: fibres; POINTS: dots) in the file, in
// scene units, with their indices (LINES) rebased to the returned array. The file is our
// own export, read with tinygltf directly (the hardened importer keeps triangles only).
struct Primitives {
  std::vector<glm::vec3> positions;
  std::vector<std::uint32_t> indices;
};

Primitives read_primitives(const fs::path& glb, int mode) {
  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  EXPECT_TRUE(loader.LoadBinaryFromFile(&model, &err, &warn, glb.string())) << err;
  Primitives out;
  for (const auto& mesh : model.meshes)
    for (const auto& prim : mesh.primitives) {
      if (prim.mode != mode) continue;
      const auto& pa = model.accessors[std::size_t(prim.attributes.at("POSITION"))];
      const auto& pv = model.bufferViews[std::size_t(pa.bufferView)];
      const auto* pos = reinterpret_cast<const float*>(model.buffers[std::size_t(pv.buffer)].data.data() +
                                                       pv.byteOffset + pa.byteOffset);
      const auto base = std::uint32_t(out.positions.size());
      for (std::size_t i = 0; i < pa.count; ++i)
        out.positions.push_back(glm::vec3(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]) * 1e6f);
      if (prim.indices < 0) continue;
      const auto& ia = model.accessors[std::size_t(prim.indices)];
      const auto& iv = model.bufferViews[std::size_t(ia.bufferView)];
      const unsigned char* ib = model.buffers[std::size_t(iv.buffer)].data.data() + iv.byteOffset + ia.byteOffset;
      for (std::size_t i = 0; i < ia.count; ++i)
        out.indices.push_back(base + (ia.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT
                                          ? reinterpret_cast<const std::uint16_t*>(ib)[i]
                                          : reinterpret_cast<const std::uint32_t*>(ib)[i]));
    }
  return out;
}

std::vector<Segment> read_fibres(const fs::path& glb) {
  const Primitives p = read_primitives(glb, TINYGLTF_MODE_LINE);
  std::vector<Segment> out;
  for (std::size_t i = 0; i + 1 < p.indices.size(); i += 2) out.push_back({p.positions[p.indices[i]], p.positions[p.indices[i + 1]]});
  return out;
}

// The default front view: the texture frame lies in the plane z = 0 through the target,
// view x to the right (world +x), view y down (world -y).
struct FrontView {
  Camera cam;
  float height;  // world units per view height at the target
  FrontView() {
    cam.aspect = 1.6f;
    height = cam.world_per_view_height(cam.distance);
  }
  glm::vec2 to_world(glm::vec2 v) const { return {(v.x - 0.5f) * 1.6f * height, -(v.y - 0.5f) * height}; }
};

// Length-weighted histogram of axial orientations (mod pi) in the XY plane, normalised.
template <class Seg>
std::array<double, 12> orientation_histogram(const std::vector<Seg>& segs) {
  std::array<double, 12> h{};
  double total = 0;
  for (const auto& s : segs) {
    const glm::vec2 d = glm::vec2(s.b) - glm::vec2(s.a);
    const float len = glm::length(d);
    if (!(len > 0)) continue;
    float a = std::atan2(d.y, d.x);
    if (a < 0) a += kPi;
    h[std::min<std::size_t>(11, std::size_t(a / kPi * 12))] += len;
    total += len;
  }
  for (auto& v : h) v /= std::max(total, 1e-12);
  return h;
}

// Histogram distance with a one-bin tolerance: half the L1 distance of the histograms
// smoothed over neighbouring bins (0 identical, 1 disjoint).
double histogram_distance(const std::array<double, 12>& a, const std::array<double, 12>& b) {
  double d = 0;
  for (std::size_t i = 0; i < 12; ++i) {
    auto sm = [&](const std::array<double, 12>& h) { return 0.25 * h[(i + 11) % 12] + 0.5 * h[i] + 0.25 * h[(i + 1) % 12]; };
    d += std::abs(sm(a) - sm(b));
  }
  return 0.5 * d;
}

struct Exemplar2D {
  std::vector<Segment> segments;        // world XY at z = 0
  std::vector<test::Polyline> strokes;  // the same, stroke by stroke
  double length = 0;
};

// Draws the fibres of `strokes` (view coordinates) into the texture frame and grows them.
Exemplar2D sketch_and_synthesize(TraceWriter& w, const std::vector<std::vector<glm::vec2>>& strokes) {
  FrontView view;
  Exemplar2D ex;
  w.action("tool.texture");
  w.action("texture.color", "collagen");
  for (const auto& s : strokes) {
    w.stroke(s, 0.6f);
    ex.strokes.emplace_back();
    for (const glm::vec2 v : s) ex.strokes.back().push_back(view.to_world(v));
    for (std::size_t i = 0; i + 1 < s.size(); ++i) {
      const glm::vec2 a = view.to_world(s[i]), b = view.to_world(s[i + 1]);
      ex.segments.push_back({{a, 0.0f}, {b, 0.0f}});
      ex.length += glm::length(b - a);
    }
  }
  w.action("texture.synthesize");
  w.pause(1.5);
  return ex;
}

// The texture frame in view coordinates: x in [0.5 - 0.25 / 1.6, 0.5 + 0.25 / 1.6], y in [0.25, 0.75].
constexpr float kFrameX0 = 0.5f - 0.25f / 1.6f, kFrameX1 = 0.5f + 0.25f / 1.6f;

// A point of the frame in view coordinates from frame coordinates (0..1 each, y down).
glm::vec2 in_frame(glm::vec2 f) { return {kFrameX0 + (kFrameX1 - kFrameX0) * f.x, 0.25f + 0.5f * f.y}; }

// n fibres at `angle` (radians, in the view: x right, y down), 0.36 view heights long
// (times `length`), side by side from y_from to y_to (view heights) about `centre`.
std::vector<std::vector<glm::vec2>> parallel(float angle, int n, float wave, float y_from = 0.3f, float y_to = 0.7f,
                                             glm::vec2 centre = {0.5f, 0.5f}, float length = 1.0f) {
  std::vector<std::vector<glm::vec2>> out;
  const glm::vec2 u{std::cos(angle) / 1.6f, std::sin(angle)};  // view units: x is 1.6 x shorter
  const glm::vec2 nrm{-std::sin(angle) / 1.6f, std::cos(angle)};
  for (int i = 0; i < n; ++i) {
    const float off = y_from - 0.5f + (y_to - y_from) * (float(i) + 0.5f) / float(n);
    std::vector<glm::vec2> s;
    for (int k = 0; k < 20; ++k) {
      const float t = float(k) / 19.0f - 0.5f;
      s.push_back(centre + off * nrm + t * 0.36f * length * u + wave * std::sin(6.0f * t + float(i)) * nrm);
    }
    out.push_back(s);
  }
  return out;
}

// The acceptance statistics of a field against its exemplar (tests/util/field_statistics.hpp),
// in world XY: the domain is k = 4 frames on a side, centred on the frame.
struct FieldStats {
  float disc_field = 0, disc_exemplar = 0;
  glm::vec2 disc_at{0.0f};
  double density_ratio = 0;   // per area of the field / the exemplar's over its extent
  std::vector<int> empty;     // cells of a 6 x 6 grid over the domain with no stroke
};

FieldStats field_stats(const std::vector<test::Polyline>& field, const std::vector<test::Polyline>& exemplar,
                       bool dots) {
  FrontView view;
  const float side = 0.5f * view.height, half_domain = 2.0f * side;
  FieldStats st;
  const auto extent = test::exemplar_extent(exemplar, glm::vec2(-0.5f * side), glm::vec2(0.5f * side));
  st.disc_exemplar = test::largest_empty_disc_in_extent(exemplar, extent, side / 500.0f).radius;
  // Away from the border: half a grid cell, or half the longest exemplar stroke (strokes
  // are kept whole when their centre is in the domain).
  float longest = 0;
  for (const auto& s : exemplar) longest = std::max(longest, test::polyline_length(s));
  const float margin = std::max(2.0f * half_domain / 12.0f, 0.5f * longest);
  const glm::vec2 lo(-half_domain + margin), hi(half_domain - margin);
  const auto disc = test::largest_empty_disc(field, lo, hi, side / 250.0f, [](glm::vec2) { return true; }, margin);
  st.disc_field = disc.radius;
  st.disc_at = disc.centre;
  const double area = double(hi.x - lo.x) * double(hi.y - lo.y);
  if (dots) {
    std::size_t n = 0;
    for (const auto& d : field) n += d[0].x >= lo.x && d[0].x < hi.x && d[0].y >= lo.y && d[0].y < hi.y;
    st.density_ratio = (double(n) / area) / (double(exemplar.size()) / extent.area);
  } else {
    double ex_length = 0;
    for (const auto& s : exemplar) ex_length += test::polyline_length(s);
    st.density_ratio = (test::length_in_box(field, lo, hi) / area) / (ex_length / extent.area);
  }
  st.empty = test::empty_cells(field, glm::vec2(-half_domain), glm::vec2(half_domain), 6);
  return st;
}

void expect_field_like_exemplar(const std::string& name, const FieldStats& st) {
  std::printf("%s: largest empty disc %.1f (exemplar %.1f: x%.2f at %.0f,%.0f), density x%.2f of the exemplar's over its "
              "extent, %zu empty cells\n",
              name.c_str(), st.disc_field, st.disc_exemplar, st.disc_field / st.disc_exemplar, st.disc_at.x, st.disc_at.y,
              st.density_ratio, st.empty.size());
  EXPECT_LE(st.disc_field, 2.0f * st.disc_exemplar) << name << ": a hole at " << st.disc_at.x << "," << st.disc_at.y;
  EXPECT_GE(st.density_ratio, 0.7) << name;
  EXPECT_LE(st.density_ratio, 1.4) << name;
  for (int c : st.empty) ADD_FAILURE() << name << ": empty cell " << c % 6 << "," << c / 6;
}

void check_field_against_exemplar(const std::string& name, const std::vector<std::vector<glm::vec2>>& strokes,
                                  double max_histogram_distance) {
  TraceWriter w;
  const Exemplar2D ex = sketch_and_synthesize(w, strokes);
  const auto fibres = read_fibres(replay_to_glb("distribution", name, w));
  ASSERT_GT(fibres.size(), ex.segments.size() * 4) << "the field is larger than its exemplar";
  FrontView view;
  const float side = 0.5f * view.height;  // the exemplar frame

  // Orientation: the field looks like its exemplar.
  const double hd = histogram_distance(orientation_histogram(fibres), orientation_histogram(ex.segments));
  EXPECT_LT(hd, max_histogram_distance) << name << ": orientation histogram distance";
  std::printf("%s: %zu segments, orientation histogram distance %.3f\n", name.c_str(), fibres.size(), hd);

  // Structure: no hole wider than twice the exemplar's own, its density over its own
  // extent (not over the frame), every cell of a 6 x 6 grid over the domain holds fibre.
  std::vector<test::Polyline> field;
  for (const auto& s : fibres) field.push_back({glm::vec2(s.a), glm::vec2(s.b)});
  expect_field_like_exemplar(name, field_stats(field, ex.strokes, false));

  // Depth bounds: the volume [0, h) centred on the sketch plane (h = the frame side), with
  // the oblique billboards' ends at most lg/2 * tan(pi/4) beyond it.
  float longest = 0;
  for (const auto& s : ex.strokes) longest = std::max(longest, test::polyline_length(s));
  for (const auto& s : fibres)
    for (const glm::vec3 p : {s.a, s.b}) EXPECT_LE(std::abs(p.z), 0.5f * side + 0.5f * 1.3f * longest + 1e-3f);
}

TEST(FibreField, ParallelFibresGrowIntoAParallelField) {
  check_field_against_exemplar("parallel", parallel(0.4f, 8, 0.01f), 0.12);
}

TEST(FibreField, CrossingFamiliesKeepBothDirections) {
  auto a = parallel(0.3f, 5, 0.008f), b = parallel(0.3f + 1.5f, 5, 0.008f);
  a.insert(a.end(), b.begin(), b.end());
  check_field_against_exemplar("crossing", a, 0.12);
}

TEST(FibreField, CurvedBundle) {
  std::vector<std::vector<glm::vec2>> arcs;
  for (int i = 0; i < 6; ++i) {
    std::vector<glm::vec2> s;
    const float R = 0.35f + 0.04f * float(i);
    for (int k = 0; k < 20; ++k) {
      const float a = -0.45f + 0.9f * float(k) / 19.0f;
      s.push_back({0.5f + R * std::sin(a) / 1.6f, 0.9f - R * std::cos(a)});
    }
    arcs.push_back(s);
  }
  check_field_against_exemplar("curved", arcs, 0.12);
}

// Exemplars that leave most of their frame empty: the margins are not part of the
// texture, so the field continues the fibres at their own spacing (issue 8).
TEST(FibreField, ParallelFamilyOffCentreContinuesAtItsSpacing) {
  check_field_against_exemplar("parallel_off_centre", parallel(0.25f, 5, 0.006f, 0.44f, 0.56f, in_frame({0.3f, 0.35f}), 0.45f),
                               0.12);
}

TEST(FibreField, SmallCrossingPatchCrossesEverywhere) {
  auto a = parallel(0.2f, 5, 0.005f, 0.43f, 0.57f, in_frame({0.6f, 0.6f}), 0.4f);
  auto b = parallel(0.2f + 1.5f, 5, 0.005f, 0.43f, 0.57f, in_frame({0.6f, 0.6f}), 0.4f);
  a.insert(a.end(), b.begin(), b.end());
  check_field_against_exemplar("crossing_small", a, 0.12);
}

TEST(FibreField, SparseFibresOverTheFrameStaySparse) {
  std::vector<std::vector<glm::vec2>> strokes;
  const glm::vec2 at[5] = {{0.2f, 0.25f}, {0.75f, 0.2f}, {0.5f, 0.55f}, {0.2f, 0.8f}, {0.8f, 0.75f}};
  const float angle[5] = {0.3f, 1.2f, 2.4f, 0.9f, 2.9f};
  for (int i = 0; i < 5; ++i) {
    std::vector<glm::vec2> s;
    for (int k = 0; k < 12; ++k) {
      const float t = float(k) / 11.0f - 0.5f;
      s.push_back(in_frame(at[i] + 0.22f * t * glm::vec2(std::cos(angle[i]), std::sin(angle[i]))));
    }
    strokes.push_back(s);
  }
  check_field_against_exemplar("sparse", strokes, 0.12);
}

TEST(FibreField, ASingleStrokeGrowsAField) {
  std::vector<glm::vec2> one;
  for (int k = 0; k < 16; ++k) one.push_back(in_frame({0.3f + 0.3f * float(k) / 15.0f, 0.6f - 0.2f * float(k) / 15.0f}));
  check_field_against_exemplar("single", {one}, 0.12);
}

TEST(FibreField, FibresFromEdgeToEdgeOfTheFrame) {
  std::vector<std::vector<glm::vec2>> strokes;
  for (int i = 0; i < 5; ++i) {
    std::vector<glm::vec2> s;
    for (int k = 0; k < 20; ++k)
      s.push_back(in_frame({0.01f + 0.98f * float(k) / 19.0f, 0.12f + 0.19f * float(i) + 0.01f * std::sin(float(k + i))}));
    strokes.push_back(s);
  }
  check_field_against_exemplar("edge_to_edge", strokes, 0.12);
}

// Dots tapped into the frame (view coordinates), grown; the dots read back from the export.
std::vector<glm::vec3> grow_dots(const std::string& name, const std::vector<glm::vec2>& taps) {
  TraceWriter w;
  w.action("tool.texture");
  for (const glm::vec2 v : taps) w.stroke({v, v}, 0.6f);
  w.action("texture.synthesize");
  w.pause(1.5);
  return read_primitives(replay_to_glb("distribution", name, w), TINYGLTF_MODE_POINTS).positions;
}

void check_dots(const std::string& name, const std::vector<glm::vec2>& taps) {
  FrontView view;
  const auto dots = grow_dots(name, taps);
  std::vector<glm::vec2> exemplar;
  std::vector<test::Polyline> ex_lines, field;
  for (const glm::vec2 v : taps) {
    exemplar.push_back(view.to_world(v));
    ex_lines.push_back({view.to_world(v)});
  }
  std::vector<glm::vec2> xy;
  for (const glm::vec3& d : dots) {
    xy.push_back(glm::vec2(d));
    field.push_back({glm::vec2(d)});
  }
  ASSERT_GT(xy.size(), 4 * exemplar.size());
  // Spacing: no two dots much closer than the exemplar's closest pair (Poisson-disk).
  auto closest = [](const std::vector<glm::vec2>& p) {
    float best = 1e30f;
    for (std::size_t i = 0; i < p.size(); ++i)
      for (std::size_t j = i + 1; j < p.size(); ++j) best = std::min(best, glm::length(p[i] - p[j]));
    return best;
  };
  EXPECT_GT(closest(xy), 0.3f * closest(exemplar)) << name;
  expect_field_like_exemplar(name, field_stats(field, ex_lines, true));
}

TEST(FibreField, SparseDotsKeepTheirDensityAndSpacing) {
  // Twelve dots tapped into the frame (a jittered grid), no strokes.
  std::vector<glm::vec2> taps;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 3; ++j)
      taps.push_back(in_frame({0.15f + 0.23f * float(i) + 0.03f * float(j % 2), 0.1f + 0.32f * float(j) + 0.04f * float(i % 2)}));
  check_dots("dots", taps);
}

TEST(FibreField, ASmallDotGridKeepsItsSpacing) {
  // A 4 x 4 grid of dots in a corner of the frame.
  std::vector<glm::vec2> taps;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) taps.push_back(in_frame({0.15f + 0.08f * float(i), 0.6f + 0.08f * float(j)}));
  check_dots("dot_grid", taps);
}

// Generalised winding number of a closed mesh at p (1 inside, 0 outside).
double winding_number(const TriMesh& m, glm::vec3 p) {
  double sum = 0;
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const glm::dvec3 a = glm::dvec3(m.positions[m.indices[t]] - p), b = glm::dvec3(m.positions[m.indices[t + 1]] - p),
                     c = glm::dvec3(m.positions[m.indices[t + 2]] - p);
    const double la = glm::length(a), lb = glm::length(b), lc = glm::length(c);
    const double num = glm::dot(a, glm::cross(b, c));
    const double den = la * lb * lc + glm::dot(a, b) * lc + glm::dot(b, c) * la + glm::dot(c, a) * lb;
    sum += 2.0 * std::atan2(num, den);
  }
  return sum / (4.0 * std::numbers::pi);
}

glm::vec3 centroid(const TriMesh& m) {
  glm::dvec3 c(0);
  for (const auto& p : m.positions) c += glm::dvec3(p);
  return glm::vec3(c / double(std::max<std::size_t>(1, m.positions.size())));
}

float bounding_radius(const TriMesh& m, glm::vec3 c) {
  float r = 0;
  for (const auto& p : m.positions) r = std::max(r, glm::length(p - c));
  return r;
}

TEST(ContainerFill, AYVesselIsFilledInEveryBranchWithCellsInside) {
  // A Y: a trunk from the left, two arms to the upper and lower right.
  TraceWriter w;
  w.action("tool.brush");
  w.action("shape.category", "vessel");
  const glm::vec2 fork{0.45f, 0.5f};
  const std::array<glm::vec2, 3> tips{glm::vec2{0.1f, 0.5f}, glm::vec2{0.85f, 0.18f}, glm::vec2{0.85f, 0.82f}};
  for (const glm::vec2 tip : tips)
    for (float off : {-0.03f, 0.0f, 0.03f}) w.stroke(line(fork + glm::vec2(0, off), tip + glm::vec2(0, off), 50), 0.9f);
  w.pause(1.0);
  // Four cells in the trunk only: the exemplar.
  w.action("shape.category", "red_cell");
  for (float x : {0.18f, 0.25f, 0.32f, 0.39f}) {
    w.stroke({{x, 0.5f + (x > 0.3f ? 0.02f : -0.02f)}, {x + 0.003f, 0.5f}}, 0.45f);
    w.pause(0.8);
  }
  w.action("tool.fill");
  w.stroke({{0.2f, 0.46f}, {0.2f, 0.46f}});
  w.action("fill.run");
  w.pause(0.5);
  auto asset = import_gltf(replay_to_glb("distribution", "y_fill", w));
  ASSERT_TRUE(asset) << asset.error().message();
  const TriMesh* vessel = nullptr;
  std::vector<TriMesh> cells;  // exemplar cells and clones, scene units
  std::size_t clones = 0;
  for (auto& m : asset->meshes) {
    for (auto& p : m.mesh.positions) p *= 1e6f;
    if (m.name.starts_with("vessel")) vessel = &m.mesh;
    if (m.name.find("red_cell") != std::string::npos) {
      cells.push_back(m.mesh);
      clones += m.name.starts_with("clone");
    }
  }
  ASSERT_NE(vessel, nullptr);
  EXPECT_GE(clones, 8u) << "the arms are empty in the exemplar: synthesis fills them";

  FrontView view;
  std::array<int, 3> per_branch{};
  std::vector<glm::vec3> centres;
  std::vector<float> radii;
  for (const TriMesh& c : cells) {
    const glm::vec3 ctr = centroid(c);
    centres.push_back(ctr);
    radii.push_back(bounding_radius(c, ctr));
    EXPECT_GT(winding_number(*vessel, ctr), 0.5) << "a cell's centre lies outside the vessel";
    std::size_t outside = 0;
    for (std::size_t i = 0; i < c.positions.size(); i += 7) outside += winding_number(*vessel, c.positions[i]) < 0.5;
    EXPECT_EQ(outside, 0u) << "a cell pokes through the vessel wall at " << ctr.x << "," << ctr.y << "," << ctr.z;
    // Which branch: the nearest arm's far half.
    const glm::vec2 f = view.to_world(fork);
    for (std::size_t b = 0; b < 3; ++b) {
      const glm::vec2 t = view.to_world(tips[b]);
      const glm::vec2 mid = 0.5f * (f + t);
      const float along = glm::dot(glm::vec2(ctr) - mid, glm::normalize(t - f));
      const float across = std::abs(glm::dot(glm::vec2(ctr) - mid, glm::normalize(glm::vec2(-(t - f).y, (t - f).x))));
      if (along > -0.1f * glm::length(t - f) && across < 0.1f * view.height) ++per_branch[b];
    }
  }
  std::printf("Y fill: %zu clones; cells per branch (trunk, upper, lower): %d %d %d\n", clones, per_branch[0],
              per_branch[1], per_branch[2]);
  for (std::size_t b = 0; b < 3; ++b) EXPECT_GT(per_branch[b], 0) << "branch " << b << " holds no cell";
  // No two cells interpenetrate beyond the synthesis tolerance (10% of the smaller radius),
  // with 5% slack for the bounding sphere of a meshed dab.
  for (std::size_t i = 0; i < centres.size(); ++i)
    for (std::size_t j = i + 1; j < centres.size(); ++j) {
      const float d = glm::length(centres[i] - centres[j]);
      const float r = std::min(radii[i], radii[j]);
      EXPECT_GT(d, radii[i] + radii[j] - 0.15f * r) << "cells " << i << " and " << j << " overlap";
    }
}

}  // namespace
}  // namespace bs
