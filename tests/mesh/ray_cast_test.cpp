#include <cmath>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "core/rng.hpp"
#include "mesh/polygonizer.hpp"
#include "mesh/ray_cast.hpp"
#include "test_shapes.hpp"

namespace bs {
namespace {

TEST(RayCast, FieldHitOnSphere) {
  Field f;
  f.add_point({1, 2, 3}, 0.5f);
  const auto hit = ray_cast(f, Ray{{1, 2, 10}, {0, 0, -2}});
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->point.z, 3.5f, 1e-3f);
  EXPECT_NEAR(hit->t, (10.0f - 3.5f) / 2.0f, 1e-3f);
  EXPECT_GT(glm::dot(hit->normal, glm::vec3(0, 0, 1)), 0.999f);
  EXPECT_FALSE(ray_cast(f, Ray{{3, 2, 10}, {0, 0, -1}}));
  EXPECT_FALSE(ray_cast(f, Ray{{1, 2, 10}, {0, 0, 1}}));
  EXPECT_FALSE(ray_cast(f, Ray{{1, 2, 10}, {0, 0, -1}}, FieldRaySettings{.max_t = 5.0f}));
  // From inside: the exit.
  const auto out = ray_cast(f, Ray{{1, 2, 3}, {1, 0, 0}});
  ASSERT_TRUE(out);
  EXPECT_NEAR(out->point.x, 1.5f, 1e-3f);
  EXPECT_FALSE(ray_cast(f, Ray{{NAN, 0, 0}, {1, 0, 0}}));
}

TEST(RayCast, ThinTubeBehindThickOneIsHitFirstWhenInFront) {
  Field f;
  f.add_segment({-3, 0, 0}, {3, 0, 0}, 1.0f, 1.0f);
  f.add_segment({-3, 0, 2.5f}, {3, 0, 2.5f}, 0.1f, 0.1f);
  const auto hit = ray_cast(f, Ray{{0.5f, 0, 10}, {0, 0, -1}});
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->point.z, 2.6f, 0.01f);
}

TEST(RayCast, MeshHitsAgreeWithFieldAndBvh) {
  Field f;
  test::vessel(0.5f).add_to(f);
  const TriMesh m = *polygonize(f, {});
  const MeshRayCaster caster(m);
  Rng rng(4);
  int hits = 0;
  for (int i = 0; i < 80; ++i) {
    const Ray ray{{float(rng.uniform(-5, 5)), float(rng.uniform(-2, 2)), 5.0f},
                  glm::normalize(glm::vec3(float(rng.uniform(-0.2, 0.2)), float(rng.uniform(-0.2, 0.2)), -1.0f))};
    const auto brute = ray_cast(m, ray);
    const auto fast = caster.cast(ray);
    ASSERT_EQ(bool(brute), bool(fast));
    const auto field_hit = ray_cast(f, ray);
    if (!brute) continue;
    ++hits;
    EXPECT_EQ(brute->triangle, fast->triangle);
    EXPECT_FLOAT_EQ(brute->t, fast->t);
    EXPECT_NEAR(glm::length(brute->normal), 1.0f, 1e-4f);
    // The mesh is within a fraction of a cell of the surface.
    if (field_hit) {
      EXPECT_NEAR(brute->t, field_hit->t, 0.05f);
    }
  }
  EXPECT_GT(hits, 15);
}

}  // namespace
}  // namespace bs
