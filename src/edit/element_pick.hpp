#pragma once
// Which story element is under a view position, where the elements are NOW (their story
// state at the playhead): shapes by their fields (painted) or meshes (imported), clones by
// their source's, carried by the clone's placement and the element's motion. Translucent
// shapes (containers: vessels, skin) are seen through when something else is hit behind
// them, so a tap on a cell inside a vessel picks the cell, not the vessel's wall: of the
// elements hit up to (and with) the first opaque one, the smallest.
#include <cstddef>
#include <optional>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "edit/edit_context.hpp"

namespace bs {

struct ElementPick {
  std::size_t index = 0;        // into ctx.story_elements() and ctx.story_state().elements
  glm::vec3 point{0.0f};        // world hit point
  glm::vec3 centre{0.0f};       // the element's centre now, world
  glm::mat4 world_from_rest{1.0f};  // its drawn placement (motion * clone placement)
};

std::optional<ElementPick> pick_element(const EditContext& ctx, glm::vec2 view_pos);

// An element's drawn placement: the clone's own placement (identity for a shape) moved by
// its story state.
glm::mat4 element_placement(const EditContext& ctx, std::size_t index);

}  // namespace bs
