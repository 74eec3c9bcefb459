#pragma once
// Shapes in the document: what the person painted, kept as user input. A shape is one or
// more painted parts (each a region of brush stamps in the view plane it was painted in,
// from any viewpoint) whose SCALIS fields add up to one implicit surface; its mesh is
// derived (derive/shape_geometry.hpp) and never saved.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "implicit/aabb.hpp"
#include "sketch/brush_region.hpp"

namespace bs {

enum class ShapeCategory : std::uint8_t { vessel, red_cell, white_cell, bacterium, skin, generic };

struct CategoryInfo {
  ShapeCategory category;
  const char* name;      // as in the shape.category action: "vessel", "red_cell", ...
  glm::vec4 color;       // default linear RGB + opacity (containers are more transparent)
};

const CategoryInfo& category_info(ShapeCategory c);
std::optional<ShapeCategory> category_from_name(std::string_view name);

// The plane a part was painted in: world = origin + u * x_axis + v * y_axis, with x_axis
// and y_axis the view's right and down directions at painting time (orthonormal).
struct PlaneFrame {
  glm::vec3 origin{0.0f};
  glm::vec3 x_axis{1.0f, 0.0f, 0.0f};
  glm::vec3 y_axis{0.0f, -1.0f, 0.0f};
  glm::vec3 to_world(glm::vec2 uv) const { return origin + uv.x * x_axis + uv.y * y_axis; }
  glm::vec3 normal() const;  // toward the viewer who painted it
  bool operator==(const PlaneFrame&) const = default;
};

struct ShapePart {
  PlaneFrame frame;
  BrushRegion region;  // stamps in plane coordinates, world units
  // The painting view's scale: world units per view height in this plane when the part
  // was painted (Camera::world_per_view_height at the plane's depth); it sets how finely
  // the shape is meshed (derive/shape_geometry.hpp, painting_pixel_size). 0 = not
  // recorded (a scene file from before it was saved): estimated from the stamps then.
  float view_height = 0.0f;
  bool operator==(const ShapePart&) const = default;
};

struct Shape {
  std::uint32_t id = 0;
  ShapeCategory category = ShapeCategory::generic;
  glm::vec4 color{1.0f};  // RGB + opacity
  std::vector<ShapePart> parts;
  // An imported mesh instead of painted parts (io/asset_library.hpp): the glTF file,
  // and where its centre was placed. Empty for painted shapes.
  std::string asset;
  glm::vec3 asset_offset{0.0f};
  std::uint64_t revision = 0;  // stamped when this shape's input changes (model/document.hpp)
  bool operator==(const Shape&) const = default;
};

// The world box around a painted shape's paint stamps (each a ball of its radius at its
// world centre; erasing stamps left out): where the person painted it. Its centre is the
// shape's centre for "is it inside that container" and for the story (the field's own
// bounds are its primitives' supports, three radii wider and lopsided at free ends).
// Empty for an imported shape.
AABB painted_bounds(const Shape& shape);

}  // namespace bs
