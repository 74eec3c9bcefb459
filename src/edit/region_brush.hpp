#pragma once
// The region brush (paper §4: "brushes are used to paint a 2D region"), shared by the
// tools that paint regions (the brush tool paints shapes, the fill tool sub-shapes inside
// a container; the eraser tool and the pen's eraser end carve it). Pen and mouse contacts
// paint disc stamps into a live region in the view plane; the region grows stroke by
// stroke until it is committed, then handed on (as view-space stamps + the view aspect)
// to placement (edit/shape_placement.hpp). GL-free and deterministic: the same events and
// step() times give the same stamps, bit for bit.
//
// Coordinates. Stamps are in VIEW units: u = x * aspect, v = y for a normalised view
// position (x, y) in [0,1]^2, origin top left; one unit is the view height, so a brush
// disc stays round on a wide view. The renderer draws the preview from live_region()
// (x = u / aspect). Positions outside the view are clamped to its edge: a stroke that
// leaves the screen paints along the edge, as the pen stays on the glass border.
//
// Brush radius (view heights) = base_radius * pressure_scale(pressure), with
//   pressure_scale(p) = kMinPressureScale + (1 - kMinPressureScale) * clamp(p, 0, 1)
// linear (what pen users expect from a drawing app), floored at kMinPressureScale = 0.25
// so that the lightest touch still paints a visible, skeletonisable stroke. Mouse and
// touch report pressure 1 (full radius). Stamps between two samples are interpolated by
// stamps_from_samples (sketch/brush_region.hpp: gap-free, scallops < 1% of r).
//
// Events (apply): touch contacts are not the brush's (fingers navigate) and are refused
// (false). For pen/mouse:
//   down   starts a stroke (one stamp); e.eraser makes it an erase stroke, which carves
//          the live region (last stamp wins) and is ignored while the region is empty;
//   move   extends the stroke of that contact id; a move of an unknown id (hover, or a
//          contact whose stroke was ended by a commit) is ignored;
//   up     ends the stroke (the up position is painted too when finite);
//   cancel drops every stamp of that contact's stroke (the rest of the region stays).
// A second down of an id that is still down ends the old stroke first.
//
// Commit: when no contact is down and the last one was lifted (or cancelled) at least
// kCommitDelay seconds of simulation time ago, step(now) commits; commit_now() (the
// shape.commit action, a tool change) commits at once, ending any stroke in progress. A
// region with no paint left (never painted, or erased so that it rasterises to nothing
// with region_raster's default settings, i.e. what region_to_skeleton would see as
// empty) commits nothing. Committed regions queue up for take_committed(), oldest first.
//
// Bad input: a non-finite position on down is refused (no stroke starts), on move/up the
// sample is skipped; a non-finite pressure takes the stroke's last valid pressure (1 if
// none), so a glitching pen still paints at a sensible size; a non-finite event time is
// replaced by the latest finite time seen. The live region is capped at kMaxLiveStamps
// stamps: past that, further paint is refused (logged once per region) - a scribble that
// long is still skeletonised by the raster's own bounds.
#include <cstddef>
#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <span>
#include <vector>

#include <glm/vec2.hpp>

#include "input/pointer_event.hpp"
#include "sketch/brush_region.hpp"

namespace bs {

struct CommittedRegion {
  BrushRegion region;  // stamps in view units (u = x * aspect, v = y)
  float aspect = 1.0f;  // view width / height when it was painted
};

class RegionBrush {
public:
  static constexpr double kCommitDelay = 0.6;        // seconds, simulation clock
  static constexpr float kDefaultBaseRadius = 0.03f;  // view heights at full pressure
  static constexpr float kMinPressureScale = 0.25f;
  static constexpr std::size_t kMaxLiveStamps = 200000;

  explicit RegionBrush(float aspect = 1.6f);

  // Returns true when the event was the brush's (pen or mouse), even if it was ignored
  // as invalid; false for touch.
  bool apply(const PointerEvent& e);
  // Commits when the delay has passed (see above). Returns true if it committed.
  bool step(double now);
  // Commits the live region now (ending strokes in progress). False if nothing committed.
  bool commit_now();
  // Drops the live region and any stroke in progress without committing.
  void discard();

  std::optional<CommittedRegion> take_committed();
  bool has_committed() const { return !m_committed.empty(); }

  // The live region for the preview: view units, see above.
  const BrushRegion& live_region() const { return m_region; }
  bool has_live_region() const { return !m_region.empty(); }
  bool painting() const { return !m_active.empty(); }
  // Simulation time at which step() will commit, when a commit is pending.
  std::optional<double> commit_deadline() const;

  // A new aspect (window resize) shifts the live stamps so that they stay over the same
  // scene points: the view's vertical field of view is fixed, so u - aspect / 2 is what
  // is invariant. Non-finite or <= 0 is refused (false).
  bool set_aspect(float aspect);
  float aspect() const { return m_aspect; }
  // Non-finite or <= 0 is refused (false).
  bool set_base_radius(float radius_view_heights);
  float base_radius() const { return m_base_radius; }

  static float pressure_scale(float pressure);

private:
  struct Active {
    std::uint32_t tag = 0;  // which stroke its stamps belong to
    bool erase = false;
    bool has_last = false;
    glm::vec2 last{0.0f};   // view units
    float last_scale = 1.0f;  // pressure_scale of the last sample
  };
  struct TaggedStamp {
    std::uint32_t tag;
    BrushStamp stamp;
  };

  double event_time(double t);
  glm::vec2 to_view(glm::vec2 normalised) const;
  void paint_to(Active& a, glm::vec2 p, float scale);
  void push(std::uint32_t tag, const BrushStamp& s);
  void end_stroke(std::int32_t id, double t);
  void rebuild_region();
  bool has_visible_paint() const;

  float m_aspect;
  float m_base_radius = kDefaultBaseRadius;
  std::map<std::int32_t, Active> m_active;  // contact id -> stroke in progress
  std::vector<TaggedStamp> m_stamps;        // live region, in painting order
  BrushRegion m_region;                     // the same stamps, for rendering and output
  std::uint32_t m_next_tag = 1;
  std::optional<double> m_released_at;      // last lift/cancel with stamps pending
  double m_last_time = 0.0;
  bool m_cap_logged = false;
  std::deque<CommittedRegion> m_committed;
};

}  // namespace bs
