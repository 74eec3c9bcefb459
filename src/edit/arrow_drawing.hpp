#pragma once
// Trajectories drawn as arrows (paper 5.1, Fig. 6) over the scene while editing: the path
// from where the element was when the arrow was drawn, and a head at its end, as 3D guide
// strokes in world coordinates (ToolOverlay::Guide). Hidden in play mode (the editor draws
// no overlay there).
#include <vector>

#include "anim/simulation.hpp"
#include "edit/tool.hpp"
#include "model/camera.hpp"
#include "model/story.hpp"

namespace bs {

inline constexpr std::uint32_t kArrowGuideIdBase = 1000;  // guide ids: kArrowGuideIdBase + trajectory id

// `width` in world units (the arrow's ribbon); `selected` draws it in the highlight colour.
ToolOverlay::Guide arrow_guide(const Trajectory& t, float width, bool selected);

// The ribbon width of an arrow seen through `cam`: kArrowWidth view heights at the depth
// where it starts, so arrows read alike at any zoom.
inline constexpr float kArrowWidth = 0.004f;
float arrow_width(const Trajectory& t, const Camera& cam);

// Distance in view widths from a view position to the arrow's path as seen by `cam`
// (infinity when it is behind the camera), for picking an arrow.
float arrow_view_distance(const Trajectory& t, const Camera& cam, glm::vec2 view_pos);

}  // namespace bs
