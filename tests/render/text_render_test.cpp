// UI text through the renderer (render/text_pass.hpp) under ES 3.0 on llvmpipe: the hint's
// text is dark ink inside its panel and nowhere else, its look (golden image, cropped
// around the panel), and the pass uploads the atlas and the glyphs only when they change.
#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "golden.hpp"
#include "render/text_pass.hpp"
#include "render_fixture.hpp"
#include "ui/ui.hpp"

namespace bs {
namespace {
using namespace test_render;

const glm::ivec2 kView{1280, 800};

RgbaImage crop(const RgbaImage& img, glm::ivec2 min, glm::ivec2 max) {
  min = glm::clamp(min, glm::ivec2(0), glm::ivec2(img.width, img.height));
  max = glm::clamp(max, min, glm::ivec2(img.width, img.height));
  RgbaImage out{max.x - min.x, max.y - min.y, {}};
  out.pixels.reserve(std::size_t(out.width) * std::size_t(out.height) * 4);
  for (int y = min.y; y < max.y; ++y) {
    const auto* row = &img.pixels[(std::size_t(y) * std::size_t(img.width) + std::size_t(min.x)) * 4];
    out.pixels.insert(out.pixels.end(), row, row + std::size_t(out.width) * 4);
  }
  return out;
}

draw::Frame ui_frame(ui::Ui& ui) {
  draw::Frame in;
  in.size = kView;
  in.ui = &ui.draw_list();
  return in;
}

ui::UiState hint_state(const std::string& hint) {
  ui::UiState st;
  st.active_tool = "tool.ink";
  st.time = 2.5;
  st.hint = hint;
  return st;
}

TEST_F(RenderTest, AHintIsDarkTextInsideItsPanelAndNothingElseChanges) {
  ui::Ui hinted;
  hinted.layout(kView);
  hinted.set_state(hint_state("Start the arrow on a cell, then draw it to the place it points to"));
  ASSERT_TRUE(hinted.hint().shown) << "no font? install fonts-dejavu-core";
  ui::Ui plain;
  plain.layout(kView);
  plain.set_state(hint_state(""));
  const RgbaImage with = render_once(ui_frame(hinted));
  const RgbaImage without = render_once(ui_frame(plain));
  ASSERT_TRUE(write_png(artifact("bs_ui_hint_full.png"), with.width, with.height, with.pixels).has_value());

  const ui::HintView& h = hinted.hint();
  // Outside the panel (and its one-pixel antialiased rim) the two frames are identical.
  std::size_t outside_diffs = 0;
  for (int y = 0; y < kView.y; ++y)
    for (int x = 0; x < kView.x; ++x) {
      const bool near_panel = x >= int(h.min.x) - 2 && x < int(h.max.x) + 2 && y >= int(h.min.y) - 2 && y < int(h.max.y) + 2;
      if (near_panel) continue;
      const std::size_t i = (std::size_t(y) * std::size_t(kView.x) + std::size_t(x)) * 4;
      outside_diffs += !std::equal(&with.pixels[i], &with.pixels[i] + 4, &without.pixels[i]);
    }
  EXPECT_EQ(outside_diffs, 0u);

  // Dark pixels (the text colour is near black) lie in the text block only, and fill it
  // from end to end.
  const float dark = 0.35f;
  glm::ivec2 lo{kView}, hi{-1};
  std::size_t dark_pixels = 0;
  for (int y = int(h.min.y); y < int(h.max.y); ++y)
    for (int x = int(h.min.x); x < int(h.max.x); ++x)
      if (luminance(with, x, y) < dark) {
        ++dark_pixels;
        lo = glm::min(lo, glm::ivec2(x, y));
        hi = glm::max(hi, glm::ivec2(x, y));
      }
  ASSERT_GT(dark_pixels, 300u);
  EXPECT_GE(float(lo.x), h.text_min.x - 1.0f);
  EXPECT_LE(float(hi.x), h.text_max.x + 1.0f);
  EXPECT_GE(float(lo.y), h.text_min.y - 1.0f);
  EXPECT_LE(float(hi.y), h.text_max.y + 1.0f);
  EXPECT_GT(float(hi.x - lo.x), 0.9f * (h.text_max.x - h.text_min.x));
  // The darkest ink is the theme's text colour; the panel's padding is the panel colour.
  const glm::vec4 text = ui::builtin_theme().color("text");
  float darkest = 1.0f;
  glm::vec3 darkest_rgb{1.0f};
  for (int y = lo.y; y <= hi.y; ++y)
    for (int x = lo.x; x <= hi.x; ++x)
      if (const float l = luminance(with, x, y); l < darkest) {
        darkest = l;
        darkest_rgb = rgb(with, {float(x), float(y)});
      }
  EXPECT_NEAR(darkest_rgb.r, text.r, 0.06f);
  EXPECT_NEAR(darkest_rgb.g, text.g, 0.06f);
  EXPECT_NEAR(darkest_rgb.b, text.b, 0.06f);
  const glm::vec4 panel = ui::builtin_theme().color("hint_panel");
  const glm::vec3 pad = rgb(with, {0.5f * (h.min.x + h.max.x), h.min.y + 0.5f * (h.text_min.y - h.min.y)});
  EXPECT_NEAR(pad.r, panel.r, 0.03f);
  EXPECT_NEAR(pad.g, panel.g, 0.03f);
  EXPECT_NEAR(pad.b, panel.b, 0.03f);
  // Each line's ink sits on its own band: a third of an em under the first baseline is
  // below the descenders and above the second line's capitals.
  ASSERT_GE(h.text->lines.size(), 2u);
  const int gap_row = int(h.text_min.y + h.text->lines[0].baseline + 0.33f * float(h.text->font_px));
  int dark_in_gap = 0;
  for (int x = int(h.min.x); x < int(h.max.x); ++x) dark_in_gap += luminance(with, x, gap_row) < dark;
  EXPECT_EQ(dark_in_gap, 0);
}

TEST_F(RenderTest, GoldenHint) {
  ui::Ui ui;
  ui.layout(kView);
  // Two lines, accents and Greek: the guideline's 55 characters make the break.
  ui.set_state(hint_state("Draw the vessel wall first, then paint the red cells (Erythrozyten, "
                          "αίμα) inside it."));
  ASSERT_TRUE(ui.hint().shown) << "no font? install fonts-dejavu-core";
  const RgbaImage img = render_once(ui_frame(ui));
  const ui::HintView& h = ui.hint();
  const glm::ivec2 margin{24, 12};
  // The panel and the top of the timeline bar below it.
  check_golden("ui_hint", crop(img, glm::ivec2(h.min) - margin, glm::ivec2(h.max.x, ui.track_max().y) + margin));
}

TEST_F(RenderTest, TextPassUploadsOnlyWhatChanged) {
  ui::Ui ui;
  ui.layout(kView);
  ui.set_state(hint_state("Tap a shape to fill it"));
  OffscreenTarget target;
  ASSERT_TRUE(target.create(kView.x, kView.y).has_value());
  target.bind();
  TextPass pass;
  auto ok = pass.init();
  ASSERT_TRUE(ok.has_value()) << ok.error();
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  const glm::vec2 view{kView};

  pass.draw(ui.draw_list(), view);
  EXPECT_TRUE(pass.stats().atlas_uploaded);
  EXPECT_TRUE(pass.stats().instances_uploaded);
  EXPECT_EQ(pass.stats().glyphs_drawn, ui.draw_list().texts.at(0).glyphs.size());
  // A still UI: nothing is uploaded, the same glyphs are drawn.
  pass.draw(ui.draw_list(), view);
  EXPECT_FALSE(pass.stats().atlas_uploaded);
  EXPECT_FALSE(pass.stats().instances_uploaded);
  EXPECT_GT(pass.stats().glyphs_drawn, 0u);
  // The time marker moves: new list revision, same glyphs: the instances only.
  auto st = hint_state("Tap a shape to fill it");
  st.time = 4.0;
  ui.set_state(st);
  pass.draw(ui.draw_list(), view);
  EXPECT_FALSE(pass.stats().atlas_uploaded);
  EXPECT_TRUE(pass.stats().instances_uploaded);
  // A hint with letters not seen yet: the atlas too.
  ui.set_state(hint_state("Wójcik's quixotic zebra"));
  pass.draw(ui.draw_list(), view);
  EXPECT_TRUE(pass.stats().atlas_uploaded);
  EXPECT_EQ(pass.stats().atlas_uploads, 2u);
  // No hint: nothing drawn, no GL work.
  ui.set_state(hint_state(""));
  pass.draw(ui.draw_list(), view);
  EXPECT_EQ(pass.stats().glyphs_drawn, 0u);
  EXPECT_FALSE(pass.stats().instances_uploaded);
  // Bad glyphs in a hand-made list are skipped, not drawn as garbage.
  ui::DrawList bad = ui::DrawList{};
  bad.revision = 1;
  std::uint8_t pixel = 255;
  bad.atlas = {&pixel, {1, 1}, 0xFFFFFFFFull};
  bad.texts.push_back({{{{0.0f, 0.0f}, {std::nanf(""), 4.0f}, {0.0f, 0.0f}, {1.0f, 1.0f}},
                        {{10.0f, 10.0f}, {14.0f, 14.0f}, {0.0f, 0.0f}, {1.0f, 1.0f}}},
                       {0.0f, 0.0f, 0.0f, 1.0f}});
  pass.draw(bad, view);
  EXPECT_EQ(pass.stats().glyphs_drawn, 1u);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

}  // namespace
}  // namespace bs
