// Vessel and cell creation, region -> mesh, as the bench will measure them: checks that
// repeated creation is deterministic and closed, and PRINTS the median times (never
// asserted: tests do not judge wall-clock time).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <functional>
#include <vector>

#include <gtest/gtest.h>

#include "core/job_pool.hpp"
#include "mesh/polygonizer.hpp"
#include "util/shape_test_helpers.hpp"
#include "util/mesh_checks.hpp"

namespace bs {
namespace {

constexpr float kAspect = 1.6f;

double now_ms() {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
double cpu_ms() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) * 1e3 + double(ts.tv_nsec) * 1e-6;
}

// A branching vessel like the paper's Figure 5: a wavy trunk across the view and three
// side branches, painted as one region (four strokes), vessel-sized brushes.
CommittedRegion vessel_region() {
  test::Painter p(kAspect);
  p.tool.set_base_radius(0.045f);
  std::vector<glm::vec2> trunk;
  for (int i = 0; i <= 40; ++i) {
    const float x = 0.08f + 0.84f * float(i) / 40.0f;
    trunk.push_back({x, 0.55f + 0.06f * std::sin(7.0f * x)});
  }
  p.stroke(trunk);
  p.tool.set_base_radius(0.028f);
  auto at = [&](float x) { return glm::vec2(x, 0.55f + 0.06f * std::sin(7.0f * x)); };
  p.stroke(test::polyline({at(0.3f), at(0.3f) + glm::vec2(0.08f, -0.2f), at(0.3f) + glm::vec2(0.12f, -0.33f)}, kAspect));
  p.stroke(test::polyline({at(0.55f), at(0.55f) + glm::vec2(0.06f, 0.2f), at(0.55f) + glm::vec2(0.14f, 0.32f)}, kAspect));
  p.stroke(test::polyline({at(0.75f), at(0.75f) + glm::vec2(0.05f, -0.18f)}, kAspect));
  return *p.commit();
}

// A red cell: one dot of the cell's radius (3.75 um at the default view).
CommittedRegion red_cell_region(const Camera& cam) {
  test::Painter p(kAspect);
  p.tool.set_base_radius(3.75f / cam.world_per_view_height(cam.distance));
  p.stroke({{0.4f, 0.45f}});
  return *p.commit();
}

// A white cell: a short blob-like stroke (a little elongated).
CommittedRegion white_cell_region(const Camera& cam) {
  test::Painter p(kAspect);
  p.tool.set_base_radius(5.0f / cam.world_per_view_height(cam.distance));
  p.stroke(test::polyline({{0.58f, 0.52f}, {0.62f, 0.5f}}, kAspect));
  return *p.commit();
}

struct Timing {
  double skeleton = 0, mesh = 0, total = 0, cpu = 0;
};

// Region -> placement -> field -> mesh, timed per stage.
// `threads` in all: the calling one, helped by a pool of threads - 1.
TriMesh create(const CommittedRegion& r, const Camera& cam, unsigned threads, Timing& t) {
  static JobPool one(1);
  JobPool* pool = threads >= 2 ? &one : nullptr;
  const double t0 = now_ms(), c0 = cpu_ms();
  const Placement pl = place_region(r.region, r.aspect, cam, {});
  Shape shape;
  shape.id = 1;
  shape.parts.push_back(pl.part);
  auto sf = build_shape_field(shape, JobControl{}, nullptr, pool);
  const double t1 = now_ms();
  // As the geometry service meshes it: its lattice rule, an incremental polygonizer.
  IncrementalPolygonizer poly([&] {
    PolygonizeSettings ps;
    ps.pool = pool;
    ps.cell_size = shape_cell_size(sf->field, painting_pixel_size(shape));
    return ps;
  }());
  auto m = poly.update(sf->field, {});
  const double t2 = now_ms();
  t.skeleton = t1 - t0;
  t.mesh = t2 - t1;
  t.total = t2 - t0;
  t.cpu = cpu_ms() - c0;
  return m ? *m : TriMesh{};
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

void run(const char* name, const CommittedRegion& r, const Camera& cam, int runs) {
  for (unsigned threads : {1u, 2u}) {
    std::vector<double> sk, me, to, cpu;
    TriMesh first;
    for (int i = 0; i < runs; ++i) {
      Timing t;
      TriMesh m = create(r, cam, threads, t);
      if (i == 0) {
        first = m;
        ASSERT_TRUE(test::closed_manifold(m)) << name;
        EXPECT_EQ(test::component_count(m), 1u) << name;
      } else {
        ASSERT_TRUE(m.positions == first.positions && m.indices == first.indices) << name << " run " << i;
      }
      sk.push_back(t.skeleton);
      me.push_back(t.mesh);
      to.push_back(t.total);
      cpu.push_back(t.cpu);
    }
    std::printf("%-11s threads=%u  %6zu tris  median: region->field %.2f ms, mesh %.2f ms, total %.2f ms (cpu %.2f ms)\n",
                name, threads, first.triangle_count(), median(sk), median(me), median(to), median(cpu));
  }
}

TEST(ShapeTiming, CreationIsDeterministicAndClosed) {
  const Camera cam;
  run("vessel", vessel_region(), cam, 9);
  run("red cell", red_cell_region(cam), cam, 21);
  run("white cell", white_cell_region(cam), cam, 21);
}

}  // namespace
}  // namespace bs
