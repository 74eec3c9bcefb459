// The text module (ui/text.hpp) without GL: shaping, line breaking, measuring, the glyph
// atlas, bad input and a missing font. Needs DejaVu Sans (fonts-dejavu-core, installed by
// deploy/packages.sh); without it the tests that need glyphs fail and say so.
#include "ui/text.hpp"

#include <algorithm>
#include <cstring>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "core/rng.hpp"
#include "ui/utf8.hpp"

namespace bs::ui {
namespace {

constexpr const char* kNoFont = "no font: install fonts-dejavu-core";

TextEngine& shared_engine() {
  static TextEngine engine;
  return engine;
}

FontLookup missing_font() {
  FontLookup l;
  l.use_fontconfig = false;
  l.fallback_paths = {"/nonexistent/bio-sketch/NoSuchFont.ttf"};
  return l;
}

bool is_space_byte(char c) { return c == ' ' || c == '\t'; }

// Seeded "sentences" of words of 1..max_word letters, with some non-ASCII ones.
std::string random_text(Rng& rng, int words, int max_word) {
  static const char* const kExtra[] = {"é", "ß", "ω", "Ж", "ü", "ø"};
  std::string s;
  for (int w = 0; w < words; ++w) {
    if (w) s += rng.below(8) == 0 ? "  " : " ";
    const int n = 1 + int(rng.below(std::uint32_t(max_word)));
    for (int i = 0; i < n; ++i) {
      if (rng.below(10) == 0) s += kExtra[rng.below(6)];
      else s += char('a' + rng.below(26));
    }
  }
  return s;
}

TEST(Utf8, IllFormedBytesBecomeOneReplacementPerMaximalSubpart) {
  // The Unicode Standard's own example (chapter 3, "U+FFFD Substitution of Maximal Subparts").
  const std::string bytes = "\x61\xF1\x80\x80\xE1\x80\xC2\x62\x80\x63\x80\xBF\x64";
  const DecodedText d = decode_utf8(bytes, 100);
  const std::u32string want = U"a\uFFFD\uFFFD\uFFFDb\uFFFDc\uFFFD\uFFFDd";
  EXPECT_EQ(std::u32string(d.code_points.begin(), d.code_points.end()), want);
  ASSERT_EQ(d.offsets.size(), d.code_points.size() + 1);
  EXPECT_EQ(d.offsets.back(), bytes.size());
  // Overlong forms, surrogates and values past U+10FFFF are never decoded as characters.
  for (const std::string bad : {"\xC0\xAF", "\xE0\x80\xAF", "\xED\xA0\x80", "\xF4\x90\x80\x80", "\xF8\x88\x80\x80\x80"}) {
    const DecodedText b = decode_utf8(bad, 100);
    ASSERT_FALSE(b.code_points.empty());
    for (char32_t c : b.code_points) EXPECT_EQ(c, kReplacementCharacter);
  }
  const DecodedText ok = decode_utf8("é€𝄞", 100);
  EXPECT_EQ(std::u32string(ok.code_points.begin(), ok.code_points.end()), U"é€𝄞");
  bool truncated = false;
  EXPECT_EQ(decode_utf8("abcdef", 3, &truncated).code_points.size(), 3u);
  EXPECT_TRUE(truncated);
}

TEST(Text, ShapesAsciiAndNonAsciiIntoRealGlyphs) {
  TextEngine& e = shared_engine();
  ASSERT_TRUE(e.has_font()) << kNoFont;
  for (const char* s : {"Start the arrow on a cell", "é ß Ωμέγα Ελληνικά", "Grüße, Zoë!"}) {
    const auto glyphs = e.shape(s, 20);
    ASSERT_FALSE(glyphs.empty()) << s;
    for (const ShapedGlyph& g : glyphs) EXPECT_NE(g.glyph, 0u) << s << ": a character fell back to .notdef";
  }
  // A decomposed é (e + combining acute) is one character, like the precomposed one.
  TextStyle st;
  st.font_px = 20;
  EXPECT_EQ(e.layout("e\xCC\x81", st)->lines.at(0).chars, 1);
  EXPECT_EQ(e.layout("é", st)->lines.at(0).chars, 1);
  // Shaping is more than one glyph per character: kerning pulls "AV" together...
  const auto av = e.shape("AV", 40);
  const float separate = e.shape("A", 40).at(0).advance + e.shape("V", 40).at(0).advance;
  ASSERT_EQ(av.size(), 2u);
  EXPECT_LT(av[0].advance + av[1].advance, separate - 0.5f);
  // ... Arabic letters join (lam + alef become one ligature glyph), right to left.
  const auto lam_alef = e.shape("\xD9\x84\xD8\xA7", 30);  // U+0644 U+0627
  EXPECT_EQ(lam_alef.size(), 1u);
  const auto hebrew = e.shape("\xD7\xA9\xD7\x9C\xD7\x95\xD7\x9D", 30);  // shalom: visual order is reversed
  ASSERT_EQ(hebrew.size(), 4u);
  EXPECT_GT(hebrew.front().cluster, hebrew.back().cluster);
}

TEST(Text, WrappingNeverExceedsTheWidthAndBreaksOnlyBetweenWordsThatFit) {
  TextEngine& e = shared_engine();
  ASSERT_TRUE(e.has_font()) << kNoFont;
  Rng rng(2024);
  int lines_checked = 0, breaks_checked = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const std::string text = random_text(rng, 5 + int(rng.below(40)), trial % 5 == 0 ? 30 : 9);
    TextStyle st;
    st.font_px = 10 + int(rng.below(20));
    st.max_width_px = float(rng.uniform(60.0, 500.0));
    st.max_line_chars = trial % 3 == 0 ? 0 : 20 + int(rng.below(40));
    st.align = TextAlign(rng.below(3));
    const auto lay = e.layout(text, st);
    ASSERT_FALSE(lay->lines.empty());
    TextStyle unbounded = st;
    unbounded.max_width_px = 0.0f;
    unbounded.max_line_chars = 0;
    for (std::size_t i = 0; i < lay->lines.size(); ++i) {
      const TextLine& l = lay->lines[i];
      const std::string shown = text.substr(l.byte_begin, l.byte_end - l.byte_begin);
      const bool single_cluster = l.chars == 1;  // may be wider than anything: it must go somewhere
      if (!single_cluster) {
        EXPECT_LE(l.width, st.max_width_px + 1e-3f) << "\"" << shown << "\"";
        if (st.max_line_chars > 0) {
          EXPECT_LE(l.chars, st.max_line_chars) << "\"" << shown << "\"";
        }
      }
      ++lines_checked;
      if (i + 1 == lay->lines.size()) continue;
      const TextLine& next = lay->lines[i + 1];
      const std::string between = text.substr(l.byte_end, next.byte_begin - l.byte_end);
      if (!between.empty()) {
        // A break at white space: the gap is only spaces, and the next word really did not
        // fit after this line (the filling is greedy).
        EXPECT_TRUE(std::all_of(between.begin(), between.end(), is_space_byte)) << "\"" << between << "\"";
        std::size_t word_end = next.byte_begin;
        while (word_end < text.size() && !is_space_byte(text[word_end])) ++word_end;
        const std::string joined = text.substr(l.byte_begin, word_end - l.byte_begin);
        const auto together = e.layout(joined, unbounded);
        const int joined_chars = together->lines.at(0).chars;
        const bool too_wide = together->size.x > st.max_width_px + 1e-3f;
        const bool too_long = st.max_line_chars > 0 && joined_chars > st.max_line_chars;
        EXPECT_TRUE(too_wide || too_long) << "\"" << joined << "\" would have fitted";
      } else {
        // A break inside a word: only when the whole word does not fit a line on its own.
        std::size_t a = l.byte_begin, b = next.byte_begin;
        while (a > 0 && !is_space_byte(text[a - 1])) --a;
        while (b < text.size() && !is_space_byte(text[b])) ++b;
        const std::string word = text.substr(a, b - a);
        const auto alone = e.layout(word, unbounded);
        const bool too_wide = alone->size.x > st.max_width_px + 1e-3f;
        const bool too_long = st.max_line_chars > 0 && alone->lines.at(0).chars > st.max_line_chars;
        EXPECT_TRUE(too_wide || too_long) << "the word \"" << word << "\" fits a line but was split";
      }
      ++breaks_checked;
    }
    // Nothing is lost: the lines hold every non-space byte of the text, in order.
    std::string all, kept;
    for (char c : text)
      if (!is_space_byte(c)) all += c;
    for (const TextLine& l : lay->lines)
      for (std::size_t k = l.byte_begin; k < l.byte_end; ++k)
        if (!is_space_byte(text[k])) kept += text[k];
    EXPECT_EQ(kept, all);
  }
  EXPECT_GT(lines_checked, 100);
  EXPECT_GT(breaks_checked, 60);
}

TEST(Text, MeasureMatchesTheQuads) {
  TextEngine& e = shared_engine();
  ASSERT_TRUE(e.has_font()) << kNoFont;
  Rng rng(77);
  for (int trial = 0; trial < 25; ++trial) {
    const std::string text = random_text(rng, 3 + int(rng.below(25)), 8);
    TextStyle st;
    st.font_px = 9 + int(rng.below(40));
    st.max_width_px = float(rng.uniform(80.0, 700.0));
    st.align = TextAlign(rng.below(3));
    const auto lay = e.layout(text, st);
    EXPECT_EQ(e.measure(text, st), lay->size);
    float widest = 0.0f;
    std::size_t quads = 0;
    for (const TextLine& l : lay->lines) {
      widest = std::max(widest, l.width);
      quads += l.quad_count;
      // Ink stays near the line's advance box: a glyph overhangs its advance by its
      // side bearings at most (a fraction of the em).
      const float tol = 0.25f * float(st.font_px) + 1.0f;
      for (std::size_t q = l.first_quad; q < l.first_quad + l.quad_count; ++q) {
        const GlyphQuad& g = lay->quads[q];
        EXPECT_GE(g.min.x, l.x - tol);
        EXPECT_LE(g.max.x, l.x + l.width + tol);
        EXPECT_GE(g.min.y, l.baseline - float(st.font_px) * 1.2f);
        EXPECT_LE(g.max.y, l.baseline + float(st.font_px) * 0.4f);
        EXPECT_EQ(g.max - g.min, g.uv_max - g.uv_min) << "texel for pixel";
      }
      const float anchor = st.align == TextAlign::left    ? l.x
                           : st.align == TextAlign::right ? l.x + l.width - lay->size.x
                                                          : l.x + 0.5f * l.width - 0.5f * lay->size.x;
      EXPECT_NEAR(anchor, 0.0f, 1.0f);
    }
    EXPECT_EQ(quads, lay->quads.size());
    EXPECT_EQ(lay->size.x, std::ceil(widest));
    // The block is the stacked lines: every quad inside it, up to the glyphs' overhang.
    for (const GlyphQuad& g : lay->quads) {
      EXPECT_GE(g.min.y, -1.0f);
      EXPECT_LE(g.max.y, lay->size.y + 1.0f);
    }
    EXPECT_NEAR(lay->size.y, float(lay->lines.size() - 1) * lay->line_height + lay->line_height, 2.0f);
  }
  // Longer text is wider; two lines are taller than one.
  TextStyle st;
  st.font_px = 16;
  EXPECT_GT(e.measure("cell", st).x, e.measure("cel", st).x);
  EXPECT_GT(e.measure("a\nb", st).y, e.measure("a b", st).y);
  EXPECT_EQ(e.layout("a\nb", st)->lines.size(), 2u);
  EXPECT_EQ(e.layout("a\r\nb", st)->lines.size(), 2u);
}

TEST(Text, CapHeightSetsTheFontSize) {
  TextEngine& e = shared_engine();
  ASSERT_TRUE(e.has_font()) << kNoFont;
  // A capital H's bitmap is the cap height tall (within hinting's pixel).
  for (float cap : {8.0f, 10.0f, 16.0f, 30.0f}) {
    TextStyle st;
    st.font_px = e.font_px_for_cap_height(cap);
    const auto lay = e.layout("H", st);
    ASSERT_EQ(lay->quads.size(), 1u);
    EXPECT_NEAR(lay->quads[0].max.y - lay->quads[0].min.y, cap, 1.5f) << cap;
  }
  EXPECT_EQ(e.font_px_for_cap_height(std::nanf("")), TextEngine::kMinFontPx);
}

TEST(Text, BadAndEmptyTextIsFine) {
  TextEngine& e = shared_engine();
  ASSERT_TRUE(e.has_font()) << kNoFont;
  TextStyle st;
  st.font_px = 18;
  const auto empty = e.layout("", st);
  EXPECT_TRUE(empty->lines.empty());
  EXPECT_TRUE(empty->quads.empty());
  EXPECT_EQ(empty->size, glm::vec2(0.0f));
  const auto spaces = e.layout("     ", st);
  EXPECT_EQ(spaces->lines.size(), 1u);
  EXPECT_TRUE(spaces->quads.empty());
  // Each ill-formed sequence shows as the replacement character; the rest of the text is intact.
  const std::string bad = std::string("ok\xFF\xC3 go\xED\xA0\x80") + '\0' + "end\x80";
  const auto lay = e.layout(bad, st);
  ASSERT_EQ(lay->lines.size(), 1u);
  const auto fffd = e.shape("\xEF\xBF\xBD", 18).at(0).glyph;
  const auto count = std::count_if(lay->quads.begin(), lay->quads.end(), [&](const GlyphQuad& q) { return q.glyph == fffd; });
  // FF; C3 (cut short by the space); ED A0 80 (a surrogate: ED cannot start it, so each
  // byte is its own subpart); NUL (a control); the stray 80.
  EXPECT_EQ(count, 1 + 1 + 3 + 1 + 1);
  // Random bytes never crash and always lay out inside the width.
  Rng rng(5);
  for (int i = 0; i < 200; ++i) {
    std::string junk(rng.below(64), '\0');
    for (char& c : junk) c = char(rng.below(256));
    st.max_width_px = float(rng.uniform(-10.0, 300.0));
    const auto j = e.layout(junk, st);
    for (const TextLine& l : j->lines)
      if (st.max_width_px > 0.0f && l.chars > 1) {
        EXPECT_LE(l.width, st.max_width_px + 1e-3f);
      }
  }
  // Out-of-range styles are clamped, not obeyed into a crash.
  st.font_px = 100000;
  st.max_width_px = std::nanf("");
  EXPECT_EQ(e.layout("x", st)->font_px, TextEngine::kMaxFontPx);
  st.font_px = -3;
  EXPECT_EQ(e.layout("x", st)->font_px, TextEngine::kMinFontPx);
  // Huge text is cut at kMaxCodePoints.
  st.font_px = 10;
  st.max_width_px = 2000.0f;
  const auto huge = e.layout(std::string(20000, 'w'), st);
  std::size_t chars = 0;
  for (const TextLine& l : huge->lines) chars += std::size_t(l.chars);
  EXPECT_EQ(chars, TextEngine::kMaxCodePoints);
}

TEST(Text, TooManyLinesEndInAnEllipsisThatFits) {
  TextEngine& e = shared_engine();
  ASSERT_TRUE(e.has_font()) << kNoFont;
  const std::uint32_t dots = e.shape("\xE2\x80\xA6", 16).at(0).glyph;
  Rng rng(31);
  for (int trial = 0; trial < 20; ++trial) {
    const std::string text = random_text(rng, 40, trial % 4 == 0 ? 40 : 8);
    TextStyle st;
    st.font_px = 16;
    st.max_width_px = float(rng.uniform(120.0, 400.0));
    st.max_line_chars = trial % 2 ? 30 : 0;
    st.max_lines = 1 + int(rng.below(3));
    TextStyle all = st;
    all.max_lines = 0;
    const auto full = e.layout(text, all);
    const auto cut = e.layout(text, st);
    if (full->lines.size() <= std::size_t(st.max_lines)) {
      EXPECT_EQ(cut->lines.size(), full->lines.size());
      continue;
    }
    ASSERT_EQ(cut->lines.size(), std::size_t(st.max_lines));
    for (std::size_t i = 0; i + 1 < cut->lines.size(); ++i) {
      EXPECT_FALSE(cut->lines[i].ellipsized);
      EXPECT_EQ(cut->lines[i].byte_end, full->lines[i].byte_end);  // the lines before are untouched
    }
    const TextLine& last = cut->lines.back();
    EXPECT_TRUE(last.ellipsized);
    EXPECT_LE(last.width, st.max_width_px + 1e-3f);
    if (st.max_line_chars > 0) {
      EXPECT_LE(last.chars, st.max_line_chars);
    }
    ASSERT_GT(last.quad_count, 0u);
    EXPECT_EQ(cut->quads[last.first_quad + last.quad_count - 1].glyph, dots);
    EXPECT_LE(last.byte_end, full->lines[cut->lines.size() - 1].byte_end);
    EXPECT_LT(cut->size.y, full->size.y);
  }
}

TEST(Text, AtlasRevisionChangesOnlyWithNewGlyphs) {
  TextEngine e;  // its own atlas
  ASSERT_TRUE(e.has_font()) << kNoFont;
  TextStyle st;
  st.font_px = 22;
  e.layout("cab", st);
  const std::uint64_t r1 = e.atlas().revision();
  const std::size_t n1 = e.atlas().glyph_count();
  st.max_width_px = 30.0f;  // a new layout (cache miss) of the same glyphs
  e.layout("abc cab", st);
  EXPECT_EQ(e.atlas().revision(), r1);
  st.max_width_px = 0.0f;
  e.layout("a b", st);
  EXPECT_EQ(e.atlas().revision(), r1);
  EXPECT_EQ(e.atlas().glyph_count(), n1 + 1);  // the space: known now, but blank (no pixels)
  e.layout("   ", st);
  EXPECT_EQ(e.atlas().revision(), r1);
  e.layout("abd", st);
  const std::uint64_t r2 = e.atlas().revision();
  EXPECT_NE(r2, r1);
  st.font_px = 23;  // the same glyphs at another size are new bitmaps
  e.layout("abd", st);
  EXPECT_NE(e.atlas().revision(), r2);

  // Growth keeps every earlier glyph's texels where they were.
  st.font_px = 22;
  const auto first = e.layout("abd", st);
  const GlyphAtlas& atlas = e.atlas();
  const glm::ivec2 size0 = atlas.size();
  auto texels = [&](const GlyphQuad& q) {
    std::vector<std::uint8_t> out;
    for (int y = int(q.uv_min.y); y < int(q.uv_max.y); ++y)
      for (int x = int(q.uv_min.x); x < int(q.uv_max.x); ++x)
        out.push_back(atlas.pixels()[std::size_t(y) * std::size_t(atlas.size().x) + std::size_t(x)]);
    return out;
  };
  std::vector<std::vector<std::uint8_t>> before;
  for (const GlyphQuad& q : first->quads) before.push_back(texels(q));
  for (int px = 30; px < 90; px += 6) {
    st.font_px = px;
    e.layout("ABCDEFGHIJKLMNOPQRSTUVWXYZ abcdefghijklmnopqrstuvwxyz 0123456789", st);
  }
  EXPECT_GT(atlas.size().x * atlas.size().y, size0.x * size0.y);
  for (std::size_t i = 0; i < first->quads.size(); ++i) EXPECT_EQ(texels(first->quads[i]), before[i]);
  // And no two glyphs share a texel.
  st.font_px = 40;
  const auto many = e.layout("ABCDEFGHIJKLMNOPQRSTUVWXYZ", st);
  for (std::size_t i = 0; i < many->quads.size(); ++i)
    for (std::size_t j = 0; j < i; ++j) {
      const GlyphQuad& a = many->quads[i];
      const GlyphQuad& b = many->quads[j];
      if (a.glyph == b.glyph) continue;
      const bool apart = a.uv_max.x <= b.uv_min.x || b.uv_max.x <= a.uv_min.x || a.uv_max.y <= b.uv_min.y ||
                         b.uv_max.y <= a.uv_min.y;
      EXPECT_TRUE(apart);
    }
}

TEST(Text, LayoutsAreCachedByTextSizeAndWidth) {
  TextEngine e;
  ASSERT_TRUE(e.has_font()) << kNoFont;
  TextStyle st;
  st.font_px = 15;
  st.max_width_px = 200.0f;
  const auto a = e.layout("Start the arrow on a cell", st);
  const auto made = e.stats().layouts_made;
  const auto rasterised = e.stats().glyphs_rasterised;
  const auto b = e.layout("Start the arrow on a cell", st);
  EXPECT_EQ(a.get(), b.get());
  EXPECT_EQ(e.stats().layouts_made, made);
  EXPECT_EQ(e.stats().glyphs_rasterised, rasterised);
  EXPECT_EQ(e.stats().cache_hits, 1u);
  st.max_width_px = 100.0f;
  EXPECT_NE(e.layout("Start the arrow on a cell", st).get(), a.get());
  EXPECT_EQ(e.stats().layouts_made, made + 1);
  EXPECT_EQ(e.stats().glyphs_rasterised, rasterised);  // same glyphs, already in the atlas
  // The cache is bounded; a layout held by a caller outlives its eviction.
  for (std::size_t i = 0; i < TextEngine::kCacheEntries + 10; ++i) e.layout(std::to_string(i), st);
  EXPECT_EQ(a->lines.size(), b->lines.size());
  EXPECT_FALSE(a->quads.empty());
}

TEST(Text, AMissingFontMeansNoTextAndNoCrash) {
  TextEngine e(missing_font());
  EXPECT_FALSE(e.has_font());
  EXPECT_TRUE(e.font_path().empty());
  TextStyle st;
  st.font_px = 20;
  const auto lay = e.layout("Start the arrow on a cell", st);
  EXPECT_TRUE(lay->lines.empty());
  EXPECT_TRUE(lay->quads.empty());
  EXPECT_EQ(e.measure("anything", st), glm::vec2(0.0f));
  EXPECT_TRUE(e.shape("abc", 20).empty());
  EXPECT_GT(e.font_px_for_cap_height(10.0f), 10);  // still a sensible number
  // A file that exists but is not a font is refused the same way.
  FontLookup not_a_font;
  not_a_font.use_fontconfig = false;
  not_a_font.fallback_paths = {std::string(BIOSKETCH_SOURCE_ROOT) + "/ui/layout.json"};
  TextEngine junk(not_a_font);
  EXPECT_FALSE(junk.has_font());
  EXPECT_TRUE(junk.layout("abc", st)->quads.empty());
}

TEST(Text, FontconfigAndTheFallbackPathsFindDejaVu) {
  FontLookup no_fc;
  no_fc.use_fontconfig = false;
  const auto fixed = find_font_file(no_fc);
  ASSERT_TRUE(fixed.has_value()) << kNoFont;
  EXPECT_NE(fixed->find("DejaVuSans"), std::string::npos) << *fixed;
  FontLookup fc_only;
  fc_only.fallback_paths.clear();
  const auto matched = find_font_file(fc_only);
  ASSERT_TRUE(matched.has_value());
  EXPECT_NE(matched->find("DejaVuSans"), std::string::npos) << *matched;
  std::string tried;
  EXPECT_FALSE(find_font_file(missing_font(), &tried).has_value());
  EXPECT_NE(tried.find("NoSuchFont.ttf"), std::string::npos) << tried;
}

}  // namespace
}  // namespace bs::ui
