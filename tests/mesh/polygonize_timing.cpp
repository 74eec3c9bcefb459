// Prints the median time of skeleton -> field -> mesh for the test vessel and cell.
#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <functional>
#include <vector>

#include "mesh/polygonizer.hpp"
#include "test_shapes.hpp"

namespace {

double cpu_ms() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

// Median wall time and median process CPU time (all threads): on a loaded shared machine
// the CPU time is the steadier figure.
std::pair<double, double> median_ms(const std::function<void()>& body, int runs = 15) {
  std::vector<double> ms, cpu;
  for (int i = 0; i < runs; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = cpu_ms();
    body();
    cpu.push_back(cpu_ms() - c0);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  std::sort(cpu.begin(), cpu.end());
  return {ms[ms.size() / 2], cpu[cpu.size() / 2]};
}

void report(const char* name, const bs::test::Skeleton& skel, unsigned threads) {
  bs::PolygonizeSettings settings;
  settings.threads = threads;
  std::size_t tris = 0;
  float h = 0;
  const auto [ms, cpu] = median_ms([&] {
    bs::Field field;
    skel.add_to(field);
    h = bs::default_cell_size(field);
    tris = bs::polygonize(field, settings)->triangle_count();
  });
  std::printf("%-28s threads=%u  h=%.3f  %7zu triangles  median wall %.2f ms  cpu %.2f ms\n", name,
              threads, h, tris, ms, cpu);
}

}  // namespace

int main() {
  for (unsigned threads : {1u, 2u}) {
    report("vessel 20 seg, r 0.5..0.2", bs::test::vessel(0.5f), threads);
    report("vessel 20 seg, r 1..0.4", bs::test::vessel(1.0f), threads);
    report("cell 3 seg, r 0.3..0.6", bs::test::cell(), threads);
  }
  return 0;
}
