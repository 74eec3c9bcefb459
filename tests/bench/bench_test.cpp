// The runner's bookkeeping (not timings: tests never assert wall-clock times).
#include "bench/bench.hpp"

#include <gtest/gtest.h>

#include <sstream>

namespace bs::bench {
namespace {

Registry counting_registry(int* prepared, int* ran) {
  Registry r;
  r.add({"count", "counts calls", [=] {
           ++*prepared;
           return std::function<void()>([=] { ++*ran; });
         },
         4});
  return r;
}

TEST(Bench, PreparesOnceAndRunsWarmUpPlusRuns) {
  int prepared = 0, ran = 0;
  auto reg = counting_registry(&prepared, &ran);
  const auto res = run_step(reg.steps()[0]);
  EXPECT_EQ(prepared, 1);
  EXPECT_EQ(ran, 5);
  EXPECT_EQ(res.ms.size(), 4u);
  EXPECT_LE(res.min_ms, res.median_ms);
  EXPECT_LE(res.median_ms, res.max_ms);
}

TEST(Bench, JsonHasTheDocumentedShape) {
  int prepared = 0, ran = 0;
  auto reg = counting_registry(&prepared, &ran);
  std::ostringstream out, err;
  ASSERT_EQ(main(reg, {"--json", "--runs", "3"}, out, err), 0);
  const std::string s = out.str();
  EXPECT_EQ(s.rfind("{\"steps\":{\"count\":{\"median_ms\":", 0), 0u) << s;
  EXPECT_NE(s.find("\"runs\":3"), std::string::npos) << s;
}

TEST(Bench, ANoteIsPrintedWithTheTimes) {
  Registry reg;
  int ran = 0;
  reg.add({"noted", "has a note", [&] { return std::function<void()>([&] { ++ran; }); }, 2,
           [&] { return std::to_string(ran) + " runs seen"; }});
  std::ostringstream text, json, err;
  ASSERT_EQ(main(reg, {"--runs", "2"}, text, err), 0);
  EXPECT_NE(text.str().find("  3 runs seen\n"), std::string::npos) << text.str();  // warm-up + 2
  ASSERT_EQ(main(reg, {"--json", "--runs", "2"}, json, err), 0);
  EXPECT_NE(json.str().find(",\"note\":\"6 runs seen\"}"), std::string::npos) << json.str();
}

TEST(Bench, ShapeCreationStepsNoteTheirTriangles) {
  Registry reg;
  register_core_steps(reg);
  std::ostringstream out, err;
  ASSERT_EQ(main(reg, {"--json", "--runs", "1", "--filter", "cell creation"}, out, err), 0);
  EXPECT_NE(out.str().find(" triangles\"}"), std::string::npos) << out.str();
}

TEST(Bench, RefusesBadOptions) {
  int prepared = 0, ran = 0;
  auto reg = counting_registry(&prepared, &ran);
  std::ostringstream out, err;
  EXPECT_EQ(main(reg, {"--runs", "zero"}, out, err), 2);
  EXPECT_EQ(main(reg, {"--what"}, out, err), 2);
  EXPECT_EQ(prepared, 0);
}

TEST(Bench, CoreStepsAreRegistered) {
  Registry reg;
  register_core_steps(reg);
  ASSERT_FALSE(reg.steps().empty());
  std::ostringstream out, err;
  ASSERT_EQ(main(reg, {"--json", "--runs", "1", "--filter", "trace replay"}, out, err), 0);
  EXPECT_NE(out.str().find("\"trace replay (demo, core)\""), std::string::npos) << out.str();
}

}  // namespace
}  // namespace bs::bench
