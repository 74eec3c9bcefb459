// Rendering through EGL surfaceless (Mesa llvmpipe here) into an OffscreenTarget, capped
// at OpenGL ES 3.0 with MESA_GLES_VERSION_OVERRIDE (set by CTest, and here for direct runs).
#include <algorithm>
#include <chrono>
#include <map>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>

#include <GLES3/gl3.h>
#include <glm/vec3.hpp>
#include <gtest/gtest.h>

#include "core/rng.hpp"
#include "platform/egl_surfaceless.hpp"
#include "render/offscreen_target.hpp"
#include "render/png_io.hpp"
#include "render/renderer.hpp"
#include "render/shader_source.hpp"
#include "ui/ui.hpp"
#include "util/image_compare.hpp"
#include "render_fixture.hpp"

namespace bs {
namespace {
using namespace test_render;

Stroke segment(glm::vec2 a, glm::vec2 b, float width, int n = 40) {
  Stroke s;
  s.width = width;
  for (int i = 0; i < n; ++i) {
    const float t = float(i) / float(n - 1);
    s.samples.push_back({a + (b - a) * t, 1.0f, 0.01 * i});
  }
  return s;
}

// Luminance of the default ink as the framebuffer holds it (Stroke::color is linear).
float ink_luminance() {
  const glm::vec4 c = linear_to_srgb(Stroke{}.color);
  return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b;
}


TEST_F(RenderTest, GlVersionIsEs30UnderTheOverride) {
  const char* v = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  ASSERT_NE(v, nullptr);
  EXPECT_NE(std::string(v).find("OpenGL ES 3.0"), std::string::npos) << v;
  const char* sl = reinterpret_cast<const char*>(glGetString(GL_SHADING_LANGUAGE_VERSION));
  ASSERT_NE(sl, nullptr);
  EXPECT_NE(std::string(sl).find("3.00"), std::string::npos) << sl;
}

TEST_F(RenderTest, PaperHasGrainAndIsDeterministic) {
  draw::Frame in;
  in.size = {320, 200};
  in.paper_seed = 7;
  const RgbaImage a = render_once(in);
  const RgbaImage b = render_once(in);
  ASSERT_EQ(a.pixels.size(), 320u * 200u * 4u);
  EXPECT_EQ(a.pixels, b.pixels) << "two renders of the same seed differ";
  auto cmp = test::compare_images(a, b, {0, 0.0, 0.0, artifact("bs_paper_diff.png")});
  EXPECT_TRUE(cmp.passed) << cmp.message;

  // Not flat: a spread of luminance, pixel to pixel and over the sheet.
  double sum = 0, sum2 = 0, r = 0, bl = 0;
  int neighbours_differ = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const double l = luminance(a, x, y);
      sum += l;
      sum2 += l * l;
      r += a.pixels[(std::size_t(y) * 320 + std::size_t(x)) * 4];
      bl += a.pixels[(std::size_t(y) * 320 + std::size_t(x)) * 4 + 2];
      if (x > 0 && a.pixels[(std::size_t(y) * 320 + std::size_t(x)) * 4 + 1] !=
                       a.pixels[(std::size_t(y) * 320 + std::size_t(x) - 1) * 4 + 1])
        ++neighbours_differ;
    }
  const double n = 320.0 * 200.0;
  const double mean = sum / n;
  const double sd = std::sqrt(std::max(0.0, sum2 / n - mean * mean));
  EXPECT_GT(mean, 0.82);  // off-white
  EXPECT_LT(mean, 0.97);
  EXPECT_GT(sd, 0.006) << "paper looks flat";
  EXPECT_LT(sd, 0.06) << "paper too busy for ink on top";
  EXPECT_GT(r, bl * 1.03) << "paper should be warm (more red than blue)";
  EXPECT_GT(neighbours_differ, int(0.2 * n));
  // Alpha is opaque.
  for (std::size_t i = 3; i < a.pixels.size(); i += 4) ASSERT_EQ(a.pixels[i], 255);

  draw::Frame other = in;
  other.paper_seed = 8;
  const RgbaImage c = render_once(other);
  auto diff = test::compare_images(c, a, {2, 0.05, 10.0, {}});
  EXPECT_FALSE(diff.passed) << "another seed should give another sheet";
}

TEST_F(RenderTest, AStrokePutsInkWhereItGoesAndNowhereElse) {
  // 8 px wide at 400 px, centred a quarter pixel off the pixel grid so that its edges
  // fall inside pixels (an edge on a pixel boundary has no partially covered pixel).
  const float cy = 200.25f / 400.0f;
  Stroke s = segment({0.2f, cy}, {0.8f, cy}, 0.02f);
  draw::Frame in;
  in.size = {640, 400};
  in.ink = std::span<const Stroke>(&s, 1);
  const RgbaImage img = render_once(in);
  ASSERT_TRUE(write_png(artifact("bs_stroke.png"), img.width, img.height, img.pixels).has_value());
  // Along the centre line (away from the tapered start): dark ink.
  for (int x = 150; x <= 510; x += 5) EXPECT_NEAR(luminance(img, x, 200), ink_luminance(), 0.03f) << "x " << x;
  // Nothing dark farther than 8 px from the segment.
  int stray = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const float dx = std::max({128.0f - float(x), 0.0f, float(x) - 512.0f});
      const float dy = std::abs(float(y) + 0.5f - 200.25f);
      if (std::hypot(dx, dy) > 8.0f && luminance(img, x, y) < 0.6f) ++stray;
    }
  EXPECT_EQ(stray, 0);
  // The edge is antialiased: some pixels between ink and paper.
  int mid = 0;
  for (int y = 190; y < 210; ++y) {
    const float l = luminance(img, 320, y);
    mid += l > ink_luminance() + 0.1f && l < 0.75f;
  }
  EXPECT_GE(mid, 1);
}

TEST_F(RenderTest, LiveInkIsDrawnAndFinishedInkIsCachedByTail) {
  Renderer r;
  ASSERT_TRUE(r.init().has_value());
  std::vector<Stroke> ink = {segment({0.1f, 0.2f}, {0.9f, 0.2f}, 0.015f)};
  Stroke live = segment({0.1f, 0.7f}, {0.9f, 0.7f}, 0.015f);
  draw::Frame in;
  in.size = {400, 300};
  in.ink = ink;
  in.live_ink = std::span<const Stroke>(&live, 1);
  RgbaImage img = render(r, in);
  EXPECT_EQ(r.stats().strokes_tessellated, 1u);
  EXPECT_TRUE(r.stats().paper_rendered);
  EXPECT_GT(r.stats().live_vertices, 0u);
  const float dark = ink_luminance() + 0.05f;
  EXPECT_LT(luminance(img, 200, 60), dark);
  EXPECT_LT(luminance(img, 200, 210), dark);
  EXPECT_TRUE(r.stats().sheet_rebaked);

  const RgbaImage again = render(r, in);
  EXPECT_EQ(r.stats().strokes_tessellated, 0u);  // nothing changed
  EXPECT_FALSE(r.stats().paper_rendered);
  EXPECT_FALSE(r.stats().sheet_rebaked);
  EXPECT_EQ(r.stats().triangles_baked, 0u);
  EXPECT_EQ(again.pixels, img.pixels);

  ink.push_back(segment({0.5f, 0.05f}, {0.5f, 0.95f}, 0.015f));
  in.ink = ink;
  in.live_ink = {};
  img = render(r, in);
  EXPECT_EQ(r.stats().strokes_tessellated, 1u);  // only the appended one
  EXPECT_FALSE(r.stats().sheet_rebaked);          // drawn onto the baked sheet
  EXPECT_GT(r.stats().triangles_baked, 0u);
  EXPECT_LT(r.stats().triangles_baked, r.stats().ink_triangles);
  EXPECT_LT(luminance(img, 200, 150), dark);
  EXPECT_GT(luminance(img, 100, 210), 0.8f);  // the live stroke is gone

  // Undo then a different stroke with as many samples: caught by the sample hash.
  ink.back() = segment({0.05f, 0.5f}, {0.3f, 0.9f}, 0.015f);
  in.ink = ink;
  img = render(r, in);
  EXPECT_EQ(r.stats().strokes_tessellated, 1u);
  EXPECT_TRUE(r.stats().sheet_rebaked);
  EXPECT_GT(luminance(img, 200, 150), 0.8f);
  const RgbaImage replaced = img;
  ink.pop_back();
  in.ink = ink;
  img = render(r, in);
  EXPECT_EQ(r.stats().strokes_tessellated, 0u);
  EXPECT_TRUE(r.stats().sheet_rebaked);
  EXPECT_LT(luminance(img, 200, 60), dark);
  EXPECT_GT(luminance(img, 40, 165), 0.8f);

  // Baking is exact: the incrementally baked image equals a fresh renderer's.
  ink.push_back(segment({0.05f, 0.5f}, {0.3f, 0.9f}, 0.015f));
  in.ink = ink;
  const RgbaImage incremental = render(r, in);
  EXPECT_FALSE(r.stats().sheet_rebaked);
  EXPECT_EQ(incremental.pixels, replaced.pixels);
  const RgbaImage fresh = render_once(in);
  auto cmp = test::compare_images(incremental, fresh, {0, 0.0, 0.0, artifact("bs_bake_diff.png")});
  EXPECT_TRUE(cmp.passed) << cmp.message;
}

TEST_F(RenderTest, UiButtonsAppear) {
  ui::Ui ui;
  const glm::ivec2 size{1280, 800};
  ui.layout(size);
  ui::UiState st;
  st.active_tool = "tool.ink";
  st.implemented_tools = {"tool.ink", "tool.brush"};
  st.events = {{1, 2.0}, {2, 5.0}};
  st.time = 3.0;
  ui.set_state(st);
  draw::Frame in;
  in.size = size;
  in.ui = &ui.draw_list();
  const RgbaImage img = render_once(in);
  ASSERT_TRUE(write_png(artifact("bs_ui.png"), img.width, img.height, img.pixels).has_value());
  draw::Frame bare = in;
  bare.ui = nullptr;
  const RgbaImage paper = render_once(bare);

  const ui::ThemeSpec& theme = ui::builtin_theme();
  int checked = 0;
  for (const ui::ButtonView& b : ui.buttons()) {
    // A point inside the button, off its icon (the icon sits in the middle 60%).
    const glm::vec2 probe = b.min + glm::vec2(0.1f * (b.max.x - b.min.x), 0.5f * (b.max.y - b.min.y));
    const glm::vec4 want = !b.enabled ? theme.color("button_disabled")
                           : b.active ? theme.color("button_active")
                                      : theme.color("button");
    const glm::vec3 got = rgb(img, probe);
    EXPECT_NEAR(got.r, want.r, 0.02f) << b.action << " " << b.value;
    EXPECT_NEAR(got.g, want.g, 0.02f) << b.action << " " << b.value;
    EXPECT_NEAR(got.b, want.b, 0.02f) << b.action << " " << b.value;
    // The icon: dark ink lines somewhere inside the middle of an enabled button.
    float darkest = 1.0f;
    for (float y = b.min.y + 0.2f * (b.max.y - b.min.y); y < b.max.y - 0.2f * (b.max.y - b.min.y); y += 1.0f)
      for (float x = b.min.x + 0.2f * (b.max.x - b.min.x); x < b.max.x - 0.2f * (b.max.x - b.min.x); x += 1.0f)
        darkest = std::min(darkest, luminance(img, int(x), int(y)));
    if (b.enabled) EXPECT_LT(darkest, 0.35f) << b.action << " has no visible icon";
    else EXPECT_GT(darkest, 0.5f) << b.action << " should be greyed";
    ++checked;
  }
  EXPECT_GE(checked, 19);
  // Outside the widgets the UI changes nothing.
  EXPECT_EQ(rgb(img, {900.0f, 300.0f}), rgb(paper, {900.0f, 300.0f}));
  // The current-time marker is drawn in its colour on the track.
  const glm::vec4 marker = theme.color("time_marker");
  const float mx = ui.x_at(3.0);
  const float my = ui.track_min().y + 0.2f * (ui.track_max().y - ui.track_min().y);
  const glm::vec3 m = rgb(img, {mx, my});
  EXPECT_NEAR(m.r, marker.r, 0.08f);
  EXPECT_NEAR(m.g, marker.g, 0.08f);
}

TEST_F(RenderTest, TwoHundredStrokesAreCachedAcrossFrames) {
  // The kiosk's budget case: paper + 200 strokes + UI at 1280x800. Prints the frame time
  // (not asserted: wall-clock numbers are for the benchmark report, never for tests).
  Rng rng(42);
  std::vector<Stroke> ink;
  for (int i = 0; i < 200; ++i) {
    Stroke s;
    s.width = float(rng.uniform(0.003, 0.01));
    glm::vec2 p{float(rng.uniform(0.15, 0.85)), float(rng.uniform(0.1, 0.8))};
    glm::vec2 v{float(rng.uniform(-1, 1)), float(rng.uniform(-1, 1))};
    for (int k = 0; k < 60; ++k) {
      v += glm::vec2(float(rng.normal(0, 0.3)), float(rng.normal(0, 0.3)));
      p += 0.003f * v / std::max(1.0f, std::hypot(v.x, v.y));
      s.samples.push_back({p, float(0.3 + 0.7 * rng.uniform()), k / 120.0});
    }
    ink.push_back(std::move(s));
  }
  ui::Ui ui;
  const glm::ivec2 size{1280, 800};
  ui.layout(size);
  Renderer r;
  ASSERT_TRUE(r.init().has_value());
  OffscreenTarget target;
  ASSERT_TRUE(target.create(size.x, size.y).has_value());
  target.bind();
  draw::Frame in;
  in.size = size;
  in.ink = ink;
  in.ui = &ui.draw_list();
  r.draw(in);
  glFinish();
  EXPECT_EQ(r.stats().strokes_tessellated, 200u);
  EXPECT_GT(r.stats().ink_triangles, 200u * 50u);
  using clock = std::chrono::steady_clock;
  std::vector<double> ms;
  for (int f = 0; f < 20; ++f) {
    const auto t0 = clock::now();
    r.draw(in);
    glFinish();
    ms.push_back(std::chrono::duration<double, std::milli>(clock::now() - t0).count());
    ASSERT_EQ(r.stats().strokes_tessellated, 0u);
  }
  std::sort(ms.begin(), ms.end());
  std::printf("[ frame ] paper + 200 strokes (%zu triangles) + UI at 1280x800: median %.2f ms, max %.2f ms\n",
              r.stats().ink_triangles, ms[ms.size() / 2], ms.back());
  // One more stroke: only it is tessellated.
  ink.push_back(ink.front());
  in.ink = ink;
  const auto t0 = clock::now();
  r.draw(in);
  glFinish();
  std::printf("[ frame ] ... with one stroke appended: %.2f ms\n",
              std::chrono::duration<double, std::milli>(clock::now() - t0).count());
  EXPECT_EQ(r.stats().strokes_tessellated, 1u);
  const RgbaImage img{size.x, size.y, target.read_rgba()};
  ASSERT_TRUE(write_png(artifact("bs_200_strokes.png"), img.width, img.height, img.pixels).has_value());
}

TEST_F(RenderTest, AMultisampledTargetGetsTheSameFrame) {
  // A window framebuffer may be multisampled; ES 3.0 cannot blit single-sampled into it,
  // so the renderer copies its cached sheet with a textured triangle there instead.
  Stroke s = segment({0.2f, 0.3f}, {0.8f, 0.6f}, 0.02f);
  draw::Frame in;
  in.size = {320, 200};
  in.ink = std::span<const Stroke>(&s, 1);
  const RgbaImage direct = render_once(in);

  GLuint rb = 0, fbo = 0;
  glGenRenderbuffers(1, &rb);
  glBindRenderbuffer(GL_RENDERBUFFER, rb);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_RGBA8, in.size.x, in.size.y);
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb);
  ASSERT_EQ(glCheckFramebufferStatus(GL_FRAMEBUFFER), GLenum(GL_FRAMEBUFFER_COMPLETE));
  GLint samples = 0;
  glGetIntegerv(GL_SAMPLE_BUFFERS, &samples);
  ASSERT_EQ(samples, 1);
  Renderer r;
  ASSERT_TRUE(r.init().has_value());
  glViewport(0, 0, in.size.x, in.size.y);
  r.draw(in);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  OffscreenTarget resolved;
  ASSERT_TRUE(resolved.create(in.size.x, in.size.y).has_value());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolved.framebuffer());
  glBlitFramebuffer(0, 0, in.size.x, in.size.y, 0, 0, in.size.x, in.size.y, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  const RgbaImage msaa{in.size.x, in.size.y, resolved.read_rgba()};
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glDeleteFramebuffers(1, &fbo);
  glDeleteRenderbuffers(1, &rb);
  // Same paper texel for texel; the ink edge may differ by the multisampled rasterisation.
  auto cmp = test::compare_images(msaa, direct, {24, 0.01, 0.5, artifact("bs_msaa_diff.png")});
  EXPECT_TRUE(cmp.passed) << cmp.message;
  EXPECT_NEAR(luminance(msaa, 160, 90), ink_luminance(), 0.05f);
}

TEST_F(RenderTest, PngRoundTripIsExactAndWritesAtomically) {
  std::vector<std::uint8_t> px(7 * 5 * 4);
  for (std::size_t i = 0; i < px.size(); ++i) px[i] = std::uint8_t(i * 37);
  const auto path = std::filesystem::temp_directory_path() / "bs_png_round_trip.png";
  ASSERT_TRUE(write_png(path, 7, 5, px).has_value());
  auto img = load_png(path);
  ASSERT_TRUE(img.has_value()) << img.error();
  EXPECT_EQ(img->width, 7);
  EXPECT_EQ(img->height, 5);
  EXPECT_EQ(img->pixels, px);
  for (const auto& e : std::filesystem::directory_iterator(path.parent_path()))
    EXPECT_EQ(e.path().string().find("bs_png_round_trip.png.tmp"), std::string::npos);
  // Failures name the file (the writer is core/atomic_file.hpp's).
  const auto missing = write_png("/nonexistent-dir/x.png", 7, 5, px);
  ASSERT_FALSE(missing.has_value());
  EXPECT_EQ(missing.error(),
            "cannot write /nonexistent-dir/x.png: cannot create a temporary file in /nonexistent-dir: No such file or "
            "directory");
  const auto wrong_size = write_png(path, 7, 6, px);
  ASSERT_FALSE(wrong_size.has_value());
  EXPECT_EQ(wrong_size.error().rfind("cannot write " + path.string() + ": pixel buffer holds", 0), 0u) << wrong_size.error();
  EXPECT_FALSE(load_png("/nonexistent-dir/x.png").has_value());
}

TEST(ShaderSource, IncludesExpandOnceAndErrorsNameTheFile) {
  const std::map<std::string, std::string, std::less<>> files = {
      {"a.frag", "#version 300 es\n#include \"inc/x.glsl\"\n#include \"inc/x.glsl\"\nvoid main() {}\n"},
      {"inc/x.glsl", "float x() { return 1.0; }\n"},
      {"bad.frag", "#version 300 es\n#include <x.glsl>\n"},
      {"missing.frag", "#version 300 es\n#include \"nope.glsl\"\n"},
      {"loop.glsl", "#include \"loop2.glsl\"\n"},
      {"loop2.glsl", "#include \"loop.glsl\"\n"},
  };
  auto lookup = [&](std::string_view n) -> std::optional<std::string_view> {
    auto it = files.find(n);
    if (it == files.end()) return std::nullopt;
    return std::string_view(it->second);
  };
  auto a = expand_includes("a.frag", lookup);
  ASSERT_TRUE(a.has_value()) << a.error();
  EXPECT_EQ(a->find("#version 300 es"), 0u);
  EXPECT_EQ(a->find("float x()"), a->rfind("float x()"));  // included once
  EXPECT_NE(a->find("#line 3"), std::string::npos);
  auto bad = expand_includes("bad.frag", lookup);
  ASSERT_FALSE(bad.has_value());
  EXPECT_NE(bad.error().find("bad.frag:2"), std::string::npos) << bad.error();
  auto missing = expand_includes("missing.frag", lookup);
  ASSERT_FALSE(missing.has_value());
  EXPECT_NE(missing.error().find("nope.glsl"), std::string::npos) << missing.error();
  EXPECT_TRUE(expand_includes("loop.glsl", lookup).has_value());  // once-only breaks cycles
  // Every embedded stage expands.
  for (const char* f : {"paper.frag", "ink.vert", "ink.frag", "ui_rect.vert", "ui_rect.frag", "fullscreen.vert",
                        "blit.frag"}) {
    auto s = shader_source(f);
    ASSERT_TRUE(s.has_value()) << s.error();
    EXPECT_EQ(s->find("#version 300 es"), 0u) << f;
    EXPECT_EQ(s->find("#include"), std::string::npos) << f;
  }
}

}  // namespace
}  // namespace bs
