// The structure of a synthesized field against its exemplar, on exemplars that do not
// fill their frame and on ones that do (the frame is where the person sketches, not the
// texture's tile). The statements, measured by tests/util/field_statistics.hpp:
//   - the largest empty disc inside the field (away from its border) is at most twice the
//     largest one inside the exemplar's own extent (its strokes' hull padded by half their
//     spacing): no frame-sized gaps between copies;
//   - fibre length (dots: count) per area of the field is 0.7-1.4 x the exemplar's over
//     its own extent: a sparse exemplar stays sparse, a small dense one stays dense;
//   - the orientation histogram matches (as vector_texture_synthesis_test.cpp);
//   - every cell of a 6 x 6 grid over the field holds a stroke.
#include "synth/vector_texture_synthesis.hpp"

#include <gtest/gtest.h>

#include <cstdio>

#include "synth_fixtures.hpp"
#include "util/field_statistics.hpp"

namespace bs::synth {
namespace {

using namespace test;
using namespace ::bs::test;

constexpr double kMaxEmptyDiscRatio = 2.0;
constexpr double kDensityMin = 0.7, kDensityMax = 1.4;
constexpr double kHistL1 = 0.35;  // as OrientationHistogramsMatch

struct Case {
  const char* name;
  Exemplar ex;
  bool dots;
};

std::vector<Case> cases() {
  return {{"parallel_off_centre", parallel_off_centre(), false},
          {"crossing_small", crossing_small(), false},
          {"curved_small", curved_small(), false},
          {"dot_grid", dot_grid(), true},
          {"sparse_spread", sparse_spread(), false},
          {"single_stroke", single_stroke(), false},
          {"edge_to_edge", edge_to_edge(), false},
          {"parallel_full", parallel_fibres(), false},
          {"crossing_full", crossing_families(), false},
          {"curved_full", curved_bundle(), false},
          {"dots_full", sparse_dots(), true},
          {"grouped", grouped_fibres(), false}};
}

std::vector<Polyline> polylines(const std::vector<ExemplarStroke>& s) {
  std::vector<Polyline> out;
  for (auto& x : s) out.push_back(x.points);
  return out;
}
std::vector<Polyline> polylines(const std::vector<SynthStroke>& s) {
  std::vector<Polyline> out;
  for (auto& x : s) out.push_back(x.points);
  return out;
}

struct Measures {
  float disc_exemplar = 0, disc_field = 0;
  glm::vec2 disc_at{0.0f};
  double density_ratio = 0, hist = 0;
  std::vector<int> empty;
};

Measures measure(const Case& c, const VectorTextureResult& r) {
  Measures m;
  const auto ex = polylines(c.ex.strokes), field = polylines(r.strokes);
  const Extent e = ::bs::test::exemplar_extent(ex, c.ex.frame_min, c.ex.frame_max);
  const glm::vec2 size = r.domain_max - r.domain_min;
  const float cell = std::min(size.x, size.y) / 1000.0f;
  m.disc_exemplar = largest_empty_disc_in_extent(ex, e, 0.5f * cell).radius;
  // Away from the border: half a 6 x 6 grid cell in from each side, or half the longest
  // exemplar stroke (strokes are kept whole when their centre is in the domain, so the
  // field's border is that fuzzy).
  float longest = 0.0f;
  for (auto& s : ex) longest = std::max(longest, polyline_length(s));
  const glm::vec2 margin = glm::max(size / 12.0f, glm::vec2(0.5f * longest));
  const glm::vec2 lo = r.domain_min + margin, hi = r.domain_max - margin;
  const EmptyDisc d = largest_empty_disc(field, lo, hi, cell, [](glm::vec2) { return true; }, margin.x);
  m.disc_field = d.radius;
  m.disc_at = d.centre;
  const double area = double(hi.x - lo.x) * double(hi.y - lo.y);
  if (c.dots) {
    int n = 0;
    for (auto& s : r.strokes) {
      const glm::vec2 p = arc_midpoint(s.points);
      n += p.x >= lo.x && p.x < hi.x && p.y >= lo.y && p.y < hi.y;
    }
    m.density_ratio = (double(n) / area) / (double(ex.size()) / e.area);
  } else {
    double ex_length = 0;
    for (auto& s : ex) ex_length += polyline_length(s);
    m.density_ratio = (length_in_box(field, lo, hi) / area) / (ex_length / e.area);
    m.hist = l1(orientation_histogram(c.ex.strokes), orientation_histogram(r.strokes));
  }
  m.empty = empty_cells(field, r.domain_min, r.domain_max, 6);
  return m;
}

TEST(FibreFieldStructure, ContinuesTheExemplarWithoutFrameGaps) {
  for (const Case& c : cases())
    for (std::uint64_t seed : {3u, 4u, 5u}) {
      VectorTextureSettings st;
      st.seed = seed;
      const auto r = synthesize_vector_texture(c.ex, st);
      ASSERT_TRUE(r.has_value());
      const Measures m = measure(c, *r);
      std::printf("%-20s seed %llu: %5zu strokes, empty disc %.3f (exemplar %.3f, x%.2f at %.2f,%.2f), density x%.2f, "
                  "hist %.3f, empty cells %zu\n",
                  c.name, static_cast<unsigned long long>(seed), r->strokes.size(), m.disc_field, m.disc_exemplar,
                  m.disc_field / m.disc_exemplar, m.disc_at.x, m.disc_at.y, m.density_ratio, m.hist, m.empty.size());
      SCOPED_TRACE(std::string(c.name) + " seed " + std::to_string(seed));
      EXPECT_LE(m.disc_field, kMaxEmptyDiscRatio * m.disc_exemplar) << "at " << m.disc_at.x << "," << m.disc_at.y;
      EXPECT_GE(m.density_ratio, kDensityMin);
      EXPECT_LE(m.density_ratio, kDensityMax);
      if (!c.dots) {
        EXPECT_LT(m.hist, kHistL1);
      }
      EXPECT_TRUE(m.empty.empty()) << m.empty.size() << " empty cells, first " << (m.empty.empty() ? -1 : m.empty[0]);
    }
}

}  // namespace
}  // namespace bs::synth
