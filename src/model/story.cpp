#include "model/story.hpp"

#include <algorithm>

namespace bs {

const ElementState* StoryState::find(const ElementRef& e) const {
  const auto it = std::lower_bound(elements.begin(), elements.end(), e,
                                   [](const auto& x, const ElementRef& r) { return x.first < r; });
  return it != elements.end() && it->first == e ? &it->second : nullptr;
}

}  // namespace bs
