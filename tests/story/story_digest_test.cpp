// The story digest tells states apart to the bit: equal states agree, any change of a
// value, an element or the step changes it.
#include "story/story_digest.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace bs {
namespace {

StoryState sample() {
  StoryState s;
  s.step = 120;
  ElementState a;
  a.offset = {1.0f, -2.0f, 0.5f};
  a.wander = {0.25f, 0.0f, 0.0f};
  a.velocity = {0.0f, 1.0f, 0.0f};
  s.elements.push_back({ElementRef{3, 0, 0}, a});
  ElementState b;
  b.rotation = glm::quat(0.8f, 0.6f, 0.0f, 0.0f);
  b.opacity = 0.5f;
  s.elements.push_back({ElementRef{4, 2, 17}, b});
  return s;
}

TEST(StoryDigest, EqualStatesAgreeAndAnyBitDiffers) {
  const StoryState s = sample();
  EXPECT_EQ(story_digest(s), story_digest(sample()));
  auto differs = [&](auto change) {
    StoryState t = sample();
    change(t);
    return story_digest(t) != story_digest(s);
  };
  EXPECT_TRUE(differs([](StoryState& t) { t.step += 1; }));
  EXPECT_TRUE(differs([](StoryState& t) {
    t.elements[0].second.offset.x = std::nextafter(t.elements[0].second.offset.x, 2.0f);
  }));
  EXPECT_TRUE(differs([](StoryState& t) { t.elements[1].second.rotation.y = -0.6f; }));
  EXPECT_TRUE(differs([](StoryState& t) { t.elements[1].second.visible = false; }));
  EXPECT_TRUE(differs([](StoryState& t) { t.elements[0].second.velocity.y = 1.5f; }));
  EXPECT_TRUE(differs([](StoryState& t) { t.elements[1].first.clone = 18; }));
  EXPECT_TRUE(differs([](StoryState& t) { t.elements.pop_back(); }));
  EXPECT_TRUE(differs([](StoryState& t) { std::swap(t.elements[0], t.elements[1]); }));
}

}  // namespace
}  // namespace bs
