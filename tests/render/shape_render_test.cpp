// The 3D pass (render/shape_pass.hpp) and the painted-region preview
// (render/region_preview.hpp), through the Renderer, under ES 3.0 on llvmpipe.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "core/rng.hpp"
#include "mesh/tri_mesh.hpp"
#include "render/png_io.hpp"
#include "render_fixture.hpp"
#include "test_meshes.hpp"
#include "model/camera.hpp"
#include "sketch/brush_region.hpp"
#include "sketch/stroke_ribbon.hpp"
#include "ui/ui.hpp"

namespace bs {
namespace {
using namespace test_render;

// A vessel-like tube along a gentle S curve in the XY plane, closed by flat caps:
// rings x segments x 2 triangles.
TriMesh bent_tube(int rings, int segments, float length, float radius) {
  TriMesh m;
  auto center = [&](float s) { return glm::vec3(length * (s - 0.5f), 0.12f * length * std::sin(6.2831853f * s), 0); };
  for (int i = 0; i <= rings; ++i) {
    const float s = float(i) / float(rings);
    const glm::vec3 c = center(s);
    const glm::vec3 tan = glm::normalize(center(std::min(1.0f, s + 1e-3f)) - center(std::max(0.0f, s - 1e-3f)));
    const glm::vec3 a = glm::normalize(glm::cross(tan, glm::vec3(0, 0, 1))), b = glm::cross(a, tan);
    const float r = radius * (1.0f + 0.15f * std::sin(12.0f * s));
    for (int j = 0; j < segments; ++j) {
      const float phi = 6.2831853f * float(j) / float(segments);
      const glm::vec3 n = std::cos(phi) * a + std::sin(phi) * b;
      m.positions.push_back(c + r * n);
      m.normals.push_back(n);
    }
  }
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const std::uint32_t p = std::uint32_t(i * segments + j), q = std::uint32_t(i * segments + (j + 1) % segments);
      const std::uint32_t P = p + std::uint32_t(segments), Q = q + std::uint32_t(segments);
      m.indices.insert(m.indices.end(), {p, P, q, q, P, Q});
    }
  for (int end = 0; end < 2; ++end) {
    const float s = float(end);
    const glm::vec3 tan = glm::normalize(center(std::min(1.0f, s + 1e-3f)) - center(std::max(0.0f, s - 1e-3f)));
    const glm::vec3 out = end ? tan : -tan;
    const std::uint32_t c = std::uint32_t(m.positions.size());
    m.positions.push_back(center(s));
    m.normals.push_back(out);
    const std::uint32_t ring = std::uint32_t(end * rings * segments);
    for (int j = 0; j < segments; ++j) {
      const std::uint32_t a = ring + std::uint32_t(j), b = ring + std::uint32_t((j + 1) % segments);
      if (glm::dot(glm::cross(m.positions[a] - m.positions[c], m.positions[b] - m.positions[c]), out) > 0)
        m.indices.insert(m.indices.end(), {c, a, b});
      else
        m.indices.insert(m.indices.end(), {c, b, a});
    }
  }
  return m;
}

Camera front_camera(glm::ivec2 size, float distance = 40.0f) {
  Camera c;
  c.distance = distance;
  c.aspect = float(size.x) / float(size.y);
  return c;
}

// Where a world point lands in the image (px, origin top left).
glm::vec2 project_px(const Camera& c, glm::vec3 w, glm::ivec2 size) {
  const glm::vec3 p = c.project(w);
  return {p.x * float(size.x), p.y * float(size.y)};
}

// Radius in px of a sphere at the view centre (its silhouette).
float sphere_radius_px(const Camera& c, float radius, glm::ivec2 size) {
  const float d = c.distance;
  const float angular = std::asin(radius / d);
  return std::tan(angular) / std::tan(0.5f * c.fov_y) * 0.5f * float(size.y);
}

float lum(glm::vec3 c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; }

glm::vec3 at(const RgbaImage& img, glm::vec2 px) { return rgb(img, glm::floor(px) + 0.0f); }

class ShapeRenderTest : public RenderTest {};

TEST_F(ShapeRenderTest, OpaqueSphereIsShadedTowardTheKeyLight) {
  const glm::ivec2 size{400, 400};
  const Camera cam = front_camera(size);
  const TriMesh sphere = icosphere(4, 8.0f);
  draw::MeshItem s{1, 1, &sphere, {{0.75f, 0.35f, 0.3f, 1.0f}, false}};
  draw::Frame in;
  in.size = size;
  in.camera = &cam;
  in.meshes = std::span<const draw::MeshItem>(&s, 1);
  const RgbaImage img = render_once(in);
  ASSERT_TRUE(write_png(artifact("bs_shape_opaque.png"), img.width, img.height, img.pixels).has_value());
  const glm::vec2 c = project_px(cam, glm::vec3(0), size);
  const float r = sphere_radius_px(cam, 8.0f, size);
  ASSERT_GT(r, 40.0f);
  // Upper left (toward the key light) against lower right, averaged over a few pixels so
  // that the noise does not decide.
  auto mean_lum = [&](glm::vec2 p) {
    float sum = 0;
    for (int dy = -3; dy <= 3; ++dy)
      for (int dx = -3; dx <= 3; ++dx) sum += lum(at(img, p + glm::vec2(dx, dy)));
    return sum / 49.0f;
  };
  const float lit = mean_lum(c + glm::vec2(-0.45f, -0.45f) * r);
  const float dark = mean_lum(c + glm::vec2(0.45f, 0.45f) * r);
  EXPECT_GT(lit, dark + 0.12f) << "lit " << lit << " dark " << dark;
  // It is the shape's colour (reddish), and opaque: nothing like the paper.
  const glm::vec3 mid = at(img, c);
  EXPECT_GT(mid.r, mid.g + 0.15f);
  EXPECT_GT(mid.r, mid.b + 0.15f);
  // The shading is not flat noise: a ramp from lit to dark along the diagonal, from near
  // the highlight to the far side.
  float prev = 2.0f;
  for (int k = -2; k <= 4; k += 2) {
    const float l = mean_lum(c + glm::vec2(0.15f * float(k)) * r);
    EXPECT_LT(l, prev) << "k " << k;
    prev = l;
  }
}

TEST_F(ShapeRenderTest, ContourIsADarkRingAtTheSilhouetteOnly) {
  const glm::ivec2 size{400, 400};
  const Camera cam = front_camera(size);
  const TriMesh sphere = icosphere(4, 8.0f);
  draw::MeshItem s{1, 1, &sphere, {{0.85f, 0.8f, 0.6f, 1.0f}, false}};
  draw::Frame in;
  in.size = size;
  in.camera = &cam;
  in.meshes = std::span<const draw::MeshItem>(&s, 1);
  const RgbaImage img = render_once(in);
  const glm::vec2 c = project_px(cam, glm::vec3(0), size);
  const float r = sphere_radius_px(cam, 8.0f, size);
  int rings = 0;
  for (int k = 0; k < 32; ++k) {
    const float a = 6.2831853f * float(k) / 32.0f;
    const glm::vec2 dir{std::cos(a), std::sin(a)};
    float darkest = 1.0f;
    for (float t = r - 6.0f; t <= r + 1.0f; t += 0.5f) darkest = std::min(darkest, lum(at(img, c + dir * t)));
    rings += darkest < 0.25f;
    // Inside the band: no ink (the shaded colour, never near-black).
    for (float t = 0.0f; t < r - 8.0f; t += 2.0f) ASSERT_GT(lum(at(img, c + dir * t)), 0.25f) << "angle " << a << " t " << t;
    // Outside: the paper.
    EXPECT_GT(lum(at(img, c + dir * (r + 4.0f))), 0.8f);
  }
  EXPECT_EQ(rings, 32) << "the contour should close around the silhouette";
  // About constant pixel width: the same at another zoom (the sphere half as big again).
  const Camera near_cam = front_camera(size, 28.0f);
  in.camera = &near_cam;
  const RgbaImage big = render_once(in);
  ASSERT_TRUE(write_png(artifact("bs_shape_contour.png"), big.width, big.height, big.pixels).has_value());
  auto band_px = [&](const RgbaImage& im, float rad) {
    int n = 0;
    // On the lit side (left), where the shading is far from the ink's darkness.
    for (float t = rad - 12.0f; t <= rad + 2.0f; t += 0.25f) n += lum(at(im, c - glm::vec2(t, 0.0f))) < 0.3f;
    return 0.25f * float(n);
  };
  const float w1 = band_px(img, r), w2 = band_px(big, sphere_radius_px(near_cam, 8.0f, size));
  EXPECT_GT(w1, 0.9f);
  EXPECT_LT(w1, 4.0f);
  EXPECT_NEAR(w2, w1, 1.5f) << "contour width should not scale with the zoom";
}

TEST_F(ShapeRenderTest, TransparentShapeLetsThePaperThrough) {
  const glm::ivec2 size{300, 300};
  const Camera cam = front_camera(size);
  const TriMesh sphere = icosphere(4, 8.0f);
  draw::Frame in;
  in.size = size;
  in.camera = &cam;
  const RgbaImage paper = render_once(in);
  draw::MeshItem s{1, 1, &sphere, {{0.1f, 0.3f, 0.9f, 1.0f}, false}};
  in.meshes = std::span<const draw::MeshItem>(&s, 1);
  const RgbaImage opaque = render_once(in);
  s.material.color.a = 0.35f;
  const RgbaImage glass = render_once(in);
  ASSERT_TRUE(write_png(artifact("bs_shape_transparent.png"), glass.width, glass.height, glass.pixels).has_value());
  const glm::vec2 c = project_px(cam, glm::vec3(0), size) + glm::vec2(10.0f, 10.0f);
  const glm::vec3 p = at(paper, c), o = at(opaque, c), g = at(glass, c);
  // Blue channel tells: the paper is warm, the shape blue; red tells the other way.
  EXPECT_GT(g.r, o.r + 0.1f) << "the transparent shape should let the warm paper through";
  EXPECT_LT(g.r, p.r - 0.1f) << "... but still tint it";
  EXPECT_GT(g.b, g.r) << "bluish";
  // Each pixel of the disc is a blend: between the opaque shape and the paper, channel by
  // channel (within rounding and the paper grain multiplying the shape).
  int between = 0, total = 0;
  for (int y = int(c.y) - 20; y < int(c.y) + 20; y += 4)
    for (int x = int(c.x) - 20; x < int(c.x) + 20; x += 4) {
      const glm::vec3 pp = at(paper, {x, y}), oo = at(opaque, {x, y}), gg = at(glass, {x, y});
      ++total;
      between += gg.r > std::min(pp.r, oo.r) - 0.02f && gg.r < std::max(pp.r, oo.r) + 0.02f &&
                 gg.b > std::min(pp.b, oo.b) - 0.02f && gg.b < std::max(pp.b, oo.b) + 0.02f;
    }
  EXPECT_EQ(between, total);
}

// The container picked for filling opens a see-through window: inside it the paper shows
// as if the shape were not there, outside it the shape is unchanged.
TEST_F(ShapeRenderTest, AWindowMakesTheShapeFullyTransparentLocally) {
  const glm::ivec2 size{300, 300};
  const Camera cam = front_camera(size);
  const TriMesh sphere = icosphere(4, 8.0f);
  draw::Frame in;
  in.size = size;
  in.camera = &cam;
  const RgbaImage paper = render_once(in);
  draw::MeshItem s{1, 1, &sphere, {{0.1f, 0.3f, 0.9f, 0.6f}, false}};
  in.meshes = std::span<const draw::MeshItem>(&s, 1);
  const RgbaImage whole = render_once(in);
  s.material.window = glm::vec4(0.0f, 0.0f, 8.0f, 5.0f);  // on the front of the sphere, facing the camera
  const RgbaImage open = render_once(in);
  ASSERT_TRUE(write_png(artifact("bs_shape_window.png"), open.width, open.height, open.pixels).has_value());
  // At the centre the front wall is gone and only the back wall (16 away from the window's
  // centre) tints the paper: closer to the paper than the two walls were.
  const glm::vec2 c = project_px(cam, glm::vec3(0), size);
  EXPECT_LT(glm::length(at(open, c) - at(paper, c)), glm::length(at(whole, c) - at(paper, c)) - 0.03f);
  const glm::vec2 far = project_px(cam, glm::vec3(0.0f, 7.9f, -1.0f), size);
  EXPECT_LT(glm::length(at(open, far) - at(whole, far)), 0.02f) << "outside the window nothing changes";
  // A window around the whole sphere leaves only the paper.
  s.material.window = glm::vec4(0.0f, 0.0f, 0.0f, 20.0f);
  const RgbaImage gone = render_once(in);
  EXPECT_LT(glm::length(at(gone, c) - at(paper, c)), 0.01f);
  // A non-finite window is ignored.
  s.material.window = glm::vec4(std::numeric_limits<float>::quiet_NaN(), 0.0f, 0.0f, 5.0f);
  EXPECT_EQ(render_once(in).pixels, whole.pixels);
}

TEST_F(ShapeRenderTest, NestedShapesShowThroughTheirContainer) {
  const glm::ivec2 size{320, 320};
  const Camera cam = front_camera(size, 50.0f);
  const TriMesh vessel = icosphere(4, 12.0f);
  const TriMesh cell = icosphere(3, 3.5f, {0.0f, 0.0f, 2.0f});
  const glm::vec2 c = project_px(cam, glm::vec3(0, 0, 2.0f), size);
  std::vector<draw::MeshItem> shapes = {{1, 1, &vessel, {{0.85f, 0.75f, 0.55f, 0.35f}, false}},
                                   {2, 1, &cell, {{0.8f, 0.08f, 0.08f, 1.0f}, false}}};
  draw::Frame in;
  in.size = size;
  in.camera = &cam;
  in.meshes = std::span<const draw::MeshItem>(shapes.data(), 1);
  const RgbaImage vessel_only = render_once(in);
  in.meshes = shapes;
  const RgbaImage both = render_once(in);
  ASSERT_TRUE(write_png(artifact("bs_shape_nested.png"), both.width, both.height, both.pixels).has_value());
  in.meshes = std::span<const draw::MeshItem>(shapes.data() + 1, 1);
  const RgbaImage cell_only = render_once(in);
  const glm::vec3 v = at(vessel_only, c), b = at(both, c), k = at(cell_only, c);
  EXPECT_GT(b.r - b.g, v.r - v.g + 0.15f) << "the red cell should show through the vessel";
  // ... seen THROUGH the vessel's front wall: tinted by it, not drawn on top of it.
  EXPECT_GT(glm::length(b - k), 0.04f);

  // A transparent cell inside: still visible, still behind the front wall, and the list
  // order does not matter (the layer sort decides).
  shapes[1].material.color.a = 0.6f;
  in.meshes = shapes;
  const RgbaImage glass_cell = render_once(in);
  std::vector<draw::MeshItem> reversed = {shapes[1], shapes[0]};
  in.meshes = reversed;
  const RgbaImage glass_cell_reversed = render_once(in);
  EXPECT_EQ(glass_cell.pixels, glass_cell_reversed.pixels);
  in.meshes = std::span<const draw::MeshItem>(shapes.data() + 1, 1);
  const RgbaImage glass_cell_alone = render_once(in);
  const glm::vec3 g = at(glass_cell, c), ga = at(glass_cell_alone, c);
  EXPECT_GT(g.r - g.g, v.r - v.g + 0.1f);
  // The vessel's front wall (warm, light) is composited last: the cell looks lighter and
  // less saturated through it than alone on the paper.
  EXPECT_LT((g.r - g.g), (ga.r - ga.g) - 0.03f);
}

TEST_F(ShapeRenderTest, MeshesUploadOnlyWhenTheirRevisionChanges) {
  const glm::ivec2 size{256, 256};
  Camera cam = front_camera(size);
  const TriMesh a = icosphere(3, 6.0f, {-6, 0, 0});
  const TriMesh b = icosphere(2, 4.0f, {7, 0, 0});
  std::vector<draw::MeshItem> shapes = {{10, 1, &a, {{0.9f, 0.3f, 0.3f, 0.6f}, false}},
                                   {20, 5, &b, {{0.3f, 0.3f, 0.9f, 1.0f}, false}}};
  Renderer r;
  ASSERT_TRUE(r.init().has_value());
  draw::Frame in;
  in.size = size;
  in.camera = &cam;
  in.meshes = shapes;
  const RgbaImage first = render(r, in);
  EXPECT_EQ(r.stats().shapes.uploads, 2u);
  EXPECT_EQ(r.stats().shapes.resident, 2u);
  EXPECT_TRUE(r.stats().shapes_rendered);
  EXPECT_EQ(r.stats().shapes.shapes_drawn, 2u);
  EXPECT_EQ(r.stats().shapes.triangles, a.triangle_count() + b.triangle_count());
  EXPECT_EQ(r.stats().shapes.layers, 3u);  // transparent: back + front; opaque: front

  // Nothing changed: no upload, and the sheet already has the shapes.
  const RgbaImage same = render(r, in);
  EXPECT_EQ(r.stats().shapes.uploads, 0u);
  EXPECT_FALSE(r.stats().shapes_rendered);
  EXPECT_EQ(same.pixels, first.pixels);

  // The camera moves: drawn again, still no upload.
  cam.orbit({0.05f, 0.02f});
  const RgbaImage moved = render(r, in);
  EXPECT_EQ(r.stats().shapes.uploads, 0u);
  EXPECT_TRUE(r.stats().shapes_rendered);
  EXPECT_NE(moved.pixels, first.pixels);

  // A colour or highlight change redraws without uploading.
  shapes[0].material.highlighted = true;
  render(r, in);
  EXPECT_EQ(r.stats().shapes.uploads, 0u);
  EXPECT_TRUE(r.stats().shapes_rendered);

  // A new revision of one mesh: one upload.
  shapes[1].mesh_revision = 6;
  render(r, in);
  EXPECT_EQ(r.stats().shapes.uploads, 1u);

  // A shape disappears: its buffers go.
  in.meshes = std::span<const draw::MeshItem>(shapes.data(), 1);
  render(r, in);
  EXPECT_EQ(r.stats().shapes.freed, 1u);
  EXPECT_EQ(r.stats().shapes.resident, 1u);
  EXPECT_EQ(r.stats().shapes.uploads, 0u);
  // It comes back: uploaded again (its buffers were freed).
  in.meshes = shapes;
  render(r, in);
  EXPECT_EQ(r.stats().shapes.uploads, 1u);

  // No camera: no 3D pass, meshes kept while listed; all gone with an empty list.
  in.camera = nullptr;
  render(r, in);
  EXPECT_FALSE(r.stats().shapes.shapes_drawn);
  EXPECT_EQ(r.stats().shapes.resident, 2u);
  in.meshes = {};
  render(r, in);
  EXPECT_EQ(r.stats().shapes.resident, 0u);
  EXPECT_EQ(r.stats().shapes.freed, 2u);
}

TEST_F(ShapeRenderTest, BadMeshesHaveADefinedOutcome) {
  const glm::ivec2 size{200, 200};
  const Camera cam = front_camera(size);
  draw::Frame in;
  in.size = size;
  in.camera = &cam;
  const RgbaImage paper = render_once(in);

  TriMesh out_of_range = icosphere(1, 6.0f);
  out_of_range.indices[7] = 100000;
  TriMesh no_normals = icosphere(3, 6.0f);
  no_normals.normals.clear();
  TriMesh with_nan = icosphere(2, 6.0f);
  with_nan.positions[3] = glm::vec3(std::numeric_limits<float>::quiet_NaN());
  TriMesh ragged = icosphere(1, 6.0f);
  ragged.indices.pop_back();  // not a multiple of 3
  const TriMesh empty;
  std::vector<draw::MeshItem> shapes = {{1, 1, &out_of_range, {{1, 0, 0, 1}, false}},
                                   {2, 1, &empty, {{1, 0, 0, 1}, false}},
                                   {3, 1, nullptr, {{1, 0, 0, 1}, false}}};
  in.meshes = shapes;
  Renderer r;
  ASSERT_TRUE(r.init().has_value());
  const RgbaImage refused = render(r, in);
  EXPECT_EQ(r.stats().shapes.rejected, 1u);
  EXPECT_EQ(r.stats().shapes.shapes_drawn, 0u);
  EXPECT_EQ(refused.pixels, paper.pixels);

  // Normals recomputed: the same picture, within the difference between exact and
  // area-weighted normals of an icosphere.
  TriMesh with_normals = icosphere(3, 6.0f);
  draw::MeshItem s{4, 1, &with_normals, {{0.5f, 0.7f, 0.4f, 1.0f}, false}};
  in.meshes = std::span<const draw::MeshItem>(&s, 1);
  const RgbaImage exact = render_once(in);
  s.mesh = &no_normals;
  const RgbaImage computed = render_once(in);
  auto cmp = test::compare_images(computed, exact, {40, 0.03, 2.0, artifact("bs_shape_normals_diff.png")});
  EXPECT_TRUE(cmp.passed) << cmp.message;

  // NaN vertex, ragged index list, a degenerate model matrix and a NaN colour: no crash.
  std::vector<draw::MeshItem> odd = {{5, 1, &with_nan, {{0.5f, 0.5f, 0.5f, 0.5f}, false}},
                                {6, 1, &ragged, {{0.5f, 0.5f, 0.5f, 1.0f}, false}},
                                {7, 1, &with_normals, {{0.5f, 0.5f, 0.5f, 1.0f}, false}, glm::mat4(0.0f)},
                                {8, 1, &with_normals, {{std::nanf(""), 0.5f, 0.5f, std::nanf("")}, false}},
                                {5, 1, &with_nan, {{0.5f, 0.5f, 0.5f, 0.5f}, false}}};  // repeated id
  in.meshes = odd;
  render(r, in);
  EXPECT_EQ(r.stats().shapes.duplicates, 1u);
  EXPECT_EQ(r.stats().shapes.shapes_drawn, 2u);  // the flattened and the NaN-alpha shapes skipped
}

TEST_F(ShapeRenderTest, InkStaysOnTopOfTheShapes) {
  const glm::ivec2 size{300, 300};
  const Camera cam = front_camera(size);
  const TriMesh sphere = icosphere(4, 8.0f);
  draw::MeshItem s{1, 1, &sphere, {{0.9f, 0.9f, 0.9f, 1.0f}, false}};
  Stroke ink;
  ink.width = 0.02f;
  for (int i = 0; i < 40; ++i) ink.samples.push_back({{0.1f + 0.8f * float(i) / 39.0f, 0.5f}, 1.0f, 0.01 * i});
  draw::Frame in;
  in.size = size;
  in.camera = &cam;
  in.meshes = std::span<const draw::MeshItem>(&s, 1);
  in.ink = std::span<const Stroke>(&ink, 1);
  Renderer r;
  ASSERT_TRUE(r.init().has_value());
  const RgbaImage img = render(r, in);
  const glm::vec2 c = project_px(cam, glm::vec3(0), size);
  const float ink_lum = lum(glm::vec3(linear_to_srgb(Stroke{}.color))) + 0.03f;
  EXPECT_LT(lum(at(img, {c.x + 20.0f, 150.0f})), ink_lum) << "ink over the sphere";
  EXPECT_GT(lum(at(img, {c.x + 20.0f, 170.0f})), 0.4f) << "the sphere next to it";
  // An appended stroke goes onto the baked sheet, shapes not re-drawn.
  std::vector<Stroke> two = {ink, ink};
  for (auto& p : two[1].samples) p.pos.y = 0.6f;
  in.ink = two;
  const RgbaImage appended = render(r, in);
  EXPECT_FALSE(r.stats().shapes_rendered);
  EXPECT_GT(r.stats().triangles_baked, 0u);
  EXPECT_LT(lum(at(appended, {c.x + 20.0f, 180.0f})), ink_lum);
  EXPECT_EQ(appended.pixels, render_once(in).pixels) << "incremental bake must equal a fresh frame";
}

std::vector<BrushStamp> line_of_stamps(glm::vec2 a, glm::vec2 b, float radius, bool erase = false) {
  const glm::vec2 pts[2] = {a, b};
  return stamps_from_samples(pts, {}, radius, 0.0f, erase);
}

TEST_F(ShapeRenderTest, RegionPreviewTintsPaintAndNotErase) {
  const glm::ivec2 size{480, 300};
  const float aspect = float(size.x) / float(size.y);
  // A band across the view (view-height units), the middle carved out by an eraser.
  std::vector<BrushStamp> stamps = line_of_stamps({0.3f, 0.5f}, {1.3f, 0.5f}, 0.08f);
  const std::size_t painted = stamps.size();
  auto erase = line_of_stamps({0.8f, 0.4f}, {0.8f, 0.6f}, 0.05f, true);
  stamps.insert(stamps.end(), erase.begin(), erase.end());
  draw::Frame in;
  in.size = size;
  const RgbaImage paper = render_once(in);
  in.region.stamps = stamps;
  in.region.aspect = aspect;
  in.region.color = {0.1f, 0.35f, 0.9f, 0.4f};
  Renderer r;
  ASSERT_TRUE(r.init().has_value());
  const RgbaImage img = render(r, in);
  ASSERT_TRUE(write_png(artifact("bs_region_preview.png"), img.width, img.height, img.pixels).has_value());
  EXPECT_TRUE(r.stats().region.rebuilt);
  EXPECT_EQ(r.stats().region.stamps_drawn, stamps.size());
  auto px = [&](glm::vec2 uv) { return glm::vec2(uv.x / aspect * float(size.x), uv.y * float(size.y)); };
  // Painted: tinted blue, well inside the band.
  for (float u : {0.4f, 0.6f, 1.0f, 1.2f}) {
    const glm::vec3 p = at(img, px({u, 0.5f})), q = at(paper, px({u, 0.5f}));
    EXPECT_GT(p.b - p.r, q.b - q.r + 0.2f) << "u " << u;
  }
  // Erased middle and outside the band: the paper, exactly.
  for (glm::vec2 uv : {glm::vec2(0.8f, 0.5f), glm::vec2(0.8f, 0.47f), glm::vec2(0.6f, 0.7f), glm::vec2(0.1f, 0.5f)})
    EXPECT_EQ(at(img, px(uv)), at(paper, px(uv))) << uv.x << "," << uv.y;
  // A darker edge along the boundary: the band's top edge (v = 0.42), scanned down.
  const float edge_y = 0.42f * float(size.y);
  float edge_min = 1.0f;
  for (float y = edge_y - 2.0f; y < edge_y + 4.0f; y += 0.5f)
    edge_min = std::min(edge_min, lum(at(img, {px({0.5f, 0.5f}).x, y})));
  EXPECT_LT(edge_min, lum(at(img, px({0.5f, 0.5f}))) - 0.05f);
  // The boundary between two stamps is one smooth line, not scallops: along the top edge
  // the first tinted row varies by at most a pixel.
  int lo = 1 << 30, hi = -1;
  for (float u = 0.4f; u < 0.7f; u += 0.01f) {
    const float x = px({u, 0.0f}).x;
    int y = int(edge_y) - 6;
    while (y < int(edge_y) + 6 && at(img, {x, float(y)}) == at(paper, {x, float(y)})) ++y;
    lo = std::min(lo, y);
    hi = std::max(hi, y);
  }
  EXPECT_LE(hi - lo, 1);

  // Appending stamps draws only them and equals a fresh render.
  auto more = line_of_stamps({0.5f, 0.8f}, {0.9f, 0.8f}, 0.05f);
  stamps.insert(stamps.end(), more.begin(), more.end());
  in.region.stamps = stamps;
  const RgbaImage appended = render(r, in);
  EXPECT_FALSE(r.stats().region.rebuilt);
  EXPECT_EQ(r.stats().region.stamps_drawn, more.size());
  EXPECT_EQ(appended.pixels, render_once(in).pixels);
  // Undoing back to the paint only: redrawn, the erased middle is tinted again.
  in.region.stamps = std::span<const BrushStamp>(stamps.data(), painted);
  const RgbaImage undone = render(r, in);
  EXPECT_TRUE(r.stats().region.rebuilt);
  const glm::vec3 m = at(undone, px({0.8f, 0.5f})), mp = at(paper, px({0.8f, 0.5f}));
  EXPECT_GT(m.b - m.r, mp.b - mp.r + 0.2f);
  // Gone when the region is committed (empty), and a new region does not show the old.
  in.region.stamps = {};
  EXPECT_EQ(render(r, in).pixels, paper.pixels);
  in.region.stamps = std::span<const BrushStamp>(more.data(), more.size());
  const RgbaImage fresh_region = render(r, in);
  EXPECT_EQ(at(fresh_region, px({0.4f, 0.5f})), at(paper, px({0.4f, 0.5f})));
  // Bad stamps are skipped.
  std::vector<BrushStamp> bad = {{{std::nanf(""), 0.5f}, 0.1f, false}, {{0.5f, 0.5f}, -1.0f, false},
                                 {{0.5f, 0.5f}, std::numeric_limits<float>::infinity(), false}};
  in.region.stamps = bad;
  EXPECT_EQ(render(r, in).pixels, paper.pixels);
}

// The kiosk's 3D budget case: a vessel (~100k triangles) holding 20 cells, all partly
// transparent, plus ink and UI, at 1280x800. Prints frame times (never asserted).
// Orbiting a big transparent vessel with cells: while the camera moves the vessel is drawn
// from its motion level of detail, the first still frame from the full mesh.
TEST_F(ShapeRenderTest, ABigMeshIsDrawnFromItsMotionMeshWhileTheCameraMoves) {
  const glm::ivec2 size{1280, 800};
  const TriMesh vessel = bent_tube(500, 100, 120.0f, 14.0f);
  ASSERT_GE(vessel.triangle_count(), 100000u);
  Rng rng(7);
  std::vector<TriMesh> cells;
  for (int i = 0; i < 20; ++i) {
    const float s = float(rng.uniform(0.05, 0.95));
    const glm::vec3 c{120.0f * (s - 0.5f), 0.12f * 120.0f * std::sin(6.2831853f * s) + float(rng.uniform(-6, 6)),
                      float(rng.uniform(-6, 6))};
    cells.push_back(icosphere(3, 3.5f, c));  // 1280 triangles
  }
  std::vector<draw::MeshItem> shapes;
  shapes.push_back({1, 1, &vessel, {{0.85f, 0.45f, 0.4f, 0.35f}, false}});
  for (std::size_t i = 0; i < cells.size(); ++i)
    shapes.push_back({std::uint32_t(10 + i), 1, &cells[i],
                      {i % 3 ? glm::vec4(0.8f, 0.12f, 0.1f, 0.8f) : glm::vec4(0.92f, 0.9f, 0.85f, 0.7f), false}});
  Camera cam;
  cam.aspect = 1.6f;
  cam.distance = 150.0f;
  cam.orbit({0.06f, 0.05f});
  ui::Ui ui;
  ui.layout(size);
  Renderer r;
  ASSERT_TRUE(r.init().has_value());
  OffscreenTarget target;
  ASSERT_TRUE(target.create(size.x, size.y).has_value());
  target.bind();
  draw::Frame in;
  in.size = size;
  in.camera = &cam;
  in.meshes = shapes;
  in.ui = &ui.draw_list();
  r.draw(in);
  glFinish();
  EXPECT_EQ(r.stats().shapes.uploads, 21u);
  EXPECT_EQ(r.stats().shapes.shapes_drawn, 21u);
  const RgbaImage img{size.x, size.y, target.read_rgba()};
  ASSERT_TRUE(write_png(artifact("bs_shape_vessel.png"), img.width, img.height, img.pixels).has_value());
  const std::size_t full = r.stats().shapes.triangles;
  EXPECT_FALSE(r.stats().shapes_in_motion);

  // Orbiting: every frame redraws the 3D pass, the vessel from its motion mesh (the cells
  // are under the LOD threshold), nothing is uploaded again.
  for (int f = 0; f < 5; ++f) {
    cam.orbit({0.002f, 0.0f});
    r.draw(in);
    EXPECT_TRUE(r.stats().shapes_rendered);
    EXPECT_TRUE(r.stats().shapes_in_motion);
    EXPECT_EQ(r.stats().shapes.uploads, 0u);
    EXPECT_LT(r.stats().shapes.triangles, full * 3 / 10);
    EXPECT_GT(r.stats().shapes.triangles, 20u * 1280u) << "cells are drawn in full";
  }
  glFinish();
  const RgbaImage moving{size.x, size.y, target.read_rgba()};
  // The camera holds still: one re-bake from the full meshes, then the sheet holds it.
  r.draw(in);
  EXPECT_TRUE(r.stats().shapes_rendered);
  EXPECT_FALSE(r.stats().shapes_in_motion);
  EXPECT_EQ(r.stats().shapes.triangles, full);
  glFinish();
  const RgbaImage still{size.x, size.y, target.read_rgba()};
  r.draw(in);
  EXPECT_FALSE(r.stats().shapes_rendered);
  // The motion picture is the same picture: a few pixels along contours and facets differ.
  test::ImageCompareSettings close;
  close.channel_threshold = 24;
  close.max_differing_fraction = 0.02;
  close.max_mean_abs_error = 1.5;
  close.diff_path = artifact("bs_shape_motion_diff.png");
  const auto cmp = test::compare_images(moving, still, close);
  EXPECT_TRUE(cmp.passed) << cmp.message;
  EXPECT_GT(cmp.differing_pixels, 0u) << "the motion mesh was not used";
  std::printf("[ motion ] %zu of %zu pixels differ by more than 24, mean error %.3f\n", cmp.differing_pixels,
              std::size_t(size.x) * std::size_t(size.y), cmp.mean_abs_error);
}

TEST_F(ShapeRenderTest, ShapesFrameIsDeterministic) {
  const glm::ivec2 size{320, 200};
  Camera cam = front_camera(size, 45.0f);
  cam.orbit({0.1f, 0.07f});
  const TriMesh vessel = bent_tube(60, 24, 40.0f, 6.0f);
  const TriMesh cell = icosphere(3, 2.5f, {3, 1, 0});
  std::vector<draw::MeshItem> shapes = {{1, 3, &vessel, {{0.85f, 0.45f, 0.4f, 0.4f}, false}},
                                   {2, 1, &cell, {{0.9f, 0.9f, 0.85f, 0.8f}, true}}};
  const std::vector<BrushStamp> stamps = line_of_stamps({0.3f, 0.3f}, {1.1f, 0.7f}, 0.05f);
  draw::Frame in;
  in.size = size;
  in.camera = &cam;
  in.meshes = shapes;
  in.region.stamps = stamps;
  in.region.aspect = 1.6f;
  const RgbaImage a = render_once(in);
  const RgbaImage b = render_once(in);
  EXPECT_EQ(a.pixels, b.pixels);
  ASSERT_TRUE(write_png(artifact("bs_shape_scene.png"), a.width, a.height, a.pixels).has_value());
  for (std::size_t i = 3; i < a.pixels.size(); i += 4) ASSERT_EQ(a.pixels[i], 255);
}

}  // namespace
}  // namespace bs
