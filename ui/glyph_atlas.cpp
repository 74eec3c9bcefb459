#include "ui/glyph_atlas.hpp"

#include <algorithm>
#include <atomic>
#include <cstring>

namespace bs::ui {
namespace {

constexpr int kGutter = 1;

std::uint64_t next_atlas_revision() {
  static std::atomic<std::uint64_t> counter{0};
  return ++counter;
}

}  // namespace

GlyphAtlas::GlyphAtlas(int initial_size, int max_size)
    : m_max_size(std::max(max_size, 16)),
      m_size(std::clamp(initial_size, 16, m_max_size)),
      m_pixels(std::size_t(m_size.x) * std::size_t(m_size.y), 0),
      m_revision(next_atlas_revision()) {}

const AtlasGlyph* GlyphAtlas::find(GlyphKey key) const {
  auto it = m_glyphs.find(key);
  return it == m_glyphs.end() ? nullptr : &it->second;
}

bool GlyphAtlas::place(glm::ivec2 padded, glm::ivec2& at) {
  Shelf* best = nullptr;
  for (Shelf& s : m_shelves)
    if (s.height >= padded.y && s.height * 3 <= padded.y * 4 + 3 && s.x + padded.x <= m_size.x &&
        (!best || s.height < best->height))
      best = &s;
  if (!best) {
    const int y = m_shelves.empty() ? 0 : m_shelves.back().y + m_shelves.back().height;
    if (y + padded.y > m_size.y || padded.x > m_size.x) return false;
    m_shelves.push_back({y, padded.y, 0});
    best = &m_shelves.back();
  }
  at = {best->x, best->y};
  best->x += padded.x;
  return true;
}

bool GlyphAtlas::grow() {
  glm::ivec2 next = m_size;
  if (m_size.x <= m_size.y && m_size.x < m_max_size) next.x = std::min(m_size.x * 2, m_max_size);
  else if (m_size.y < m_max_size) next.y = std::min(m_size.y * 2, m_max_size);
  else if (m_size.x < m_max_size) next.x = std::min(m_size.x * 2, m_max_size);
  else return false;
  std::vector<std::uint8_t> pixels(std::size_t(next.x) * std::size_t(next.y), 0);
  for (int y = 0; y < m_size.y; ++y)
    std::memcpy(&pixels[std::size_t(y) * std::size_t(next.x)], &m_pixels[std::size_t(y) * std::size_t(m_size.x)],
                std::size_t(m_size.x));
  m_pixels = std::move(pixels);
  m_size = next;
  return true;
}

const AtlasGlyph* GlyphAtlas::insert(GlyphKey key, glm::ivec2 size, glm::ivec2 bearing, const std::uint8_t* rows,
                                     int pitch) {
  if (auto it = m_glyphs.find(key); it != m_glyphs.end()) return &it->second;
  AtlasGlyph g;
  g.bearing = bearing;
  const bool blank = size.x <= 0 || size.y <= 0 || !rows;
  if (blank) return &m_glyphs.emplace(key, g).first->second;  // takes no room, changes no pixel
  // Each glyph takes a cell one gutter wider and taller than its bitmap and sits in the
  // cell's bottom-right corner: the cell's first column and row stay zero, so there is a
  // zero texel between any two glyphs and between a glyph and the atlas's top or left edge.
  const glm::ivec2 padded = size + glm::ivec2(kGutter);
  glm::ivec2 at{0};
  while (!place(padded, at))
    if (!grow()) return nullptr;
  g.texel_min = at + glm::ivec2(kGutter);
  g.size = size;
  for (int y = 0; y < size.y; ++y)
    std::memcpy(&m_pixels[std::size_t(g.texel_min.y + y) * std::size_t(m_size.x) + std::size_t(g.texel_min.x)],
                rows + std::ptrdiff_t(y) * pitch, std::size_t(size.x));
  m_revision = next_atlas_revision();
  return &m_glyphs.emplace(key, g).first->second;
}

}  // namespace bs::ui
