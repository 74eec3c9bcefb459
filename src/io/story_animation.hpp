#pragma once
// The story as node animation, for the glTF export (io/scene_export.hpp): every story
// element's state sampled at every simulation step of the story, through a StoryPlayer
// (story/story_player.hpp) - the simulation that plays on screen, not a second one - and
// reduced to keys.
//
// Length: from story time 0 to the end of the last trajectory or event, plus
// kStoryTailSeconds, rounded up to whole kStoryRoundSeconds (the span the timeline bar
// shows for that story), and at most kMaxStorySeconds: 120 s is 7201 samples an element
// before reduction, so a story with a far event or a long arrow cannot blow the file up.
// Random motion never ends; it is exported over that same length.
//
// An element's track, per step k (time k * kSimStep seconds), is the TRS of a node that
// carries the element's mesh as a child placed at -rest_centre (for a clone: at
// -rest_centre, then the clone's placement):
//   translation  rest_centre + offset (scene units)
//   rotation     the state's rotation (about the rest centre), each key's sign chosen on
//                the previous key's side so that every interpolation takes the short way
//   scale        the state's scale, or 0 at a step where the element is hidden (glTF has
//                no visibility; a viewer shrinks it to nothing over the step before)
// which is exactly element_motion(state, rest_centre) (edit/story_scene.hpp), composed the
// same way: T(rest + offset) R S T(-rest). Opacity is not exported (a glTF material's
// alpha cannot be animated without an extension).
//
// Keys: each of the three is reduced on its own (io/key_reduction.hpp), to within a third
// of the tolerance each: translation by distance, rotation by angle x the element's
// bounding radius x its largest scale, scale by change x the radius. A point of the
// element's surface is then within `tolerance` of where the story puts it at EVERY step.
// The tolerance is kKeyTolerance x the scene's size (the diagonal of the box around every
// element's bounding sphere). A part that never changes gets no keys (the node's static
// TRS, the step-0 state, holds it).
#include <cstdint>
#include <span>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "anim/simulation.hpp"
#include "model/story.hpp"

namespace bs {

inline constexpr double kMaxStorySeconds = 120.0;
inline constexpr double kStoryTailSeconds = 2.0;
inline constexpr double kStoryRoundSeconds = 10.0;
inline constexpr double kKeyTolerance = 1e-4;  // of the scene's size

struct ElementTrack {
  ElementRef ref;
  glm::vec3 rest_centre{0.0f};
  // At step 0: the node's static TRS.
  glm::vec3 translation{0.0f};
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
  float scale = 1.0f;
  // Reduced keys (times in seconds); empty where that part never changes.
  std::vector<float> translation_times;
  std::vector<glm::vec3> translations;
  std::vector<float> rotation_times;
  std::vector<glm::quat> rotations;
  std::vector<float> scale_times;
  std::vector<float> scales;
  bool animated() const { return !translation_times.empty() || !rotation_times.empty() || !scale_times.empty(); }
};

struct StoryAnimation {
  std::int64_t steps = 0;  // sampled at steps 0 .. steps
  double tolerance = 0.0;  // scene units
  // The elements that are not at rest at every step (moving, or held elsewhere by an
  // event), by ref.
  std::vector<ElementTrack> elements;
};

// The last step of the exported story (see the length rule above).
std::int64_t story_export_steps(std::span<const anim::SimElement> elements, std::span<const StoryEvent> events);

// `elements` as the editor's StoryPlayer has them (story_elements(), sorted by ref),
// `events` the document's.
StoryAnimation sample_story_animation(std::span<const anim::SimElement> elements,
                                      const std::vector<StoryEvent>& events);

}  // namespace bs
