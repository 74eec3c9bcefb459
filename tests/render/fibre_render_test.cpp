// The fibre pass (render/fibre_pass.hpp, paper 6.2), through the Renderer and on its own,
// under ES 3.0 on llvmpipe: the look (golden image), the fade with distance, the toroidal
// layers (seamless repeat, strokes behind the camera moved to the back), the flat preview,
// bad input, GPU resources and the sheet cache; and the README's picture of synthesized
// fields (golden fibre_synthesis.png).
//
// The golden is regenerated with BIOSKETCH_UPDATE_GOLDEN=1 after an intended visual
// change: look at it before committing it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "core/rng.hpp"
#include "mesh/tri_mesh.hpp"
#include "render/fibre_pass.hpp"
#include "render/png_io.hpp"
#include "golden.hpp"
#include "render_fixture.hpp"
#include "model/camera.hpp"
#include "synth/depth_lift.hpp"
#include "synth/synth_fixtures.hpp"
#include "synth/vector_texture_synthesis.hpp"

namespace bs {
namespace {
using namespace test_render;

constexpr float kH = 20.0f;  // depth period of the test fields
const glm::ivec2 kSize{320, 240};

// The frame model/fibre_field.hpp makes for a plane facing the default camera: u right,
// v down, depth away from the viewer (world -Z), the field's z = 0 at world z = origin_z.
glm::mat4 facing_frame(float origin_z) {
  glm::mat4 m(1.0f);
  m[1] = glm::vec4(0, -1, 0, 0);
  m[2] = glm::vec4(0, 0, -1, 0);
  m[3] = glm::vec4(0, 0, origin_z, 1);
  return m;
}

// Looking down -Z from (0, 0, eye_z) (the eye is at field depth origin_z - eye_z).
Camera camera_at(float eye_z, glm::ivec2 size = kSize) {
  Camera c;
  c.distance = 10.0f;
  c.target = glm::vec3(0, 0, eye_z - c.distance);
  c.aspect = float(size.x) / float(size.y);
  return c;
}

glm::vec2 project_px(const Camera& c, const glm::mat4& frame, glm::vec3 field, glm::ivec2 size = kSize) {
  const glm::vec3 p = c.project(glm::vec3(frame * glm::vec4(field, 1.0f)));
  return {p.x * float(size.x), p.y * float(size.y)};
}

float lum(glm::vec3 c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; }
glm::vec3 at(const RgbaImage& img, glm::vec2 px) {
  const glm::vec2 q = glm::clamp(glm::floor(px), glm::vec2(0), glm::vec2(img.width - 1, img.height - 1));
  return rgb(img, q);
}
// The darkest luminance in a (2r+1)^2 window.
float darkest(const RgbaImage& img, glm::vec2 px, int r) {
  float m = 1.0f;
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx) m = std::min(m, lum(at(img, px + glm::vec2(dx, dy))));
  return m;
}
// Summed |difference| of the RGB channels (0..1 each) between two images in a window.
float difference(const RgbaImage& a, const RgbaImage& b, glm::vec2 px, int r) {
  float s = 0.0f;
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx) {
      const glm::vec3 d = glm::abs(at(a, px + glm::vec2(dx, dy)) - at(b, px + glm::vec2(dx, dy)));
      s += d.r + d.g + d.b;
    }
  return s;
}

synth::Stroke3D line(glm::vec3 from, glm::vec3 to, glm::vec4 color, float width, int n = 8) {
  synth::Stroke3D s;
  for (int i = 0; i < n; ++i) s.points.push_back(glm::mix(from, to, float(i) / float(n - 1)));
  s.color = color;
  s.width = width;
  return s;
}

// A small field in the manner of the lift (synth/depth_lift.hpp): two families of slightly
// curved fibres, each an oblique billboard around its midpoint depth in [0, h).
std::vector<synth::Stroke3D> fibre_field(int count, std::uint64_t seed, float spread = 25.0f, int points = 16) {
  Rng r(seed);
  std::vector<synth::Stroke3D> out;
  for (int i = 0; i < count; ++i) {
    const int family = i % 2;
    const float angle = (family ? 0.45f : 2.2f) + float(r.normal(0.0, 0.12));
    const glm::vec2 dir{std::cos(angle), std::sin(angle)}, nrm{-dir.y, dir.x};
    const glm::vec2 c{float(r.uniform(-spread, spread)), float(r.uniform(-spread, spread))};
    const float mid = float(r.uniform(0.0, kH)), slope = std::tan(float(r.uniform(-0.6, 0.6)));
    const float length = float(r.uniform(8.0, 14.0)), bend = float(r.uniform(-0.15, 0.15));
    synth::Stroke3D s;
    for (int k = 0; k < points; ++k) {
      const float t = float(k) / float(points - 1) - 0.5f;
      const glm::vec2 p = c + t * length * dir + bend * length * (t * t - 1.0f / 12.0f) * nrm;
      s.points.push_back({p.x, p.y, mid + t * length * slope});
    }
    s.color = family ? glm::vec4(0.85f, 0.62f, 0.30f, 1.0f) : glm::vec4(0.78f, 0.30f, 0.32f, 1.0f);
    s.width = float(r.uniform(0.3, 0.45));
    s.cluster = i;
    out.push_back(std::move(s));
  }
  return out;
}

draw::Frame fibre_frame(const Camera& cam, const draw::RibbonSet& f, glm::ivec2 size = kSize) {
  draw::Frame in;
  in.size = size;
  in.camera = &cam;
  in.ribbons = std::span<const draw::RibbonSet>(&f, 1);
  return in;
}

// A UV sphere, CCW seen from outside, for the occlusion tests.
TriMesh sphere(float radius, int rings = 24, int segments = 32) {
  TriMesh m;
  for (int i = 0; i <= rings; ++i) {
    const float th = std::numbers::pi_v<float> * float(i) / float(rings);
    for (int j = 0; j <= segments; ++j) {
      const float ph = 2.0f * std::numbers::pi_v<float> * float(j) / float(segments);
      const glm::vec3 n{std::sin(th) * std::cos(ph), std::cos(th), std::sin(th) * std::sin(ph)};
      m.positions.push_back(radius * n);
      m.normals.push_back(n);
    }
  }
  const auto w = std::uint32_t(segments + 1);
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const std::uint32_t a = std::uint32_t(i) * w + std::uint32_t(j), b = a + w;
      m.indices.insert(m.indices.end(), {a, a + 1, b, a + 1, b + 1, b});
    }
  return m;
}

class FibreRenderTest : public RenderTest {
protected:
  // Draws with FibrePass alone onto white, with a look that keeps every copy black and
  // full width: what is measured is where the copies are, not how they fade.
  static RgbaImage draw_flat(std::span<const draw::RibbonSet> fields, const Camera& cam, FibrePassStats* stats = nullptr) {
    FibrePass pass;
    EXPECT_TRUE(pass.init().has_value());
    pass.look.far_ink = pass.look.near_ink = glm::vec3(0.0f);
    pass.look.far_opacity = 1.0f;
    pass.look.far_width = 1.0f;
    pass.look.lighten_power = 1000.0f;
    pass.look.near_fade = 1e-4f;
    OffscreenTarget target;
    EXPECT_TRUE(target.create(kSize.x, kSize.y).has_value());
    target.bind();
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    pass.reset_frame_stats();
    pass.sync(fields);
    pass.draw(fields, cam, kSize);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    if (stats) *stats = pass.stats();
    return {kSize.x, kSize.y, target.read_rgba()};
  }
};

TEST(FibreCopies, AreTheLayerCopiesOfDepthLift) {
  // fibre_copy_shift (mirrored by shaders/fibre.vert) places the same copies as
  // synth::stroke_layer_shift over the layers, the window starting at max(camera, 0).
  Rng r(3);
  for (int trial = 0; trial < 500; ++trial) {
    const float h = float(r.uniform(0.5, 30.0));
    const int L = 1 + int(r.uniform(0.0, 6.0));
    const float z = float(r.uniform(-2.0 * h, 3.0 * h));
    const float cam = trial % 3 == 0 ? -float(r.uniform(0.0, 50.0)) : float(r.uniform(0.0, 200.0));
    const float w0 = std::max(cam, 0.0f);
    std::vector<float> ours;
    for (int k = 0; k < L; ++k) ours.push_back(z + fibre_copy_shift(z, k, cam, h, L, true));
    std::vector<float> theirs;
    for (int l = 0; l < L; ++l) theirs.push_back(z + synth::stroke_layer_shift(z, l, w0, h, L));
    std::sort(theirs.begin(), theirs.end());
    ASSERT_TRUE(std::is_sorted(ours.begin(), ours.end()));
    for (int k = 0; k < L; ++k) {
      // Copy k lies in slab k of the window.
      EXPECT_GE(ours[std::size_t(k)], w0 + float(k) * h - 1e-3f * h);
      EXPECT_LT(ours[std::size_t(k)], w0 + float(k + 1) * h + 1e-3f * h);
      // A copy exactly on a slab boundary may sit on either side of it in float.
      const float d = std::abs(ours[std::size_t(k)] - theirs[std::size_t(k)]);
      EXPECT_TRUE(d < 1e-3f * h || std::abs(d - float(L) * h) < 1e-3f * h) << "trial " << trial << " k " << k;
    }
  }
  EXPECT_EQ(fibre_copy_shift(3.0f, 2, 10.0f, 5.0f, 4, false), 0.0f);
  EXPECT_EQ(fibre_copy_shift(3.0f, 2, 10.0f, 0.0f, 4, true), 0.0f);
  EXPECT_EQ(fibre_copy_shift(3.0f, 2, 10.0f, 5.0f, 0, true), 0.0f);
}

TEST_F(FibreRenderTest, GoldenFibreField) {
  // Inside the field (eye at field depth 10 of a 20-deep period, 4 layers): near fibres
  // wide, coloured, black-outlined; far ones thin, pale and grey.
  const auto strokes = fibre_field(160, 11);
  const Camera cam = camera_at(10.0f);
  draw::RibbonSet f{1, 1, strokes, facing_frame(20.0f), kH, 4, true};
  Renderer r;
  ASSERT_TRUE(r.init().has_value());
  const RgbaImage img = render(r, fibre_frame(cam, f));
  EXPECT_EQ(r.stats().fibres.fields_drawn, 1u);
  EXPECT_EQ(r.stats().fibres.strokes_drawn, 160u);
  EXPECT_EQ(r.stats().fibres.instances, 640u);
  EXPECT_EQ(r.stats().fibres.uploads, 1u);
  EXPECT_TRUE(r.stats().shapes_rendered);
  check_golden("fibre_field", img);
}

TEST_F(FibreRenderTest, NearStrokeIsDarkerAndMoreOpaqueThanTheSameStrokeFarAway) {
  // One layer, the eye at field depth 10: a stroke 4 units ahead, and the same stroke
  // scaled about the eye to 18 units ahead (same size on screen, before the distance
  // thinning), each drawn alone.
  const Camera cam = camera_at(10.0f);
  const glm::mat4 frame = facing_frame(20.0f);
  const glm::vec4 red{0.8f, 0.1f, 0.1f, 1.0f};
  auto scaled = [&](float rel) {
    const float k = rel / 4.0f;
    return std::vector<synth::Stroke3D>{
        line({-1.2f * k, -0.3f * k, 10.0f + rel}, {1.2f * k, -0.3f * k, 10.0f + rel}, red, 0.25f * k)};
  };
  const auto near = scaled(4.0f), far = scaled(18.0f);
  const std::vector<synth::Stroke3D> none;
  draw::RibbonSet fn{1, 1, near, frame, kH, 1, true}, ff{1, 2, far, frame, kH, 1, true};
  const RgbaImage img_near = render_once(fibre_frame(cam, fn));
  const RgbaImage img_far = render_once(fibre_frame(cam, ff));
  draw::Frame blank;
  blank.size = kSize;
  const RgbaImage paper = render_once(blank);
  const glm::vec2 c = project_px(cam, frame, {0.0f, -0.3f, 14.0f});
  ASSERT_NEAR(glm::distance(c, project_px(cam, frame, {0.0f, -0.3f * 4.5f, 28.0f})), 0.0f, 0.5f);
  // Centre: the stroke's own red near, lightened toward white far away.
  const glm::vec3 cn = at(img_near, c), cf = at(img_far, c);
  EXPECT_GT(cn.r, cn.g + 0.3f) << "near centre " << cn.r << " " << cn.g;
  EXPECT_GT(lum(cf), lum(cn) + 0.2f);
  // Outline: black near, much lighter far away.
  const float dn = darkest(img_near, c, 12), df = darkest(img_far, c, 12);
  EXPECT_LT(dn, 0.15f);
  EXPECT_GT(df, dn + 0.3f);
  // Opacity and width: far away it changes the paper much less.
  const float on = difference(img_near, paper, c, 12), of = difference(img_far, paper, c, 12);
  EXPECT_GT(on, 4.0f * of) << "near " << on << " far " << of;
  EXPECT_GT(of, 0.0f) << "the far stroke is faint, not gone";
}

TEST_F(FibreRenderTest, MovingForwardByOnePeriodIsSeamless) {
  const auto strokes = fibre_field(160, 11);
  draw::RibbonSet f{1, 1, strokes, facing_frame(20.0f), kH, 4, true};
  Renderer r;
  ASSERT_TRUE(r.init().has_value());
  const Camera a = camera_at(10.0f), b = camera_at(10.0f - kH), half = camera_at(10.0f - 0.5f * kH);
  const RgbaImage ia = render(r, fibre_frame(a, f));
  const RgbaImage ib = render(r, fibre_frame(b, f));
  const RgbaImage ih = render(r, fibre_frame(half, f));
  ASSERT_TRUE(write_png(artifact("bs_fibre_forward_h.png"), ib.width, ib.height, ib.pixels).has_value());
  test::ImageCompareSettings s;
  s.channel_threshold = 10;
  s.max_differing_fraction = 0.002;
  s.max_mean_abs_error = 0.5;
  s.diff_path = artifact("bs_fibre_forward_h.diff.png");
  const auto same = test::compare_images(ib, ia, s);
  EXPECT_TRUE(same.passed) << same.message;
  // Half a period is a different picture (the test can tell pictures apart).
  s.diff_path.clear();
  const auto other = test::compare_images(ih, ia, s);
  EXPECT_FALSE(other.passed);
  EXPECT_GT(other.differing_fraction, 0.03);
}

TEST_F(FibreRenderTest, StrokeBehindTheCameraMovesToTheDeepestLayer) {
  // Eye at field depth 10, h = 20, 4 layers: window [10, 90). A stroke at depth 9 (just
  // behind the eye) has copies at 29, 49, 69 and, moved from behind the camera, 89.
  const Camera cam = camera_at(10.0f);
  const glm::mat4 frame = facing_frame(20.0f);
  const std::vector<synth::Stroke3D> strokes{line({-2, -6, 9}, {2, -6, 9}, glm::vec4(0, 0, 0, 1), 1.0f)};
  draw::RibbonSet f{1, 1, strokes, frame, kH, 4, true};
  FibrePassStats stats;
  const RgbaImage img = draw_flat(std::span<const draw::RibbonSet>(&f, 1), cam, &stats);
  ASSERT_TRUE(write_png(artifact("bs_fibre_behind.png"), img.width, img.height, img.pixels).has_value());
  EXPECT_EQ(stats.instances, 4u);
  for (float z : {29.0f, 49.0f, 69.0f, 89.0f})
    EXPECT_LT(darkest(img, project_px(cam, frame, {0, -6, z}), 1), 0.3f) << "copy at " << z;
  // Nothing beyond the window (109), nothing between the copies.
  EXPECT_GT(darkest(img, project_px(cam, frame, {0, -6, 109}), 0), 0.95f);
  EXPECT_GT(darkest(img, project_px(cam, frame, {0, -6, 37}), 0), 0.95f);
  // Through the Renderer (the real fade): the deepest copy is faint but drawn.
  draw::Frame blank;
  blank.size = kSize;
  const RgbaImage paper = render_once(blank);
  const RgbaImage real = render_once(fibre_frame(cam, f));
  EXPECT_GT(difference(real, paper, project_px(cam, frame, {0, -6, 89}), 3), 0.05f);
}

TEST_F(FibreRenderTest, WrapOffDrawsExactlyOneCopyAsGiven) {
  // Eye in front of the field (field depth -10): strokes at depth 5.
  const Camera cam = camera_at(10.0f);
  const glm::mat4 frame = facing_frame(0.0f);
  const std::vector<synth::Stroke3D> strokes{line({-2, -3, 5}, {2, -3, 5}, glm::vec4(0, 0, 0, 1), 0.5f),
                                             line({-2, 3, 5}, {2, 3, 5}, glm::vec4(0, 0, 0, 1), 0.5f)};
  draw::RibbonSet flat{1, 1, strokes, frame, kH, 4, false};
  FibrePassStats stats;
  const RgbaImage img = draw_flat(std::span<const draw::RibbonSet>(&flat, 1), cam, &stats);
  EXPECT_EQ(stats.instances, 2u);
  EXPECT_EQ(stats.layers, 1u);
  EXPECT_LT(darkest(img, project_px(cam, frame, {0, -3, 5}), 1), 0.3f);
  EXPECT_LT(darkest(img, project_px(cam, frame, {0, 3, 5}), 1), 0.3f);
  EXPECT_GT(darkest(img, project_px(cam, frame, {0, -3, 25}), 1), 0.95f);
  // With wrap the copy one period deeper is there (the check above can fail).
  draw::RibbonSet wrapped = flat;
  wrapped.wrap = true;
  const RgbaImage img2 = draw_flat(std::span<const draw::RibbonSet>(&wrapped, 1), cam, &stats);
  EXPECT_EQ(stats.instances, 8u);
  EXPECT_LT(darkest(img2, project_px(cam, frame, {0, -3, 25}), 1), 0.3f);
  // The preview through the Renderer is the full material: black outline, coloured middle.
  const std::vector<synth::Stroke3D> green{line({-2, 0, 5}, {2, 0, 5}, glm::vec4(0.1f, 0.6f, 0.1f, 1), 0.8f)};
  draw::RibbonSet preview{2, 1, green, frame, kH, 1, false};
  const RgbaImage ip = render_once(fibre_frame(cam, preview));
  const glm::vec2 c = project_px(cam, frame, {0, 0, 5});
  const glm::vec3 mid = at(ip, c);
  EXPECT_GT(mid.g, mid.r + 0.2f);
  EXPECT_LT(darkest(ip, c, 8), 0.15f);
}

TEST_F(FibreRenderTest, BadInputIsSkippedAndTheRestIsDrawn) {
  const Camera cam = camera_at(10.0f);
  const glm::mat4 frame = facing_frame(0.0f);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const glm::vec4 black{0, 0, 0, 1};
  std::vector<synth::Stroke3D> mixed{line({-2, -3, 5}, {2, -3, 5}, black, 0.5f)};
  mixed.push_back(line({-2, 0, 5}, {2, 0, 5}, black, 0.5f));
  mixed.back().points[3].y = nan;
  mixed.push_back(synth::Stroke3D{{{0, 1, 5}}, black, 0.5f, -1});                // a dot
  mixed.push_back(synth::Stroke3D{{{1.5f, 1, 5}, {1.5f, 1, 5}}, black, 0.5f, -1});  // a dot, repeated
  mixed.push_back(line({-2, 2, 5}, {2, 2, 5}, {nan, 0, 0, 1}, 0.5f));
  mixed.push_back(line({-2, 2, 5}, {2, 2, 5}, black, 0.0f));
  mixed.push_back(line({-2, 2, 5}, {2, 2, 5}, black, std::numeric_limits<float>::infinity()));
  mixed.push_back(synth::Stroke3D{});  // no points
  mixed.push_back(line({-2, 3, 5}, {2, 3, 5}, black, 0.5f));
  const std::vector<synth::Stroke3D> empty, good{line({-2, 0, 5}, {2, 0, 5}, black, 0.5f)};
  glm::mat4 nan_frame = frame;
  nan_frame[3][1] = nan;
  glm::mat4 flat_frame = frame;
  flat_frame[2] = glm::vec4(0.0f);
  const std::vector<draw::RibbonSet> fields{
      {1, 1, {}, frame, kH, 4, true},   {2, 1, empty, frame, kH, 4, true},
      {3, 1, mixed, frame, kH, 1, true},    {3, 1, good, frame, kH, 1, true},  // repeated id
      {4, 1, good, nan_frame, kH, 4, true}, {5, 1, good, flat_frame, kH, 4, true},
      {6, 1, good, frame, 0.0f, 4, true},   {7, 1, good, frame, nan, 4, true},
      {8, 1, good, frame, kH, 0, true},     {9, 1, good, frame, -1.0f, -3, false},  // flat: fine
  };
  Renderer r;
  ASSERT_TRUE(r.init().has_value());
  draw::Frame in;
  in.size = kSize;
  in.camera = &cam;
  in.ribbons = fields;
  const RgbaImage img = render(r, in);
  const FibrePassStats& s = r.stats().fibres;
  EXPECT_EQ(s.skipped_strokes, 5u);
  EXPECT_EQ(s.duplicates, 1u);
  EXPECT_EQ(s.skipped_fields, 5u);
  EXPECT_EQ(s.fields_drawn, 2u);
  EXPECT_EQ(s.strokes_drawn, 5u);  // four of field 3 (two lines, two dots), one of field 9
  EXPECT_EQ(s.resident, 7u);       // 3 to 9 (null / empty strokes hold nothing)
  EXPECT_LT(darkest(img, project_px(cam, frame, {0, -3, 5}), 2), 0.2f);
  EXPECT_LT(darkest(img, project_px(cam, frame, {0, 3, 5}), 2), 0.2f);
  EXPECT_LT(darkest(img, project_px(cam, frame, {0, 0, 5}), 2), 0.2f);  // field 9
  EXPECT_LT(darkest(img, project_px(cam, frame, {0, 1, 5}), 2), 0.2f);  // the dots
  EXPECT_LT(darkest(img, project_px(cam, frame, {1.5f, 1, 5}), 2), 0.2f);
  // A camera with NaN: nothing drawn, no crash.
  Camera bad = cam;
  bad.yaw = nan;
  in.camera = &bad;
  render(r, in);
  EXPECT_EQ(r.stats().fibres.fields_drawn, 0u);
}

TEST_F(FibreRenderTest, BuffersAreUploadedOncePerRevisionAndFreedWithTheirId) {
  const Camera cam = camera_at(10.0f);
  const auto a = fibre_field(20, 1), b = fibre_field(30, 2);
  draw::RibbonSet fa{1, 1, a, facing_frame(20.0f), kH, 4, true}, fb{2, 1, b, facing_frame(20.0f), kH, 4, true};
  Renderer r;
  ASSERT_TRUE(r.init().has_value());
  OffscreenTarget target;
  ASSERT_TRUE(target.create(kSize.x, kSize.y).has_value());
  target.bind();
  std::vector<draw::RibbonSet> list{fa, fb};
  draw::Frame in;
  in.size = kSize;
  in.camera = &cam;
  in.ribbons = list;
  r.draw(in);
  EXPECT_EQ(r.stats().fibres.uploads, 2u);
  EXPECT_EQ(r.stats().fibres.resident, 2u);
  EXPECT_EQ(r.stats().fibres.strokes_drawn, 50u);
  r.draw(in);
  EXPECT_EQ(r.stats().fibres.uploads, 0u);
  list[1].revision = 2;
  in.ribbons = list;
  r.draw(in);
  EXPECT_EQ(r.stats().fibres.uploads, 1u);
  list.pop_back();
  in.ribbons = list;
  r.draw(in);
  EXPECT_EQ(r.stats().fibres.freed, 1u);
  EXPECT_EQ(r.stats().fibres.resident, 1u);
  EXPECT_EQ(r.stats().fibres.strokes_drawn, 20u);
  in.ribbons = {};
  r.draw(in);
  EXPECT_EQ(r.stats().fibres.freed, 1u);
  EXPECT_EQ(r.stats().fibres.resident, 0u);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(FibreRenderTest, StillPictureStaysInTheSheetAndChangesRebake) {
  const auto strokes = fibre_field(40, 5);
  Camera cam = camera_at(10.0f);
  draw::RibbonSet f{1, 1, strokes, facing_frame(20.0f), kH, 4, true};
  Renderer r;
  ASSERT_TRUE(r.init().has_value());
  OffscreenTarget target;
  ASSERT_TRUE(target.create(kSize.x, kSize.y).has_value());
  target.bind();
  auto frame = [&] {
    r.draw(fibre_frame(cam, f));
    return r.stats();
  };
  EXPECT_TRUE(frame().sheet_rebaked);
  const RenderStats still = frame();
  EXPECT_FALSE(still.sheet_rebaked);
  EXPECT_FALSE(still.shapes_rendered);
  EXPECT_EQ(still.fibres.instances, 0u);
  const RgbaImage cached{kSize.x, kSize.y, target.read_rgba()};
  f.revision = 2;
  EXPECT_TRUE(frame().sheet_rebaked) << "revision";
  EXPECT_FALSE(frame().sheet_rebaked);
  f.to_world[3][0] = 0.5f;
  EXPECT_TRUE(frame().sheet_rebaked) << "field_to_world";
  f.layers = 3;
  EXPECT_TRUE(frame().sheet_rebaked) << "layers";
  f.depth = 15.0f;
  EXPECT_TRUE(frame().sheet_rebaked) << "depth";
  f.wrap = false;
  EXPECT_TRUE(frame().sheet_rebaked) << "wrap";
  cam.yaw = 0.05f;
  EXPECT_TRUE(frame().sheet_rebaked) << "camera";
  EXPECT_FALSE(frame().sheet_rebaked);
  // The cached copy is the picture drawn: back to the first state, re-baked, same pixels.
  cam = camera_at(10.0f);
  f = draw::RibbonSet{1, 2, strokes, facing_frame(20.0f), kH, 4, true};
  EXPECT_TRUE(frame().sheet_rebaked);
  const RgbaImage again{kSize.x, kSize.y, target.read_rgba()};
  EXPECT_EQ(again.pixels, cached.pixels);
}

TEST_F(FibreRenderTest, NoDrawableFibresIsTheInkOnlyPath) {
  // Fibre entries with nothing to draw, and a camera: the same pixels as no 3D at all,
  // and no 3D pass.
  const Camera cam = camera_at(10.0f);
  const std::vector<synth::Stroke3D> empty;
  const std::vector<draw::RibbonSet> fields{{1, 1, {}, facing_frame(0.0f), kH, 4, true},
                                      {2, 1, empty, facing_frame(0.0f), kH, 4, true}};
  Stroke ink;
  for (int i = 0; i < 20; ++i) ink.samples.push_back({{0.2f + 0.03f * float(i), 0.5f}, 1.0f, 0.01 * i});
  draw::Frame plain;
  plain.size = kSize;
  plain.ink = std::span<const Stroke>(&ink, 1);
  draw::Frame with = plain;
  with.camera = &cam;
  with.ribbons = fields;
  Renderer r;
  ASSERT_TRUE(r.init().has_value());
  const RgbaImage a = render_once(plain);
  const RgbaImage b = render(r, with);
  EXPECT_FALSE(r.stats().shapes_rendered);
  EXPECT_EQ(a.pixels, b.pixels);
}

TEST_F(FibreRenderTest, OpaqueShapesHideFibresAndMembranesShowThem) {
  // A sphere between the eye and the field; a dark fibre across the view behind it.
  Camera cam;
  cam.distance = 30.0f;
  cam.aspect = float(kSize.x) / float(kSize.y);
  const glm::mat4 frame = facing_frame(-6.0f);
  const std::vector<synth::Stroke3D> strokes{line({-20, 0, 2}, {20, 0, 2}, glm::vec4(0.1f, 0.1f, 0.6f, 1), 1.2f, 24)};
  draw::RibbonSet f{1, 1, strokes, frame, kH, 1, false};
  const TriMesh ball = sphere(4.0f);
  for (float opacity : {1.0f, 0.4f}) {
    draw::MeshItem s;
    s.id = 1;
    s.mesh_revision = 1;
    s.mesh = &ball;
    s.material.color = {0.9f, 0.85f, 0.7f, opacity};
    draw::Frame in;
    in.size = kSize;
    in.camera = &cam;
    in.meshes = std::span<const draw::MeshItem>(&s, 1);
    const RgbaImage shapes_only = render_once(in);
    in.ribbons = std::span<const draw::RibbonSet>(&f, 1);
    const RgbaImage both = render_once(in);
    const glm::vec2 centre = project_px(cam, frame, {0, 0, 2});
    const glm::vec2 beside = project_px(cam, frame, {12, 0, 2});
    EXPECT_GT(difference(both, shapes_only, beside, 1), 1.0f) << "opacity " << opacity;
    if (opacity >= 1.0f)
      EXPECT_EQ(difference(both, shapes_only, centre, 2), 0.0f) << "behind an opaque shape";
    else
      EXPECT_GT(difference(both, shapes_only, centre, 2), 0.5f) << "through a membrane";
  }
}

// A fibre in front of a membrane is drawn over it (the membrane's front depth, then the
// fibres again), one behind it is seen through it, tinted; a moving camera skips the pass
// and the first still frame brings it back.
TEST_F(FibreRenderTest, FibresInFrontOfAMembraneAreDrawnOverIt) {
  Camera cam;
  cam.distance = 30.0f;
  cam.aspect = float(kSize.x) / float(kSize.y);
  const TriMesh ball = sphere(4.0f);
  draw::MeshItem s;
  s.id = 1;
  s.mesh_revision = 1;
  s.mesh = &ball;
  s.material.color = {0.9f, 0.3f, 0.3f, 0.5f};
  const glm::vec4 blue{0.1f, 0.1f, 0.6f, 1.0f};
  for (float z : {8.0f, -8.0f}) {  // world depth of the fibre: in front of / behind the sphere
    const glm::mat4 frame = facing_frame(z);
    const std::vector<synth::Stroke3D> strokes{line({-20, 0, 0}, {20, 0, 0}, blue, 1.2f, 24)};
    draw::RibbonSet f{1, 1, strokes, frame, kH, 1, false};
    draw::Frame in;
    in.size = kSize;
    in.camera = &cam;
    in.ribbons = std::span<const draw::RibbonSet>(&f, 1);
    const RgbaImage fibre_only = render_once(in);
    in.meshes = std::span<const draw::MeshItem>(&s, 1);
    const RgbaImage both = render_once(in);
    const glm::vec2 centre = project_px(cam, frame, {0, 0, 0});
    if (z > 0)
      EXPECT_LT(difference(both, fibre_only, centre, 0), 0.05f) << "in front: untinted";
    else
      EXPECT_GT(difference(both, fibre_only, centre, 0), 0.2f) << "behind: seen through the membrane";
    if (z > 0) {
      // The same frame while the camera moves: tinted (pass skipped); still again: over it.
      Renderer r;
      ASSERT_TRUE(r.init().has_value());
      (void)render(r, in);
      Camera moved = cam;
      moved.yaw += 1e-4f;
      in.camera = &moved;
      const RgbaImage moving = render(r, in);
      EXPECT_TRUE(r.stats().shapes_in_motion);
      EXPECT_GT(difference(moving, fibre_only, centre, 0), 0.1f);
      const RgbaImage still = render(r, in);
      EXPECT_TRUE(r.stats().sheet_rebaked);
      EXPECT_LT(difference(still, fibre_only, centre, 0), 0.05f);
    }
  }
}

// The README's picture of synthesized fields (synth/vector_texture_synthesis.hpp): six
// exemplars that leave most of their frame empty, each grown over its k = 4 domain and
// drawn flat from the front by the fibre pass: the fibres in ink, the exemplar's own
// strokes over them in red, its frame outlined in blue. What must show: one continuous
// field per exemplar at the exemplar's own spacing, no frame-sized clumps or gaps. Also
// checked on the pixels: every cell of a 6 x 6 grid over each panel's domain is inked.
TEST_F(FibreRenderTest, GoldenSynthesizedFields) {
  const std::vector<std::pair<const char*, synth::Exemplar>> exemplars = {
      {"parallel off-centre", synth::test::parallel_off_centre()}, {"crossing patch", synth::test::crossing_small()},
      {"curved bundle", synth::test::curved_small()},             {"dot grid", synth::test::dot_grid()},
      {"sparse fibres", synth::test::sparse_spread()},            {"single stroke", synth::test::single_stroke()}};
  const glm::ivec2 size{1200, 800};
  constexpr float kPanel = 4.4f;  // world units per panel: the domain (4 frames) and a margin
  std::vector<std::vector<synth::Stroke3D>> fields(exemplars.size());
  std::vector<draw::RibbonSet> draws;
  std::vector<glm::vec2> panel_centre;
  const glm::vec4 ink{0.09f, 0.08f, 0.07f, 1.0f}, red{0.75f, 0.12f, 0.10f, 1.0f}, blue{0.25f, 0.35f, 0.8f, 1.0f};
  for (std::size_t i = 0; i < exemplars.size(); ++i) {
    synth::VectorTextureSettings st;
    st.seed = 3;
    const auto r = synth::synthesize_vector_texture(exemplars[i].second, st);
    ASSERT_TRUE(r.has_value());
    auto& out = fields[i];
    for (const auto& s : r->strokes) {
      synth::Stroke3D t;
      for (const glm::vec2 p : s.points) t.points.push_back({p, 0.0f});
      t.color = ink;
      t.width = 0.014f;
      out.push_back(std::move(t));
    }
    for (const auto& s : exemplars[i].second.strokes) {
      synth::Stroke3D t;
      for (const glm::vec2 p : s.points) t.points.push_back({p, 0.0f});
      t.color = red;
      t.width = 0.02f;
      out.push_back(std::move(t));
    }
    const glm::vec2 lo = exemplars[i].second.frame_min, hi = exemplars[i].second.frame_max;
    synth::Stroke3D frame;
    for (const glm::vec2 c : {lo, glm::vec2(hi.x, lo.y), hi, glm::vec2(lo.x, hi.y), lo}) frame.points.push_back({c, 0.0f});
    frame.color = blue;
    frame.width = 0.012f;
    out.push_back(frame);
    // Panels in 3 columns and 2 rows, world y up (the fixtures' y); the field's z = 0 in
    // the plane z = 0, facing the camera.
    const glm::vec2 centre{(float(i % 3) - 1.0f) * kPanel, (0.5f - float(i / 3)) * kPanel};
    const glm::vec2 domain_centre = 0.5f * (r->domain_min + r->domain_max);
    glm::mat4 m(1.0f);
    m[3] = glm::vec4(centre - domain_centre, 0.0f, 1.0f);
    draws.push_back(draw::RibbonSet{std::uint32_t(i + 1), 1, out, m, 1.0f, 1, false});
    panel_centre.push_back(centre);
  }
  Camera cam;
  cam.aspect = float(size.x) / float(size.y);
  cam.distance = 2.0f * kPanel / (2.0f * std::tan(0.5f * cam.fov_y));
  // The fibre pass alone on white (the app's fibre look without the paper, which would
  // make the picture a noisy, large file).
  FibrePass pass;
  ASSERT_TRUE(pass.init().has_value());
  OffscreenTarget target;
  ASSERT_TRUE(target.create(size.x, size.y).has_value());
  target.bind();
  glClearColor(1, 1, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  pass.reset_frame_stats();
  pass.sync(draws);
  pass.draw(draws, cam, size);
  ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(pass.stats().fields_drawn, exemplars.size());
  const RgbaImage img{size.x, size.y, target.read_rgba()};
  for (std::size_t i = 0; i < exemplars.size(); ++i) {
    int empty = 0;
    for (int cj = 0; cj < 6; ++cj)
      for (int ci = 0; ci < 6; ++ci) {
        // The cell's pixel box, from the projection of its world corners.
        const glm::vec2 a = panel_centre[i] + glm::vec2(-2.0f + 4.0f * float(ci) / 6.0f, -2.0f + 4.0f * float(cj) / 6.0f);
        const glm::vec3 pa = cam.project({a, 0.0f}), pb = cam.project({a + glm::vec2(4.0f / 6.0f), 0.0f});
        const glm::ivec2 p0 = glm::ivec2(glm::min(glm::vec2(pa), glm::vec2(pb)) * glm::vec2(size));
        const glm::ivec2 p1 = glm::ivec2(glm::max(glm::vec2(pa), glm::vec2(pb)) * glm::vec2(size));
        float darkest = 1.0f;
        for (int y = p0.y + 1; y < p1.y - 1; ++y)
          for (int x = p0.x + 1; x < p1.x - 1; ++x) darkest = std::min(darkest, lum(rgb(img, glm::vec2(x, y))));
        empty += darkest > 0.45f;
      }
    EXPECT_EQ(empty, 0) << exemplars[i].first << ": cells without a fibre";
  }
  check_golden("fibre_synthesis", img);
}

}  // namespace
}  // namespace bs
