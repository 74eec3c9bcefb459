#include "story/timeline.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace bs {
namespace {

TEST(Timeline, PlaysOnlyWhilePlayingOneStepAtATime) {
  Timeline t;
  EXPECT_EQ(t.mode(), StoryMode::create);
  t.advance();
  EXPECT_EQ(t.step(), 0);
  t.play();
  for (int i = 0; i < 600; ++i) t.advance();
  EXPECT_EQ(t.step(), 600);
  EXPECT_EQ(t.time(), 10.0);  // counted in steps: no rounding builds up
  t.toggle();
  EXPECT_FALSE(t.playing());
}

TEST(Timeline, SeekRoundsToAStepAndRefusesBadTimes) {
  Timeline t;
  EXPECT_TRUE(t.seek(2.5));
  EXPECT_EQ(t.step(), 150);
  EXPECT_TRUE(t.seek(1.0 / 60 * 0.6));
  EXPECT_EQ(t.step(), 1);
  EXPECT_TRUE(t.seek(2.5));
  EXPECT_FALSE(t.seek(-0.1));
  EXPECT_FALSE(t.seek(std::numeric_limits<double>::infinity()));
  EXPECT_FALSE(t.seek(std::numeric_limits<double>::quiet_NaN()));
  EXPECT_FALSE(t.seek(1e30));
  EXPECT_EQ(t.time(), 2.5);
}

TEST(Timeline, PlayModePlaysAndCreationModeKeepsPlaying) {
  Timeline t;
  t.set_mode(StoryMode::play);
  EXPECT_TRUE(t.playing());
  EXPECT_FALSE(t.editing());
  t.advance();
  t.set_mode(StoryMode::create);
  EXPECT_TRUE(t.playing());  // periodic animations keep running while one edits
  EXPECT_TRUE(t.editing());
  EXPECT_EQ(t.step(), 1);
}

}  // namespace
}  // namespace bs
