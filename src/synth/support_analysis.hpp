#pragma once
// Multi-scale alignment analysis of a vector exemplar (after Olivier, Mahmoud-... & Cani,
// "OMC22", as Bio-Sketch 4.1 uses it): strokes -> elements -> a hierarchy of support
// structures, each with a main direction and a ribbon of statistics over its children.
//
// Elements. Each stroke becomes a StrokeElement: centre of its support segment, main
// direction from the PCA of its length-weighted segment midpoints (angle in [0, pi)),
// lg = extent along that direction, across-extent, anisotropy sqrt(l2/l1), curvature
// (total absolute turning / arc length). Elements with anisotropy > point_anisotropy are
// point-like (dots, small blobs): they have no meaningful direction.
//
// Level 0, chains (SupportKind::chain). Agglomerative, greedy: every pair of elongated
// elements (i, j) is a candidate when
//   angle(i, j)                              < chain_angle,
//   lateral offset of each centre from the
//   other element's line                     < chain_lateral * s,
//   end-to-end gap along the pair's axis     in [-chain_overlap * s, chain_gap * s],
// with s the mean lg of the pair. Candidates are sorted by
//   D = lateral / (chain_lateral * s) + angle / chain_angle + max(gap, 0) / (chain_gap * s)
// (ties by index, so the order is deterministic) and merged with union-find when the
// merged cluster still is a support: a line fit (PCA of the member centres) or, if its RMS
// residual exceeds curve_residual * s and at least 4 members, a quadratic s(p) fit whose
// residual is below chain_lateral * s; every member's direction within chain_angle of the
// fitted curve's tangent at its position; every consecutive gap within chain_gap * s.
// Unmerged elongated elements are chains of one (a single fibre is a support).
//
// Levels >= 1, bands (SupportKind::band). The supports of the previous level are merged
// the same way when they are near-parallel (band_angle) and overlap along their common
// direction, and the merged set, sorted across the direction, has every consecutive
// lateral centre gap below a level threshold: band_gap * (median element lg) at level 1
// (parallel fibres), group_gap * (mean item lateral width + mean item inner spacing) above
// (bands repeating), and the gaps are regular (largest <= band_regularity x smallest):
// since candidates merge closest first, fibres 0.06 apart form bands before a 0.3 gap
// is tried, and that gap, 5x the others, is refused at this level and taken at the next
// (bands of bands). Levels repeat until nothing merges (at most max_levels).
//
// Points (SupportKind::points). All point-like elements form one support with a spatial
// density (count / area of the exemplar's own extent, exemplar_extent.hpp: not of the
// frame, which is only where the dots were drawn) and a Poisson-disk radius
// sqrt(kPoissonPacking / density): a near-maximal Poisson-disk sampling with that radius
// has that density, so the field keeps the exemplar's spacing and its dot count per area.
// SIMPLIFICATION: dots are not chained into dotted lines (a grid of dots continues as
// blue noise at the grid's spacing, not as a grid).
//
// Root (SupportKind::root): the remaining top supports and the points support.
//
// Frames and ribbons. A support has origin o, main direction u, normal n. Children sit at
// (p, q) in its frame, p on the ARRANGEMENT axis (u for chains: children follow each
// other along the support; n for bands: children lie side by side across it), q on the
// other axis. q(p) is fitted by a line or a quadratic (shape linear/curved); the ribbon
// holds the spacing of consecutive children along p (mean, std), the residual of q about
// the fit (mean, std), the children's orientation relative to the support (for chains:
// relative to the fitted curve's local tangent) (mean, std), their lengths (mean, std),
// and the children's p range. Extent: [extent_min, extent_max] along u, [width_min,
// width_max] along n, in the support's frame, covering the children's geometry.
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "synth/exemplar.hpp"
#include "synth/exemplar_extent.hpp"

namespace bs::synth {

// Samples per r^2 of a near-maximal Poisson-disk sampling of radius r: Bridson's algorithm
// with 30 tries per active point, as vector_texture_synthesis.cpp runs it, measured at
// 0.61 on the synth tests' dot exemplars (random sequential packing saturates at 0.70).
inline constexpr float kPoissonPacking = 0.61f;

struct StrokeElement {
  int stroke = -1;            // index into Exemplar::strokes
  glm::vec2 center{0.0f};     // midpoint of the support segment
  glm::vec2 direction{1.0f, 0.0f};
  float angle = 0.0f;         // of direction, in [0, pi)
  float length = 0.0f;        // lg: extent along direction
  float across = 0.0f;        // extent along the normal
  float anisotropy = 1.0f;    // sqrt(l2 / l1) of the PCA, 0 = a segment, 1 = isotropic
  float curvature = 0.0f;     // total absolute turning / arc length, 1/units
  bool point_like = false;
};

StrokeElement describe_element(const ExemplarStroke& stroke, float point_anisotropy = 0.45f);

enum class SupportKind { chain, band, points, root };
enum class SupportShape { point, linear, curved };

struct Ribbon {
  int count = 0;                                   // children
  float spacing_mean = 0.0f, spacing_std = 0.0f;   // consecutive p gaps (count >= 2)
  float offset_mean = 0.0f, offset_std = 0.0f;     // q residual about the fit
  float angle_mean = 0.0f, angle_std = 0.0f;       // child orientation relative to the support
  float length_mean = 0.0f, length_std = 0.0f;     // child lg (elements) or along-extent (supports)
  float p_min = 0.0f, p_max = 0.0f;                // children's arrangement coordinates
};

struct Support {
  SupportKind kind = SupportKind::chain;
  SupportShape shape = SupportShape::linear;
  int level = 0;
  glm::vec2 origin{0.0f};
  glm::vec2 direction{1.0f, 0.0f};  // u
  glm::vec2 normal{0.0f, 1.0f};     // n = u rotated by +pi/2
  float angle = 0.0f;               // of u, in [0, pi)
  float extent_min = 0.0f, extent_max = 0.0f;  // along u
  float width_min = 0.0f, width_max = 0.0f;    // along n
  float curve[3] = {0.0f, 0.0f, 0.0f};         // q(p) = c0 + c1 p + c2 p^2
  float fit_residual = 0.0f;                   // RMS of q about the fit
  Ribbon ribbon;
  // Element indices (chain, points) or support indices (band, root).
  std::vector<int> children;
  // Per child: (p, q) in this frame and orientation relative to the support
  // (chains: to the local tangent of the fit; bands: to u).
  std::vector<glm::vec2> child_coords;
  std::vector<float> child_angles;
  // points only
  float density = 0.0f;       // children per unit area of the exemplar's extent
  float min_distance = 0.0f;  // Poisson-disk radius
};

struct SupportAnalysisSettings {
  float point_anisotropy = 0.45f;
  float chain_angle = 0.26f;      // rad, ~15 degrees
  float chain_lateral = 0.2f;     // x mean lg
  float chain_gap = 1.0f;         // x mean lg
  float chain_overlap = 0.25f;    // x mean lg
  float curve_residual = 0.05f;   // x mean lg: line residual above which a quadratic is tried
  float band_angle = 0.35f;       // rad, ~20 degrees
  float band_gap = 1.0f;          // x median element lg, level 1
  float group_gap = 2.0f;         // x (mean item width + mean inner spacing), levels >= 2
  float band_regularity = 3.0f;   // max / min consecutive gap inside one band
  int max_levels = 4;
};

struct SupportTree {
  std::vector<StrokeElement> elements;  // one per usable exemplar stroke
  std::vector<Support> supports;        // children before parents; root last
  int root = -1;
  std::vector<int> lowest_support;      // per element: its chain or points support
  glm::vec2 frame_min{0.0f}, frame_max{1.0f};
  ExemplarExtent extent;                // what the strokes cover (densities are per its area)
  std::string note;                     // what was skipped or repaired in the input
};

// Never fails: strokes with no finite point are skipped (noted), a degenerate frame is
// replaced by the strokes' bounding box. An exemplar with no usable stroke gives a tree
// with only an empty root.
SupportTree analyse_supports(const Exemplar& exemplar, const SupportAnalysisSettings& settings = {});

// Axial (mod pi) signed difference a - b in [-pi/2, pi/2).
float axial_difference(float a, float b);

}  // namespace bs::synth
