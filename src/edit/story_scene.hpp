#pragma once
// The story's elements as the simulation sees them (anim/simulation.hpp), made from the
// document and its derived geometry: every shape (painted: centre and radius from its
// paint stamps, which bound its surface; imported: its mesh's bounds) and every clone of
// every filling (its source's sphere carried by the clone's placement), with the motions
// that apply to each (a shape's random motion applies to its clones too), its
// trajectories (start steps resolved: after an event when attached to one), and the field
// it is kept inside (a clone: its filling's container; a shape: the innermost other shape
// whose field holds its centre).
//
// story_key digests every input of that (ids and revisions of shapes, fills and their
// clones, motions, trajectories, events, mesh revisions of imported shapes), so the
// player's snapshots are dropped exactly when the story could come out differently.
#include <cstdint>
#include <vector>

#include "anim/simulation.hpp"
#include "model/document.hpp"

namespace bs {

class GeometryService;
class ImportedMeshes;
struct FillGeometry;

struct StoryInputs {
  const Document* doc = nullptr;
  const GeometryService* geometry = nullptr;
  const std::vector<FillGeometry>* fills = nullptr;
  const ImportedMeshes* imported = nullptr;
};

std::vector<anim::SimElement> story_elements(const StoryInputs& in);
std::uint64_t story_key(const StoryInputs& in);

// The rigid motion an element's state puts on it: world to world, about `rest_centre`.
glm::mat4 element_motion(const ElementState& s, const glm::vec3& rest_centre);

}  // namespace bs
