#pragma once
// Container fillings in the document (paper 4.2): a shape chosen as container and the
// sub-shapes the person placed inside it as the exemplar (painted with the brush, or
// instances of existing shapes). User input only: the clones are derived
// (derive/fill_service.hpp) and never saved.
#include <cstdint>
#include <vector>

#include <glm/mat4x4.hpp>

namespace bs {

struct ContainerFill {
  std::uint32_t id = 0;
  std::uint32_t container = 0;            // shape id of the container
  std::vector<std::uint32_t> elements;    // shape ids of the exemplar sub-shapes, inside it
  std::uint64_t seed = 1;
  std::uint64_t revision = 0;             // stamped when this fill's input changes (model/document.hpp)
  bool operator==(const ContainerFill&) const = default;
};

// One synthesized clone: the mesh of shape `source` drawn with `model` (mesh units to world).
struct CloneInstance {
  std::uint32_t source = 0;  // exemplar element's shape id
  glm::mat4 model{1.0f};
  int cluster = -1;          // iso-line cluster that placed it
};

}  // namespace bs
