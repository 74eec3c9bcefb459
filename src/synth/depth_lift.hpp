#pragma once
// 3D lift of a synthesized 2D vector texture (Bio-Sketch 4.1) and the toroidal depth
// layers it is shown with (6.2).
//
// Lift. Per cluster (lowest support instance, SynthStroke::cluster) a midpoint depth
// d_e ~ U[0, h] and a slope delta ~ U[-max_slope, max_slope] (pi/4 by default, the
// paper's perceptual bound); each stroke keeps its XY and gets depth
//   z(p) = d_e + ((p - support_center) . direction) * tan(delta),
// so the two ends of its support segment (projections +-lg/2) sit at d_e +- (lg/2) tan(delta)
// and every point lies between them: a planar oblique billboard. Draws are per cluster
// from Rng(seed).fork(cluster), so a stroke's depth does not depend on the others.
// Depth bounds: z in [-(lg/2) tan(max_slope), h + (lg/2) tan(max_slope)].
//
// Layers. The volume [0, h) repeats in depth at z + l h. With L visible layers the
// visible window is [camera_z, camera_z + L h) (depth grows away from the viewer); a
// copy that falls behind the camera moves to the deepest visible layer, i.e. by a
// multiple of L h into the window. That is wrapped_layer_depth, a pure function of the
// camera depth. Applied to a stroke's CENTRE and the same shift given to all its points
// (stroke_layer_shift), a stroke that crosses a wrap boundary stays in one piece, as the
// paper does stroke by stroke.
//
// XY wrap (optional, for a camera flying sideways): wrap_xy moves a point by whole
// domain periods into the domain-sized window centred on the camera. The synthesized
// field is not periodic, so a seam can show where the window wraps; the paper only wraps
// in depth.
#include <cstdint>
#include <optional>
#include <vector>

#include <glm/vec2.hpp>

#include "core/job_control.hpp"
#include "synth/exemplar.hpp"

namespace bs::synth {

struct DepthLiftSettings {
  float depth = 1.0f;                        // h, > 0 (non-finite or <= 0 gives 1)
  float max_slope = 0.78539816339744831f;    // pi/4
  std::uint64_t seed = 1;
  JobControl job;
};

struct ClusterDepth {
  float mid_depth = 0.0f;  // d_e
  float slope = 0.0f;      // delta, radians
};

// The d_e and delta of one cluster; what lift_to_3d uses.
ClusterDepth cluster_depth(int cluster, const DepthLiftSettings& settings);

// std::nullopt when cancelled. Strokes keep their order.
std::optional<std::vector<Stroke3D>> lift_to_3d(const std::vector<SynthStroke>& strokes,
                                                const DepthLiftSettings& settings);

// z wrapped into [0, h).
float toroidal_depth(float z, float h);

// Depth of a layer copy z (e.g. base + l h) once the window [camera_z, camera_z + L h)
// has taken back what fell behind the camera. layers < 1 counts as 1; h <= 0 returns z.
float wrapped_layer_depth(float z, float camera_z, float h, int layers);

// The shift to add to every point of a stroke whose centre depth is center_z, for its
// layer copy l in [0, layers): wrapped_layer_depth(toroidal(center)+l h) - center_z.
float stroke_layer_shift(float center_z, int layer, float camera_z, float h, int layers);

// All L visible copies' depths of z, ascending.
std::vector<float> visible_layer_depths(float z, float camera_z, float h, int layers);

// p moved by whole periods (domain_max - domain_min) into the window of that size
// centred on camera_xy.
glm::vec2 wrap_xy(glm::vec2 p, glm::vec2 camera_xy, glm::vec2 domain_min, glm::vec2 domain_max);

}  // namespace bs::synth
