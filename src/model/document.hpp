#pragma once
// The document: what the person made. It holds user input (strokes, regions, exemplars,
// taps, parameters); derived geometry is rebuilt from it. `revision` changes on every edit so
// that consumers (renderer uploads, exporters) can tell when to refresh.
#include <cstdint>
#include <vector>

#include "model/container_fill.hpp"
#include "model/fibre_field.hpp"
#include "model/shape.hpp"
#include "sketch/stroke.hpp"

namespace bs {

struct Document {
  std::vector<Stroke> ink;     // finished ink strokes, in drawing order
  std::vector<Shape> shapes;   // painted shapes, in creation order
  std::vector<FibreField> fibres;      // texture-tool exemplars, in creation order
  std::vector<ContainerFill> fills;    // container fillings, in creation order
  std::uint32_t next_shape_id = 1;
  std::uint32_t next_fibre_id = 1;
  std::uint32_t next_fill_id = 1;
  std::uint64_t revision = 0;
};

}  // namespace bs
