#pragma once
// A pen stroke as the person drew it. The raw samples are the source of truth: they are
// what a scene saves and a trace replays; resampled, smoothed and tessellated forms are
// derived from them (sketch/stroke_path.hpp, sketch/stroke_ribbon.hpp).
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

namespace bs {

struct StrokeSample {
  glm::vec2 pos{0.0f};    // normalised view coordinates, [0,1]^2, origin top left
  float pressure = 1.0f;  // [0,1]
  double time = 0.0;      // seconds on the simulation clock
  bool operator==(const StrokeSample&) const = default;
};

struct Stroke {
  std::vector<StrokeSample> samples;
  glm::vec4 color{0.018f, 0.016f, 0.014f, 1.0f};  // linear RGBA; the default is the pen's near-black ink
  // Full width at pressure 1, as a fraction of the view height (so ink keeps its look
  // when the window is resized).
  float width = 0.006f;
  bool operator==(const Stroke&) const = default;
};

}  // namespace bs
