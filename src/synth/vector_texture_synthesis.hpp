#pragma once
// 2D vector-texture synthesis over a larger domain (Bio-Sketch 4.1 after OMC22), top down
// over the support hierarchy of support_analysis.hpp.
//
// Domain: the exemplar frame scaled by k about its centre, so the output is k times the
// frame in EACH direction (k^2 its area) and the exemplar frame is the central 1/k of it:
// the exemplar is reproduced in place (its strokes are kept exactly there).
//
// Top level. Each child T of the root (chain, band) is duplicated across its direction:
// copies at lateral offsets j*P (+ jitter for j != 0), j covering the domain. P is the
// larger of the band's own repeat (lateral width + mean child spacing) and the frame's
// chord across T through T's centre (chords along and across scaled so that their
// product is the frame area): a band drawn with empty space around it repeats with that
// space, and the count per frame area is kept. A chain alone repeats with the chord.
// Copies j != 0 also get a random along phase (uniform over the chains' along period) so
// they do not line up into a lattice. Copy j = 0 is the ORIGINAL: it keeps the exemplar
// children exactly and only extends them.
//
// Bands, recursively. An original band recurses into its children at their exemplar
// places. A duplicated band regenerates its children: the same count, lateral positions
// from the band's first exemplar offset (+ jitter) stepping by N(spacing_mean,
// spacing_std) (at least 0.3 * mean), along offset from the fitted q(p) + N(0, offset_std),
// orientation = the template child's relative orientation + N(0, angle_std / 2); templates
// are the exemplar children in their lateral order, so mixed bands keep their sequence.
//
// Chains (lowest supports) are EXTENDED along their (extrapolated) fitted curve to span
// the domain: element positions step by spacing_mean + a deviation of std spacing_std
// from the exemplar ones (original) or from the copy's phase + N(0, spacing_std / 2)
// (duplicates); the deviation sequence is shared by all chains of one top-level copy
// (plus a tenth of it per chain), so the fibres of a band advance together and the band
// stays a band; a chain of one element steps by max(1.05 lg, scaled frame chord along
// it) (density per frame area kept). Each slot places a clone of the exemplar element
// cycling through the chain's sequence, with lateral residual N(0, offset_std),
// orientation = tangent + template's relative angle + N(0, angle_std), uniform scale
// N(1, length_std / length_mean) clamped to [0.75, 1.25];
// floors on those deviations (2 degrees, 5 % length, 2 % lg lateral) keep one drawn
// fibre from turning into a field of perfect copies. Every chain instance gets its own
// cluster id. A stroke is emitted when its support centre lies in the domain.
//
// Points: Poisson-disk dart throwing over the domain outside the exemplar frame (which
// keeps exactly the drawn dots) with the support's radius, up to its density x that
// area; every dot is its own cluster.
//
// SIMPLIFICATIONS vs OMC22: curved supports are quadratics q(p), extrapolated along
// their end tangents outside the exemplar (no arc continuation, so a circle is not closed);
// randomisation is per copy and per slot (no explicit neighbourhood matching between
// copies); the domain is a rectangle (no clipping mask).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/job_control.hpp"
#include "synth/exemplar.hpp"
#include "synth/support_analysis.hpp"

namespace bs::synth {

struct VectorTextureSettings {
  float k = 4.0f;                // output domain = k x the frame in each direction; clamped to [1, 64]
  std::uint64_t seed = 1;
  float jitter = 1.0f;           // scales every random deviation; 0 = a regular tiling
  std::size_t max_strokes = 200000;  // guard against degenerate spacings
  SupportAnalysisSettings analysis;
  JobControl job;
};

struct VectorTextureResult {
  SupportTree tree;
  std::vector<SynthStroke> strokes;
  glm::vec2 domain_min{0.0f}, domain_max{0.0f};
  int cluster_count = 0;
  std::string note;  // repaired input, hit limits
};

// std::nullopt only when settings.job was cancelled.
std::optional<VectorTextureResult> synthesize_vector_texture(const Exemplar& exemplar,
                                                             const VectorTextureSettings& settings);

}  // namespace bs::synth
