// The point pass (render/point_pass.hpp, draw/point_set.hpp) through the Renderer: discs of
// their colour and diameter facing the camera, antialiased at the rim, depth tested against
// opaque meshes and seen through translucent ones; bad input; GPU buffers by revision.
#include <cmath>
#include <limits>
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

Camera front_camera() {
  Camera c;
  c.distance = 40.0f;
  c.aspect = float(kSize.x) / float(kSize.y);
  return c;
}

glm::vec2 project_px(const Camera& c, glm::vec3 w) {
  const glm::vec3 p = c.project(w);
  return {p.x * float(kSize.x), p.y * float(kSize.y)};
}

// The pixel whose centre is nearest to px.
glm::vec3 pixel(const RgbaImage& img, glm::vec2 px) { return rgb(img, glm::floor(px)); }
float lum(glm::vec3 c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; }
glm::vec3 display(glm::vec4 linear) { return glm::vec3(linear_to_srgb(linear)); }

draw::Frame points_frame(const Camera& cam, std::span<const draw::PointSet> sets) {
  draw::Frame in;
  in.size = kSize;
  in.camera = &cam;
  in.points = sets;
  return in;
}

class PointRenderTest : public RenderTest {};

TEST_F(PointRenderTest, PointsAreDiscsOfTheirColourAndSize) {
  const Camera cam = front_camera();
  const std::vector<draw::Point> pts{{{-8, 2, 0}, {0.8f, 0.1f, 0.1f, 1.0f}, 4.0f},
                                     {{7, 1, 5}, {0.1f, 0.6f, 0.2f, 1.0f}, 2.5f},    // nearer: bigger on screen
                                     {{0, -5, 0}, {0.1f, 0.2f, 0.9f, 0.5f}, 3.0f}};  // half transparent
  const std::vector<draw::PointSet> sets{{1, 1, pts}};
  const RgbaImage paper = render_once(points_frame(cam, {}));
  const RgbaImage img = render_once(points_frame(cam, sets));
  ASSERT_TRUE(write_png(artifact("bs_points.png"), img.width, img.height, img.pixels).has_value());
  for (const draw::Point& p : pts) {
    const glm::vec2 c = project_px(cam, p.position);
    // The radius in px: the disc lies in the view plane through its centre.
    const float r = glm::length(project_px(cam, p.position + cam.right() * (0.5f * p.size)) - c);
    ASSERT_GT(r, 8.0f);
    // Inside: exactly the colour (opaque) or the colour over the paper by its opacity.
    for (glm::vec2 d : {glm::vec2(0, 0), glm::vec2(0.6f * r, 0), glm::vec2(0, -0.6f * r), glm::vec2(-0.4f * r, 0.4f * r)}) {
      const glm::vec3 got = pixel(img, c + d), bg = pixel(paper, c + d);
      const glm::vec3 expect = glm::mix(bg, display(p.color), p.color.a);
      EXPECT_LT(glm::length(got - expect), p.color.a < 1.0f ? 0.02f : 0.004f) << p.position.x << " at " << d.x << "," << d.y;
    }
    // The rim: along 16 directions the colour gives way to the paper within a pixel of r
    // (half covered at r itself).
    for (int k = 0; k < 16; ++k) {
      const float a = 6.2831853f * float(k) / 16.0f;
      const glm::vec2 dir{std::cos(a), std::sin(a)};
      float edge = -1.0f;
      for (float t = 0.0f; t < r + 4.0f; t += 0.25f) {
        const glm::vec2 q = c + dir * t;
        const glm::vec3 inside = glm::mix(pixel(paper, q), display(p.color), p.color.a);
        const float dist_to_paper = glm::length(pixel(img, q) - pixel(paper, q));
        const float full = glm::length(inside - pixel(paper, q));
        if (dist_to_paper < 0.5f * full) {
          edge = t;
          break;
        }
      }
      EXPECT_NEAR(edge, r, 1.25f) << "point " << p.position.x << " direction " << k;
      // Beyond the antialiasing margin: the paper, exactly.
      EXPECT_EQ(pixel(img, c + dir * (r + 2.0f)), pixel(paper, c + dir * (r + 2.0f)));
    }
  }
  // Between the discs nothing is drawn.
  for (glm::vec2 q : {glm::vec2(160, 40), glm::vec2(20, 220), glm::vec2(300, 120)}) EXPECT_EQ(pixel(img, q), pixel(paper, q));
}

TEST_F(PointRenderTest, ASubPixelPointIsDrawnFainterNotDropped) {
  const Camera cam = front_camera();
  // 0.05 um at 40 um: about 0.2 px across, drawn one pixel wide at a fraction of its opacity.
  const std::vector<draw::Point> tiny{{{0, 0, 0}, {0, 0, 0, 1}, 0.05f}};
  const std::vector<draw::PointSet> sets{{1, 1, tiny}};
  const RgbaImage paper = render_once(points_frame(cam, {}));
  const RgbaImage img = render_once(points_frame(cam, sets));
  const glm::vec2 c = project_px(cam, {0, 0, 0});
  float darkening = 0.0f;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const glm::vec2 q = c + glm::vec2(dx, dy);
      darkening = std::max(darkening, lum(pixel(paper, q)) - lum(pixel(img, q)));
    }
  EXPECT_GT(darkening, 0.01f) << "a visible trace";
  EXPECT_LT(darkening, 0.5f) << "fainter than a full black pixel";
}

TEST_F(PointRenderTest, OpaqueMeshesHidePointsAndMembranesShowThem) {
  const Camera cam = front_camera();
  const TriMesh ball = icosphere(3, 5.0f);
  const std::vector<draw::Point> behind{{{0, 0, -8}, {0.1f, 0.2f, 0.9f, 1.0f}, 3.0f}};
  const std::vector<draw::Point> in_front{{{0, 0, 8}, {0.1f, 0.2f, 0.9f, 1.0f}, 3.0f}};
  const glm::vec2 c = project_px(cam, {0, 0, 0});
  for (float opacity : {1.0f, 0.4f}) {
    const std::vector<draw::MeshItem> meshes{{1, 1, &ball, {{0.9f, 0.85f, 0.7f, opacity}, false}}};
    draw::Frame in = points_frame(cam, {});
    in.meshes = meshes;
    const RgbaImage ball_only = render_once(in);
    const std::vector<draw::PointSet> back{{1, 1, behind}}, front{{1, 1, in_front}};
    in.points = back;
    const RgbaImage b = render_once(in);
    in.points = front;
    const RgbaImage f = render_once(in);
    const glm::vec3 blue = display({0.1f, 0.2f, 0.9f, 1.0f});
    EXPECT_LT(glm::length(pixel(f, c) - blue), 0.004f) << "in front of the ball, opacity " << opacity;
    if (opacity >= 1.0f) {
      EXPECT_EQ(b.pixels, ball_only.pixels) << "behind an opaque ball";
    } else {
      const glm::vec3 seen = pixel(b, c);
      EXPECT_GT(glm::length(seen - pixel(ball_only, c)), 0.1f) << "seen through the membrane";
      EXPECT_GT(glm::length(seen - blue), 0.1f) << "... and tinted by it";
    }
  }
}

TEST_F(PointRenderTest, BadPointsAreSkippedAndBuffersFollowTheRevision) {
  const Camera cam = front_camera();
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  const glm::vec4 black{0, 0, 0, 1};
  const std::vector<draw::Point> mixed{{{-6, 0, 0}, black, 2.0f},   {{nan, 0, 0}, black, 2.0f},
                                       {{0, 0, 0}, {nan, 0, 0, 1}, 2.0f}, {{0, 0, 0}, black, 0.0f},
                                       {{0, 0, 0}, black, -1.0f},   {{0, 0, 0}, black, inf},
                                       {{6, 0, 0}, black, 2.0f}};
  glm::mat4 nan_frame(1.0f);
  nan_frame[3][0] = nan;
  std::vector<draw::PointSet> sets{{1, 1, mixed},
                                   {2, 1, mixed, nan_frame},
                                   {3, 1, mixed, glm::mat4(0.0f)},
                                   {1, 1, mixed},  // repeated id
                                   {4, 1, {}}};    // empty
  Renderer r;
  ASSERT_TRUE(r.init().has_value());
  const RgbaImage img = render(r, points_frame(cam, sets));
  const PointPassStats& s = r.stats().points;
  EXPECT_EQ(s.uploads, 3u);
  EXPECT_EQ(s.skipped_points, 15u);  // 5 of each set uploaded
  EXPECT_EQ(s.duplicates, 1u);
  EXPECT_EQ(s.skipped_sets, 2u);
  EXPECT_EQ(s.sets_drawn, 1u);
  EXPECT_EQ(s.points_drawn, 2u);
  EXPECT_EQ(s.resident, 3u);
  EXPECT_LT(lum(pixel(img, project_px(cam, {-6, 0, 0}))), 0.05f);
  EXPECT_LT(lum(pixel(img, project_px(cam, {6, 0, 0}))), 0.05f);
  EXPECT_GT(lum(pixel(img, project_px(cam, {0, 0, 0}))), 0.8f);

  // Moving a set is no upload (but re-bakes: it is a still set); a new revision uploads.
  sets.resize(1);
  render(r, points_frame(cam, sets));
  EXPECT_EQ(r.stats().points.freed, 2u);
  sets[0].to_world = glm::translate(glm::mat4(1.0f), glm::vec3(0, 3, 0));
  const RgbaImage moved = render(r, points_frame(cam, sets));
  EXPECT_EQ(r.stats().points.uploads, 0u);
  EXPECT_TRUE(r.stats().sheet_rebaked);
  EXPECT_LT(lum(pixel(moved, project_px(cam, {-6, 3, 0}))), 0.05f);
  render(r, points_frame(cam, sets));
  EXPECT_FALSE(r.stats().sheet_rebaked);
  EXPECT_EQ(r.stats().points.points_drawn, 0u) << "the sheet holds them";
  sets[0].revision = 2;
  render(r, points_frame(cam, sets));
  EXPECT_EQ(r.stats().points.uploads, 1u);
  // A camera with NaN: nothing drawn, no crash.
  Camera bad = cam;
  bad.yaw = nan;
  render(r, points_frame(bad, sets));
  EXPECT_EQ(r.stats().points.sets_drawn, 0u);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

}  // namespace
}  // namespace bs
