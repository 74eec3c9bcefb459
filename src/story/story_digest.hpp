#pragma once
// A 64-bit digest of a story state: its step and, for every element in order, its
// reference and every bit of its state (FNV-1a over the values' bytes). Two states have
// the same digest when they are equal to the bit (a different digest proves they
// differ), so the determinism checks compare digests of long stories instead of whole
// states: the same trace must give the same digests on any number of worker threads.
#include <cstdint>

#include "model/story.hpp"

namespace bs {

std::uint64_t story_digest(const StoryState& state);

}  // namespace bs
