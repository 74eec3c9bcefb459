#pragma once
// The CPU side of the finished-ink cache: all finished strokes tessellated into one
// InkMesh, kept in stroke order, with a per-stroke key (index, sample count and a hash
// of samples, colour and width). sync() re-tessellates only from the first stroke whose
// key changed (strokes are normally appended, so that is the new one; an undo or a
// replaced stroke re-does the tail), and says which tail of the arrays must be uploaded.
// A different view size re-does everything (ink is tessellated in pixels).
// GL-free, so the renderer's upload logic is plain code.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include <glm/vec2.hpp>

#include "sketch/stroke.hpp"
#include "sketch/stroke_path.hpp"
#include "sketch/stroke_ribbon.hpp"

namespace bs {

// Tessellates one stroke for the view (process_stroke + append_ribbon, colour encoded
// for the framebuffer).
void tessellate_stroke(const Stroke& stroke, glm::vec2 view_px, const StrokePathSettings& path_settings,
                       const RibbonSettings& ribbon, InkMesh& out);

class InkBatch {
public:
  struct Dirty {
    std::size_t vertex_from = 0;  // upload vertices [vertex_from, size)
    std::size_t index_from = 0;   // upload indices [index_from, size)
  };

  // nullopt: nothing changed since the last sync.
  std::optional<Dirty> sync(std::span<const Stroke> strokes, glm::vec2 view_px);

  const InkMesh& mesh() const { return m_mesh; }
  std::size_t strokes_tessellated_last_sync() const { return m_last_tessellated; }

  StrokePathSettings path_settings;
  RibbonSettings ribbon_settings;

private:
  struct Entry {
    std::size_t samples = 0;
    std::uint64_t hash = 0;
    std::size_t vertex_first = 0, index_first = 0;
  };
  std::vector<Entry> m_entries;
  InkMesh m_mesh;
  glm::vec2 m_view{0.0f};
  std::size_t m_last_tessellated = 0;
};

std::uint64_t stroke_hash(const Stroke& s);

}  // namespace bs
