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
  std::vector<Segment> segments;  // world XY at z = 0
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

std::vector<std::vector<glm::vec2>> parallel(float angle, int n, float wave, float y_from = 0.3f, float y_to = 0.7f) {
  // n fibres across the frame at `angle` (radians, in the view: x right, y down).
  std::vector<std::vector<glm::vec2>> out;
  const glm::vec2 c{0.5f, 0.5f};
  const glm::vec2 u{std::cos(angle) / 1.6f, std::sin(angle)};  // view units: x is 1.6 x shorter
  const glm::vec2 nrm{-std::sin(angle) / 1.6f, std::cos(angle)};
  for (int i = 0; i < n; ++i) {
    const float off = y_from - 0.5f + (y_to - y_from) * (float(i) + 0.5f) / float(n);
    std::vector<glm::vec2> s;
    for (int k = 0; k < 20; ++k) {
      const float t = float(k) / 19.0f - 0.5f;
      s.push_back(c + off * nrm + t * 0.36f * u + wave * std::sin(6.0f * t + float(i)) * nrm);
    }
    out.push_back(s);
  }
  return out;
}

void check_field_against_exemplar(const std::string& name, const std::vector<std::vector<glm::vec2>>& strokes,
                                  double max_histogram_distance) {
  TraceWriter w;
  const Exemplar2D ex = sketch_and_synthesize(w, strokes);
  const auto fibres = read_fibres(replay_to_glb("distribution", name, w));
  ASSERT_GT(fibres.size(), ex.segments.size() * 4) << "the field is larger than its exemplar";
  FrontView view;
  const float side = 0.5f * view.height;  // the exemplar frame
  const float half_domain = 2.0f * side;   // k = 4 frames across, centred on the frame

  // Orientation: the field looks like its exemplar.
  const double hd = histogram_distance(orientation_histogram(fibres), orientation_histogram(ex.segments));
  EXPECT_LT(hd, max_histogram_distance) << name << ": orientation histogram distance";

  // Density: fibre length per unit area of the domain, against the exemplar's per frame area.
  double length = 0;
  for (const auto& s : fibres) length += glm::length(glm::vec2(s.b) - glm::vec2(s.a));
  const double density = length / double(4 * half_domain * half_domain);
  const double ex_density = ex.length / double(side * side);
  std::printf("%s: %zu segments, orientation histogram distance %.3f, density %.2f x the exemplar's\n", name.c_str(),
              fibres.size(), hd, density / ex_density);
  EXPECT_GT(density, 0.75 * ex_density) << name;
  EXPECT_LT(density, 1.33 * ex_density) << name;

  // Coverage: no empty band; every cell of a 6 x 6 grid over the inner domain holds fibre.
  std::array<int, 36> cells{};
  for (const auto& s : fibres) {
    const glm::vec2 m = 0.5f * (glm::vec2(s.a) + glm::vec2(s.b));
    const int i = int(std::floor((m.x + half_domain) / (2 * half_domain) * 6));
    const int j = int(std::floor((m.y + half_domain) / (2 * half_domain) * 6));
    if (i >= 0 && i < 6 && j >= 0 && j < 6) ++cells[std::size_t(j * 6 + i)];
  }
  for (int c = 0; c < 36; ++c) EXPECT_GT(cells[std::size_t(c)], 0) << name << ": empty cell " << c % 6 << "," << c / 6;

  // Depth bounds: the volume [0, h) centred on the sketch plane (h = the frame side), with
  // the oblique billboards' ends at most lg/2 * tan(pi/4) beyond it.
  float longest = 0;
  for (const auto& s : strokes) {
    float l = 0;
    for (std::size_t i = 0; i + 1 < s.size(); ++i) l += glm::length(view.to_world(s[i + 1]) - view.to_world(s[i]));
    longest = std::max(longest, l);
  }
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

TEST(FibreField, SparseDotsKeepTheirDensityAndSpacing) {
  // Twelve dots tapped into the frame (a jittered grid), no strokes.
  TraceWriter w;
  FrontView view;
  w.action("tool.texture");
  std::vector<glm::vec2> exemplar;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 3; ++j) {
      const glm::vec2 v{kFrameX0 + (kFrameX1 - kFrameX0) * (0.15f + 0.23f * float(i) + 0.03f * float(j % 2)),
                        0.3f + 0.16f * float(j) + 0.02f * float(i % 2)};
      w.stroke({v, v}, 0.6f);
      exemplar.push_back(view.to_world(v));
    }
  w.action("texture.synthesize");
  w.pause(1.5);
  const fs::path glb = replay_to_glb("distribution", "dots", w);
  const auto dots = read_primitives(glb, TINYGLTF_MODE_POINTS).positions;
  const float side = 0.5f * view.height, half_domain = 2.0f * side;
  const double density = double(dots.size()) / double(4 * half_domain * half_domain);
  const double ex_density = double(exemplar.size()) / double(side * side);
  std::printf("dots: %zu, density %.2f x the exemplar's\n", dots.size(), density / ex_density);
  EXPECT_GT(density, 0.6 * ex_density);
  EXPECT_LT(density, 1.4 * ex_density);
  // Spacing: no two dots much closer than the exemplar's closest pair (Poisson-disk).
  auto closest = [](const std::vector<glm::vec2>& p) {
    float best = 1e30f;
    for (std::size_t i = 0; i < p.size(); ++i)
      for (std::size_t j = i + 1; j < p.size(); ++j) best = std::min(best, glm::length(p[i] - p[j]));
    return best;
  };
  std::vector<glm::vec2> xy;
  for (const glm::vec3& d : dots) xy.push_back(glm::vec2(d));
  EXPECT_GT(closest(xy), 0.3f * closest(exemplar));
  // Coverage: every cell of a 4 x 4 grid over the domain holds dots.
  std::array<int, 16> cells{};
  for (const glm::vec2 p : xy) {
    const int i = int(std::floor((p.x + half_domain) / (2 * half_domain) * 4));
    const int j = int(std::floor((p.y + half_domain) / (2 * half_domain) * 4));
    if (i >= 0 && i < 4 && j >= 0 && j < 4) ++cells[std::size_t(j * 4 + i)];
  }
  for (int c = 0; c < 16; ++c) EXPECT_GT(cells[std::size_t(c)], 0) << "empty cell " << c % 4 << "," << c / 4;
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
