#include "synth/container_distribution.hpp"

#include <cstdio>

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
  st.extend_levels = false;
  const ContainerAnalysis a = analyse_container(tube_view(f), tube_exemplar(), st);
  // rows at |y| = 0.6, 0.3, 0: the two sides of the tube share an iso-value
  ASSERT_EQ(a.clusters.size(), 3u);
  EXPECT_EQ(a.clusters[0].elements.size(), 8u);
  EXPECT_EQ(a.clusters[1].elements.size(), 8u);
  EXPECT_EQ(a.clusters[2].elements.size(), 4u);
  for (auto& c : a.clusters) EXPECT_NEAR(c.spacing_mean, 0.3f, 0.03f);
  EXPECT_LT(a.clusters[0].level_mean, a.clusters[1].level_mean);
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

// Cells dabbed along the axis: their iso-line is the axis itself (the old summed-value
// iso-line was a crest there and stopped at once, or existed in some branches only); the
// row follows the skeleton into every branch, one clone per exemplar spacing.
TEST(ContainerDistribution, ACentreRowFollowsEveryBranch) {
  const CapsuleField f = y_shape();
  const FieldView v = y_view(f);
  std::vector<ContainerElement> ex;
  for (int i = 0; i < 5; ++i) ex.push_back({{-3.0f + 0.35f * float(i), 0.0f, 0.0f}, 0.12f, 0.0f, 0});
  const ContainerResult r = run(v, ex);
  expect_inside_and_apart(v, r);
  ASSERT_FALSE(r.analysis.clusters.empty());
  EXPECT_TRUE(r.analysis.clusters.back().ridge);
  EXPECT_NEAR(r.analysis.clusters.back().spacing_mean, 0.35f, 1e-3f);
  // Per branch, away from the junction (1.2) and the tips (0.3 short of them): a row on the
  // axis at one clone per 0.35.
  const glm::vec3 tips[3] = {{-3.5f, 0, 0}, {2.6f, 2.2f, 0}, {2.6f, -2.2f, 0}};
  for (int b = 0; b < 3; ++b) {
    const glm::vec3 u = glm::normalize(tips[b]);
    const float len = glm::length(tips[b]);
    int n = 0, off_axis = 0;
    for (const auto& c : r.clones) {
      const float t = glm::dot(c.position, u);
      const float lat = glm::length(glm::vec3(glm::vec2(c.position - t * u), 0.0f));
      if (t < 1.2f || t > len - 0.3f || lat > 0.5f) continue;
      ++n;
      off_axis += lat > 0.05f ? 1 : 0;
    }
    const double rel = n * 0.35 / double(len - 1.5f);
    EXPECT_GT(rel, 0.7) << "branch " << b << ": " << n;
    EXPECT_LT(rel, 1.4) << "branch " << b << ": " << n;
    EXPECT_EQ(off_axis, 0) << "branch " << b << ": the exemplar's row has no lateral spread";
  }
}

// A Y whose arms are wider (1.4) and thinner (0.75) than the trunk (1): the exemplar's
// three rows go across every branch at the same relative depths, and their spacing along
// follows the width, so each branch keeps the exemplar's cells per unit area.
TEST(ContainerDistribution, WiderAndThinnerBranchesKeepTheDensityPerArea) {
  const CapsuleField f({{{-6.5f, 0, 0}, {0, 0, 0}, 1.0f}, {{0, 0, 0}, {6.0f, 5.0f, 0}, 1.4f},
                        {{0, 0, 0}, {6.0f, -5.0f, 0}, 0.75f}});
  const FieldView v = f.view({-8, -7, -2}, {8, 7, 2});
  std::vector<ContainerElement> ex;
  for (int i = 0; i < 4; ++i)
    for (float y : {-0.5f, 0.0f, 0.5f}) ex.push_back({{-3.2f + 0.35f * float(i), y, 0.0f}, 0.1f, 0.0f, 0});
  const ContainerResult r = run(v, ex);
  expect_inside_and_apart(v, r);
  const double exemplar = 3.0 / (0.35 * 2.0 * 1.0);  // three rows, 0.35 apart, across a width of 2
  const glm::vec3 tips[3] = {{-6.5f, 0, 0}, {6.0f, 5.0f, 0}, {6.0f, -5.0f, 0}};
  const float radius[3] = {1.0f, 1.4f, 0.75f};
  for (int b = 0; b < 3; ++b) {
    const glm::vec3 u = glm::normalize(tips[b]);
    const float len = glm::length(tips[b]);
    const float t0 = 2.0f * radius[b] + 0.5f, t1 = len - radius[b];
    int n = 0;
    for (const auto& c : r.clones) {
      const float t = glm::dot(c.position, u);
      const float lat = glm::length(glm::vec2(c.position - t * u));
      n += (t > t0 && t < t1 && lat < radius[b]) ? 1 : 0;
    }
    ASSERT_GT(t1, t0 + 2.0f);
    const double rel = n / (double(t1 - t0) * 2.0 * radius[b]) / exemplar;
    EXPECT_GT(rel, 0.7) << "branch " << b << ": " << n;
    EXPECT_LT(rel, 1.4) << "branch " << b << ": " << n;
    std::printf("branch of radius %.2f: %d clones, density %.2f x the exemplar's\n", double(radius[b]), n, rel);
  }
}

// A run fills only where FieldView::run_at gives it (the other planes' runs fill the rest).
TEST(ContainerDistribution, ClonesStayWhereThePlaneIsTheirs) {
  const CapsuleField f = y_shape();
  FieldView v = y_view(f);
  v.run_at = [](glm::vec3 p) { return p.y > -0.5f ? 0 : 1; };  // the lower arm is another run's
  const ContainerResult r = run(v, tube_exemplar(-3.0f));
  int upper = 0;
  for (const auto& c : r.clones) {
    if (c.from_exemplar) continue;
    EXPECT_GT(c.position.y, -0.5f);
    upper += (c.position.x > 1.0f && c.position.y > 1.0f) ? 1 : 0;
  }
  EXPECT_GT(upper, 20) << "the own arm is filled";
}

TEST(ContainerDistribution, NoOwnSkeletonSegmentFillsNothingButAnalyses) {
  const CapsuleField f = tube();
  FieldView v = tube_view(f);
  v.skeleton[0].run = 1;
  const auto r = distribute_in_container(v, tube_exemplar(), ContainerSettings{});
  ASSERT_TRUE(r.has_value());
  EXPECT_TRUE(r->clones.empty());
  EXPECT_FALSE(r->note.empty());
  EXPECT_FALSE(r->analysis.clusters.empty()) << "a later plane's run may still use it";
}

// The relative depth and the home of a point (synth/container_skeleton.hpp).
TEST(ContainerSkeleton, LevelIsOneOnTheAxisAndZeroAtTheRadius) {
  SkeletonSegment s;
  s.a = {0, 0, 0};
  s.b = {4, 0, 0};
  s.ra = 1.0f;
  s.rb = 2.0f;  // a cone
  const ContainerSkeleton sk({s}, 0);
  EXPECT_NEAR(sk.level({2, 0}), 1.0f, 1e-6f);
  EXPECT_NEAR(sk.level({2, 1.5f}), 0.0f, 1e-5f);
  EXPECT_NEAR(sk.level({0, 0.5f}), 0.5f, 1e-5f);
  EXPECT_NEAR(sk.level({-1, 0}), 0.0f, 1e-5f) << "around the end: a cap of the end's radius";
  EXPECT_LT(sk.level({2, 3}), 0.0f);
  // The gradient is the level's (finite differences), on the side and in the cap.
  for (glm::vec2 p : {glm::vec2(1.3f, 0.7f), glm::vec2(3.1f, -1.2f), glm::vec2(-0.4f, 0.3f)}) {
    const auto f = sk.nearest(p);
    ASSERT_TRUE(f.has_value());
    const float e = 1e-3f;
    const glm::vec2 fd{(sk.level(p + glm::vec2(e, 0)) - sk.level(p - glm::vec2(e, 0))) / (2 * e),
                       (sk.level(p + glm::vec2(0, e)) - sk.level(p - glm::vec2(0, e))) / (2 * e)};
    EXPECT_NEAR(f->gradient.x, fd.x, 2e-3f) << p.x << " " << p.y;
    EXPECT_NEAR(f->gradient.y, fd.y, 2e-3f) << p.x << " " << p.y;
  }
}

TEST(ContainerSkeleton, HomeIsTheRelativelyNearestSegmentInItsOwnPlane) {
  SkeletonSegment thick, thin;
  thick.a = {-5, 0, 0};
  thick.b = {0, 0, 0};
  thick.ra = thick.rb = 3.0f;
  thick.va = 0;
  thick.vb = 1;
  thin.a = {0, 0, 0};
  thin.b = {0, 0, 5};  // in the plane x = 0: normal x
  thin.ra = thin.rb = 0.5f;
  thin.normal = {1, 0, 0};
  thin.va = 1;
  thin.vb = 2;
  thin.run = 1;
  const ContainerSkeleton sk({thick, thin}, 0);
  // 1.2 from the thin axis (2.4 radii), 1.5 from the thick one's end (0.5 radii): thick.
  const auto h = sk.home({0.9f, 0.0f, 1.2f});
  ASSERT_TRUE(h.has_value());
  EXPECT_EQ(h->segment, 0);
  EXPECT_TRUE(h->own);
  EXPECT_NEAR(h->depth, 1.2f, 1e-5f) << "along the thick one's normal (z)";
  EXPECT_NEAR(h->h, 0.9f, 1e-5f);
  // Far along the thin one: its home, measured in its plane (x = 0).
  const auto t = sk.home({0.2f, 0.3f, 4.0f});
  ASSERT_TRUE(t.has_value());
  EXPECT_EQ(t->segment, 1);
  EXPECT_FALSE(t->own);
  EXPECT_NEAR(t->depth, 0.2f, 1e-5f);
  EXPECT_NEAR(t->h, 0.3f, 1e-5f);
  // Only own segments are in the plane's graph.
  EXPECT_EQ(sk.incident(1), std::vector<int>{0});
  EXPECT_TRUE(sk.incident(2).empty());
  // Bad segments are dropped.
  SkeletonSegment bad = thick;
  bad.ra = NAN;
  EXPECT_TRUE(ContainerSkeleton({bad}, 0).empty());
  // A home among one plane's segments only.
  const auto only_thin = sk.home({0.9f, 0.0f, 1.2f}, 1);
  ASSERT_TRUE(only_thin.has_value());
  EXPECT_EQ(only_thin->segment, 1);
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
