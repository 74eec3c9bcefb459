#pragma once
// 2D vector-texture synthesis over a larger domain (Bio-Sketch 4.1 after OMC22), top down
// over the support hierarchy of support_analysis.hpp.
//
// Domain: the exemplar frame scaled by k about its centre, so the output is k times the
// frame in EACH direction (k^2 its area) and the exemplar frame is the central 1/k of it.
// The frame is only where the person sketched, not the texture's tile: the domain is one
// continuous field continuing the exemplar's supports, and every density is the
// exemplar's over its own extent (exemplar_extent.hpp: the hull of its strokes padded by
// half their spacing), so empty margins of the frame are not part of the texture and an
// exemplar drawn sparse over the whole frame stays sparse. The exemplar's strokes are
// kept exactly in place, and nothing synthesized is added inside its hull (a quarter
// spacing in from the hull's edge): what was drawn there is the texture as drawn.
//
// Families. Each child T of the root that is a band, or a chain that is not one of
// several unaligned fibres (below), is a family: its chains (lowest supports) as tracks
// in T's frame (a along T's direction u, b across it), in lateral order. A chain in a
// band runs through its elements' centres and, outside them, parallel to the band, so
// the band's fibres keep their spacing across the whole domain; a chain alone follows
// its fitted curve q(p), extended by its end tangents.
//
// Across: copies of T at lateral period P, outward from the exemplar's own (copy 0).
// A band repeats at its own spacing: P = (its tracks' lateral range) + (the mean gap
// between T's own children), so a parallel family continues as a family at the
// exemplar's spacing and a band of bands keeps its coarse gap. A copy's tracks are
// regenerated from the exemplar's consecutive lateral gaps, each gap + N(0, the spacing
// std of the lowest band joining the two neighbours) (at least 0.3 x the gap): fine gaps
// stay fine, coarse ones coarse; the copy's lateral place gets N(0, copy_sigma). A chain
// alone has no lateral neighbour to measure: P = (extent area) / (its element count x
// its along period), so its fibre length per area is the exemplar's over its extent.
//
// Along: a track's slots step by its along period N(mu, sigma) (at least 0.3 mu): a
// chain of several elements by its own spacing (mean, std); a fibre alone on its line by
// lg + g with g one spacing (the band's lateral spacing, or the extent's), std 0.3 g.
// Copy 0 keeps the exemplar's elements and extends each chain from its first and last
// element outward. Placement between copies follows the neighbours: a copy's first track
// lies one exemplar gap beyond the last track of the copy next to it, each extension
// starts one period after the fibre it continues, and in copy j != 0 each track's along
// phase is its own (uniform over its period), so the gaps of neighbouring lines do not
// line up into empty lanes or a lattice across the band. Each slot places a clone of the
// exemplar element cycling through the chain's sequence (backwards in reverse), with
// lateral residual N(0, offset_std), orientation = T's direction + the track's slope +
// the template's relative angle + N(0, angle_std), uniform scale N(1, length_std /
// length_mean) clamped to [0.75, 1.25]; floors on those deviations (2 degrees, 5 %
// length, 2 % lg lateral) keep one drawn fibre from turning into a field of perfect
// copies. Every track instance gets its own cluster id. A stroke is emitted when its
// support centre lies in the domain.
//
// Unaligned fibres (two or more chains of one element at the root, aligned with nothing)
// and dots (the points support) are point processes: Bridson's Poisson-disk sampling
// grown from the exemplar's own elements, of radius sqrt(kPoissonPacking / density) with
// density = their count / extent area, so the near-maximal sampling has the exemplar's
// density and spacing; each sample clones one of them, dealt from a shuffled deck so
// each is cloned as often as the others (dots at any rotation, fibres at their
// template's orientation + N(0, 2 degrees)); each its own cluster. A
// single fibre alone is a family (a support extended along its line and duplicated).
//
// Deterministic: all draws come from Rng(seed) forked per top-level support, per copy
// and per track; single-threaded.
//
// SIMPLIFICATIONS vs OMC22: curved supports are quadratics q(p), extrapolated along
// their end tangents outside the exemplar (no arc continuation, so a circle is not
// closed); inside a band, chains continue straight, parallel to the band, beyond their
// exemplar elements (a fan of fibres becomes parallel outside the exemplar); copies are
// placed by the exemplar's spacings and random phases, not by matching their
// neighbourhoods against the exemplar's (a scored placement of each line against the
// fibres already placed was tried and measured no different); two families
// drawn in different parts of the exemplar each continue over the whole domain (they
// cross everywhere outside the exemplar's hull); dots are not chained into dotted lines
// (a grid of dots continues as blue noise at its spacing); the domain is a rectangle
// (no clipping mask).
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
  float jitter = 1.0f;           // scales every random deviation; 0 = a regular repeat of the supports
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
