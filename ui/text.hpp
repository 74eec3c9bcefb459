#pragma once
// Text for the UI: shaping, line breaking, alignment and glyph quads, GL-free.
//
//   TextEngine engine;                          // finds the font (ui/font_lookup.hpp)
//   TextStyle st{.font_px = engine.font_px_for_cap_height(4.0f * px_per_mm),
//                .max_width_px = 600, .max_line_chars = 55, .align = TextAlign::centre};
//   auto layout = engine.layout("Start the arrow on a cell", st);
//   // layout->quads: px rects relative to the block's top-left + atlas texel rects;
//   // engine.atlas(): the R8 bitmap they sample (ui/glyph_atlas.hpp).
//
// Pipeline (one paragraph at a time; '\n', "\r\n", '\r', U+2028 and U+2029 end one):
//  1. UTF-8 -> code points (ui/utf8.hpp: ill-formed bytes become U+FFFD, never an error).
//     C0 / C1 controls other than tab become U+FFFD too (visible, not silently dropped);
//     a tab is a space.
//  2. HarfBuzz shapes the paragraph with the FreeType face at font_px (kerning,
//     ligatures, marks, complex scripts; direction and script guessed from the text).
//     Clusters are HarfBuzz's default (graphemes): a "character" below is one cluster,
//     so "é" counts one whether it came precomposed or as e + U+0301.
//  3. Greedy line breaking at word boundaries: a break may follow a run of white space
//     (Unicode Zs except the no-break spaces U+00A0, U+2007, U+202F). A line holds as
//     many words as fit both max_width_px (its advance width, trailing spaces excluded)
//     and max_line_chars. A word that does not fit an empty line alone is split between
//     clusters (the only break inside a word); a word that fits on a line is never split.
//  4. With max_lines, the lines past it are dropped and the last one kept ends in an
//     ellipsis (U+2026), clusters taken off its end until the ellipsis fits both limits.
//  5. Lines are stacked at the face's line height; each is aligned inside the block, whose
//     width is the widest line (so the caller places the block, and `align` places the
//     lines in it). Pen positions are rounded to whole pixels per glyph and glyph bitmaps
//     are hinted (FreeType's light, vertical-only hinting) for crisp small text.
//  6. Each glyph with ink gets a quad: its bitmap from the atlas (rasterised once per
//     (glyph id, font_px)), placed at its bearing. Blank glyphs (spaces) have no quad.
//
// measure() is layout()->size: the same numbers by construction.
//
// Cache: layouts are kept by (text and every TextStyle field), the
// least recently used dropped past kCacheEntries, so a UI that rebuilds its draw list
// with the same texts shapes nothing (stats() counts hits and misses).
//
// What is simplified (said here so nobody mistakes it for more):
//  - One face, no font fallback: a character DejaVu Sans lacks (CJK, most emoji) shows
//    as the font's .notdef box.
//  - One direction per paragraph (HarfBuzz's guess from its first strong character): no
//    bidirectional reordering of mixed right-to-left / left-to-right text (fribidi).
//  - Break opportunities are white space only (not UAX #14: no breaks after hyphens,
//    none between CJK ideographs, which then wrap only by the over-long-word rule).
//
// Bad input: empty text lays out as no lines, size (0, 0). Text past kMaxCodePoints is
// cut there (logged once per engine). font_px is clamped to [kMinFontPx, kMaxFontPx];
// max_width_px <= 0 or non-finite means no width limit, max_line_chars <= 0 none.
//
// No font: when no font file is found or FreeType cannot open it, the engine logs one
// clear message (what it looked at, which package to install), has_font() is false and
// every layout is empty: the UI keeps working without text.
//
// Not thread-safe: one engine per UI, used from the UI's thread.
#include <cstddef>
#include <cstdint>
#include <list>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include <glm/vec2.hpp>

#include "ui/font_lookup.hpp"
#include "ui/glyph_atlas.hpp"

namespace bs::ui {

enum class TextAlign : std::uint8_t { left, centre, right };

struct TextStyle {
  int font_px = 16;          // em size in px (see TextEngine::font_px_for_cap_height)
  float max_width_px = 0.0f;  // wrap width; <= 0 or non-finite: none
  int max_line_chars = 0;     // characters (clusters) a line at most; <= 0: no limit
  int max_lines = 0;          // lines past it are dropped, the last kept ends in "…"; <= 0: all
  TextAlign align = TextAlign::left;
  bool operator==(const TextStyle&) const = default;
};

// One shaped glyph, as HarfBuzz placed it (px, y down).
struct ShapedGlyph {
  std::uint32_t glyph = 0;    // glyph id in the face (0: .notdef, the font lacks the character)
  std::uint32_t cluster = 0;  // index of the first code point of its cluster in the paragraph
  float advance = 0.0f;       // horizontal advance
  glm::vec2 offset{0.0f};     // from the pen position
};

struct GlyphQuad {
  glm::vec2 min{0.0f}, max{0.0f};        // px, relative to the block's top-left
  glm::vec2 uv_min{0.0f}, uv_max{0.0f};  // atlas texels
  std::uint32_t glyph = 0;
};

struct TextLine {
  // The input bytes the line shows (trailing white space and the line break excluded).
  std::size_t byte_begin = 0, byte_end = 0;
  float x = 0.0f;         // left edge of the line's advance box in the block, px
  float baseline = 0.0f;  // px from the block's top
  float width = 0.0f;     // advance width, trailing white space excluded
  int chars = 0;          // clusters, trailing white space excluded (the ellipsis counts)
  bool ellipsized = false;  // ends in "…" standing for the lines dropped by max_lines
  std::size_t first_quad = 0, quad_count = 0;  // the line's quads in TextLayout::quads
};

struct TextLayout {
  glm::vec2 size{0.0f};  // block size: widest line x (ascent + line gaps + descent)
  std::vector<TextLine> lines;
  std::vector<GlyphQuad> quads;
  float line_height = 0.0f;  // baseline to baseline
  int font_px = 0;           // the size used (after clamping)
};

struct TextStats {
  std::size_t layouts_made = 0;  // cache misses: shaped and broken into lines
  std::size_t cache_hits = 0;
  std::size_t glyphs_rasterised = 0;
};

class TextEngine {
public:
  static constexpr std::size_t kMaxCodePoints = 4096;
  static constexpr std::size_t kCacheEntries = 256;
  static constexpr int kMinFontPx = 4, kMaxFontPx = 512;

  explicit TextEngine(const FontLookup& lookup = {});
  TextEngine(const TextEngine&) = delete;
  TextEngine& operator=(const TextEngine&) = delete;
  ~TextEngine();

  bool has_font() const;
  const std::string& font_path() const { return m_font_path; }  // empty without a font

  // The em size whose capital letters are `cap_height_px` tall (the face's OS/2 cap
  // height; 0.73 em - DejaVu Sans' - without a font or that table), rounded to a whole px.
  int font_px_for_cap_height(float cap_height_px) const;

  // Shapes one paragraph (line breaks inside count as characters). Empty without a font.
  std::vector<ShapedGlyph> shape(std::string_view utf8, int font_px);

  // The laid-out text; the pointer stays valid however the cache changes later.
  std::shared_ptr<const TextLayout> layout(std::string_view utf8, const TextStyle& style);
  glm::vec2 measure(std::string_view utf8, const TextStyle& style) { return layout(utf8, style)->size; }

  const GlyphAtlas& atlas() const { return m_atlas; }
  const TextStats& stats() const { return m_stats; }

private:
  struct Font;
  struct CacheEntry {
    std::shared_ptr<const TextLayout> layout;
    std::list<std::string>::iterator lru;
  };
  std::shared_ptr<const TextLayout> make_layout(std::string_view utf8, const TextStyle& style);
  const AtlasGlyph* glyph(std::uint32_t glyph_id, int font_px);

  std::unique_ptr<Font> m_font;
  std::string m_font_path;
  GlyphAtlas m_atlas;
  std::unordered_map<std::string, CacheEntry> m_cache;
  std::list<std::string> m_lru;  // cache keys, most recently used first
  TextStats m_stats;
  bool m_truncation_logged = false;
  bool m_atlas_full_logged = false;
};

}  // namespace bs::ui
