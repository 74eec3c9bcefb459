#pragma once
// Stroke path: turns the raw samples of a pen stroke into the evenly spaced, smoothed,
// width-annotated centre line that ink is drawn from (sketch/stroke_ribbon.hpp).
//
// Work happens in PIXEL space (samples are normalised to the view, which is not square),
// so that spacing, smoothing and width are isotropic on screen.
//
//   input   Stroke::samples, n >= 0, pos in [0,1]^2 (top left origin), pressure in [0,1]
//   output  StrokePath::points, m >= 0, pos in pixels, half_width in pixels, arc in
//           pixels from the first point; m == 1 means a dot (a tap).
//
// Steps:
//  1. Drop samples with a non-finite position or pressure (NaN/inf from a flaky driver),
//     clamp pressure to [0,1], collapse consecutive duplicates (< 1e-3 px apart).
//  2. Resample by arc length every `spacing_px` (pressure interpolated linearly); the
//     last raw sample is always kept exactly, a remainder shorter than 0.35 spacing is
//     merged into it so the tail is not a cluster of points.
//  3. Taubin smoothing (a Laplacian step lambda followed by an inflating step mu, so the
//     curve does not shrink) of positions and pressures with BOTH ENDPOINTS FIXED: the
//     last point stays exactly under the pen tip, so a live stroke never lags the pen,
//     and smoothing is symmetric (no exponential filter delay).
//  4. Resample again (smoothing makes the spacing slightly uneven).
//  5. Width from pressure:  w(p) = w_min + (w_max - w_min) * p^gamma,  gamma < 1 so that
//     a light touch already gives a useful line; w_max = stroke.width * view height;
//     w_min = min_width_px (a hairline even at zero pressure). Strictly increasing in p.
//  6. Start taper: over the first taper_px of arc length (at most a third of the stroke)
//     the width ramps from taper_start * w to w with a smoothstep, never below w_min:
//     a pen touching down draws a point, not a blunt end. The end is not tapered:
//     it is where the pen is while drawing.
// Cost O(n + length / spacing).
#include <vector>

#include <glm/vec2.hpp>

#include "sketch/stroke.hpp"

namespace bs {

struct StrokePathSettings {
  glm::vec2 view_px{1280.0f, 800.0f};  // view size in pixels
  float spacing_px = 2.0f;             // arc-length spacing of the output points
  int smoothing_iterations = 3;        // Taubin lambda/mu pairs
  float smoothing_lambda = 0.5f;
  float smoothing_mu = -0.53f;
  float min_width_px = 1.0f;     // full width at pressure 0 (hairline)
  float pressure_gamma = 0.6f;   // exponent of the pressure curve
  float taper_px = 8.0f;         // length of the start taper
  float taper_start = 0.3f;      // width factor at the very first point
};

struct StrokePoint {
  glm::vec2 pos{0.0f};     // pixels, top left origin
  float half_width = 0.5f; // pixels
  float arc = 0.0f;        // pixels of arc length from the first point
};

struct StrokePath {
  std::vector<StrokePoint> points;  // empty: nothing to draw; one point: a dot
  float length = 0.0f;              // total arc length in pixels
  bool is_dot() const { return points.size() == 1; }
};

// Full width in pixels at the given pressure (the documented curve, step 5 above).
float pressure_to_width_px(float pressure, float max_width_px, const StrokePathSettings& s);

StrokePath process_stroke(const Stroke& stroke, const StrokePathSettings& settings);

// A constant-width path through the given pixel points (no resampling, smoothing or
// taper): UI icons and outlines use it to get ink-look lines. Non-finite points dropped.
StrokePath polyline_path(const std::vector<glm::vec2>& points_px, float width_px);

}  // namespace bs
