// Moving items (the `moving` flag of draw/mesh_item.hpp, draw/ribbon_set.hpp and
// draw/point_set.hpp; render/renderer.hpp, "Moving items"): drawn over the cached still
// scene every frame without re-baking it, the finished ink over them, and - where nothing
// still and translucent lies in front of them - as if everything were still: pixel for
// pixel, but for a moving mesh's antialiased rim (see MovingRenderTest::expect_as_if_still).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "mesh/tri_mesh.hpp"
#include "model/camera.hpp"
#include "render/png_io.hpp"
#include "render_fixture.hpp"
#include "sketch/stroke_ribbon.hpp"
#include "test_meshes.hpp"

namespace bs {
namespace {
using namespace test_render;

constexpr glm::ivec2 kSize{320, 240};

Camera front_camera(float distance = 40.0f) {
  Camera c;
  c.distance = distance;
  c.aspect = float(kSize.x) / float(kSize.y);
  return c;
}

glm::vec2 project_px(const Camera& c, glm::vec3 w) {
  const glm::vec3 p = c.project(w);
  return {p.x * float(kSize.x), p.y * float(kSize.y)};
}

glm::vec3 at(const RgbaImage& img, glm::vec2 px) { return rgb(img, glm::floor(px)); }
float lum(glm::vec3 c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; }
glm::mat4 at_point(glm::vec3 p) { return glm::translate(glm::mat4(1.0f), p); }

Stroke ink_line(glm::vec2 a, glm::vec2 b, float width = 0.012f) {
  Stroke s;
  s.width = width;
  for (int i = 0; i < 40; ++i) s.samples.push_back({a + (b - a) * (float(i) / 39.0f), 1.0f, 0.01 * i});
  return s;
}

synth::Stroke3D fibre_line(glm::vec3 from, glm::vec3 to, float width) {
  synth::Stroke3D s;
  for (int k = 0; k < 24; ++k) s.points.push_back(from + (to - from) * (float(k) / 23.0f));
  s.color = {0.1f, 0.1f, 0.55f, 1.0f};
  s.width = width;
  return s;
}

// Still: an opaque sphere on the left, a translucent one up on the right, a fibre behind
// the mover's path, a line of ink across the middle. The mover: an opaque cell sliding
// left to right in front of them all (over the opaque sphere, over the translucent one's
// lower edge: in front of translucent things, never behind them).
struct SlidingCell {
  TriMesh big = icosphere(3, 4.0f), glass = icosphere(3, 3.0f), cell = icosphere(3, 2.5f);
  std::vector<synth::Stroke3D> fibre{fibre_line({-20, 1, -3}, {20, 1, -3}, 0.8f)};
  std::vector<Stroke> ink{ink_line({0.1f, 0.52f}, {0.9f, 0.52f})};
  Camera cam = front_camera();
  std::vector<draw::MeshItem> meshes;
  std::vector<draw::RibbonSet> ribbons;

  SlidingCell() {
    meshes.push_back({1, 1, &big, {{0.75f, 0.35f, 0.3f, 1.0f}, false}, at_point({-8, 0, 0})});
    meshes.push_back({2, 1, &glass, {{0.3f, 0.7f, 0.35f, 0.4f}, false}, at_point({9, 5, 0})});
    meshes.push_back({3, 1, &cell, {{0.15f, 0.25f, 0.8f, 1.0f}, false}, at_point({-12, 0, 5}), {}, true});
    ribbons.push_back({1, 1, fibre, glm::mat4(1.0f), 1.0f, 1, false});
  }
  draw::MeshItem& mover() { return meshes[2]; }
  draw::Frame frame() const {
    draw::Frame in;
    in.size = kSize;
    in.camera = &cam;
    in.meshes = meshes;
    in.ribbons = ribbons;
    in.ink = ink;
    return in;
  }
};

class MovingRenderTest : public RenderTest {
protected:
  // The scene's frame with every item still, drawn by a fresh renderer.
  static RgbaImage all_still(SlidingCell& scene) {
    const bool was = scene.mover().moving;
    scene.mover().moving = false;
    RgbaImage img = render_once(scene.frame());
    scene.mover().moving = was;
    return img;
  }
  // `moving` (the scene drawn with its mover moving) against `still` (drawn still): the
  // same pixels, except on the mover's rim. A mesh's outermost pixels are antialiased
  // (partly transparent, shaders/shape.frag); drawn moving they blend over the whole still
  // scene behind them, drawn still over only what was drawn before the mover (a still
  // fibre or a farther mesh behind it comes later and fails the depth test there). The rim:
  // pixels with both the mover and the bare paper in their 3 x 3 neighbourhood, in a
  // picture of the mover alone. Everywhere else not one pixel may differ, and the whole
  // picture must pass the golden-image tolerance.
  static void expect_as_if_still(const RgbaImage& moving, const RgbaImage& still, SlidingCell& scene,
                                 const std::string& what) {
    draw::Frame bare;
    bare.size = kSize;
    const RgbaImage paper = render_once(bare);
    draw::Frame alone = bare;
    alone.camera = &scene.cam;
    alone.meshes = std::span<const draw::MeshItem>(&scene.mover(), 1);
    const RgbaImage cell = render_once(alone);
    auto covered = [&](int x, int y) {
      const std::size_t i = (std::size_t(y) * std::size_t(kSize.x) + std::size_t(x)) * 4;
      return !std::equal(&cell.pixels[i], &cell.pixels[i] + 3, &paper.pixels[i]);
    };
    std::size_t off_rim = 0, on_rim = 0;
    for (int y = 0; y < kSize.y; ++y)
      for (int x = 0; x < kSize.x; ++x) {
        const std::size_t i = (std::size_t(y) * std::size_t(kSize.x) + std::size_t(x)) * 4;
        if (std::equal(&moving.pixels[i], &moving.pixels[i] + 4, &still.pixels[i])) continue;
        bool in = false, out = false;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const int u = std::clamp(x + dx, 0, kSize.x - 1), v = std::clamp(y + dy, 0, kSize.y - 1);
            (covered(u, v) ? in : out) = true;
          }
        ++(in && out ? on_rim : off_rim);
      }
    EXPECT_EQ(off_rim, 0u) << what << ": pixels differing away from the mover's rim";
    test::ImageCompareSettings golden;  // as the golden images (tests/render/fibre_render_test.cpp)
    golden.channel_threshold = 10;
    golden.max_differing_fraction = 0.002;
    golden.max_mean_abs_error = 0.5;
    golden.diff_path = artifact("bs_moving_cell_diff.png");
    const auto cmp = test::compare_images(moving, still, golden);
    EXPECT_TRUE(cmp.passed) << what << ": " << cmp.message;
    std::printf("[ moving ] %s: %zu pixels differ, all on the mover's rim\n", what.c_str(), on_rim);
  }
};

TEST_F(MovingRenderTest, AMovingCellNeverRebakesTheSheetAndLooksAsIfStill) {
  SlidingCell scene;
  Renderer r;
  ASSERT_TRUE(r.init().has_value());
  const float ink_lum = lum(glm::vec3(linear_to_srgb(Stroke{}.color))) + 0.05f;
  bool first = true;
  for (float x : {-12.0f, -8.0f, -4.0f, 0.0f, 3.0f, 6.0f}) {
    scene.mover().model = at_point({x, 0, 5});
    const RgbaImage img = render(r, scene.frame());
    const RenderStats& s = r.stats();
    EXPECT_TRUE(s.movers_rendered);
    EXPECT_EQ(s.triangles_baked, 0u) << "no ink is baked while things move";
    EXPECT_EQ(s.ink_triangles_drawn, s.ink_triangles) << "the finished ink is drawn over the movers";
    if (first) {
      EXPECT_TRUE(s.sheet_rebaked);
      EXPECT_TRUE(s.shapes_rendered);
      EXPECT_EQ(s.shapes.shapes_drawn, 3u);
    } else {
      EXPECT_FALSE(s.sheet_rebaked) << "x " << x;
      EXPECT_FALSE(s.shapes_rendered) << "x " << x;
      EXPECT_EQ(s.shapes.shapes_drawn, 1u) << "only the mover is drawn, x " << x;
      EXPECT_EQ(s.shapes.uploads, 0u);
      EXPECT_EQ(s.fibres.strokes_drawn, 0u) << "the still fibre stays in the sheet";
    }
    first = false;
    // The picture of the same scene with nothing moving.
    ASSERT_TRUE(write_png(artifact("bs_moving_cell.png"), img.width, img.height, img.pixels).has_value());
    expect_as_if_still(img, all_still(scene), scene, "x " + std::to_string(int(x)));
    // The mover is there (blue), under the ink where the ink crosses it.
    const glm::vec2 c = project_px(scene.cam, {x, 0, 5});
    const glm::vec3 body = at(img, c + glm::vec2(0.0f, -6.0f));
    EXPECT_GT(body.b, body.r + 0.15f) << "x " << x;
    EXPECT_LT(lum(at(img, {c.x, 0.52f * float(kSize.y)})), ink_lum) << "ink over the mover, x " << x;
  }

  // The same motion with the cell not flagged as moving re-bakes the sheet every frame.
  scene.mover().moving = false;
  Renderer still;
  ASSERT_TRUE(still.init().has_value());
  for (float x : {-12.0f, -8.0f, -4.0f}) {
    scene.mover().model = at_point({x, 0, 5});
    render(still, scene.frame());
    EXPECT_TRUE(still.stats().sheet_rebaked);
    EXPECT_TRUE(still.stats().shapes_rendered);
    EXPECT_FALSE(still.stats().movers_rendered);
  }
}

TEST_F(MovingRenderTest, AStillOpaqueShapeInFrontHidesTheMover) {
  const TriMesh front = icosphere(3, 4.0f), cell = icosphere(3, 2.0f);
  const Camera cam = front_camera();
  std::vector<draw::MeshItem> meshes = {{1, 1, &front, {{0.85f, 0.8f, 0.6f, 1.0f}, false}, at_point({0, 0, 8})},
                                        {2, 1, &cell, {{0.15f, 0.25f, 0.8f, 1.0f}, false}, at_point({0, 0, 0}), {}, true}};
  draw::Frame in;
  in.size = kSize;
  in.camera = &cam;
  in.meshes = std::span<const draw::MeshItem>(meshes.data(), 1);
  const RgbaImage front_only = render_once(in);
  in.meshes = meshes;
  Renderer r;
  ASSERT_TRUE(r.init().has_value());
  // Right behind the still sphere: not a pixel of it shows.
  const RgbaImage hidden = render(r, in);
  EXPECT_TRUE(r.stats().movers_rendered);
  EXPECT_EQ(hidden.pixels, front_only.pixels);
  // Out to the right it shows beside the sphere, which still covers the rest of it.
  meshes[1].model = at_point({7, 0, 0});
  const RgbaImage beside = render(r, in);
  EXPECT_FALSE(r.stats().sheet_rebaked);
  const glm::vec3 body = at(beside, project_px(cam, {8, 0, 0}));
  EXPECT_GT(body.b, body.r + 0.15f);
  const glm::vec2 centre = project_px(cam, {0, 0, 8});
  EXPECT_EQ(at(beside, centre), at(front_only, centre));
  meshes[1].moving = false;
  EXPECT_EQ(beside.pixels, render_once(in).pixels);
}

TEST_F(MovingRenderTest, InkWrittenWhileThingsMoveIsDrawnNotBaked) {
  SlidingCell scene;
  Renderer r;
  ASSERT_TRUE(r.init().has_value());
  render(r, scene.frame());
  scene.ink.push_back(ink_line({0.3f, 0.1f}, {0.4f, 0.9f}));
  const RgbaImage appended = render(r, scene.frame());
  EXPECT_FALSE(r.stats().sheet_rebaked) << "ink does not touch the sheet while things move";
  EXPECT_EQ(r.stats().strokes_tessellated, 1u);
  EXPECT_EQ(r.stats().triangles_baked, 0u);
  expect_as_if_still(appended, all_still(scene), scene, "ink appended");
  // Undo: still no re-bake, and the stroke is gone.
  scene.ink.pop_back();
  const RgbaImage undone = render(r, scene.frame());
  EXPECT_FALSE(r.stats().sheet_rebaked);
  expect_as_if_still(undone, all_still(scene), scene, "ink undone");
}

TEST_F(MovingRenderTest, StartingOrStoppingToMoveRebakesOnce) {
  SlidingCell scene;
  scene.mover().moving = false;
  Renderer r;
  ASSERT_TRUE(r.init().has_value());
  const RgbaImage still = render(r, scene.frame());
  EXPECT_TRUE(r.stats().sheet_rebaked);
  EXPECT_FALSE(r.stats().movers_rendered);
  EXPECT_EQ(r.stats().ink_triangles_drawn, 0u);
  EXPECT_GT(r.stats().triangles_baked, 0u) << "without movers the ink is baked, as ever";
  scene.mover().moving = true;
  expect_as_if_still(render(r, scene.frame()), still, scene, "starting");
  EXPECT_TRUE(r.stats().sheet_rebaked) << "the sheet now holds the still items only";
  EXPECT_TRUE(r.stats().movers_rendered);
  const RgbaImage moving = render(r, scene.frame());
  EXPECT_FALSE(r.stats().sheet_rebaked);
  expect_as_if_still(moving, still, scene, "moving");
  scene.mover().moving = false;
  EXPECT_EQ(render(r, scene.frame()).pixels, still.pixels);
  EXPECT_TRUE(r.stats().sheet_rebaked);
  EXPECT_FALSE(r.stats().movers_rendered);
  EXPECT_EQ(render(r, scene.frame()).pixels, still.pixels);
  EXPECT_FALSE(r.stats().sheet_rebaked);
  // A mover that leaves the frame's list: the sheet goes back to holding everything.
  scene.mover().moving = true;
  render(r, scene.frame());
  scene.meshes.pop_back();
  const RgbaImage gone = render(r, scene.frame());
  EXPECT_TRUE(r.stats().sheet_rebaked);
  EXPECT_FALSE(r.stats().movers_rendered);
  EXPECT_EQ(gone.pixels, render_once(scene.frame()).pixels);
}

// The documented simplification: a mover is composited over the still translucent things
// in front of it. A cell inside a still membrane is drawn over the membrane's front wall,
// exactly as it looks alone, where drawn still it is seen through the wall, tinted.
TEST_F(MovingRenderTest, AMoverInsideAStillMembraneIsDrawnOverIt) {
  const TriMesh membrane = icosphere(3, 6.0f), cell = icosphere(3, 2.0f);
  const Camera cam = front_camera();
  std::vector<draw::MeshItem> meshes = {{1, 1, &membrane, {{0.85f, 0.75f, 0.55f, 0.5f}, false}},
                                        {2, 1, &cell, {{0.8f, 0.1f, 0.1f, 1.0f}, false}, glm::mat4(1.0f), {}, true}};
  draw::Frame in;
  in.size = kSize;
  in.camera = &cam;
  in.meshes = meshes;
  const RgbaImage moving = render_once(in);
  in.meshes = std::span<const draw::MeshItem>(meshes.data() + 1, 1);
  const RgbaImage cell_alone = render_once(in);
  in.meshes = std::span<const draw::MeshItem>(meshes.data(), 1);
  const RgbaImage membrane_alone = render_once(in);
  meshes[1].moving = false;
  in.meshes = meshes;
  const RgbaImage still = render_once(in);
  const glm::vec2 c = project_px(cam, {0, 0, 0});
  EXPECT_EQ(at(moving, c), at(cell_alone, c)) << "over the membrane's front wall";
  EXPECT_GT(glm::length(at(still, c) - at(cell_alone, c)), 0.05f) << "drawn still, it is tinted by the wall";
  // Away from the cell, the membrane as drawn still.
  const glm::vec2 side = project_px(cam, {0, 4.5f, 0});
  EXPECT_EQ(at(moving, side), at(still, side));
  EXPECT_EQ(at(moving, side), at(membrane_alone, side));
}

TEST_F(MovingRenderTest, MovingRibbonsAndPointsDoNotRebakeTheSheet) {
  const TriMesh ball = icosphere(3, 4.0f);
  const Camera cam = front_camera();
  const std::vector<synth::Stroke3D> strokes{fibre_line({-15, -4, 2}, {15, -4, 2}, 0.6f),
                                             fibre_line({-15, 4, -6}, {15, 6, -6}, 0.9f)};
  const std::vector<draw::Point> dots{{{-3, 0, 6}, {0.9f, 0.6f, 0.1f, 1.0f}, 1.2f},
                                      {{3, 0, -6}, {0.1f, 0.6f, 0.2f, 1.0f}, 1.5f}};
  std::vector<draw::MeshItem> meshes = {{1, 1, &ball, {{0.75f, 0.35f, 0.3f, 1.0f}, false}}};
  std::vector<draw::RibbonSet> ribbons = {{1, 1, strokes, glm::mat4(1.0f), 1.0f, 1, false, true}};
  std::vector<draw::PointSet> points = {{1, 1, dots, glm::mat4(1.0f), true}};
  draw::Frame in;
  in.size = kSize;
  in.camera = &cam;
  in.meshes = meshes;
  in.ribbons = ribbons;
  in.points = points;
  Renderer r;
  ASSERT_TRUE(r.init().has_value());
  for (int f = 0; f < 4; ++f) {
    const glm::mat4 shift = at_point({1.5f * float(f), 0.5f * float(f), 0});
    ribbons[0].to_world = points[0].to_world = shift;
    const RgbaImage img = render(r, in);
    EXPECT_EQ(r.stats().sheet_rebaked, f == 0) << "frame " << f;
    EXPECT_TRUE(r.stats().movers_rendered);
    EXPECT_EQ(r.stats().fibres.strokes_drawn, 2u);
    EXPECT_EQ(r.stats().points.points_drawn, 2u);
    EXPECT_EQ(r.stats().fibres.uploads + r.stats().points.uploads, f == 0 ? 2u : 0u);
    if (f > 0) {
      EXPECT_EQ(r.stats().shapes.shapes_drawn, 0u);
    }
    // Nothing translucent: the same pixels as drawn still (the opaque ball hides what is behind it).
    ribbons[0].moving = points[0].moving = false;
    EXPECT_EQ(img.pixels, render_once(in).pixels) << "frame " << f;
    ribbons[0].moving = points[0].moving = true;
  }
}

}  // namespace
}  // namespace bs
