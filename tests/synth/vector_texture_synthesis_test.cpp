#include "synth/vector_texture_synthesis.hpp"

#include <gtest/gtest.h>

#include <map>

#include "synth_fixtures.hpp"
#include "util/field_statistics.hpp"

namespace bs::synth {
namespace {

using namespace test;

// Tolerances (the statements the tests make):
constexpr double kHistL1 = 0.35;        // L1 of 18-bin normalised orientation histograms (max 2)
constexpr double kLengthMeanRel = 0.10; // |mean_synth - mean_ex| / mean_ex
constexpr double kLengthStdAbs = 0.10;  // |std_synth - std_ex| / mean_ex
constexpr double kDensityRel = 0.30;    // |stroke length in a frame-sized window - mean over windows| / mean
constexpr double kDensityMin = 0.7, kDensityMax = 1.4;  // count per area / the exemplar's over its extent
constexpr double kCollinear = 0.15;     // lateral RMS of a cluster's centres / mean stroke length

struct Case {
  const char* name;
  Exemplar ex;
  bool oriented;
  bool aligned;  // its fibres form chains and bands (not a few unaligned fibres or dots)
};

std::vector<Case> cases() {
  return {{"parallel", parallel_fibres(), true, true},
          {"crossing", crossing_families(), true, true},
          {"curved", curved_bundle(), true, true},
          {"dots", sparse_dots(), false, false},
          {"single_fibre", [] {
             Exemplar e;
             e.strokes.push_back(line_stroke({0.5f, 0.5f}, 0.8f, 0.6f, 0.02f));
             return e;
           }(), true, true},
          // Exemplars that leave most of their frame empty.
          {"parallel_off_centre", parallel_off_centre(), true, true},
          {"crossing_small", crossing_small(), true, true},
          {"sparse_spread", sparse_spread(), true, false},
          {"dot_grid", dot_grid(), false, false}};
}

VectorTextureResult run(const Exemplar& ex, std::uint64_t seed = 3, float k = 4.0f) {
  VectorTextureSettings st;
  st.seed = seed;
  st.k = k;
  auto r = synthesize_vector_texture(ex, st);
  EXPECT_TRUE(r.has_value());
  return std::move(*r);
}

int count_in(const std::vector<SynthStroke>& s, glm::vec2 lo, glm::vec2 hi) {
  int n = 0;
  for (auto& x : s) {
    const glm::vec2 c = x.support_center;
    n += (c.x >= lo.x && c.x < hi.x && c.y >= lo.y && c.y < hi.y) ? 1 : 0;
  }
  return n;
}

TEST(VectorTextureSynthesis, DomainIsKTimesTheFrameAroundIt) {
  const auto r = run(parallel_fibres(), 3, 4.0f);
  EXPECT_NEAR(r.domain_min.x, -1.5f, 1e-5f);
  EXPECT_NEAR(r.domain_max.x, 2.5f, 1e-5f);
  EXPECT_NEAR(r.domain_min.y, -1.5f, 1e-5f);
  EXPECT_NEAR(r.domain_max.y, 2.5f, 1e-5f);
  for (auto& s : r.strokes) {
    EXPECT_GE(s.support_center.x, r.domain_min.x);
    EXPECT_LE(s.support_center.x, r.domain_max.x);
  }
}

TEST(VectorTextureSynthesis, ExemplarIsReproducedInPlace) {
  const Exemplar ex = crossing_families();
  const auto r = run(ex);
  for (std::size_t i = 0; i < ex.strokes.size(); ++i) {
    bool found = false;
    for (auto& s : r.strokes)
      if (s.source_stroke == int(i) && s.points.size() == ex.strokes[i].points.size() &&
          glm::length(s.points[0] - ex.strokes[i].points[0]) < 1e-5f && glm::length(s.points.back() - ex.strokes[i].points.back()) < 1e-5f)
        found = true;
    EXPECT_TRUE(found) << "exemplar stroke " << i;
  }
}

TEST(VectorTextureSynthesis, OrientationHistogramsMatch) {
  for (auto& c : cases()) {
    if (!c.oriented) continue;  // dots are isotropic: their segment histogram is noise
    const auto r = run(c.ex);
    const double d = l1(orientation_histogram(c.ex.strokes), orientation_histogram(r.strokes));
    EXPECT_LT(d, kHistL1) << c.name;
    RecordProperty(std::string("hist_l1_") + c.name, std::to_string(d));
  }
}

TEST(VectorTextureSynthesis, LengthDistributionMatches) {
  for (auto& c : cases()) {
    const auto r = run(c.ex);
    std::vector<float> le, ls;
    for (auto& s : c.ex.strokes) le.push_back(arc_length(s));
    for (auto& s : r.strokes) ls.push_back(arc_length(s));
    auto ms = [](const std::vector<float>& v, double& m, double& sd) {
      m = 0;
      for (float x : v) m += x;
      m /= double(v.size());
      sd = 0;
      for (float x : v) sd += (x - m) * (x - m);
      sd = std::sqrt(sd / double(v.size()));
    };
    double me, se, mS, sS;
    ms(le, me, se);
    ms(ls, mS, sS);
    EXPECT_LT(std::abs(mS - me) / me, kLengthMeanRel) << c.name;
    EXPECT_LT(std::abs(sS - se) / me, kLengthStdAbs) << c.name;
  }
}

// Density is the exemplar's over its own extent (the area its strokes cover, padded by
// half their spacing: tests/util/field_statistics.hpp), not over its frame, and the field
// is stationary: the 3 x 3 frame-sized windows around the exemplar hold about as much
// stroke length each (no frame-sized copies with gaps between them).
TEST(VectorTextureSynthesis, DensityPerAreaMatchesTheExemplar) {
  for (auto& c : cases()) {
    const auto r = run(c.ex);
    std::vector<::bs::test::Polyline> lines, field;
    for (auto& s : c.ex.strokes) lines.push_back(s.points);
    for (auto& s : r.strokes) field.push_back(s.points);
    const auto extent = ::bs::test::exemplar_extent(lines, c.ex.frame_min, c.ex.frame_max);
    const double ratio = (count_in(r.strokes, {-1, -1}, {2, 2}) / 9.0) / (double(c.ex.strokes.size()) / extent.area);
    EXPECT_GT(ratio, kDensityMin) << c.name;
    EXPECT_LT(ratio, kDensityMax) << c.name;
    // Per window: stroke length in exemplar strokes' worth (dots: their count).
    double ex_length = 0;
    for (auto& l : lines) ex_length += ::bs::test::polyline_length(l);
    const double stroke_length = ex_length / double(lines.size());
    std::vector<double> windows;
    double mean = 0;
    for (int j = -1; j <= 1; ++j)
      for (int i = -1; i <= 1; ++i) {
        const glm::vec2 lo{float(i), float(j)}, hi = lo + 1.0f;
        windows.push_back(c.oriented ? ::bs::test::length_in_box(field, lo, hi) / stroke_length : count_in(r.strokes, lo, hi));
        mean += windows.back() / 9.0;
      }
    if (mean < 8.0) continue;  // a few strokes per window: nothing to compare
    for (std::size_t w = 0; w < windows.size(); ++w)
      EXPECT_LT(std::abs(windows[w] - mean) / mean, kDensityRel) << c.name << " window " << w << ": " << windows[w];
  }
}

TEST(VectorTextureSynthesis, LowestSupportsStayNearCollinear) {
  for (auto& c : cases()) {
    if (!c.aligned) continue;
    const auto r = run(c.ex);
    std::map<int, std::vector<const SynthStroke*>> by;
    for (auto& s : r.strokes) by[s.cluster].push_back(&s);
    int tested = 0;
    for (auto& [id, v] : by) {
      if (v.size() < 2) continue;
      // line through the centres (PCA) and the RMS of the lateral residual
      glm::vec2 m(0.0f);
      float len = 0;
      for (auto* s : v) {
        m += s->support_center;
        len += s->support_length;
      }
      m /= float(v.size());
      len /= float(v.size());
      double xx = 0, xy = 0, yy = 0;
      for (auto* s : v) {
        const glm::vec2 d = s->support_center - m;
        xx += d.x * d.x;
        xy += d.x * d.y;
        yy += d.y * d.y;
      }
      const double tr = xx + yy, det = xx * yy - xy * xy;
      const double l2 = tr / 2 - std::sqrt(std::max(0.0, tr * tr / 4 - det));
      const double rms = std::sqrt(std::max(0.0, l2) / double(v.size()));
      EXPECT_LT(rms / len, kCollinear) << c.name << " cluster " << id;
      // and the strokes follow the line they sit on
      for (auto* s : v) {
        const float d = std::abs(s->direction.x * v[0]->direction.y - s->direction.y * v[0]->direction.x);
        EXPECT_LT(d, 0.2f) << c.name << " cluster " << id;
      }
      ++tested;
    }
    EXPECT_GT(tested, 3) << c.name;
  }
}

TEST(VectorTextureSynthesis, DomainCoveredWithoutEmptyBands) {
  for (auto& c : cases()) {
    const auto r = run(c.ex);
    // Strips at least 1.5 exemplar element spacings wide (a sparse exemplar is a sparse
    // lattice: narrower strips can fall between its rows), at most 8 per axis.
    const glm::vec2 size = r.domain_max - r.domain_min;
    const float spacing = std::sqrt(1.0f / float(c.ex.strokes.size()));
    const int strips = std::clamp(int(size.x / (1.5f * spacing)), 2, 8);
    for (int axis = 0; axis < 2; ++axis) {
      std::vector<int> cnt(strips, 0);
      for (auto& s : r.strokes) {
        const float t = (s.support_center[axis] - r.domain_min[axis]) / size[axis];
        cnt[std::size_t(std::clamp(int(t * strips), 0, strips - 1))]++;
      }
      const double mean = double(r.strokes.size()) / strips;
      for (int i = 0; i < strips; ++i)
        EXPECT_GT(cnt[std::size_t(i)], 0.3 * mean) << c.name << " axis " << axis << " strip " << i;
    }
  }
}

TEST(VectorTextureSynthesis, SeededRunsAreIdenticalAndSeedsDiffer) {
  for (auto& c : cases()) {
    const auto a = run(c.ex, 9), b = run(c.ex, 9), d = run(c.ex, 10);
    ASSERT_EQ(a.strokes.size(), b.strokes.size()) << c.name;
    for (std::size_t i = 0; i < a.strokes.size(); ++i) {
      ASSERT_EQ(a.strokes[i].points.size(), b.strokes[i].points.size());
      for (std::size_t k = 0; k < a.strokes[i].points.size(); ++k) ASSERT_EQ(a.strokes[i].points[k], b.strokes[i].points[k]);
      ASSERT_EQ(a.strokes[i].cluster, b.strokes[i].cluster);
    }
    bool differ = a.strokes.size() != d.strokes.size();
    for (std::size_t i = 0; !differ && i < a.strokes.size(); ++i) differ = a.strokes[i].points != d.strokes[i].points;
    EXPECT_TRUE(differ) << c.name;
  }
}

// Both scales of a grouped exemplar survive synthesis: each fibre's nearest neighbour
// above it (among fibres overlapping it along x by half its length) is either a fine gap
// (0.06, 2 of 3 in the exemplar) or a coarse one (0.36 between groups, 1 of 3), and the
// band between the two scales stays nearly empty.
TEST(VectorTextureSynthesis, AlignmentsAtTwoScalesAreReproduced) {
  const Exemplar ex = grouped_fibres();
  const auto r = run(ex);
  int fine = 0, coarse = 0, between = 0, total = 0;
  for (auto& a : r.strokes) {
    const glm::vec2 ca = a.support_center;
    float best = 1e9f;
    for (auto& b : r.strokes) {
      if (&a == &b) continue;
      const glm::vec2 d = b.support_center - ca;
      if (d.y <= 0.0f || std::abs(d.x) > 0.5f * a.support_length) continue;
      best = std::min(best, d.y);
    }
    if (best > 1.0f) continue;
    ++total;
    if (best < 0.1f) ++fine;
    else if (best > 0.2f && best < 0.5f) ++coarse;
    else if (best >= 0.1f && best <= 0.2f) ++between;
  }
  ASSERT_GT(total, 50);
  const double f = double(fine) / total, c = double(coarse) / total, m = double(between) / total;
  EXPECT_GT(f, 0.5) << f;
  EXPECT_LT(f, 0.8) << f;
  EXPECT_GT(c, 0.15) << c;
  EXPECT_LT(m, 0.1) << m;
}

TEST(VectorTextureSynthesis, OneFibreGivesAFieldOfVariedFibres) {
  Exemplar e;
  e.strokes.push_back(line_stroke({0.5f, 0.5f}, 0.8f, 0.6f, 0.02f));
  const auto r = run(e);
  EXPECT_GT(r.strokes.size(), 10u);
  EXPECT_GT(r.cluster_count, 3);
  std::vector<float> angles;
  for (auto& s : r.strokes) angles.push_back(std::atan2(s.direction.y, s.direction.x));
  std::sort(angles.begin(), angles.end());
  EXPECT_GT(angles.back() - angles.front(), 0.01f);  // not perfect copies
}

TEST(VectorTextureSynthesis, CancelledJobGivesNullopt) {
  VectorTextureSettings st;
  st.job = JobControl::make();
  st.job.cancel();
  EXPECT_FALSE(synthesize_vector_texture(parallel_fibres(), st).has_value());
}

TEST(VectorTextureSynthesis, ProgressReachesOne) {
  VectorTextureSettings st;
  st.job = JobControl::make();
  float last = 0;
  st.job.progress = [&](float f) { last = f; };
  ASSERT_TRUE(synthesize_vector_texture(crossing_families(), st).has_value());
  EXPECT_FLOAT_EQ(last, 1.0f);
}

TEST(VectorTextureSynthesis, BadInputDoesNotCrash) {
  Exemplar e;
  ExemplarStroke s;
  s.points = {{NAN, NAN}};
  e.strokes.push_back(s);
  VectorTextureSettings st;
  st.k = NAN;
  auto r = synthesize_vector_texture(e, st);
  ASSERT_TRUE(r.has_value());
  EXPECT_TRUE(r->strokes.empty());
  EXPECT_FALSE(r->note.empty());
  // Two coincident points: a zero-length stroke is a dot.
  Exemplar d;
  ExemplarStroke z;
  z.points = {{0.5f, 0.5f}, {0.5f, 0.5f}};
  d.strokes.push_back(z);
  auto rd = synthesize_vector_texture(d, VectorTextureSettings{});
  ASSERT_TRUE(rd.has_value());
  EXPECT_GT(rd->strokes.size(), 1u);
}

// What the person drew is the texture as drawn: inside the exemplar's hull (a quarter
// spacing in from its edge) the field holds exactly the exemplar's strokes.
TEST(VectorTextureSynthesis, NothingIsAddedInsideTheExemplarsHull) {
  for (auto& c : cases()) {
    const auto r = run(c.ex);
    const ExemplarExtent& e = r.tree.extent;
    std::size_t inside = 0;
    for (auto& s : r.strokes) {
      if (!e.inside_hull(s.support_center, 0.5f * e.pad)) continue;
      ++inside;
      bool drawn = false;
      for (auto& x : c.ex.strokes) drawn = drawn || x.points == s.points;
      EXPECT_TRUE(drawn) << c.name << ": a synthesized stroke at " << s.support_center.x << "," << s.support_center.y;
    }
    EXPECT_LE(inside, c.ex.strokes.size()) << c.name;
  }
}

// Fibres of one orientation family, and for each its nearest neighbour across it (among
// fibres of the family whose extent along overlaps its own): the lateral gaps.
std::vector<float> lateral_gaps(const std::vector<SynthStroke>& strokes, float angle) {
  const glm::vec2 u{std::cos(angle), std::sin(angle)}, n{-u.y, u.x};
  std::vector<const SynthStroke*> fam;
  for (auto& s : strokes)
    if (std::abs(glm::dot(s.direction, u)) > std::cos(0.3f)) fam.push_back(&s);
  std::vector<float> gaps;
  for (auto* a : fam) {
    float best = 1e9f;
    for (auto* b : fam) {
      const glm::vec2 d = b->support_center - a->support_center;
      const float across = glm::dot(d, n);
      if (a == b || across <= 1e-6f || std::abs(glm::dot(d, u)) > 0.5f * (a->support_length + b->support_length)) continue;
      best = std::min(best, across);
    }
    if (best < 1e8f) gaps.push_back(best);
  }
  std::sort(gaps.begin(), gaps.end());
  return gaps;
}

// A family of parallel fibres drawn in a corner of the frame continues as a family at
// the exemplar's spacing over the whole domain: the median lateral gap is the exemplar's
// and nine in ten are below 1.5 times it (no frame-sized gaps between copies).
TEST(VectorTextureSynthesis, ParallelFamilyContinuesAtItsSpacing) {
  const Exemplar ex = parallel_off_centre();
  const auto r = run(ex);
  const Support& band = r.tree.supports[std::size_t(r.tree.supports[std::size_t(r.tree.root)].children[0])];
  ASSERT_EQ(band.kind, SupportKind::band);
  const float spacing = band.ribbon.spacing_mean;
  const auto gaps = lateral_gaps(r.strokes, band.angle);
  ASSERT_GT(gaps.size(), 200u);
  const float median = gaps[gaps.size() / 2], p90 = gaps[gaps.size() * 9 / 10];
  EXPECT_NEAR(median, spacing, 0.15f * spacing);
  EXPECT_LT(p90, 1.5f * spacing);
}

// Two crossing families drawn over one small patch cross everywhere: each cell of a
// 6 x 6 grid over the field holds fibre of both directions, each at a fibre length per
// area within 0.6-1.6 x its mean over the field.
TEST(VectorTextureSynthesis, CrossingFamiliesCrossEverywhere) {
  const auto r = run(crossing_small());
  const Support& root = r.tree.supports[std::size_t(r.tree.root)];
  ASSERT_EQ(root.children.size(), 2u);
  const glm::vec2 size = (r.domain_max - r.domain_min) / 6.0f;
  for (int f = 0; f < 2; ++f) {
    const glm::vec2 u = r.tree.supports[std::size_t(root.children[std::size_t(f)])].direction;
    std::vector<::bs::test::Polyline> fam;
    for (auto& s : r.strokes)
      if (std::abs(glm::dot(s.direction, u)) > std::cos(0.3f)) fam.push_back(s.points);
    const float mean = ::bs::test::length_in_box(fam, r.domain_min, r.domain_max) / 36.0f;
    for (int j = 0; j < 6; ++j)
      for (int i = 0; i < 6; ++i) {
        const glm::vec2 lo = r.domain_min + size * glm::vec2(float(i), float(j));
        const float l = ::bs::test::length_in_box(fam, lo, lo + size);
        EXPECT_GT(l, 0.6f * mean) << "family " << f << " cell " << i << "," << j;
        EXPECT_LT(l, 1.6f * mean) << "family " << f << " cell " << i << "," << j;
      }
  }
}

// Degenerate spacings (two dots almost on top of each other: a tiny extent, so a huge
// density) stop at max_strokes with a note instead of running away.
TEST(VectorTextureSynthesis, TinyExtentStopsAtMaxStrokes) {
  Exemplar ex;
  ex.strokes.push_back(dot_stroke({0.5f, 0.5f}, 1e-4f));
  ex.strokes.push_back(dot_stroke({0.5f + 1e-3f, 0.5f}, 1e-4f));
  VectorTextureSettings st;
  st.max_strokes = 5000;
  const auto r = synthesize_vector_texture(ex, st);
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->strokes.size(), 5000u);
  EXPECT_NE(r->note.find("max_strokes"), std::string::npos);
}

}  // namespace
}  // namespace bs::synth
