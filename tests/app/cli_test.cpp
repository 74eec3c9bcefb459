#include "app/cli.hpp"

#include <gtest/gtest.h>

namespace bs::app {

TEST(Cli, DefaultsToTheFullscreenKiosk) {
  auto o = parse_cli({});
  ASSERT_TRUE(o);
  EXPECT_FALSE(o->headless);
  EXPECT_FALSE(o->window.has_value());
  EXPECT_FALSE(o->bench);
}

TEST(Cli, ParsesEveryOption) {
  auto o = parse_cli({"--window", "1024x600", "--headless", "--replay", "a.json", "--record", "b.json",
                      "--screenshot", "c.png", "--frames", "d", "--fps", "15", "--export-gltf", "e.glb"});
  ASSERT_TRUE(o) << o.error();
  EXPECT_EQ(*o->window, glm::ivec2(1024, 600));
  EXPECT_TRUE(o->headless);
  EXPECT_EQ(o->replay, "a.json");
  EXPECT_EQ(o->record, "b.json");
  EXPECT_EQ(o->screenshot, "c.png");
  EXPECT_EQ(o->frames, "d");
  EXPECT_EQ(o->frame_rate, 15);
  EXPECT_EQ(o->export_gltf, "e.glb");
}

TEST(Cli, BenchTakesTheRestOfTheLine) {
  auto o = parse_cli({"bench", "--json", "--runs", "3"});
  ASSERT_TRUE(o);
  EXPECT_TRUE(o->bench);
  EXPECT_EQ(o->bench_args, (std::vector<std::string>{"--json", "--runs", "3"}));
}

TEST(Cli, RefusesBadInputWithTheOptionNamed) {
  for (auto args : std::vector<std::vector<std::string>>{
           {"--window", "big"}, {"--window", "10x10"}, {"--window"}, {"--fps", "0"}, {"--replay"}, {"--nope"}}) {
    auto o = parse_cli(args);
    ASSERT_FALSE(o) << args[0];
    EXPECT_NE(o.error().find(args[0]), std::string::npos) << o.error();
  }
}

TEST(Cli, PlayRendersAStoryHeadless) {
  auto o = parse_cli({"--headless", "--scene", "s.json", "--play", "12.5", "--play-from", "3", "--frames", "out"});
  ASSERT_TRUE(o) << o.error();
  EXPECT_EQ(o->scene, "s.json");
  EXPECT_EQ(*o->play_seconds, 12.5);
  EXPECT_EQ(o->play_from, 3.0);
  for (auto args : std::vector<std::vector<std::string>>{{"--headless", "--play", "0"},
                                                         {"--headless", "--play", "-2"},
                                                         {"--headless", "--play", "nan"},
                                                         {"--headless", "--play", "5s"},
                                                         {"--headless", "--play-from", "-1"},
                                                         {"--headless", "--scene"}}) {
    auto bad = parse_cli(args);
    ASSERT_FALSE(bad) << args[1];
    EXPECT_NE(bad.error().find(args[1]), std::string::npos) << bad.error();
  }
  EXPECT_FALSE(parse_cli({"--play", "3"}));  // a window has no frames to write
}

TEST(Cli, ScreenshotNeedsSomethingToShow) {
  EXPECT_FALSE(parse_cli({"--screenshot", "x.png"}));
  EXPECT_TRUE(parse_cli({"--screenshot", "x.png", "--replay", "t.json"}));
}

}  // namespace bs::app

namespace bs::app {
namespace {

TEST(Cli, ThreadsAndStoryDigest) {
  auto o = parse_cli({"--headless", "--threads", "1", "--story-digest", "d.txt"});
  ASSERT_TRUE(o) << o.error();
  EXPECT_EQ(o->threads, 1u);
  EXPECT_EQ(o->story_digest, "d.txt");
  EXPECT_EQ(parse_cli({})->threads, 0u);  // one per core
  for (auto args : std::vector<std::vector<std::string>>{
           {"--threads", "0"}, {"--threads", "65"}, {"--threads", "two"}, {"--threads"}, {"--story-digest", "d.txt"}}) {
    auto r = parse_cli(args);
    ASSERT_FALSE(r) << args[0];
    EXPECT_NE(r.error().find(args[0]), std::string::npos) << r.error();
  }
}

}  // namespace
}  // namespace bs::app
