#pragma once
// The container's skeleton as the container synthesis (container_distribution.hpp) reads
// it: flat skeleton graphs, each segment with the container's radius along it (linear
// between its ends). A SCALIS container's field is a function of the distance to its
// skeleton relative to the radius there, and its surface lies at the radius; the caller
// (derive/container_cross_section.hpp) gives the skeleton of the container's cross-section
// in each plane it is filled in, and each segment says which plane's (`run`). The segments
// of the synthesis plane are its "own".
//
// Relative depth. Over the own segments (x and y of their ends; z is the depth axis), a
// point p of the plane has
//   level(p) = max_k (1 - h_k(p) / r_k(p)),
// h_k the in-plane distance from p to segment k, r_k the radius at its nearest point: 1 on
// the skeleton, 0 on the wall, negative outside, and the same in a thin and a thick
// branch. The level set {level = c} is the container's outline drawn with every radius
// scaled by (1 - c): the union of the capsules of radius (1 - c) r_k. Its gradient is that
// of the maximising segment, -n / r + h / r^2 grad r (n the unit direction from the
// nearest skeleton point, grad r the radius' slope along the segment where the nearest
// point is interior); it is undefined on the skeleton itself (h = 0), which the synthesis
// walks as a graph instead.
//
// Home of a 3D point (among the segments of one plane, or of all): the segment with the
// smallest 3D |p - s| / r, p's distance h to it measured in that segment's own plane (the
// component of p - s along the plane's normal removed), that component as p's depth about
// the plane, and the side of the segment p is on: where an exemplar element sits,
// whatever plane its branch is in.
//
// Graph. Own segments meeting at a vertex share its id (SkeletonSegment::va / vb); a
// segment of length ~0 (a round blob's point) is a vertex of its own.
//
// Invalid segments (non-finite ends or radius <= 0, or a normal that cannot be
// normalised) are dropped when the skeleton is built.
#include <algorithm>
#include <optional>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace bs::synth {

struct SkeletonSegment {
  glm::vec3 a{0.0f}, b{0.0f};  // ends, in the synthesis frame
  float ra = 1.0f, rb = 1.0f;  // the container's radius at a and b
  glm::vec3 normal{0, 0, 1};   // the normal of its graph's plane
  int va = -1, vb = -1;        // vertex ids, shared with the segments meeting there
  int run = 0;                 // the plane whose section it belongs to
};

class ContainerSkeleton {
public:
  struct Segment {
    glm::vec3 a{0.0f}, u{1, 0, 0};  // 3D start and unit direction (u arbitrary when len3 = 0)
    float len3 = 0.0f;
    glm::vec2 a2{0.0f}, u2{1, 0};    // in-plane start and unit direction
    float len2 = 0.0f;
    float ra = 1.0f, rb = 1.0f;
    glm::vec3 normal{0, 0, 1};
    int va = -1, vb = -1;
    int run = 0;
    bool own = true;
    float radius_at2(float t) const { return len2 > 0.0f ? ra + (rb - ra) * (t / len2) : std::max(ra, rb); }
    glm::vec2 point2(float t) const { return a2 + t * u2; }
  };
  struct PlaneFoot {
    int segment = -1;
    float t = 0.0f;           // in-plane arc from the segment's start
    glm::vec2 foot{0.0f};     // nearest skeleton point
    float h = 0.0f;           // distance to it
    float radius = 0.0f;      // container radius there
    float level = 0.0f;       // 1 - h / radius
    glm::vec2 gradient{0.0f}; // of the level (zero when h = 0)
  };
  struct Home {
    int segment = -1;
    glm::vec3 foot{0.0f};
    float h = 0.0f;           // in the segment's plane
    float radius = 0.0f;
    float depth = 0.0f;       // along the segment's plane normal
    int side = 1;             // +1 / -1: which side of the segment, in its plane
    glm::vec3 direction{1, 0, 0};
    bool own = false;
  };

  ContainerSkeleton() = default;
  // `run`: the synthesis plane (its segments are own).
  ContainerSkeleton(const std::vector<SkeletonSegment>& segments, int run);

  bool empty() const { return m_segments.empty(); }
  bool has_own() const { return !m_own.empty(); }
  const std::vector<Segment>& segments() const { return m_segments; }
  const std::vector<int>& own() const { return m_own; }  // indices of own segments
  // Own segments at vertex id v (empty for an unknown id).
  const std::vector<int>& incident(int v) const;

  // The own segment whose capsule p lies deepest in (largest level); nullopt without own
  // segments or for a non-finite p.
  std::optional<PlaneFoot> nearest(glm::vec2 p) const;
  float level(glm::vec2 p) const;
  // Among the segments of plane `run` when it has any (any plane's for run < 0).
  std::optional<Home> home(glm::vec3 p, int run = -1) const;

private:
  std::vector<Segment> m_segments;
  std::vector<int> m_own;
  std::vector<std::vector<int>> m_incident;  // by compacted vertex id
  std::vector<int> m_vertex_ids;             // sorted original ids, index = compacted id
};

}  // namespace bs::synth
