#pragma once
// What a tool may use of the editor: the document (read, and changed only through
// change()), the camera, the shared region brush, the current shape category, and the
// derived geometry it needs to pick things (fields to ray cast). The editor implements it;
// a tool never sees the editor itself.
#include <functional>
#include <string>
#include <vector>

#include "anim/simulation.hpp"
#include "model/camera.hpp"
#include "model/document.hpp"
#include "model/shape.hpp"
#include "model/story.hpp"
#include "story/timeline.hpp"

namespace bs {

class GeometryService;
class RegionBrush;
struct FillGeometry;
struct TriMesh;

// How a change joins the undo history.
enum class UndoStep : unsigned char {
  new_step,   // the change is one undo step of its own
  join_last,  // the change joins the previous step (an eraser contact removing strokes one by one)
};

class EditContext {
public:
  virtual const Document& document() const = 0;
  // Applies `edit` to the document as one command: the document before it becomes an undo
  // step (see UndoStep), the revisions of what changed are stamped (model/document.hpp)
  // and derived data is synced (fields at once, meshes and fills in the background).
  // Returns false, recording nothing, when the edit changed nothing.
  virtual bool change(const std::function<void(Document&)>& edit, UndoStep undo = UndoStep::new_step) = 0;

  virtual const Camera& camera() const = 0;
  virtual Camera& edit_camera() = 0;
  // The region brush that the region tools share (edit/region_brush.hpp); what it commits is
  // placed by the editor as a shape of category().
  virtual const RegionBrush& region() const = 0;
  virtual RegionBrush& edit_region() = 0;
  virtual ShapeCategory category() const = 0;
  // Fields (for ray casting and containment) and meshes of the document's shapes.
  virtual const GeometryService& geometry() const = 0;
  // The current mesh of a shape, painted or imported (null while none exists yet).
  virtual const TriMesh* shape_mesh(std::uint32_t id) const = 0;
  // Clones of the container fillings, per filling (derived; clones are story elements).
  virtual const std::vector<FillGeometry>& fill_geometry() const = 0;

  // The story: the timeline, the elements as the simulation sees them, and every element's
  // state at the playhead.
  virtual const Timeline& timeline() const = 0;
  virtual const std::vector<anim::SimElement>& story_elements() const = 0;
  virtual const StoryState& story_state() const = 0;

  // A short message for the person at the table (why a stroke was refused, what a tap
  // did), shown for a few seconds.
  virtual void hint(std::string text) = 0;

protected:
  ~EditContext() = default;
};

}  // namespace bs
