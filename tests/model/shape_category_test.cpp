#include <cmath>
#include <string>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "model/camera.hpp"
#include "model/shape.hpp"

namespace bs {
namespace {

TEST(ShapeCategory, NamesRoundTripAndUnknownIsRefused) {
  const ShapeCategory all[] = {ShapeCategory::vessel, ShapeCategory::red_cell, ShapeCategory::white_cell,
                               ShapeCategory::bacterium, ShapeCategory::skin, ShapeCategory::generic};
  const char* names[] = {"vessel", "red_cell", "white_cell", "bacterium", "skin", "generic"};
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(category_info(all[i]).category, all[i]);
    EXPECT_EQ(std::string(category_info(all[i]).name), names[i]);
    ASSERT_TRUE(category_from_name(names[i]).has_value());
    EXPECT_EQ(*category_from_name(names[i]), all[i]);
  }
  EXPECT_FALSE(category_from_name("Vessel").has_value());
  EXPECT_FALSE(category_from_name("").has_value());
  EXPECT_FALSE(category_from_name("vessel ").has_value());
  // A corrupt enum value reads as generic, never out of bounds.
  EXPECT_EQ(category_info(static_cast<ShapeCategory>(200)).category, ShapeCategory::generic);
}

TEST(ShapeCategory, DefaultLooksFollowThePaper) {
  auto c = [](ShapeCategory k) { return category_info(k).color; };
  for (auto k : {ShapeCategory::vessel, ShapeCategory::red_cell, ShapeCategory::white_cell,
                 ShapeCategory::bacterium, ShapeCategory::skin, ShapeCategory::generic})
    for (int i = 0; i < 4; ++i) {
      EXPECT_GE(c(k)[i], 0.0f);
      EXPECT_LE(c(k)[i], 1.0f);
    }
  // Containers are see-through so the cells inside show; cells nearly opaque.
  EXPECT_LT(c(ShapeCategory::vessel).a, 0.6f);
  EXPECT_LT(c(ShapeCategory::skin).a, 0.6f);
  EXPECT_GT(c(ShapeCategory::red_cell).a, 0.8f);
  EXPECT_GT(c(ShapeCategory::white_cell).a, 0.8f);
  EXPECT_GT(c(ShapeCategory::bacterium).a, 0.8f);
  EXPECT_LT(c(ShapeCategory::vessel).a, c(ShapeCategory::red_cell).a);
  // Hues: red cell red, bacterium green, white cell nearly neutral and light.
  const glm::vec4 red = c(ShapeCategory::red_cell), green = c(ShapeCategory::bacterium),
                  white = c(ShapeCategory::white_cell), vessel = c(ShapeCategory::vessel);
  EXPECT_GT(red.r, 4.0f * red.g);
  EXPECT_GT(green.g, green.r);
  EXPECT_GT(green.g, green.b);
  EXPECT_GT(vessel.r, vessel.g);
  EXPECT_GT(white.r + white.g + white.b, 2.2f);
  EXPECT_LT(std::abs(white.r - white.b), 0.15f);
}

TEST(ShapeCategory, PlaneNormalPointsBackToThePainter) {
  PlaneFrame f;  // default: view right = +x, view down = -y
  EXPECT_NEAR(glm::distance(f.normal(), glm::vec3(0, 0, 1)), 0.0f, 1e-6f);
  Camera cam;
  for (glm::vec2 d : {glm::vec2(0.3f, 0.1f), glm::vec2(-0.7f, -0.2f), glm::vec2(0.25f, 0.0f)}) {
    cam.orbit(d);
    PlaneFrame g;
    g.x_axis = cam.right();
    g.y_axis = -cam.up();
    EXPECT_NEAR(glm::distance(g.normal(), -cam.forward()), 0.0f, 1e-5f);
    EXPECT_NEAR(glm::distance(g.to_world({2.0f, 3.0f}), 2.0f * cam.right() - 3.0f * cam.up()), 0.0f, 1e-5f);
  }
  PlaneFrame bad;
  bad.x_axis = bad.y_axis = glm::vec3(0.0f);
  EXPECT_EQ(bad.normal(), glm::vec3(0, 0, 1));  // defined, finite
}

}  // namespace
}  // namespace bs
