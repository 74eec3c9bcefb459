#pragma once
// The document: what the person made. It holds user input (strokes, regions, taps,
// parameters); derived geometry is rebuilt from it. `revision` changes on every edit so
// that consumers (renderer uploads, exporters) can tell when to refresh.
#include <cstdint>
#include <vector>

#include "sketch/stroke.hpp"

namespace bs {

struct Document {
  std::vector<Stroke> ink;  // finished ink strokes, in drawing order
  std::uint64_t revision = 0;
};

}  // namespace bs
