#pragma once
// What a tool may use of the editor: the document (read, and changed only through
// change()), the camera, the shared region brush, the current shape category, and the
// derived geometry it needs to pick things (fields to ray cast). The editor implements it;
// a tool never sees the editor itself.
#include <functional>

#include "model/camera.hpp"
#include "model/document.hpp"
#include "model/shape.hpp"

namespace bs {

class GeometryService;
class RegionBrush;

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

protected:
  ~EditContext() = default;
};

}  // namespace bs
