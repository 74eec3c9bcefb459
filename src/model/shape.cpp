#include "model/shape.hpp"

#include <array>
#include <cmath>

#include <glm/geometric.hpp>

namespace bs {

namespace {

// Default looks, linear RGB + opacity, after the paper's illustrative rendering (its
// Figure 1: Chabrier's infection plate). Containers are the most transparent so that what
// they hold shows through: a vessel at 0.45 lets the cells inside read clearly, skin at 0.5
// the fibres under it. Cells are nearly opaque so their own shading and outline dominate.
// Values are linear (the renderer converts to sRGB), hence darker than their sRGB look.
constexpr std::array<CategoryInfo, 6> kCategories{{
    {ShapeCategory::vessel, "vessel", {0.80f, 0.24f, 0.28f, 0.45f}},        // pinkish red
    {ShapeCategory::red_cell, "red_cell", {0.55f, 0.03f, 0.04f, 0.90f}},    // deep red
    {ShapeCategory::white_cell, "white_cell", {0.86f, 0.84f, 0.76f, 0.85f}},  // off-white
    {ShapeCategory::bacterium, "bacterium", {0.22f, 0.55f, 0.12f, 0.90f}},  // green
    {ShapeCategory::skin, "skin", {0.85f, 0.66f, 0.48f, 0.50f}},            // beige
    {ShapeCategory::generic, "generic", {0.42f, 0.50f, 0.64f, 0.80f}},      // grey-blue
}};

}  // namespace

const CategoryInfo& category_info(ShapeCategory c) {
  for (const CategoryInfo& info : kCategories)
    if (info.category == c) return info;
  // An out-of-range enum value (a corrupt cast) reads as generic rather than UB.
  return kCategories.back();
}

std::optional<ShapeCategory> category_from_name(std::string_view name) {
  for (const CategoryInfo& info : kCategories)
    if (name == info.name) return info.category;
  return std::nullopt;
}

glm::vec3 PlaneFrame::normal() const {
  // x_axis = view right, y_axis = view down: right x up points back toward the eye, and
  // right x up = -(x_axis x y_axis) = y_axis x x_axis.
  const glm::vec3 n = glm::cross(y_axis, x_axis);
  const float len = glm::length(n);
  if (!(len > 0.0f) || !std::isfinite(len)) return {0.0f, 0.0f, 1.0f};
  return n / len;
}

AABB painted_bounds(const Shape& shape) {
  AABB box;
  for (const ShapePart& part : shape.parts)
    for (const BrushStamp& st : part.region.stamps()) {
      if (st.erase) continue;
      const glm::vec3 c = part.frame.to_world(st.center);
      box.grow(c - glm::vec3(st.radius));
      box.grow(c + glm::vec3(st.radius));
    }
  return box;
}

}  // namespace bs
