#pragma once
// The glyph atlas of the text module (ui/text.hpp): one R8 coverage bitmap holding every
// glyph bitmap laid out so far, keyed by (glyph id, pixel size), packed on shelves.
//
// Packing: a glyph goes on the lowest-waste shelf that is tall enough (at most a third
// taller than the glyph plus its gutter) and has room left; otherwise a new shelf opens
// under the last one. When neither fits, the bitmap doubles - its width when it is not
// wider than tall, else its height - and the old pixels keep their place, so every
// texel rect handed out stays valid for the atlas's whole life (that is why draw lists
// carry texel coordinates, not normalised ones). A 1-texel gutter of zeros around every
// glyph keeps bilinear sampling from bleeding between neighbours.
//
// Nothing is ever evicted: at its maximum size a full atlas refuses new glyphs (insert
// returns null and they are not drawn). The UI's texts are a handful of sizes of a few
// hundred glyphs; a 4096 x 4096 atlas holds some 15 000 glyphs at 30 px, far beyond it.
//
// revision() changes exactly when the pixels do: when a glyph with a non-empty bitmap is
// added (a growth happens only then). Revisions are unique across every atlas of the
// process, so a renderer that caches by revision never confuses two atlases.
#include <cstdint>
#include <unordered_map>
#include <vector>

#include <glm/vec2.hpp>

namespace bs::ui {

struct GlyphKey {
  std::uint32_t glyph = 0;     // the font's glyph id
  std::uint32_t pixel_size = 0;  // em size, px
  bool operator==(const GlyphKey&) const = default;
};

struct AtlasGlyph {
  glm::ivec2 texel_min{0};  // top-left texel of the bitmap in the atlas
  glm::ivec2 size{0};       // bitmap size, px (zero for blank glyphs such as a space)
  // From the pen position on the baseline to the bitmap's top-left, px, y down.
  glm::ivec2 bearing{0};
};

class GlyphAtlas {
public:
  explicit GlyphAtlas(int initial_size = 256, int max_size = 4096);

  const AtlasGlyph* find(GlyphKey key) const;
  // Packs a coverage bitmap (`size` px; row y at rows + y * pitch; null rows or an empty
  // size for a blank glyph) under `key` and returns its entry; an existing key returns the stored
  // entry unchanged. Null when the atlas is full at its maximum size.
  const AtlasGlyph* insert(GlyphKey key, glm::ivec2 size, glm::ivec2 bearing, const std::uint8_t* rows, int pitch);

  const std::vector<std::uint8_t>& pixels() const { return m_pixels; }
  glm::ivec2 size() const { return m_size; }
  std::uint64_t revision() const { return m_revision; }
  std::size_t glyph_count() const { return m_glyphs.size(); }

private:
  struct KeyHash {
    std::size_t operator()(GlyphKey k) const { return std::hash<std::uint64_t>()((std::uint64_t(k.pixel_size) << 32) | k.glyph); }
  };
  struct Shelf {
    int y = 0, height = 0, x = 0;  // x: first free texel
  };
  bool place(glm::ivec2 padded, glm::ivec2& at);
  bool grow();

  int m_max_size;
  glm::ivec2 m_size{0};
  std::vector<std::uint8_t> m_pixels;
  std::vector<Shelf> m_shelves;
  std::unordered_map<GlyphKey, AtlasGlyph, KeyHash> m_glyphs;
  std::uint64_t m_revision = 0;
};

}  // namespace bs::ui
