#include "io/story_animation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "core/sim_clock.hpp"
#include "io/key_reduction.hpp"
#include "story/story_player.hpp"

namespace bs {

namespace {

// Elements sampled together by one player: the player steps them all at once, and the
// batch bounds what is held before reduction (kBatch x 7201 samples at the cap).
constexpr std::size_t kBatch = 64;

double key_time(std::int64_t step) { return double(step) * kSimStep; }

// glTF's LINEAR rotation: spherical interpolation along the shorter arc.
glm::dquat slerp(glm::dquat a, glm::dquat b, double u) {
  double d = glm::dot(a, b);
  if (d < 0.0) b = -b, d = -d;
  if (d > 1.0 - 1e-12) return glm::normalize(a * (1.0 - u) + b * u);
  const double theta = std::acos(d);
  const double s = std::sin(theta);
  return a * (std::sin((1.0 - u) * theta) / s) + b * (std::sin(u * theta) / s);
}

// The angle between two rotations, accurate for small ones (acos of the dot is not).
double angle_between(glm::dquat p, glm::dquat q) {
  if (glm::dot(p, q) < 0.0) q = -q;
  const glm::dquat d = p - q;
  const double chord = std::sqrt(d.w * d.w + d.x * d.x + d.y * d.y + d.z * d.z);  // 2 sin(angle / 4)
  return 4.0 * std::asin(std::min(1.0, 0.5 * chord));
}

struct Samples {
  std::vector<glm::vec3> translation;
  std::vector<glm::quat> rotation;
  std::vector<float> scale;
};

template <class T>
bool constant(const std::vector<T>& v) {
  return std::all_of(v.begin(), v.end(), [&](const T& x) { return x == v.front(); });
}

bool is_identity(const glm::quat& q) {
  return q.x == 0.0f && q.y == 0.0f && q.z == 0.0f && (q.w == 1.0f || q.w == -1.0f);
}

// Interpolation weight of sample k between keys a and b, from the times a viewer sees.
double weight(const std::vector<float>& times, std::size_t a, std::size_t b, std::size_t k) {
  return (double(times[k]) - double(times[a])) / (double(times[b]) - double(times[a]));
}

ElementTrack reduce(const anim::SimElement& e, const Samples& s, const std::vector<float>& times, double tolerance) {
  ElementTrack t;
  t.ref = e.ref;
  t.rest_centre = e.rest_centre;
  t.translation = s.translation.front();
  t.rotation = s.rotation.front();
  t.scale = s.scale.front();
  const double share = tolerance / 3.0;
  const double radius = std::isfinite(e.radius) ? std::max(0.0, double(e.radius)) : 0.0;
  const double max_scale = double(*std::max_element(s.scale.begin(), s.scale.end()));
  const std::size_t n = times.size();

  if (!constant(s.translation)) {
    auto miss = [&](std::size_t a, std::size_t b, std::size_t k) {
      const double u = weight(times, a, b, k);
      // a + (b - a) u, not a (1 - u) + b u: exact where a and b are equal.
      const glm::dvec3 ta(s.translation[a]), tb(s.translation[b]);
      return glm::length(ta + (tb - ta) * u - glm::dvec3(s.translation[k]));
    };
    for (std::size_t k : reduce_keys(n, miss, share)) {
      t.translation_times.push_back(times[k]);
      t.translations.push_back(s.translation[k]);
    }
  }
  if (!constant(s.rotation)) {
    // A turn of `angle` moves a surface point by at most angle x radius x scale.
    const double lever = radius * max_scale;
    auto miss = [&](std::size_t a, std::size_t b, std::size_t k) {
      const glm::dquat q = slerp(glm::dquat(s.rotation[a]), glm::dquat(s.rotation[b]), weight(times, a, b, k));
      return angle_between(q, glm::dquat(s.rotation[k])) * lever;
    };
    for (std::size_t k : reduce_keys(n, miss, share)) {
      t.rotation_times.push_back(times[k]);
      t.rotations.push_back(s.rotation[k]);
    }
  }
  if (!constant(s.scale)) {
    auto miss = [&](std::size_t a, std::size_t b, std::size_t k) {
      const double u = weight(times, a, b, k);
      const double sa = s.scale[a], sb = s.scale[b];
      return std::fabs(sa + (sb - sa) * u - double(s.scale[k])) * radius;
    };
    for (std::size_t k : reduce_keys(n, miss, share)) {
      t.scale_times.push_back(times[k]);
      t.scales.push_back(s.scale[k]);
    }
  }
  return t;
}

bool at_rest(const ElementTrack& t) {
  return !t.animated() && t.translation == t.rest_centre && is_identity(t.rotation) && t.scale == 1.0f;
}

double scene_size(std::span<const anim::SimElement> elements) {
  glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
  for (const anim::SimElement& e : elements) {
    const glm::dvec3 c(e.rest_centre);
    const double r = std::isfinite(e.radius) ? std::max(0.0, double(e.radius)) : 0.0;
    if (!std::isfinite(c.x) || !std::isfinite(c.y) || !std::isfinite(c.z)) continue;
    lo = glm::min(lo, c - r);
    hi = glm::max(hi, c + r);
  }
  return lo.x <= hi.x ? glm::length(hi - lo) : 0.0;
}

}  // namespace

std::int64_t story_export_steps(std::span<const anim::SimElement> elements, std::span<const StoryEvent> events) {
  double end = 0.0;  // seconds
  for (const anim::SimElement& e : elements)
    for (const anim::SimElement::Motion& m : e.trajectories) {
      const double d = m.trajectory ? m.trajectory->duration() : 0.0;
      const double last = key_time(m.start) + (std::isfinite(d) ? d : 0.0);
      if (std::isfinite(last)) end = std::max(end, last);
    }
  for (const StoryEvent& ev : events) end = std::max(end, key_time(ev.step));
  // Past the cap already: no need to round (and no overflow for a far event).
  end = std::min(end, kMaxStorySeconds);
  const double seconds = std::min(kMaxStorySeconds, kStoryRoundSeconds * std::ceil((end + kStoryTailSeconds) / kStoryRoundSeconds));
  return std::llround(seconds * kSimHz);
}

StoryAnimation sample_story_animation(std::span<const anim::SimElement> elements,
                                      const std::vector<StoryEvent>& events) {
  StoryAnimation out;
  if (elements.empty()) return out;
  out.steps = story_export_steps(elements, events);
  out.tolerance = kKeyTolerance * scene_size(elements);
  std::vector<float> times(std::size_t(out.steps) + 1);
  for (std::size_t k = 0; k < times.size(); ++k) times[k] = float(key_time(std::int64_t(k)));

  // Elements move independently (anim/simulation.hpp), so a player over a batch gives each
  // the same bits as the editor's player over all of them.
  for (std::size_t first = 0; first < elements.size(); first += kBatch) {
    const std::size_t count = std::min(kBatch, elements.size() - first);
    StoryPlayer player(kSimStep);
    player.set_scene({elements.begin() + std::ptrdiff_t(first), elements.begin() + std::ptrdiff_t(first + count)},
                     events, 0);
    std::vector<Samples> samples(count);
    for (Samples& s : samples) {
      s.translation.reserve(times.size());
      s.rotation.reserve(times.size());
      s.scale.reserve(times.size());
    }
    for (std::int64_t k = 0; k <= out.steps; ++k) {
      const StoryState& state = player.state_at(k);
      for (std::size_t i = 0; i < count; ++i) {
        const ElementState& st = state.elements[i].second;
        Samples& s = samples[i];
        s.translation.push_back(elements[first + i].rest_centre + st.offset);
        glm::quat q = st.rotation;
        if (!s.rotation.empty() && glm::dot(q, s.rotation.back()) < 0.0f) q = -q;
        s.rotation.push_back(q);
        s.scale.push_back(st.visible ? st.scale : 0.0f);
      }
    }
    for (std::size_t i = 0; i < count; ++i) {
      ElementTrack t = reduce(elements[first + i], samples[i], times, out.tolerance);
      if (!at_rest(t)) out.elements.push_back(std::move(t));
    }
  }
  std::sort(out.elements.begin(), out.elements.end(),
            [](const ElementTrack& a, const ElementTrack& b) { return a.ref < b.ref; });
  return out;
}

}  // namespace bs
