#include "story/story_digest.hpp"

#include <cstring>

namespace bs {

namespace {

struct Fnv1a {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  template <class T>
  void add(const T& v) {
    unsigned char bytes[sizeof(T)];
    std::memcpy(bytes, &v, sizeof(T));
    for (unsigned char b : bytes) {
      h ^= b;
      h *= 0x100000001b3ULL;
    }
  }
  void add_vec3(const glm::vec3& v) {
    add(v.x);
    add(v.y);
    add(v.z);
  }
};

}  // namespace

std::uint64_t story_digest(const StoryState& state) {
  Fnv1a f;
  f.add(state.step);
  f.add(std::uint64_t(state.elements.size()));
  for (const auto& [ref, s] : state.elements) {
    f.add(ref.shape);
    f.add(ref.fill);
    f.add(ref.clone);
    f.add_vec3(s.offset);
    f.add(s.rotation.w);
    f.add(s.rotation.x);
    f.add(s.rotation.y);
    f.add(s.rotation.z);
    f.add(s.scale);
    f.add(s.opacity);
    f.add(std::uint8_t(s.visible));
    f.add_vec3(s.wander);
    f.add_vec3(s.velocity);
  }
  return f.h;
}

}  // namespace bs
