#pragma once
// A region being painted with a round brush in the view plane (paper §4: "brushes are
// used to paint a 2D region"). The region is the ordered list of disc stamps: a point is
// inside when the LAST stamp covering it paints (erase stamps carve, and a later paint
// stamp fills again). Coordinates and radii are in the caller's 2D unit; nothing here
// assumes pixels or normalised view coordinates.
//
// Bad input has a defined outcome: a stamp whose centre or radius is not finite, or whose
// radius is <= 0, is dropped (and counted in dropped_count()); a stroke sample with a
// non-finite position or pressure is dropped before stamps are interpolated.
#include <cstddef>
#include <span>
#include <vector>

#include <glm/vec2.hpp>

namespace bs {

struct BrushStamp {
  glm::vec2 center{0.0f};
  float radius = 0.0f;
  bool erase = false;
  bool operator==(const BrushStamp&) const = default;
};

// Axis-aligned box; lo > hi (the default) means empty.
struct RegionBounds {
  glm::vec2 lo{1.0f, 1.0f};
  glm::vec2 hi{-1.0f, -1.0f};
  bool empty() const { return !(lo.x <= hi.x && lo.y <= hi.y); }
  glm::vec2 size() const { return empty() ? glm::vec2(0.0f) : hi - lo; }
};

// Stamps along a sampled stroke, dense enough that the painted band has no gaps and its
// edge is smooth: consecutive stamps are at most min(spacing, kMaxStepFraction * r) apart
// (r the smaller of the two radii being interpolated), which keeps the scallops between
// two stamps below 1 - sqrt(1 - (kMaxStepFraction/2)^2) = 0.8% of r. spacing <= 0 means
// "as dense as that rule needs". Radius = base_radius * max(pressure, kMinPressureScale);
// pressures may be empty (all 1) or shorter than points (missing ones are 1); pressures
// are clamped to [0, 1]. A stroke never yields more than kMaxStampsPerStroke stamps: past
// that the step grows uniformly (the band can then scallop, never crash or stall).
// Samples with a non-finite position or pressure are skipped; the stroke joins the
// samples on either side. One sample gives one stamp (a dot).
std::vector<BrushStamp> stamps_from_samples(std::span<const glm::vec2> points,
                                            std::span<const float> pressures,
                                            float base_radius, float spacing,
                                            bool erase = false);

class BrushRegion {
public:
  static constexpr float kMaxStepFraction = 0.25f;
  static constexpr float kMinPressureScale = 0.1f;
  static constexpr std::size_t kMaxStampsPerStroke = 20000;

  // Returns false when the stamp was dropped as invalid.
  bool add_stamp(const BrushStamp& stamp);
  // Adds stamps_from_samples(...) in order; returns how many stamps were added.
  std::size_t add_stroke(std::span<const glm::vec2> points, std::span<const float> pressures,
                         float base_radius, float spacing, bool erase = false);
  void clear();

  const std::vector<BrushStamp>& stamps() const { return m_stamps; }
  // No paint stamp at all. A region whose paint is entirely erased is not empty() but
  // rasterises to nothing; region_to_skeleton treats both alike.
  bool empty() const { return m_paint_count == 0; }
  // Union of the paint stamps' discs (erase stamps can only shrink the region).
  const RegionBounds& bounds() const { return m_bounds; }
  std::size_t dropped_count() const { return m_dropped; }
  // Same stamps in the same order (bounds and counts follow from them).
  bool operator==(const BrushRegion& o) const { return m_stamps == o.m_stamps; }

private:
  std::vector<BrushStamp> m_stamps;
  RegionBounds m_bounds;
  std::size_t m_paint_count = 0;
  std::size_t m_dropped = 0;
};

}  // namespace bs
