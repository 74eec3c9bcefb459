#include "story/timeline.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace bs {
namespace {

TEST(Timeline, PlaysOnlyWhilePlayingAndOnlyForwardBySteps) {
  Timeline t;
  EXPECT_EQ(t.mode(), StoryMode::create);
  t.step(1.0);
  EXPECT_EQ(t.time(), 0.0);
  t.play();
  for (int i = 0; i < 60; ++i) t.step(1.0 / 60);
  EXPECT_NEAR(t.time(), 1.0, 1e-12);
  t.step(-1.0);
  t.step(std::numeric_limits<double>::quiet_NaN());
  EXPECT_NEAR(t.time(), 1.0, 1e-12);
  t.toggle();
  EXPECT_FALSE(t.playing());
}

TEST(Timeline, SeekRefusesBadTimes) {
  Timeline t;
  EXPECT_TRUE(t.seek(2.5));
  EXPECT_FALSE(t.seek(-0.1));
  EXPECT_FALSE(t.seek(std::numeric_limits<double>::infinity()));
  EXPECT_FALSE(t.seek(std::numeric_limits<double>::quiet_NaN()));
  EXPECT_EQ(t.time(), 2.5);
}

TEST(Timeline, PlayModePlaysAndCreationModeStops) {
  Timeline t;
  t.set_mode(StoryMode::play);
  EXPECT_TRUE(t.playing());
  EXPECT_FALSE(t.editing());
  t.step(0.5);
  t.set_mode(StoryMode::create);
  EXPECT_FALSE(t.playing());
  EXPECT_TRUE(t.editing());
  EXPECT_EQ(t.time(), 0.5);
}

}  // namespace
}  // namespace bs
