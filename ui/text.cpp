#include "ui/text.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_TRUETYPE_TABLES_H
#include <hb-ft.h>
#include <hb.h>

#include "core/log.hpp"
#include "ui/utf8.hpp"

namespace bs::ui {
namespace {

// Light hinting: vertical only, so stems sit on whole pixels and the advance widths
// HarfBuzz measures stay those of the design (horizontal spacing is not distorted).
constexpr FT_Int32 kLoadFlags = FT_LOAD_DEFAULT | FT_LOAD_TARGET_LIGHT;
constexpr float kDefaultCapRatio = 0.729f;  // DejaVu Sans: 1493 / 2048 units

bool is_paragraph_break(char32_t c) {
  return c == U'\n' || c == U'\r' || c == U'\u0085' || c == U'\u2028' || c == U'\u2029';
}

// A break opportunity follows a run of these: Unicode's space separators (Zs) without
// the no-break ones, plus the zero width space.
bool is_break_space(char32_t c) {
  return c == U' ' || c == U'\u1680' || (c >= U'\u2000' && c <= U'\u2006') || (c >= U'\u2008' && c <= U'\u200B') ||
         c == U'\u205F' || c == U'\u3000';
}

// What the shaper sees: a tab is a space; other control characters become U+FFFD, so
// they show instead of vanishing or reaching the font as unmapped code points.
char32_t shaping_code_point(char32_t c) {
  if (c == U'\t') return U' ';
  if (c < 0x20 || (c >= 0x7F && c <= 0x9F)) return kReplacementCharacter;
  return c;
}

}  // namespace

struct TextEngine::Font {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  hb_font_t* hb = nullptr;
  int current_px = 0;
  float cap_ratio = kDefaultCapRatio;

  Font() = default;
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;
  ~Font() {
    if (hb) hb_font_destroy(hb);
    if (face) FT_Done_Face(face);
    if (library) FT_Done_FreeType(library);
  }
  bool set_size(int px) {
    if (px == current_px) return true;
    if (FT_Set_Pixel_Sizes(face, 0, FT_UInt(px)) != 0) return false;
    hb_ft_font_changed(hb);  // HarfBuzz re-reads the face's scale
    current_px = px;
    return true;
  }
};

TextEngine::TextEngine(const FontLookup& lookup) {
  std::string looked_at;
  const auto path = find_font_file(lookup, &looked_at);
  if (!path) {
    log::warn("text: no font found (looked at " + looked_at +
              "); the UI shows no text. Install the Debian package fonts-dejavu-core.");
    return;
  }
  auto font = std::make_unique<Font>();
  if (FT_Init_FreeType(&font->library) != 0) {
    log::warn("text: FreeType could not start; the UI shows no text");
    return;
  }
  if (FT_New_Face(font->library, path->c_str(), 0, &font->face) != 0 || !FT_IS_SCALABLE(font->face)) {
    log::warn("text: " + *path + " is not a scalable font FreeType can open; the UI shows no text");
    return;
  }
  FT_Select_Charmap(font->face, FT_ENCODING_UNICODE);
  font->hb = hb_ft_font_create_referenced(font->face);
  hb_ft_font_set_load_flags(font->hb, kLoadFlags);
  const FT_UShort units = font->face->units_per_EM;
  const auto* os2 = static_cast<const TT_OS2*>(FT_Get_Sfnt_Table(font->face, FT_SFNT_OS2));
  if (os2 && os2->version >= 2 && os2->sCapHeight > 0 && units > 0) {
    font->cap_ratio = float(os2->sCapHeight) / float(units);
  } else if (const FT_UInt h = FT_Get_Char_Index(font->face, 'H');
             h && units > 0 && FT_Load_Glyph(font->face, h, FT_LOAD_NO_SCALE) == 0 &&
             font->face->glyph->metrics.horiBearingY > 0) {
    font->cap_ratio = float(font->face->glyph->metrics.horiBearingY) / float(units);
  }
  if (!font->set_size(16)) {
    log::warn("text: " + *path + " cannot be sized; the UI shows no text");
    return;
  }
  log::info("text: font " + *path);
  m_font = std::move(font);
  m_font_path = *path;
}

TextEngine::~TextEngine() = default;

bool TextEngine::has_font() const { return m_font != nullptr; }

int TextEngine::font_px_for_cap_height(float cap_height_px) const {
  if (!std::isfinite(cap_height_px) || cap_height_px <= 0.0f) return kMinFontPx;
  const float ratio = m_font ? m_font->cap_ratio : kDefaultCapRatio;
  const float px = std::round(cap_height_px / ratio);
  return int(std::clamp(px, float(kMinFontPx), float(kMaxFontPx)));
}

namespace {

// Shapes code points [begin, end) of `text` (the rest is context for the shaper).
// Clusters are indices into `text`.
std::vector<ShapedGlyph> shape_range(hb_font_t* font, const std::vector<hb_codepoint_t>& text, std::size_t begin,
                                     std::size_t end) {
  std::vector<ShapedGlyph> out;
  if (end <= begin) return out;
  hb_buffer_t* buf = hb_buffer_create();
  hb_buffer_set_cluster_level(buf, HB_BUFFER_CLUSTER_LEVEL_MONOTONE_GRAPHEMES);
  hb_buffer_add_codepoints(buf, text.data(), int(text.size()), unsigned(begin), int(end - begin));
  hb_buffer_guess_segment_properties(buf);
  hb_shape(font, buf, nullptr, 0);
  unsigned n = 0;
  const hb_glyph_info_t* info = hb_buffer_get_glyph_infos(buf, &n);
  const hb_glyph_position_t* pos = hb_buffer_get_glyph_positions(buf, &n);
  out.reserve(n);
  for (unsigned i = 0; i < n; ++i)
    out.push_back({info[i].codepoint, info[i].cluster, float(pos[i].x_advance) / 64.0f,
                   {float(pos[i].x_offset) / 64.0f, -float(pos[i].y_offset) / 64.0f}});
  hb_buffer_destroy(buf);
  return out;
}

}  // namespace

std::vector<ShapedGlyph> TextEngine::shape(std::string_view utf8, int font_px) {
  if (!m_font) return {};
  const DecodedText decoded = decode_utf8(utf8, kMaxCodePoints);
  std::vector<hb_codepoint_t> cps;
  cps.reserve(decoded.code_points.size());
  for (char32_t c : decoded.code_points) cps.push_back(is_paragraph_break(c) ? U' ' : shaping_code_point(c));
  if (!m_font->set_size(std::clamp(font_px, kMinFontPx, kMaxFontPx))) return {};
  return shape_range(m_font->hb, cps, 0, cps.size());
}

const AtlasGlyph* TextEngine::glyph(std::uint32_t glyph_id, int font_px) {
  const GlyphKey key{glyph_id, std::uint32_t(font_px)};
  if (const AtlasGlyph* g = m_atlas.find(key)) return g;
  FT_Face face = m_font->face;
  if (!m_font->set_size(font_px) || FT_Load_Glyph(face, glyph_id, kLoadFlags) != 0 ||
      FT_Render_Glyph(face->glyph, FT_RENDER_MODE_LIGHT) != 0)
    return m_atlas.insert(key, {0, 0}, {0, 0}, nullptr, 0);  // drawn as nothing, tried once
  ++m_stats.glyphs_rasterised;
  const FT_Bitmap& bm = face->glyph->bitmap;
  const glm::ivec2 size{int(bm.width), int(bm.rows)};
  const glm::ivec2 bearing{face->glyph->bitmap_left, -face->glyph->bitmap_top};
  // The pitch is the step from one row to the next one down; with an upward flow the
  // buffer starts at the bottom row.
  const std::uint8_t* top = bm.buffer;
  if (bm.pitch < 0 && top) top -= std::ptrdiff_t(bm.rows - 1) * bm.pitch;
  std::vector<std::uint8_t> expanded;
  int pitch = bm.pitch;
  if (bm.pixel_mode == FT_PIXEL_MODE_MONO && top) {  // 1 bit a pixel (embedded bitmaps)
    expanded.resize(std::size_t(size.x) * std::size_t(size.y));
    for (int y = 0; y < size.y; ++y)
      for (int x = 0; x < size.x; ++x)
        expanded[std::size_t(y * size.x + x)] = (top[std::ptrdiff_t(y) * pitch + x / 8] >> (7 - x % 8)) & 1 ? 255 : 0;
    top = expanded.data();
    pitch = size.x;
  } else if (bm.pixel_mode != FT_PIXEL_MODE_GRAY) {
    top = nullptr;  // colour or LCD bitmaps are not what a coverage atlas holds
  }
  const AtlasGlyph* g = m_atlas.insert(key, size, bearing, top, pitch);
  if (!g && !m_atlas_full_logged) {
    log::warn("text: the glyph atlas is full; further glyphs are not drawn");
    m_atlas_full_logged = true;
  }
  return g;
}

std::shared_ptr<const TextLayout> TextEngine::layout(std::string_view utf8, const TextStyle& requested) {
  TextStyle style = requested;
  style.font_px = std::clamp(style.font_px, kMinFontPx, kMaxFontPx);
  if (!std::isfinite(style.max_width_px) || style.max_width_px <= 0.0f) style.max_width_px = 0.0f;
  style.max_line_chars = std::max(style.max_line_chars, 0);
  style.max_lines = std::max(style.max_lines, 0);

  std::string key;
  key.reserve(utf8.size() + 1 + 5 * sizeof(std::uint32_t));
  key.append(utf8);
  key.push_back('\0');
  const std::uint32_t params[5] = {std::uint32_t(style.font_px), std::bit_cast<std::uint32_t>(style.max_width_px),
                                   std::uint32_t(style.max_line_chars), std::uint32_t(style.max_lines),
                                   std::uint32_t(style.align)};
  key.append(reinterpret_cast<const char*>(params), sizeof(params));

  if (auto it = m_cache.find(key); it != m_cache.end()) {
    ++m_stats.cache_hits;
    m_lru.splice(m_lru.begin(), m_lru, it->second.lru);
    return it->second.layout;
  }
  auto made = make_layout(utf8, style);
  ++m_stats.layouts_made;
  m_lru.push_front(key);
  m_cache.emplace(std::move(key), CacheEntry{made, m_lru.begin()});
  while (m_cache.size() > kCacheEntries) {
    m_cache.erase(m_lru.back());
    m_lru.pop_back();
  }
  return made;
}

std::shared_ptr<const TextLayout> TextEngine::make_layout(std::string_view utf8, const TextStyle& style) {
  auto out = std::make_shared<TextLayout>();
  out->font_px = style.font_px;
  if (!m_font || utf8.empty() || !m_font->set_size(style.font_px)) return out;

  bool truncated = false;
  const DecodedText decoded = decode_utf8(utf8, kMaxCodePoints, &truncated);
  if (truncated && !m_truncation_logged) {
    log::warn("text: a text of more than " + std::to_string(kMaxCodePoints) + " characters is cut there");
    m_truncation_logged = true;
  }
  const std::vector<char32_t>& raw = decoded.code_points;
  std::vector<hb_codepoint_t> cps(raw.size());
  for (std::size_t i = 0; i < raw.size(); ++i) cps[i] = is_paragraph_break(raw[i]) ? U' ' : shaping_code_point(raw[i]);

  const FT_Size_Metrics& m = m_font->face->size->metrics;
  const float ascent = std::ceil(float(m.ascender) / 64.0f);
  const float descent = std::ceil(float(-m.descender) / 64.0f);
  out->line_height = std::max(std::round(float(m.height) / 64.0f), 1.0f);

  // A cluster: code points [begin, end) shaped together, the unit of breaking and counting.
  struct Unit {
    std::size_t begin = 0, end = 0;
    float advance = 0.0f;
    bool space = false;
  };
  // A line before placement: units [first, content_end) are shown.
  struct LineUnits {
    std::size_t first = 0, content_end = 0;
    std::size_t paragraph = 0;
  };
  struct Paragraph {
    std::size_t begin = 0, end = 0;  // code points
    std::vector<ShapedGlyph> glyphs;
    std::vector<Unit> units;
  };
  std::vector<Paragraph> paragraphs;
  for (std::size_t i = 0; i <= raw.size();) {
    std::size_t j = i;
    while (j < raw.size() && !is_paragraph_break(raw[j])) ++j;
    paragraphs.push_back({i, j, {}, {}});
    if (j >= raw.size()) break;
    i = j + 1 + (raw[j] == U'\r' && j + 1 < raw.size() && raw[j + 1] == U'\n' ? 1 : 0);
    if (i == raw.size()) {  // the text ends with a line break: an empty last line
      paragraphs.push_back({i, i, {}, {}});
      break;
    }
  }

  const float max_w = style.max_width_px;
  const int max_c = style.max_line_chars;
  auto fits = [&](float w, int c) {
    return (max_w <= 0.0f || w <= max_w + 1e-3f) && (max_c <= 0 || c <= max_c);
  };

  std::vector<LineUnits> lines;
  for (std::size_t pi = 0; pi < paragraphs.size(); ++pi) {
    Paragraph& p = paragraphs[pi];
    p.glyphs = shape_range(m_font->hb, cps, p.begin, p.end);
    // Units from the clusters HarfBuzz made (monotone: a cluster value is its first code point).
    std::vector<float> advance(p.end - p.begin, 0.0f);
    std::vector<char> starts(p.end - p.begin, 0);
    for (const ShapedGlyph& g : p.glyphs) {
      const std::size_t k = std::min<std::size_t>(g.cluster - p.begin, advance.size() - 1);
      advance[k] += g.advance;
      starts[k] = 1;
    }
    for (std::size_t k = 0; k < advance.size(); ++k) {
      if (k == 0 || starts[k]) p.units.push_back({p.begin + k, p.begin + k + 1, 0.0f, true});
      Unit& u = p.units.back();
      u.end = p.begin + k + 1;
      u.advance += advance[k];
      u.space = u.space && is_break_space(cps[p.begin + k]);
    }

    // Greedy filling, a word (non-space units, then the spaces after them) at a time.
    const std::size_t n = p.units.size();
    bool open = false;  // a line has been started in this paragraph
    LineUnits cur{0, 0, pi};
    float cur_w = 0.0f, pend_w = 0.0f;
    int cur_c = 0, pend_c = 0;
    auto flush = [&] {
      lines.push_back(cur);
      open = false;
    };
    std::size_t u = 0;
    while (u < n) {
      std::size_t word_end = u;
      float word_w = 0.0f;
      while (word_end < n && !p.units[word_end].space) word_w += p.units[word_end++].advance;
      const int word_c = int(word_end - u);
      std::size_t space_end = word_end;
      float space_w = 0.0f;
      while (space_end < n && p.units[space_end].space) space_w += p.units[space_end++].advance;
      const int space_c = int(space_end - word_end);

      if (open && word_c > 0 && fits(cur_w + pend_w + word_w, cur_c + pend_c + word_c)) {
        cur.content_end = word_end;
        cur_w += pend_w + word_w;
        cur_c += pend_c + word_c;
      } else {
        // A line of leading spaces only is dropped when the word after them moves on.
        if (open && cur_c > 0) flush();
        cur = {u, word_end, pi};
        cur_w = word_w;
        cur_c = word_c;
        open = true;
        if (!fits(word_w, word_c)) {
          // Too long for any line: split between clusters, as much as fits on each line
          // (at least one cluster, so a single over-wide glyph still makes progress).
          cur.content_end = u;
          cur_w = 0.0f;
          cur_c = 0;
          for (std::size_t k = u; k < word_end; ++k) {
            const float a = p.units[k].advance;
            if (cur_c > 0 && !fits(cur_w + a, cur_c + 1)) {
              flush();
              cur = {k, k, pi};
              cur_w = 0.0f;
              cur_c = 0;
              open = true;
            }
            cur.content_end = k + 1;
            cur_w += a;
            cur_c += 1;
          }
        }
      }
      pend_w = space_w;
      pend_c = space_c;
      u = space_end;
    }
    if (open || n == 0) lines.push_back(n == 0 ? LineUnits{0, 0, pi} : cur);
  }

  // Too many lines: the last one kept ends in an ellipsis, dropping clusters (and then
  // the spaces before it) until the ellipsis fits.
  std::vector<ShapedGlyph> ellipsis;
  if (style.max_lines > 0 && lines.size() > std::size_t(style.max_lines)) {
    lines.resize(std::size_t(style.max_lines));
    const std::vector<hb_codepoint_t> dots{U'\u2026'};
    ellipsis = shape_range(m_font->hb, dots, 0, 1);
  }
  float ellipsis_w = 0.0f;
  for (const ShapedGlyph& g : ellipsis) ellipsis_w += g.advance;

  // Placement.
  float block_w = 0.0f;
  std::vector<float> widths(lines.size(), 0.0f);
  for (std::size_t li = 0; li < lines.size(); ++li) {
    LineUnits& lu = lines[li];
    const Paragraph& p = paragraphs[lu.paragraph];
    for (std::size_t k = lu.first; k < lu.content_end; ++k) widths[li] += p.units[k].advance;
    if (!ellipsis.empty() && li + 1 == lines.size()) {
      auto drop_last = [&] { widths[li] -= p.units[--lu.content_end].advance; };
      while (lu.content_end > lu.first &&
             !fits(widths[li] + ellipsis_w, int(lu.content_end - lu.first) + 1))
        drop_last();
      while (lu.content_end > lu.first && p.units[lu.content_end - 1].space) drop_last();
      widths[li] += ellipsis_w;
    }
    block_w = std::max(block_w, widths[li]);
  }
  block_w = std::ceil(block_w);
  for (std::size_t li = 0; li < lines.size(); ++li) {
    const LineUnits& lu = lines[li];
    const Paragraph& p = paragraphs[lu.paragraph];
    TextLine line;
    const std::size_t cp_begin = lu.content_end > lu.first ? p.units[lu.first].begin : p.begin;
    const std::size_t cp_end = lu.content_end > lu.first ? p.units[lu.content_end - 1].end : cp_begin;
    line.byte_begin = decoded.offsets[cp_begin];
    line.byte_end = decoded.offsets[cp_end];
    line.ellipsized = !ellipsis.empty() && li + 1 == lines.size();
    line.width = widths[li];
    line.chars = int(lu.content_end - lu.first) + (line.ellipsized ? 1 : 0);
    line.baseline = ascent + float(li) * out->line_height;
    line.x = style.align == TextAlign::left     ? 0.0f
             : style.align == TextAlign::centre ? std::round(0.5f * (block_w - line.width))
                                                : block_w - line.width;
    line.first_quad = out->quads.size();
    // The line's glyphs: those of its clusters, in the paragraph's visual order (then
    // the ellipsis, at the end of a left-to-right line).
    std::vector<ShapedGlyph> shown;
    for (const ShapedGlyph& g : p.glyphs)
      if (g.cluster >= cp_begin && g.cluster < cp_end) shown.push_back(g);
    if (line.ellipsized) shown.insert(shown.end(), ellipsis.begin(), ellipsis.end());
    float pen = line.x;
    for (const ShapedGlyph& g : shown) {
      const AtlasGlyph* a = glyph(g.glyph, style.font_px);
      if (a && a->size.x > 0 && a->size.y > 0) {
        const glm::vec2 origin{std::round(pen + g.offset.x), std::round(line.baseline + g.offset.y)};
        GlyphQuad q;
        q.min = origin + glm::vec2(a->bearing);
        q.max = q.min + glm::vec2(a->size);
        q.uv_min = glm::vec2(a->texel_min);
        q.uv_max = glm::vec2(a->texel_min + a->size);
        q.glyph = g.glyph;
        out->quads.push_back(q);
      }
      pen += g.advance;
    }
    line.quad_count = out->quads.size() - line.first_quad;
    out->lines.push_back(line);
  }
  if (!out->lines.empty())
    out->size = {block_w, ascent + float(out->lines.size() - 1) * out->line_height + descent};
  return out;
}

}  // namespace bs::ui
