// Timings of the two synth steps of DESIGN §4 (report only; tests never assert times):
//   "3D field of fibres": synthesis (k = 4) + 3D lift of a 20-stroke exemplar,
//   "cell distribution": filling a Y-shaped vessel (three blended capsules) from a
//   20-cell exemplar.
// Prints the median, min and max of `runs` runs (default 21) and the sizes produced.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <vector>

#include "capsule_field.hpp"
#include "synth/depth_lift.hpp"
#include "synth/vector_texture_synthesis.hpp"
#include "synth_fixtures.hpp"

using namespace bs::synth;

static void time_it(const char* name, int runs, const std::function<std::size_t()>& body) {
  std::vector<double> ms;
  std::size_t size = 0;
  for (int i = 0; i < runs; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    size = body();
    const auto t1 = std::chrono::steady_clock::now();
    ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  std::printf("%-20s median %8.3f ms  min %8.3f  max %8.3f  (%d runs, %zu items)\n", name, ms[ms.size() / 2], ms.front(),
              ms.back(), runs, size);
}

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 21;
  Exemplar fibres = test::parallel_fibres(0.35f, 10, 0.09f, 0.5f, 11);
  for (auto& s : test::parallel_fibres(1.95f, 10, 0.09f, 0.45f, 12).strokes) fibres.strokes.push_back(s);
  time_it("3D field of fibres", runs, [&] {
    VectorTextureSettings st;
    st.seed = 7;
    auto r = synthesize_vector_texture(fibres, st);
    DepthLiftSettings ls;
    ls.depth = 1.0f;
    auto l = lift_to_3d(r->strokes, ls);
    return l->size();
  });
  const test::CapsuleField y({{{-3.5f, 0, 0}, {0, 0, 0}}, {{0, 0, 0}, {2.6f, 2.2f, 0}}, {{0, 0, 0}, {2.6f, -2.2f, 0}}});
  const FieldView v = y.view({-5, -4, -2}, {4.5f, 4, 2});
  const auto cells = test::tube_exemplar(-3.0f);
  time_it("cell distribution", runs, [&] {
    ContainerSettings st;
    st.seed = 3;
    return distribute_in_container(v, cells, st)->clones.size();
  });
  return 0;
}
