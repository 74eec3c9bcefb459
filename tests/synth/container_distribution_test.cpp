#include "synth/container_distribution.hpp"

#include <gtest/gtest.h>

#include "capsule_field.hpp"

namespace bs::synth {
namespace {

using namespace test;

// Tolerances:
constexpr float kOverlapTol = 0.1f;     // penetration allowed, x min radius (the settings' default)
constexpr double kDensityRel = 0.35;    // |branch density - exemplar density| / exemplar density

CapsuleField tube() { return CapsuleField({{{-3, 0, 0}, {3, 0, 0}}}); }
CapsuleField y_shape() {
  return CapsuleField({{{-3.5f, 0, 0}, {0, 0, 0}}, {{0, 0, 0}, {2.6f, 2.2f, 0}}, {{0, 0, 0}, {2.6f, -2.2f, 0}}});
}
FieldView tube_view(const CapsuleField& f) { return f.view({-4.5f, -2, -2}, {4.5f, 2, 2}); }
FieldView y_view(const CapsuleField& f) { return f.view({-5, -4, -2}, {4.5f, 4, 2}); }

ContainerResult run(const FieldView& v, const std::vector<ContainerElement>& ex, std::uint64_t seed = 1) {
  ContainerSettings st;
  st.seed = seed;
  auto r = distribute_in_container(v, ex, st);
  EXPECT_TRUE(r.has_value());
  return std::move(*r);
}

void expect_inside_and_apart(const FieldView& v, const ContainerResult& r) {
  for (auto& c : r.clones) {
    EXPECT_GT(v.value(c.position), v.iso);
    const glm::vec3 d[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (auto& o : d) EXPECT_GT(v.value(c.position + c.radius * o), v.iso);
  }
  int bad = 0;
  for (std::size_t i = 0; i < r.clones.size(); ++i)
    for (std::size_t j = i + 1; j < r.clones.size(); ++j) {
      const auto &a = r.clones[i], &b = r.clones[j];
      const float pen = a.radius + b.radius - glm::length(a.position - b.position);
      if (pen > kOverlapTol * std::min(a.radius, b.radius) + 1e-5f && !(a.from_exemplar && b.from_exemplar)) ++bad;
    }
  EXPECT_EQ(bad, 0);
}

TEST(ContainerDistribution, AnalysisClustersRowsByIsoValue) {
  const CapsuleField f = tube();
  ContainerSettings st;
  st.extend_values = false;
  const ContainerAnalysis a = analyse_container(tube_view(f), tube_exemplar(), st);
  // rows at |y| = 0.6, 0.3, 0: the two sides of the tube share an iso-value
  ASSERT_EQ(a.clusters.size(), 3u);
  EXPECT_EQ(a.clusters[0].elements.size(), 8u);
  EXPECT_EQ(a.clusters[1].elements.size(), 8u);
  EXPECT_EQ(a.clusters[2].elements.size(), 4u);
  for (auto& c : a.clusters) EXPECT_NEAR(c.spacing_mean, 0.3f, 0.03f);
  EXPECT_LT(a.clusters[0].value_mean, a.clusters[1].value_mean);
}

TEST(ContainerDistribution, TubeIsFilledInsideWithoutInterpenetration) {
  const CapsuleField f = tube();
  const FieldView v = tube_view(f);
  const auto ex = tube_exemplar();
  const ContainerResult r = run(v, ex);
  expect_inside_and_apart(v, r);
  // Along the whole tube: cells at both ends, far from the exemplar.
  int left = 0, right = 0;
  for (auto& c : r.clones) {
    left += c.position.x < -3.0f ? 1 : 0;
    right += c.position.x > 2.5f ? 1 : 0;
  }
  EXPECT_GT(left, 2);
  EXPECT_GT(right, 5);
  // Density: the exemplar's 20 cells in its 1.2-long slice vs a slice far from it.
  int slice = 0;
  for (auto& c : r.clones) slice += (c.position.x > 0.5f && c.position.x < 1.7f) ? 1 : 0;
  EXPECT_LT(std::abs(double(slice) - 20.0) / 20.0, kDensityRel) << slice;
  // Depth recovered: clones spread in z like the exemplar (std ~0.087), not flat.
  double zz = 0;
  for (auto& c : r.clones) zz += double(c.position.z) * c.position.z;
  EXPECT_GT(std::sqrt(zz / double(r.clones.size())), 0.03);
}

// A further skeleton plane (derive/fill_service.hpp): a given analysis is used as it is, the
// elements only as templates - none placed again, none a walk seed - and the plane is
// still filled from its own iso-lines.
TEST(ContainerDistribution, AGivenAnalysisFillsAnotherPlaneFromTemplates) {
  const CapsuleField f = tube();
  const FieldView v = tube_view(f);
  const auto ex = tube_exemplar();
  ContainerSettings st;
  st.seed = 5;
  const ContainerAnalysis analysis = analyse_container(v, ex, st);
  ASSERT_FALSE(analysis.clusters.empty());
  // The "other plane": the same tube seen from its side (x along the axis, y the former
  // depth), the templates keeping their own depths.
  CapsuleField side({{{-3, 0, 0}, {3, 0, 0}}});
  const FieldView sv = side.view({-4.5f, -2, -2}, {4.5f, 2, 2});
  st.analysis = &analysis;
  const auto r = distribute_in_container(sv, ex, st);
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->analysis.clusters.size(), analysis.clusters.size());
  EXPECT_GT(r->clones.size(), ex.size()) << "the plane is filled";
  for (const auto& c : r->clones) EXPECT_FALSE(c.from_exemplar) << "templates are not placed again";
  expect_inside_and_apart(sv, *r);
}

TEST(ContainerDistribution, EveryBranchOfAYIsReached) {
  const CapsuleField f = y_shape();
  const FieldView v = y_view(f);
  const auto ex = tube_exemplar(-3.0f);
  const ContainerResult r = run(v, ex);
  expect_inside_and_apart(v, r);
  int per_branch[3] = {0, 0, 0}, far_branch[3] = {0, 0, 0};
  for (auto& c : r.clones) {
    float d;
    const int b = f.nearest(c.position, &d);
    ASSERT_GE(b, 0);
    per_branch[b]++;
    // far along the branch (more than 1.8 from the junction)
    if (glm::length(glm::vec2(c.position)) > 1.8f) far_branch[b]++;
  }
  for (int b = 0; b < 3; ++b) {
    EXPECT_GT(per_branch[b], 20) << "branch " << b;
    EXPECT_GT(far_branch[b], 10) << "branch " << b;
  }
  // Density in a slice of the upper branch far from the junction and the exemplar:
  // cells whose axis projection lies in [2.0, 3.2] along the branch (length 1.2 like the
  // exemplar's slice).
  const glm::vec2 u = glm::normalize(glm::vec2(2.6f, 2.2f));
  int slice = 0;
  for (auto& c : r.clones) {
    const glm::vec2 p(c.position);
    const float t = glm::dot(p, u), lat = std::abs(u.x * p.y - u.y * p.x);
    slice += (t > 1.8f && t < 3.0f && lat < 1.0f) ? 1 : 0;
  }
  EXPECT_LT(std::abs(double(slice) - 20.0) / 20.0, kDensityRel) << slice;
}

TEST(ContainerDistribution, DeterministicAndSeedSensitive) {
  const CapsuleField f = y_shape();
  const FieldView v = y_view(f);
  const auto ex = tube_exemplar(-3.0f);
  const ContainerResult a = run(v, ex, 5), b = run(v, ex, 5), c = run(v, ex, 6);
  ASSERT_EQ(a.clones.size(), b.clones.size());
  for (std::size_t i = 0; i < a.clones.size(); ++i) {
    EXPECT_EQ(a.clones[i].position, b.clones[i].position);
    EXPECT_EQ(a.clones[i].orientation, b.clones[i].orientation);
  }
  bool differ = a.clones.size() != c.clones.size();
  for (std::size_t i = 0; !differ && i < a.clones.size(); ++i) differ = a.clones[i].position != c.clones[i].position;
  EXPECT_TRUE(differ);
}

TEST(ContainerDistribution, ClonesAreEmittedEarlyAndProgressReported) {
  const CapsuleField f = tube();
  ContainerSettings st;
  st.job = JobControl::make();
  std::vector<ContainerClone> seen;
  std::vector<float> progress;
  st.on_clone = [&](const ContainerClone& c) { seen.push_back(c); };
  st.job.progress = [&](float p) { progress.push_back(p); };
  auto r = distribute_in_container(tube_view(f), tube_exemplar(), st);
  ASSERT_TRUE(r.has_value());
  ASSERT_EQ(seen.size(), r->clones.size());
  for (std::size_t i = 0; i < seen.size(); ++i) EXPECT_EQ(seen[i].position, r->clones[i].position);
  ASSERT_FALSE(progress.empty());
  EXPECT_FLOAT_EQ(progress.back(), 1.0f);
  EXPECT_TRUE(std::is_sorted(progress.begin(), progress.end()));
}

TEST(ContainerDistribution, CancelStopsEarly) {
  const CapsuleField f = tube();
  ContainerSettings st;
  st.job = JobControl::make();
  int n = 0;
  auto job = st.job;
  st.on_clone = [&](const ContainerClone&) {
    if (++n == 25) job.cancel();
  };
  EXPECT_FALSE(distribute_in_container(tube_view(f), tube_exemplar(), st).has_value());
  EXPECT_LT(n, 40);
}

TEST(ContainerDistribution, BadInputHasADefinedOutcome) {
  const CapsuleField f = tube();
  std::vector<ContainerElement> ex = tube_exemplar();
  ex[0].position.x = NAN;
  ex[1].radius = -1;
  auto r = distribute_in_container(tube_view(f), ex, ContainerSettings{});
  ASSERT_TRUE(r.has_value());
  EXPECT_FALSE(r->note.empty());
  EXPECT_GT(r->clones.size(), 20u);
  auto e = distribute_in_container(FieldView{}, ex, ContainerSettings{});
  ASSERT_TRUE(e.has_value());
  EXPECT_TRUE(e->clones.empty());
  auto z = distribute_in_container(tube_view(f), {}, ContainerSettings{});
  ASSERT_TRUE(z.has_value());
  EXPECT_TRUE(z->clones.empty());
}

}  // namespace
}  // namespace bs::synth
