#include "anim/trajectory.hpp"

#include <algorithm>
#include <cmath>

namespace bs::anim {

glm::vec3 trajectory_displacement(const Trajectory& tr, double seconds) {
  const auto& s = tr.samples;
  if (s.empty() || !(seconds > 0.0)) return glm::vec3(0.0f);
  // The first sample whose time is past `seconds`; its predecessor starts the segment.
  const auto it = std::upper_bound(s.begin(), s.end(), seconds,
                                   [](double t, const TrajectorySample& x) { return t < x.t; });
  if (it == s.end()) return s.back().d;
  if (it == s.begin()) return glm::vec3(0.0f);
  const TrajectorySample& a = *(it - 1);
  const TrajectorySample& b = *it;
  const double span = b.t - a.t;
  if (!(span > 0.0) || !std::isfinite(span)) return a.d;
  const float f = float((seconds - a.t) / span);
  return a.d + (b.d - a.d) * f;
}

}  // namespace bs::anim
