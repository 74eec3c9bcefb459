#pragma once
// Where a trajectory (model/story.hpp, drawn with the arrow tool) has taken its element
// `seconds` after the motion started: its samples interpolated linearly in time, (0,0,0)
// before the start, the last displacement after the end. Samples out of order or
// non-finite are skipped (a document from a file is validated, but this never trusts it).
#include <glm/vec3.hpp>

#include "model/story.hpp"

namespace bs::anim {

glm::vec3 trajectory_displacement(const Trajectory& trajectory, double seconds);

}  // namespace bs::anim
