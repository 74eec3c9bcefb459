// The scene file (io/scene_file.hpp): exact round trip, atomic saves, and a refusal
// with place and reason for every kind of bad file, hostile sizes included.
#include "io/scene_file.hpp"

#include <unistd.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/paths.hpp"
#include "core/rng.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace bs {
namespace {

const fs::path kScenes = fs::path(BIOSKETCH_TEST_DATA) / "scenes";

// ---------------------------------------------------------------------------------------
// Member-by-member comparison. Floats are compared by bit pattern: the format promises
// exact round trips, so 0.1f must come back as the same float and -0 as -0.

class Compare {
public:
  ::testing::AssertionResult result() const {
    if (m_diffs.empty()) return ::testing::AssertionSuccess();
    auto r = ::testing::AssertionFailure();
    for (const auto& d : m_diffs) r << d << "\n";
    return r;
  }

  void f(const std::string& place, float a, float b) {
    if (std::bit_cast<std::uint32_t>(a) != std::bit_cast<std::uint32_t>(b))
      diff(place, std::to_string(a) + " vs " + std::to_string(b));
  }
  void d(const std::string& place, double a, double b) {
    if (std::bit_cast<std::uint64_t>(a) != std::bit_cast<std::uint64_t>(b))
      diff(place, std::to_string(a) + " vs " + std::to_string(b));
  }
  template <class T>
  void eq(const std::string& place, const T& a, const T& b) {
    if (!(a == b)) {
      std::ostringstream s;
      if constexpr (requires(std::ostream& o, const T& t) { o << t; }) s << a << " vs " << b;
      else s << "differ";
      diff(place, s.str());
    }
  }
  template <int N>
  void v(const std::string& place, const glm::vec<N, float, glm::defaultp>& a,
         const glm::vec<N, float, glm::defaultp>& b) {
    for (int i = 0; i < N; ++i) f(place + "[" + std::to_string(i) + "]", a[i], b[i]);
  }
  bool size(const std::string& place, std::size_t a, std::size_t b) {
    if (a != b) diff(place + ".size()", std::to_string(a) + " vs " + std::to_string(b));
    return a == b;
  }

  void plane(const std::string& p, const PlaneFrame& a, const PlaneFrame& b) {
    v(p + ".origin", a.origin, b.origin);
    v(p + ".x_axis", a.x_axis, b.x_axis);
    v(p + ".y_axis", a.y_axis, b.y_axis);
  }

  void document(const Document& a, const Document& b) {
    if (size("ink", a.ink.size(), b.ink.size()))
      for (std::size_t i = 0; i < a.ink.size(); ++i) {
        const std::string p = "ink[" + std::to_string(i) + "]";
        const Stroke &x = a.ink[i], &y = b.ink[i];
        v(p + ".color", x.color, y.color);
        f(p + ".width", x.width, y.width);
        if (size(p + ".samples", x.samples.size(), y.samples.size()))
          for (std::size_t k = 0; k < x.samples.size(); ++k) {
            const std::string q = p + ".samples[" + std::to_string(k) + "]";
            v(q + ".pos", x.samples[k].pos, y.samples[k].pos);
            f(q + ".pressure", x.samples[k].pressure, y.samples[k].pressure);
            d(q + ".time", x.samples[k].time, y.samples[k].time);
          }
      }
    if (size("shapes", a.shapes.size(), b.shapes.size()))
      for (std::size_t i = 0; i < a.shapes.size(); ++i) {
        const std::string p = "shapes[" + std::to_string(i) + "]";
        const Shape &x = a.shapes[i], &y = b.shapes[i];
        eq(p + ".id", x.id, y.id);
        eq(p + ".category", int(x.category), int(y.category));
        v(p + ".color", x.color, y.color);
        eq(p + ".asset", x.asset, y.asset);
        v(p + ".asset_offset", x.asset_offset, y.asset_offset);
        eq(p + ".revision", x.revision, y.revision);
        if (size(p + ".parts", x.parts.size(), y.parts.size()))
          for (std::size_t k = 0; k < x.parts.size(); ++k) {
            const std::string q = p + ".parts[" + std::to_string(k) + "]";
            plane(q + ".frame", x.parts[k].frame, y.parts[k].frame);
            f(q + ".view_height", x.parts[k].view_height, y.parts[k].view_height);
            const BrushRegion &rx = x.parts[k].region, &ry = y.parts[k].region;
            eq(q + ".region.empty()", rx.empty(), ry.empty());
            eq(q + ".region.dropped_count()", rx.dropped_count(), ry.dropped_count());
            v(q + ".region.bounds().lo", rx.bounds().lo, ry.bounds().lo);
            v(q + ".region.bounds().hi", rx.bounds().hi, ry.bounds().hi);
            if (size(q + ".region.stamps", rx.stamps().size(), ry.stamps().size()))
              for (std::size_t s = 0; s < rx.stamps().size(); ++s) {
                const std::string r = q + ".region.stamps[" + std::to_string(s) + "]";
                v(r + ".center", rx.stamps()[s].center, ry.stamps()[s].center);
                f(r + ".radius", rx.stamps()[s].radius, ry.stamps()[s].radius);
                eq(r + ".erase", rx.stamps()[s].erase, ry.stamps()[s].erase);
              }
          }
      }
    if (size("fibres", a.fibres.size(), b.fibres.size()))
      for (std::size_t i = 0; i < a.fibres.size(); ++i) {
        const std::string p = "fibres[" + std::to_string(i) + "]";
        const FibreField &x = a.fibres[i], &y = b.fibres[i];
        eq(p + ".id", x.id, y.id);
        plane(p + ".plane", x.plane, y.plane);
        f(p + ".k", x.k, y.k);
        f(p + ".depth", x.depth, y.depth);
        eq(p + ".seed", x.seed, y.seed);
        eq(p + ".synthesized", x.synthesized, y.synthesized);
        eq(p + ".revision", x.revision, y.revision);
        v(p + ".exemplar.frame_min", x.exemplar.frame_min, y.exemplar.frame_min);
        v(p + ".exemplar.frame_max", x.exemplar.frame_max, y.exemplar.frame_max);
        if (size(p + ".exemplar.strokes", x.exemplar.strokes.size(), y.exemplar.strokes.size()))
          for (std::size_t k = 0; k < x.exemplar.strokes.size(); ++k) {
            const std::string q = p + ".exemplar.strokes[" + std::to_string(k) + "]";
            const auto &sx = x.exemplar.strokes[k], &sy = y.exemplar.strokes[k];
            v(q + ".color", sx.color, sy.color);
            f(q + ".width", sx.width, sy.width);
            if (size(q + ".points", sx.points.size(), sy.points.size()))
              for (std::size_t n = 0; n < sx.points.size(); ++n)
                v(q + ".points[" + std::to_string(n) + "]", sx.points[n], sy.points[n]);
          }
      }
    if (size("fills", a.fills.size(), b.fills.size()))
      for (std::size_t i = 0; i < a.fills.size(); ++i) {
        const std::string p = "fills[" + std::to_string(i) + "]";
        const ContainerFill &x = a.fills[i], &y = b.fills[i];
        eq(p + ".id", x.id, y.id);
        eq(p + ".container", x.container, y.container);
        eq(p + ".elements", x.elements, y.elements);
        eq(p + ".seed", x.seed, y.seed);
        eq(p + ".revision", x.revision, y.revision);
      }
    if (size("trajectories", a.trajectories.size(), b.trajectories.size()))
      for (std::size_t i = 0; i < a.trajectories.size(); ++i) {
        const std::string p = "trajectories[" + std::to_string(i) + "]";
        const Trajectory &x = a.trajectories[i], &y = b.trajectories[i];
        eq(p + ".id", x.id, y.id);
        ref(p + ".element", x.element, y.element);
        eq(p + ".event", x.event, y.event);
        eq(p + ".start", x.start, y.start);
        v(p + ".origin", x.origin, y.origin);
        eq(p + ".revision", x.revision, y.revision);
        if (size(p + ".samples", x.samples.size(), y.samples.size()))
          for (std::size_t k = 0; k < x.samples.size(); ++k) {
            const std::string q = p + ".samples[" + std::to_string(k) + "]";
            d(q + ".t", x.samples[k].t, y.samples[k].t);
            v(q + ".d", x.samples[k].d, y.samples[k].d);
          }
      }
    if (size("motions", a.motions.size(), b.motions.size()))
      for (std::size_t i = 0; i < a.motions.size(); ++i) {
        const std::string p = "motions[" + std::to_string(i) + "]";
        const RandomMotion &x = a.motions[i], &y = b.motions[i];
        eq(p + ".id", x.id, y.id);
        eq(p + ".shape", x.shape, y.shape);
        f(p + ".speed", x.speed, y.speed);
        f(p + ".range", x.range, y.range);
        eq(p + ".seed", x.seed, y.seed);
        eq(p + ".revision", x.revision, y.revision);
      }
    if (size("events", a.events.size(), b.events.size()))
      for (std::size_t i = 0; i < a.events.size(); ++i) {
        const std::string p = "events[" + std::to_string(i) + "]";
        const StoryEvent &x = a.events[i], &y = b.events[i];
        eq(p + ".id", x.id, y.id);
        eq(p + ".step", x.step, y.step);
        eq(p + ".label", x.label, y.label);
        eq(p + ".revision", x.revision, y.revision);
        eq(p + ".recorded.step", x.recorded.step, y.recorded.step);
        if (size(p + ".recorded.elements", x.recorded.elements.size(), y.recorded.elements.size()))
          for (std::size_t k = 0; k < x.recorded.elements.size(); ++k) {
            const std::string q = p + ".recorded.elements[" + std::to_string(k) + "]";
            const auto &[rx, sx] = x.recorded.elements[k];
            const auto &[ry, sy] = y.recorded.elements[k];
            ref(q + ".element", rx, ry);
            v(q + ".offset", sx.offset, sy.offset);
            for (int c = 0; c < 4; ++c) f(q + ".rotation[" + std::to_string(c) + "]", sx.rotation[c], sy.rotation[c]);
            f(q + ".scale", sx.scale, sy.scale);
            f(q + ".opacity", sx.opacity, sy.opacity);
            eq(q + ".visible", sx.visible, sy.visible);
            v(q + ".wander", sx.wander, sy.wander);
            v(q + ".velocity", sx.velocity, sy.velocity);
          }
      }
    eq("next_shape_id", a.next_shape_id, b.next_shape_id);
    eq("next_fibre_id", a.next_fibre_id, b.next_fibre_id);
    eq("next_fill_id", a.next_fill_id, b.next_fill_id);
    eq("next_trajectory_id", a.next_trajectory_id, b.next_trajectory_id);
    eq("next_motion_id", a.next_motion_id, b.next_motion_id);
    eq("next_event_id", a.next_event_id, b.next_event_id);
    eq("revision", a.revision, b.revision);
  }

  void ref(const std::string& p, const ElementRef& a, const ElementRef& b) {
    eq(p + ".shape", a.shape, b.shape);
    eq(p + ".fill", a.fill, b.fill);
    eq(p + ".clone", a.clone, b.clone);
  }

private:
  void diff(const std::string& place, const std::string& what) {
    if (m_diffs.size() < 20) m_diffs.push_back(place + ": " + what);
  }
  std::vector<std::string> m_diffs;
};

::testing::AssertionResult documents_equal(const Document& a, const Document& b) {
  Compare c;
  c.document(a, b);
  return c.result();
}

// ---------------------------------------------------------------------------------------
// A rich document: every member set to something other than its default, floats that
// have no short decimal form.

// The story of the rich document: trajectories on a shape and on a clone (that one
// attached to an event), random motions, two events (not in step order) whose recorded
// states cover shapes and clones with every member of the state set.
void add_story(Document& doc) {
  Trajectory walk;  // shape 3 along a curve drawn at uneven speed, from story step 30
  walk.id = 1;
  walk.element = {3, 0, 0};
  walk.start = 30;
  walk.origin = {-7.125f, 1.0f / 3.0f, 250.5f};
  walk.revision = 8;
  for (int i = 0; i < 20; ++i) {
    const double t = i == 0 ? 0.0 : i / 60.0 + i * i * 1e-3;
    const glm::vec3 d = i == 0 ? glm::vec3(0.0f) : glm::vec3(std::sin(0.3f * i) * 11.0f, -0.7f * i, 1e-5f * i);
    walk.samples.push_back({t, d});
  }
  doc.trajectories.push_back(walk);

  Trajectory clone_path;  // clone 7 of fill 1 (source shape 1), 12 steps after event 5
  clone_path.id = 4;
  clone_path.element = {1, 1, 7};
  clone_path.event = 5;
  clone_path.start = 12;
  clone_path.origin = {3.0f, -0.0f, 0.1f};
  clone_path.revision = 9;
  clone_path.samples = {{0.0, glm::vec3(0.0f)}, {0.1, {1.0f / 7.0f, 0.0f, 0.0f}}, {2.5, {-3.0f, 2.0f, 0.5f}}};
  doc.trajectories.push_back(clone_path);

  RandomMotion wander;
  wander.id = 1;
  wander.shape = 1;
  wander.speed = 4.0f;
  wander.range = 30.0f;
  wander.seed = 0x6261637465726961ULL ^ 1u;
  wander.revision = 10;
  doc.motions.push_back(wander);
  RandomMotion slow;
  slow.id = 3;
  slow.shape = 4;
  slow.speed = 0.1f;
  slow.range = 0.0f;  // unbounded
  slow.seed = ~std::uint64_t(0);
  slow.revision = 11;
  doc.motions.push_back(slow);

  const auto state = [](float k, bool visible) {
    ElementState s;
    s.offset = {k * 1.1f, -0.0f, k / 3.0f};
    s.rotation = glm::normalize(glm::quat(0.9f, 0.1f * k, -0.3f, 0.2f));
    s.scale = 1.0f + k / 7.0f;
    s.opacity = 0.5f + 0.01f * k;
    s.visible = visible;
    s.wander = {0.3f * k, 1e-7f, -2.0f};
    s.velocity = {-k / 9.0f, 0.25f, 1e-20f};
    return s;
  };
  StoryEvent later;  // created first, at 4 s
  later.id = 2;
  later.step = 240;
  later.label = "the white cell arrives é";
  later.revision = 12;
  later.recorded.step = 240;
  later.recorded.elements = {{{1, 0, 0}, state(1, true)},
                             {{1, 1, 0}, state(2, true)},
                             {{1, 1, 7}, state(3, false)},
                             {{3, 1, 2}, state(4, true)},
                             {{4, 0, 0}, ElementState{}}};
  doc.events.push_back(later);
  StoryEvent earlier;  // at 1.5 s
  earlier.id = 5;
  earlier.step = 90;
  earlier.revision = 13;
  earlier.recorded.step = 90;
  earlier.recorded.elements = {{{3, 0, 0}, state(5, true)}};
  doc.events.push_back(earlier);

  doc.next_trajectory_id = 5;
  doc.next_motion_id = 4;
  doc.next_event_id = 6;
}

Document rich_document() {
  Document doc;
  for (int s = 0; s < 2; ++s) {
    Stroke ink;
    ink.color = {0.1f, 0.2f + s * 0.3f, 1.0f / 3.0f, 0.75f};
    ink.width = 0.0061f + s * 1e-4f;
    for (int i = 0; i < 12; ++i)
      ink.samples.push_back({{0.1f + i * 0.0123f, 0.7f - i * 1.0f / 7.0f * 0.1f},
                             std::fmod(0.05f + i * 0.11f, 1.0f), 0.1 + 0.2 * i + 1e-13 * s});
    doc.ink.push_back(ink);
  }
  doc.ink[0].samples[0].pos.x = -0.0f;  // the sign of zero survives too
  doc.ink[0].samples[0].pressure = 0.0f;
  doc.ink[0].samples[1].pressure = 1.0f;

  Shape bacterium;  // a bundled asset: saved relative to the data root
  bacterium.id = 1;
  bacterium.category = ShapeCategory::bacterium;
  bacterium.color = category_info(ShapeCategory::bacterium).color;
  bacterium.asset = (content_path("assets") / "bacterium.glb").string();
  bacterium.asset_offset = {12.5f, -3.25f, 1e-3f};
  bacterium.revision = 1;
  doc.shapes.push_back(bacterium);

  Shape own;  // a person's own file: saved as given
  own.id = 3;
  own.category = ShapeCategory::white_cell;
  own.color = {0.86f, 0.84f, 0.76f, 0.85f};
  own.asset = "my models/cell é.glb";
  own.revision = 2;
  doc.shapes.push_back(own);

  Shape vessel;  // painted in two planes: from the front and from the side
  vessel.id = 4;
  vessel.category = ShapeCategory::vessel;
  vessel.color = {0.8f, 0.24f, 0.28f, 0.45f};
  vessel.revision = 7;
  ShapePart front;
  front.frame.origin = {1.5f, -2.25f, 0.1f};
  front.view_height = 58.3867f;  // the side part's is not recorded (0)
  for (int i = 0; i < 25; ++i)
    front.region.add_stamp({{i * 3.3f, std::sin(float(i)) * 7.0f}, 4.0f + i * 0.1f, i == 20});
  ShapePart side;
  const float c = std::cos(0.7f), s = std::sin(0.7f);
  side.frame.origin = {-10.0f, 3.0f, 5.0f};
  side.frame.x_axis = {c, 0.0f, s};
  side.frame.y_axis = {0.0f, -1.0f, 0.0f};
  for (int i = 0; i < 19; ++i) side.region.add_stamp({{-i * 2.1f, i * 0.7f}, 2.5f, false});
  vessel.parts = {front, side};
  doc.shapes.push_back(vessel);

  FibreField field;
  field.id = 2;
  field.plane.origin = {100.0f, 50.0f, -20.0f};
  field.plane.x_axis = {0.0f, 0.0f, 1.0f};
  field.plane.y_axis = {0.0f, -1.0f, 0.0f};
  field.exemplar.frame_min = {-0.5f, -0.25f};
  field.exemplar.frame_max = {30.0f, 30.125f};
  for (int k = 0; k < 3; ++k) {
    synth::ExemplarStroke st;
    st.color = {0.9f - k * 0.2f, 0.1f * k, 0.05f, 1.0f};
    st.width = 0.8f + k * 0.15f;
    for (int i = 0; i <= k + 1; ++i) st.points.push_back({i * 1.7f, k * 2.3f + i * 0.01f});
    field.exemplar.strokes.push_back(st);
  }
  field.k = 6.5f;
  field.depth = 12.75f;
  field.seed = 0xfedcba9876543210ull;
  field.synthesized = true;
  field.revision = 4;
  doc.fibres.push_back(field);

  ContainerFill fill;
  fill.id = 1;
  fill.container = 4;
  fill.elements = {1, 3};
  fill.seed = 99;
  fill.revision = 3;
  doc.fills.push_back(fill);

  add_story(doc);
  doc.next_shape_id = 5;
  doc.next_fibre_id = 3;
  doc.next_fill_id = 2;
  doc.revision = 31;
  return doc;
}

// A fresh, empty directory per test.
class SceneFiles : public ::testing::Test {
protected:
  void SetUp() override {
    m_dir = fs::temp_directory_path() /
            ("bs_document_io_" + std::to_string(::getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(m_dir);
    fs::create_directories(m_dir);
  }
  void TearDown() override { fs::remove_all(m_dir); }

  std::vector<std::string> dir_entries() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(m_dir)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }

  fs::path m_dir;
};

std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_all(const fs::path& p, std::string_view text) {
  std::ofstream out(p, std::ios::binary);
  out.write(text.data(), std::streamsize(text.size()));
}

// ---------------------------------------------------------------------------------------
// Round trip and the written form

TEST_F(SceneFiles, RichDocumentRoundTripsMemberByMember) {
  const Document doc = rich_document();
  const fs::path file = m_dir / "scene.json";
  ASSERT_TRUE(save_document(file, doc).has_value());
  auto back = load_document(file);
  ASSERT_TRUE(back.has_value()) << back.error();
  EXPECT_TRUE(documents_equal(doc, *back));
  // The helper itself sees differences (it would pass anything otherwise).
  Document changed = *back;
  changed.shapes[2].parts[1].frame.x_axis.z = std::nextafter(changed.shapes[2].parts[1].frame.x_axis.z, 2.0f);
  EXPECT_FALSE(documents_equal(doc, changed));
  changed = *back;
  changed.ink[0].samples[0].pos.x = 0.0f;  // +0 instead of -0
  EXPECT_FALSE(documents_equal(doc, changed));
  changed = *back;
  changed.events[0].recorded.elements[2].second.rotation.z =
      std::nextafter(changed.events[0].recorded.elements[2].second.rotation.z, 2.0f);
  EXPECT_FALSE(documents_equal(doc, changed));
  changed = *back;
  changed.trajectories[0].samples[7].t = std::nextafter(changed.trajectories[0].samples[7].t, 2.0);
  EXPECT_FALSE(documents_equal(doc, changed));
  // The model's own equality agrees (it sees every member, revisions included).
  EXPECT_EQ(doc, *back);
  // Writing what was read gives the same bytes.
  EXPECT_EQ(serialize_document(*back), read_all(file));
}

// Stories of every size and shape, from a seeded generator: each comes back exactly.
Document random_story_document(std::uint64_t seed) {
  Rng rng(seed);
  Document doc;
  const std::uint32_t shapes = 1 + rng.below(6);
  for (std::uint32_t i = 0; i < shapes; ++i) {
    Shape s;
    s.id = 2 * i + 1;
    s.category = ShapeCategory::bacterium;
    s.color = category_info(s.category).color;
    s.asset = "cell " + std::to_string(i) + ".glb";
    s.asset_offset = {float(rng.normal(0, 50)), float(rng.normal(0, 50)), float(rng.normal(0, 50))};
    doc.shapes.push_back(s);
  }
  doc.next_shape_id = 2 * shapes + 1;
  ContainerFill fill;
  fill.id = 1 + rng.below(100);
  fill.container = 1;
  fill.elements = {doc.shapes.back().id};
  doc.fills.push_back(fill);
  doc.next_fill_id = fill.id + 1;
  const auto any_ref = [&] {
    const std::uint32_t shape = doc.shapes[rng.below(shapes)].id;
    return rng.below(2) ? ElementRef{shape, fill.id, rng.below(1000)} : ElementRef{shape, 0, 0};
  };
  const auto vec = [&](double sigma) {
    return glm::vec3(float(rng.normal(0, sigma)), float(rng.normal(0, sigma)), float(rng.normal(0, sigma)));
  };

  const std::uint32_t events = rng.below(4);
  std::uint32_t id = 0;
  for (std::uint32_t i = 0; i < events; ++i) {
    StoryEvent e;
    e.id = id += 1 + rng.below(3);
    e.step = std::int64_t(i) * 97 + rng.below(90);
    e.recorded.step = e.step;
    std::vector<std::pair<ElementRef, ElementState>> states;
    for (std::uint32_t k = 0, n = rng.below(40); k < n; ++k) {
      ElementState st;
      st.offset = vec(20);
      st.rotation = glm::normalize(glm::quat(float(rng.normal()), float(rng.normal()), float(rng.normal()),
                                             float(rng.normal())));
      st.scale = float(rng.uniform(0.1, 3.0));
      st.opacity = float(rng.uniform());
      st.visible = rng.below(4) != 0;
      st.wander = vec(5);
      st.velocity = vec(2);
      states.push_back({any_ref(), st});
    }
    std::sort(states.begin(), states.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& st : states)
      if (e.recorded.elements.empty() || e.recorded.elements.back().first < st.first) e.recorded.elements.push_back(st);
    e.revision = rng.next_u64();
    doc.events.push_back(std::move(e));
  }
  doc.next_event_id = id + 1;

  id = 0;
  for (std::uint32_t i = 0, n = rng.below(5); i < n; ++i) {
    Trajectory t;
    t.id = id += 1 + rng.below(3);
    t.element = any_ref();
    t.event = !doc.events.empty() && rng.below(2) ? doc.events[rng.below(events)].id : 0;
    t.start = rng.below(600);
    t.origin = vec(100);
    double time = 0.0;
    t.samples.push_back({0.0, glm::vec3(0.0f)});
    for (std::uint32_t k = 0, m = rng.below(300); k < m; ++k) {
      time += rng.uniform(1e-6, 0.05);
      t.samples.push_back({time, vec(30)});
    }
    doc.trajectories.push_back(std::move(t));
  }
  doc.next_trajectory_id = id + 1 + rng.below(5);

  id = 0;
  for (const Shape& s : doc.shapes)
    if (rng.below(2)) {
      RandomMotion m;
      m.id = id += 1;
      m.shape = s.id;
      m.speed = float(rng.uniform(0, 10));
      m.range = float(rng.uniform(0, 60));
      m.seed = rng.next_u64();
      doc.motions.push_back(m);
    }
  doc.next_motion_id = id + 1;
  doc.revision = rng.next_u64();
  return doc;
}

TEST(SceneStory, RandomStoriesRoundTripExactly) {
  std::size_t states = 0, samples = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const Document doc = random_story_document(seed);
    for (const auto& e : doc.events) states += e.recorded.elements.size();
    for (const auto& t : doc.trajectories) samples += t.samples.size();
    const std::string text = serialize_document(doc);
    auto back = parse_document(text, "story.json");
    ASSERT_TRUE(back.has_value()) << "seed " << seed << ": " << back.error();
    EXPECT_TRUE(documents_equal(doc, *back)) << "seed " << seed;
    EXPECT_EQ(doc, *back) << "seed " << seed;
    EXPECT_EQ(serialize_document(*back), text) << "seed " << seed;
  }
  // The generator did make stories (not forty empty ones).
  EXPECT_GT(states, 500u);
  EXPECT_GT(samples, 2000u);
}

TEST(SceneStory, PreviousVersionLoadsWithAnEmptyStory) {
  // What the version-1 writer wrote: no story collections, no story counters.
  json j = json::parse(serialize_document(rich_document()));
  j["version"] = 1;
  for (const char* name : {"trajectories", "motions", "events", "next_trajectory_id", "next_motion_id", "next_event_id"})
    j.erase(name);
  auto back = parse_document(j.dump(), "old.json");
  ASSERT_TRUE(back.has_value()) << back.error();
  Document expected = rich_document();
  expected.trajectories.clear();
  expected.motions.clear();
  expected.events.clear();
  expected.next_trajectory_id = expected.next_motion_id = expected.next_event_id = 1;
  EXPECT_TRUE(documents_equal(expected, *back));
  EXPECT_EQ(expected, *back);
  // Saved again, it is a current file that holds the (empty) story.
  const json again = json::parse(serialize_document(*back));
  EXPECT_EQ(again.at("version"), kSceneFormatVersion);
  EXPECT_EQ(again.at("events"), json::array());
  EXPECT_EQ(again.at("next_event_id"), 1);
}

TEST(SceneStory, CurrentVersionRequiresTheStoryMembers) {
  for (const char* name : {"trajectories", "motions", "events", "next_trajectory_id", "next_motion_id", "next_event_id"}) {
    json j = json::parse(serialize_document(rich_document()));
    j.erase(name);
    const auto r = parse_document(j.dump(), "bad.json");
    ASSERT_FALSE(r.has_value()) << name;
    EXPECT_EQ(r.error(), std::string("bad.json: ") + name + ": missing");
  }
}

TEST_F(SceneFiles, NonUtf8EventLabelIsRefusedOnSave) {
  Document doc = rich_document();
  doc.events[1].label = "bad\xc3(";
  const auto r = save_document(m_dir / "scene.json", doc);
  ASSERT_FALSE(r.has_value());
  EXPECT_NE(r.error().find("events[1].label: the text is not valid UTF-8"), std::string::npos) << r.error();
  EXPECT_TRUE(dir_entries().empty());
}

TEST_F(SceneFiles, NonFiniteStoryValueIsRefusedOnSave) {
  Document doc = rich_document();
  doc.events[0].recorded.elements[3].second.velocity.y = std::numeric_limits<float>::infinity();
  auto r = save_document(m_dir / "scene.json", doc);
  ASSERT_FALSE(r.has_value());
  EXPECT_NE(r.error().find("events[0].recorded.elements[3].velocity[1]: expected a number, got null"),
            std::string::npos) << r.error();
  doc = rich_document();
  doc.trajectories[0].samples[4].t = std::numeric_limits<double>::quiet_NaN();
  r = save_document(m_dir / "scene.json", doc);
  ASSERT_FALSE(r.has_value());
  EXPECT_NE(r.error().find("trajectories[0].samples[4].t: expected a number, got null"), std::string::npos)
      << r.error();
  EXPECT_TRUE(dir_entries().empty());
}

TEST_F(SceneFiles, EmptyDocumentRoundTrips) {
  const Document doc;
  ASSERT_TRUE(save_document(m_dir / "empty.json", doc).has_value());
  auto back = load_document(m_dir / "empty.json");
  ASSERT_TRUE(back.has_value()) << back.error();
  EXPECT_TRUE(documents_equal(doc, *back));
}

TEST_F(SceneFiles, SavedFileIsJsonWithTheFormatHeader) {
  const fs::path file = m_dir / "scene.json";
  ASSERT_TRUE(save_document(file, rich_document()).has_value());
  const json j = json::parse(read_all(file));  // throws (fails the test) when not JSON
  EXPECT_EQ(j.at("format"), "bio-sketch-scene");
  EXPECT_EQ(j.at("version"), kSceneFormatVersion);
  EXPECT_EQ(j.at("shapes").size(), 3u);
  EXPECT_EQ(j.at("shapes")[2].at("parts").size(), 2u);
  EXPECT_EQ(j.at("shapes")[2].at("parts")[0].at("region").at("stamps").size(), 25u);
  EXPECT_TRUE(j.at("shapes")[2].at("asset").is_null());
  // The bundled asset is stored relative to the data root, the person's own file as given.
  EXPECT_EQ(j.at("shapes")[0].at("asset"), (json{{"path", "content/assets/bacterium.glb"}, {"base", "data_root"}}));
  EXPECT_EQ(j.at("shapes")[1].at("asset"), (json{{"path", "my models/cell é.glb"}, {"base", "as_given"}}));
  EXPECT_EQ(j.at("fills")[0].at("elements"), (json{1, 3}));
  EXPECT_EQ(j.at("fibres")[0].at("seed").get<std::uint64_t>(), 0xfedcba9876543210ull);
}

TEST_F(SceneFiles, UnknownMembersAreIgnored) {
  json j = json::parse(serialize_document(rich_document()));
  j["future_member"] = {{"nested", {1, 2, {{"deep", "x"}}}}};
  j["shapes"][2]["parts"][0]["region"]["stamps"][3]["softness"] = 0.5;
  j["shapes"][2]["parts"][0]["frame"]["skew"] = 0.0;
  j["ink"][1]["tool"] = "pencil";
  j["fibres"][0]["exemplar"]["strokes"][0]["style"] = {{"dash", {1, 2}}};
  j["fills"][0]["note"] = nullptr;
  j["trajectories"][0]["samples"][3]["pressure"] = 0.5;
  j["events"][0]["recorded"]["elements"][1]["colour"] = {1, 0, 0};
  j["motions"][1]["kind"] = "brownian";
  auto back = parse_document(j.dump(), "future.json");
  ASSERT_TRUE(back.has_value()) << back.error();
  EXPECT_TRUE(documents_equal(rich_document(), *back));
}

TEST_F(SceneFiles, PartsWithoutAViewHeightLoadAsNotRecorded) {
  // Files from before the painting view's scale was saved have none; they load with 0.
  json j = json::parse(serialize_document(rich_document()));
  EXPECT_FLOAT_EQ(j["shapes"][2]["parts"][0]["view_height"].get<float>(), 58.3867f);
  EXPECT_EQ(j["shapes"][2]["parts"][1]["view_height"], 0);
  for (auto& part : j["shapes"][2]["parts"]) part.erase("view_height");
  auto back = parse_document(j.dump(), "older.json");
  ASSERT_TRUE(back.has_value()) << back.error();
  EXPECT_EQ(back->shapes[2].parts[0].view_height, 0.0f);
  EXPECT_EQ(back->shapes[2].parts[1].view_height, 0.0f);
  Document expected = rich_document();
  expected.shapes[2].parts[0].view_height = 0.0f;
  EXPECT_TRUE(documents_equal(expected, *back));
}

// The sketch both fixtures hold (the version-1 one is the version-2 one without its story).
void expect_fixture_sketch(const Document* doc) {
  ASSERT_EQ(doc->ink.size(), 1u);
  ASSERT_EQ(doc->ink[0].samples.size(), 3u);
  EXPECT_FLOAT_EQ(doc->ink[0].samples[1].pressure, 0.8f);
  EXPECT_DOUBLE_EQ(doc->ink[0].samples[2].time, 1.25);
  ASSERT_EQ(doc->shapes.size(), 2u);
  EXPECT_EQ(doc->shapes[0].category, ShapeCategory::vessel);
  ASSERT_EQ(doc->shapes[0].parts.size(), 1u);
  EXPECT_EQ(doc->shapes[0].parts[0].region.stamps().size(), 3u);
  EXPECT_TRUE(doc->shapes[0].parts[0].region.stamps()[2].erase);
  EXPECT_EQ(doc->shapes[1].asset, (data_root() / "content/assets/bacterium.glb").string());
  ASSERT_EQ(doc->fibres.size(), 1u);
  EXPECT_EQ(doc->fibres[0].exemplar.strokes.size(), 2u);
  EXPECT_FLOAT_EQ(doc->fibres[0].k, 4.0f);
  ASSERT_EQ(doc->fills.size(), 1u);
  EXPECT_EQ(doc->fills[0].container, 1u);
  EXPECT_EQ(doc->fills[0].elements, (std::vector<std::uint32_t>{2}));
  EXPECT_EQ(doc->next_shape_id, 3u);
  EXPECT_EQ(doc->revision, 12u);
}

TEST(SceneFixture, GoodSceneLoads) {
  auto doc = load_document(kScenes / "good_scene.json");
  ASSERT_TRUE(doc.has_value()) << doc.error();
  expect_fixture_sketch(&*doc);
  ASSERT_EQ(doc->trajectories.size(), 2u);
  const Trajectory& walk = doc->trajectories[0];
  EXPECT_EQ(walk.element, (ElementRef{2, 0, 0}));
  EXPECT_EQ(walk.event, 0u);
  ASSERT_EQ(walk.samples.size(), 3u);
  EXPECT_DOUBLE_EQ(walk.duration(), 1.25);
  EXPECT_EQ(walk.samples[2].d, glm::vec3(20.0f, 5.0f, -0.5f));
  const Trajectory& clone_path = doc->trajectories[1];
  EXPECT_EQ(clone_path.element, (ElementRef{2, 1, 0}));
  EXPECT_EQ(clone_path.event, 1u);
  EXPECT_EQ(clone_path.start, 30);
  ASSERT_EQ(doc->motions.size(), 1u);
  EXPECT_EQ(doc->motions[0].shape, 2u);
  EXPECT_FLOAT_EQ(doc->motions[0].range, 30.0f);
  ASSERT_EQ(doc->events.size(), 2u);
  const StoryEvent& ev = doc->events[0];
  EXPECT_EQ(ev.step, 120);
  EXPECT_EQ(ev.label, "The bacterium reaches the wall");
  ASSERT_EQ(ev.recorded.elements.size(), 3u);
  const ElementState* turned = ev.recorded.find({2, 1, 0});
  ASSERT_NE(turned, nullptr);
  EXPECT_FLOAT_EQ(turned->rotation.w, 0.70710677f);  // [w, x, y, z]: a half turn about y
  EXPECT_FLOAT_EQ(turned->rotation.y, 0.70710677f);
  EXPECT_FLOAT_EQ(turned->rotation.x, 0.0f);
  EXPECT_FALSE(turned->visible);
  EXPECT_EQ(ev.recorded.find({2, 0, 0})->wander, glm::vec3(1.5f, -0.25f, 0.0f));
  EXPECT_TRUE(doc->events[1].recorded.elements.empty());
  EXPECT_EQ(doc->next_trajectory_id, 3u);
  EXPECT_EQ(doc->next_motion_id, 2u);
  EXPECT_EQ(doc->next_event_id, 3u);
  // And it survives a round trip of its own.
  EXPECT_EQ(*doc, *parse_document(serialize_document(*doc), "again"));
}

// The example in docs/scene-format.md is a real file, in the writer's own layout.
TEST(SceneFixture, DocumentedExampleLoadsAndIsWhatTheWriterWrites) {
  const std::string doc_text = read_all(fs::path(BIOSKETCH_DOCS) / "scene-format.md");
  const std::size_t begin = doc_text.find("```json\n");
  ASSERT_NE(begin, std::string::npos);
  const std::size_t end = doc_text.find("```", begin + 8);
  ASSERT_NE(end, std::string::npos);
  const std::string example = doc_text.substr(begin + 8, end - begin - 8);
  auto doc = parse_document(example, "scene-format.md");
  ASSERT_TRUE(doc.has_value()) << doc.error();
  EXPECT_EQ(doc->events.size(), 1u);
  EXPECT_EQ(doc->trajectories.size(), 2u);
  EXPECT_EQ(serialize_document(*doc), example);
}

TEST(SceneFixture, Version1SceneLoadsWithAnEmptyStory) {
  auto doc = load_document(kScenes / "version1_scene.json");
  ASSERT_TRUE(doc.has_value()) << doc.error();
  expect_fixture_sketch(&*doc);
  EXPECT_TRUE(doc->trajectories.empty());
  EXPECT_TRUE(doc->motions.empty());
  EXPECT_TRUE(doc->events.empty());
  EXPECT_EQ(doc->next_trajectory_id, 1u);
  EXPECT_EQ(doc->next_event_id, 1u);
  // The same sketch as the current fixture.
  Document current = *load_document(kScenes / "good_scene.json");
  current.trajectories.clear();
  current.motions.clear();
  current.events.clear();
  current.next_trajectory_id = current.next_motion_id = current.next_event_id = 1;
  EXPECT_EQ(*doc, current);
  EXPECT_EQ(*doc, *parse_document(serialize_document(*doc), "again"));
}

// ---------------------------------------------------------------------------------------
// Atomic saves

TEST_F(SceneFiles, FailedSaveIntoMissingDirectoryLeavesNothing) {
  const auto r = save_document(m_dir / "no_such_dir" / "scene.json", rich_document());
  ASSERT_FALSE(r.has_value());
  EXPECT_NE(r.error().find("no_such_dir"), std::string::npos) << r.error();
  EXPECT_TRUE(dir_entries().empty());
}

TEST_F(SceneFiles, FailedSaveUnderARegularFileNamesThePath) {
  write_all(m_dir / "plain", "keep");
  const fs::path target = m_dir / "plain" / "scene.json";
  const auto r = save_document(target, rich_document());
  ASSERT_FALSE(r.has_value());
  EXPECT_EQ(r.error().rfind("cannot write " + target.string() + ": ", 0), 0u) << r.error();
  EXPECT_NE(r.error().find("Not a directory"), std::string::npos) << r.error();
  EXPECT_EQ(dir_entries(), (std::vector<std::string>{"plain"}));
}

TEST_F(SceneFiles, FailedSaveOverADirectoryKeepsItAndLeavesNoTemporary) {
  const fs::path target = m_dir / "scene.json";
  fs::create_directory(target);
  write_all(m_dir / "previous.json", "keep me");
  const auto r = save_document(target, rich_document());
  ASSERT_FALSE(r.has_value());
  EXPECT_TRUE(fs::is_directory(target));
  EXPECT_EQ(dir_entries(), (std::vector<std::string>{"previous.json", "scene.json"}));
  EXPECT_EQ(read_all(m_dir / "previous.json"), "keep me");
}

TEST_F(SceneFiles, RefusedSaveKeepsThePreviousFile) {
  const fs::path file = m_dir / "scene.json";
  ASSERT_TRUE(save_document(file, rich_document()).has_value());
  const std::string before = read_all(file);
  Document bad = rich_document();
  bad.shapes[2].parts[0].frame.origin.y = std::numeric_limits<float>::quiet_NaN();
  const auto r = save_document(file, bad);
  ASSERT_FALSE(r.has_value());
  EXPECT_NE(r.error().find("shapes[2].parts[0].frame.origin[1]"), std::string::npos) << r.error();
  EXPECT_EQ(read_all(file), before);
  EXPECT_EQ(dir_entries(), (std::vector<std::string>{"scene.json"}));
  // A second good save replaces the file whole.
  Document other = rich_document();
  other.revision = 32;
  ASSERT_TRUE(save_document(file, other).has_value());
  EXPECT_EQ(load_document(file)->revision, 32u);
  EXPECT_EQ(dir_entries(), (std::vector<std::string>{"scene.json"}));
}

TEST_F(SceneFiles, NonUtf8AssetPathIsRefusedOnSave) {
  Document doc = rich_document();
  doc.shapes[1].asset = "bad\xff.glb";
  const auto r = save_document(m_dir / "scene.json", doc);
  ASSERT_FALSE(r.has_value());
  EXPECT_NE(r.error().find("shapes[1].asset"), std::string::npos) << r.error();
  EXPECT_TRUE(dir_entries().empty());
}

// ---------------------------------------------------------------------------------------
// Validation: each refused with the file, the place and the reason

struct BadCase {
  const char* name;
  std::function<void(json&)> edit;
  const char* place;   // must appear in the message, followed by ": "
  const char* reason;  // must appear in the message
};

class Refusals : public ::testing::TestWithParam<BadCase> {};

TEST_P(Refusals, NamesFilePlaceAndReason) {
  const BadCase& c = GetParam();
  json j = json::parse(serialize_document(rich_document()));
  c.edit(j);
  const auto r = parse_document(j.dump(), "bad.json");
  ASSERT_FALSE(r.has_value()) << c.name;
  const std::string want_place = std::string("bad.json: ") + c.place + ": ";
  EXPECT_EQ(r.error().rfind(want_place, 0), 0u) << r.error();
  EXPECT_NE(r.error().find(c.reason), std::string::npos) << r.error();
}

json& stamp17(json& j) { return j["shapes"][2]["parts"][0]["region"]["stamps"][17]; }

const BadCase kBadCases[] = {
    {"format", [](json& j) { j["format"] = "bio-sketch-trace"; }, "format", "expected \"bio-sketch-scene\""},
    {"no_format", [](json& j) { j.erase("format"); }, "format", "missing (not a Bio-Sketch scene file)"},
    {"version", [](json& j) { j["version"] = 3; }, "version", "version 3 is not supported (this build reads versions 1 to 2)"},
    {"version_zero", [](json& j) { j["version"] = 0; }, "version", "version 0 is not supported"},
    {"version_type", [](json& j) { j["version"] = "1"; }, "version", "expected an integer"},
    // The header is reported before problems further in, which a newer version may explain.
    {"version_first", [](json& j) { j["version"] = 3; stamp17(j)["radius"] = -1; }, "version", "not supported"},
    {"missing_member", [](json& j) { j["shapes"][2].erase("color"); }, "shapes[2].color", "missing"},
    {"missing_top", [](json& j) { j.erase("fills"); }, "fills", "missing"},
    {"missing_samples", [](json& j) { j["ink"][1].erase("samples"); }, "ink[1].samples", "missing"},
    {"missing_region", [](json& j) { j["shapes"][2]["parts"][1].erase("region"); }, "shapes[2].parts[1].region", "missing"},
    {"wrong_type", [](json& j) { j["ink"][0]["width"] = "thick"; }, "ink[0].width", "expected a number, got string \"thick\""},
    {"wrong_type_null", [](json& j) { stamp17(j)["radius"] = nullptr; }, "shapes[2].parts[0].region.stamps[17].radius", "expected a number, got null"},
    {"wrong_array", [](json& j) { j["ink"][0]["samples"] = json::object(); }, "ink[0].samples", "expected an array, got an object"},
    {"wrong_item", [](json& j) { j["shapes"][2]["parts"][0]["region"]["stamps"][0] = 5; }, "shapes[2].parts[0].region.stamps[0]", "expected an object, got number 5"},
    {"wrong_vec", [](json& j) { j["shapes"][0]["asset_offset"] = {1, 2}; }, "shapes[0].asset_offset", "expected an array of 3 numbers"},
    {"bool_type", [](json& j) { stamp17(j)["erase"] = 0; }, "shapes[2].parts[0].region.stamps[17].erase", "expected true or false"},
    {"negative_radius", [](json& j) { stamp17(j)["radius"] = -1.5; }, "shapes[2].parts[0].region.stamps[17].radius", "-1.5 is not positive"},
    {"zero_radius", [](json& j) { stamp17(j)["radius"] = 0; }, "shapes[2].parts[0].region.stamps[17].radius", "0 is not positive"},
    {"float_range", [](json& j) { stamp17(j)["radius"] = 1e300; }, "shapes[2].parts[0].region.stamps[17].radius", "beyond the range of a float"},
    {"negative_width", [](json& j) { j["ink"][1]["width"] = -0.5; }, "ink[1].width", "-0.5 is negative"},
    {"negative_view_height", [](json& j) { j["shapes"][2]["parts"][1]["view_height"] = -2; }, "shapes[2].parts[1].view_height", "-2 is negative"},
    {"view_height_type", [](json& j) { j["shapes"][2]["parts"][0]["view_height"] = "far"; }, "shapes[2].parts[0].view_height", "expected a number"},
    {"negative_ex_width", [](json& j) { j["fibres"][0]["exemplar"]["strokes"][2]["width"] = -1; }, "fibres[0].exemplar.strokes[2].width", "is negative"},
    {"colour", [](json& j) { j["shapes"][2]["color"][3] = 1.5; }, "shapes[2].color[3]", "1.5 is outside [0,1]"},
    {"ink_colour", [](json& j) { j["ink"][0]["color"][0] = -0.1; }, "ink[0].color[0]", "-0.1 is outside [0,1]"},
    {"ex_colour", [](json& j) { j["fibres"][0]["exemplar"]["strokes"][1]["color"][2] = 2; }, "fibres[0].exemplar.strokes[1].color[2]", "2 is outside [0,1]"},
    {"pressure", [](json& j) { j["ink"][0]["samples"][3]["pressure"] = 1.2; }, "ink[0].samples[3].pressure", "1.2 is outside [0,1]"},
    {"axis_length", [](json& j) { j["shapes"][2]["parts"][1]["frame"]["x_axis"] = {2, 0, 0}; }, "shapes[2].parts[1].frame.x_axis", "length 2 is not 1"},
    {"axes_skew", [](json& j) { j["fibres"][0]["plane"]["y_axis"] = {0.6, 0.0, 0.8}; }, "fibres[0].plane", "not perpendicular"},
    {"category", [](json& j) { j["shapes"][2]["category"] = "dragon"; }, "shapes[2].category", "\"dragon\" is not a shape category"},
    {"duplicate_shape_id", [](json& j) { j["shapes"][2]["id"] = 1; }, "shapes[2].id", "id 1 is also used by shapes[0]"},
    {"duplicate_fill_id", [](json& j) { j["fills"].push_back(j["fills"][0]); j["next_fill_id"] = 9; }, "fills[1].id", "is also used by fills[0]"},
    {"zero_id", [](json& j) { j["fibres"][0]["id"] = 0; }, "fibres[0].id", "0 is not an id"},
    {"float_id", [](json& j) { j["shapes"][1]["id"] = 3.5; }, "shapes[1].id", "expected a non-negative integer, got number 3.5"},
    {"big_id", [](json& j) { j["shapes"][1]["id"] = 4294967296ull; }, "shapes[1].id", "is above 4294967295"},
    {"negative_seed", [](json& j) { j["fills"][0]["seed"] = -4; }, "fills[0].seed", "-4 is negative"},
    {"fill_element", [](json& j) { j["fills"][0]["elements"][1] = 999; }, "fills[0].elements[1]", "shape 999 does not exist"},
    {"fill_container", [](json& j) { j["fills"][0]["container"] = 2; }, "fills[0].container", "shape 2 does not exist"},
    {"fill_element_type", [](json& j) { j["fills"][0]["elements"][0] = "one"; }, "fills[0].elements[0]", "expected a non-negative integer"},
    {"shape_counter", [](json& j) { j["next_shape_id"] = 4; }, "next_shape_id", "4 is not above the largest id in shapes (4)"},
    {"fibre_counter", [](json& j) { j["next_fibre_id"] = 1; }, "next_fibre_id", "1 is not above the largest id in fibres (2)"},
    {"k", [](json& j) { j["fibres"][0]["k"] = 0.5; }, "fibres[0].k", "0.5 is outside [1,64]"},
    {"empty_ex_stroke", [](json& j) { j["fibres"][0]["exemplar"]["strokes"][1]["points"] = json::array(); }, "fibres[0].exemplar.strokes[1].points", "empty"},
    {"ex_point", [](json& j) { j["fibres"][0]["exemplar"]["strokes"][2]["points"][1] = {1, 2, 3}; }, "fibres[0].exemplar.strokes[2].points[1]", "expected an array of 2 numbers"},
    {"ex_point_value", [](json& j) { j["fibres"][0]["exemplar"]["strokes"][2]["points"][1][1] = "y"; }, "fibres[0].exemplar.strokes[2].points[1][1]", "expected a number"},
    {"frame_order", [](json& j) { j["fibres"][0]["exemplar"]["frame_max"] = {-1, 40}; }, "fibres[0].exemplar.frame_max", "below frame_min"},
    {"asset_escape", [](json& j) { j["shapes"][0]["asset"]["path"] = "content/../../etc/passwd.glb"; }, "shapes[0].asset.path", "leaves the data root"},
    {"asset_absolute", [](json& j) { j["shapes"][0]["asset"]["path"] = "/etc/passwd"; }, "shapes[0].asset.path", "is absolute"},
    {"asset_base", [](json& j) { j["shapes"][0]["asset"]["base"] = "home"; }, "shapes[0].asset.base", "\"home\" is not \"data_root\" or \"as_given\""},
    {"asset_empty", [](json& j) { j["shapes"][1]["asset"]["path"] = ""; }, "shapes[1].asset.path", "empty"},
    {"asset_control", [](json& j) { j["shapes"][1]["asset"]["path"] = std::string("a\0b", 3); }, "shapes[1].asset.path", "control character"},
    {"asset_type", [](json& j) { j["shapes"][1]["asset"] = "cell.glb"; }, "shapes[1].asset", "expected null or"},
    // The story (version 2).
    {"missing_story", [](json& j) { j.erase("motions"); }, "motions", "missing"},
    {"missing_story_counter", [](json& j) { j.erase("next_trajectory_id"); }, "next_trajectory_id", "missing"},
    {"story_array", [](json& j) { j["events"] = json::object(); }, "events", "expected an array, got an object"},
    {"duplicate_trajectory_id", [](json& j) { j["trajectories"][1]["id"] = 1; }, "trajectories[1].id", "id 1 is also used by trajectories[0]"},
    {"duplicate_motion_id", [](json& j) { j["motions"][1]["id"] = 1; }, "motions[1].id", "id 1 is also used by motions[0]"},
    {"duplicate_event_id", [](json& j) { j["events"][1]["id"] = 2; }, "events[1].id", "id 2 is also used by events[0]"},
    {"zero_trajectory_id", [](json& j) { j["trajectories"][0]["id"] = 0; }, "trajectories[0].id", "0 is not an id"},
    {"zero_event_id", [](json& j) { j["events"][1]["id"] = 0; }, "events[1].id", "0 is not an id"},
    {"trajectory_counter", [](json& j) { j["next_trajectory_id"] = 4; }, "next_trajectory_id", "4 is not above the largest id in trajectories (4)"},
    {"motion_counter", [](json& j) { j["next_motion_id"] = 2; }, "next_motion_id", "2 is not above the largest id in motions (3)"},
    {"event_counter", [](json& j) { j["next_event_id"] = 5; }, "next_event_id", "5 is not above the largest id in events (5)"},
    {"first_sample_time", [](json& j) { j["trajectories"][0]["samples"][0]["t"] = 0.25; }, "trajectories[0].samples[0].t", "0.25 is not 0 (a trajectory's first sample is at time 0)"},
    {"first_sample_offset", [](json& j) { j["trajectories"][1]["samples"][0]["d"] = {0, 1.5, 0}; }, "trajectories[1].samples[0].d", "[0,1.5,0] is not [0,0,0]"},
    {"sample_time_repeated", [](json& j) { auto& s = j["trajectories"][0]["samples"]; s[3]["t"] = s[2]["t"]; }, "trajectories[0].samples[3].t", "is not after the previous sample's"},
    {"sample_time_back", [](json& j) { j["trajectories"][0]["samples"][5]["t"] = 0.01; }, "trajectories[0].samples[5].t", "0.01 is not after the previous sample's"},
    {"sample_time_negative", [](json& j) { j["trajectories"][1]["samples"][1]["t"] = -0.5; }, "trajectories[1].samples[1].t", "-0.5 is outside [0,1e+09]"},
    {"sample_time_huge", [](json& j) { j["trajectories"][1]["samples"][2]["t"] = 2e9; }, "trajectories[1].samples[2].t", "2e+09 is outside [0,1e+09]"},
    {"event_step_huge", [](json& j) { j["events"][0]["step"] = 9007199254740993ll; }, "events[0].step", "9007199254740993 is outside [0,9007199254740992]"},
    {"sample_offset_type", [](json& j) { j["trajectories"][0]["samples"][4]["d"][2] = "up"; }, "trajectories[0].samples[4].d[2]", "expected a number, got string \"up\""},
    {"no_samples", [](json& j) { j["trajectories"][1]["samples"] = json::array(); }, "trajectories[1].samples", "empty"},
    {"missing_samples_story", [](json& j) { j["trajectories"][1].erase("samples"); }, "trajectories[1].samples", "missing"},
    {"trajectory_start", [](json& j) { j["trajectories"][0]["start"] = -1; }, "trajectories[0].start", "-1 is outside [0,9007199254740992]"},
    {"trajectory_start_float", [](json& j) { j["trajectories"][0]["start"] = 1.5; }, "trajectories[0].start", "expected an integer"},
    {"trajectory_origin", [](json& j) { j["trajectories"][0]["origin"] = {1, 2}; }, "trajectories[0].origin", "expected an array of 3 numbers"},
    {"element_zero", [](json& j) { j["trajectories"][0]["element"]["shape"] = 0; }, "trajectories[0].element.shape", "0 is not an id"},
    {"element_clone_without_fill", [](json& j) { j["trajectories"][0]["element"]["clone"] = 3; }, "trajectories[0].element.clone", "3 without a fill"},
    {"element_type", [](json& j) { j["trajectories"][0]["element"] = 3; }, "trajectories[0].element", "expected an object, got number 3"},
    {"trajectory_shape", [](json& j) { j["trajectories"][0]["element"]["shape"] = 2; }, "trajectories[0].element.shape", "shape 2 does not exist"},
    {"trajectory_fill", [](json& j) { j["trajectories"][1]["element"]["fill"] = 9; }, "trajectories[1].element.fill", "fill 9 does not exist"},
    {"trajectory_event", [](json& j) { j["trajectories"][1]["event"] = 7; }, "trajectories[1].event", "event 7 does not exist"},
    {"motion_shape", [](json& j) { j["motions"][0]["shape"] = 2; }, "motions[0].shape", "shape 2 does not exist"},
    {"motion_twice", [](json& j) { j["motions"][1]["shape"] = 1; }, "motions[1].shape", "shape 1 already has random motion (motions[0])"},
    {"motion_speed", [](json& j) { j["motions"][1]["speed"] = -1; }, "motions[1].speed", "-1 is negative"},
    {"motion_range", [](json& j) { j["motions"][0]["range"] = "far"; }, "motions[0].range", "expected a number"},
    {"motion_seed", [](json& j) { j["motions"][0]["seed"] = -3; }, "motions[0].seed", "-3 is negative"},
    {"event_step_twice", [](json& j) { j["events"][1]["step"] = 240; j["events"][1]["recorded"]["step"] = 240; }, "events[1].step", "step 240 is also the step of events[0]"},
    {"event_step_negative", [](json& j) { j["events"][0]["step"] = -60; }, "events[0].step", "-60 is outside [0,9007199254740992]"},
    {"event_recorded_step", [](json& j) { j["events"][0]["recorded"]["step"] = 239; }, "events[0].recorded.step", "239 is not the event's step 240"},
    {"event_label", [](json& j) { j["events"][0]["label"] = 7; }, "events[0].label", "expected a string, got number 7"},
    {"event_label_long", [](json& j) { j["events"][0]["label"] = std::string(5000, 'x'); }, "events[0].label", "longer than 4096 bytes"},
    {"missing_recorded", [](json& j) { j["events"][1].erase("recorded"); }, "events[1].recorded", "missing"},
    {"states_unsorted", [](json& j) { auto& e = j["events"][0]["recorded"]["elements"]; std::swap(e[1], e[2]); }, "events[0].recorded.elements[2].element", "(shape 1, fill 1, clone 0) is not after the previous state's (shape 1, fill 1, clone 7)"},
    {"states_twice", [](json& j) { auto& e = j["events"][0]["recorded"]["elements"]; e[1] = e[0]; }, "events[0].recorded.elements[1].element", "(shape 1, fill 0, clone 0) is not after the previous state's (shape 1, fill 0, clone 0)"},
    {"state_shape", [](json& j) { j["events"][0]["recorded"]["elements"][4]["element"]["shape"] = 9; }, "events[0].recorded.elements[4].element.shape", "shape 9 does not exist"},
    {"state_fill", [](json& j) { j["events"][0]["recorded"]["elements"][3]["element"]["fill"] = 2; }, "events[0].recorded.elements[3].element.fill", "fill 2 does not exist"},
    {"rotation_length", [](json& j) { j["events"][0]["recorded"]["elements"][1]["rotation"] = {2, 0, 0, 0}; }, "events[0].recorded.elements[1].rotation", "length 2 is not 1 (within 0.001)"},
    {"rotation_zero", [](json& j) { j["events"][1]["recorded"]["elements"][0]["rotation"] = {0, 0, 0, 0}; }, "events[1].recorded.elements[0].rotation", "length 0 is not 1"},
    {"rotation_size", [](json& j) { j["events"][0]["recorded"]["elements"][0]["rotation"] = {1, 0, 0}; }, "events[0].recorded.elements[0].rotation", "expected an array of 4 numbers"},
    {"state_opacity", [](json& j) { j["events"][0]["recorded"]["elements"][2]["opacity"] = 1.5; }, "events[0].recorded.elements[2].opacity", "1.5 is outside [0,1]"},
    {"state_scale", [](json& j) { j["events"][0]["recorded"]["elements"][2]["scale"] = -2; }, "events[0].recorded.elements[2].scale", "-2 is negative"},
    {"state_visible", [](json& j) { j["events"][0]["recorded"]["elements"][2]["visible"] = "yes"; }, "events[0].recorded.elements[2].visible", "expected true or false"},
    {"state_missing", [](json& j) { j["events"][0]["recorded"]["elements"][3].erase("wander"); }, "events[0].recorded.elements[3].wander", "missing"},
    {"state_float_range", [](json& j) { j["events"][1]["recorded"]["elements"][0]["velocity"][0] = 1e300; }, "events[1].recorded.elements[0].velocity[0]", "beyond the range of a float"},
};

INSTANTIATE_TEST_SUITE_P(DocumentIo, Refusals, ::testing::ValuesIn(kBadCases),
                         [](const auto& info) { return std::string(info.param.name); });

// Text-level problems that a json edit cannot express.
std::string refusal(std::string_view text) {
  auto r = parse_document(text, "bad.json");
  return r.has_value() ? std::string("(loaded)") : r.error();
}

TEST(SceneRefusals, NumberTooLargeForADoubleNamesItsPlace) {
  json j = json::parse(serialize_document(rich_document()));
  stamp17(j)["radius"] = 123456.0;
  std::string text = j.dump();
  text.replace(text.find("123456.0"), 8, "1e999");
  const std::string e = refusal(text);
  EXPECT_NE(e.find("bad.json: shapes[2].parts[0].region.stamps[17].radius: the number 1e999 is too large"),
            std::string::npos) << e;
}

// The whole message for a value deep inside: file, the full path to it, the reason.
TEST(SceneRefusals, DeepValueGivesTheWholePath) {
  json j = json::parse(serialize_document(rich_document()));
  j["shapes"][2]["parts"][1]["region"]["stamps"][11]["center"][1] = "down";
  EXPECT_EQ(refusal(j.dump()),
            "bad.json: shapes[2].parts[1].region.stamps[11].center[1]: expected a number, got string \"down\"");
  j = json::parse(serialize_document(rich_document()));
  j["fibres"][0]["exemplar"]["strokes"][2]["points"][1] = {0.5, 1e300};
  EXPECT_EQ(refusal(j.dump()),
            "bad.json: fibres[0].exemplar.strokes[2].points[1][1]: 1e+300 is beyond the range of a float");
}

TEST(SceneRefusals, RepeatedMember) {
  const std::string e = refusal(R"({"format":"bio-sketch-scene","version":1,"revision":1,"revision":2})");
  EXPECT_NE(e.find("bad.json: revision: appears twice"), std::string::npos) << e;
}

TEST(SceneRefusals, MalformedJsonGivesLineAndColumn) {
  const std::string e = refusal("{\"format\":\"bio-sketch-scene\",\n\"version\":1,\n\"ink\":[}\n");
  EXPECT_NE(e.find("bad.json: malformed JSON at line 3, column 8"), std::string::npos) << e;
  EXPECT_NE(e.find("(byte "), std::string::npos) << e;
}

TEST(SceneRefusals, TopLevelMustBeAnObject) {
  EXPECT_NE(refusal("[1,2]").find("bad.json: expected a JSON object at the top level, got an array"),
            std::string::npos);
  EXPECT_NE(refusal("42").find("expected a JSON object at the top level, got number 42"), std::string::npos);
}

TEST_F(SceneFiles, TruncatedFile) {
  const std::string text = serialize_document(rich_document());
  for (const std::size_t cut : {text.size() / 2, text.size() - 3, std::size_t(1)}) {
    write_all(m_dir / "cut.json", text.substr(0, cut));
    const auto r = load_document(m_dir / "cut.json");
    ASSERT_FALSE(r.has_value());
    EXPECT_EQ(r.error().rfind("cut.json: malformed JSON at line ", 0), 0u) << r.error();
  }
}

TEST_F(SceneFiles, EmptyFile) {
  write_all(m_dir / "empty.json", "");
  const auto r = load_document(m_dir / "empty.json");
  ASSERT_FALSE(r.has_value());
  EXPECT_NE(r.error().find("empty.json: malformed JSON"), std::string::npos) << r.error();
  EXPECT_NE(r.error().find("unexpected end of input"), std::string::npos) << r.error();
}

TEST_F(SceneFiles, BinaryAndNonUtf8Files) {
  write_all(m_dir / "binary.json", std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16));
  auto r = load_document(m_dir / "binary.json");
  ASSERT_FALSE(r.has_value());
  EXPECT_NE(r.error().find("binary.json: malformed JSON"), std::string::npos) << r.error();

  write_all(m_dir / "latin1.json", "{\"format\":\"bio-sketch-scene\",\"version\":1,\"shapes\":[{\"category\":\"v\xe9ssel\"}]}");
  r = load_document(m_dir / "latin1.json");
  ASSERT_FALSE(r.has_value());
  EXPECT_NE(r.error().find("latin1.json: malformed JSON"), std::string::npos) << r.error();
  EXPECT_NE(r.error().find("UTF-8"), std::string::npos) << r.error();
}

TEST_F(SceneFiles, DirectoryAndMissingFile) {
  auto r = load_document(m_dir);
  ASSERT_FALSE(r.has_value());
  EXPECT_NE(r.error().find("it is a directory"), std::string::npos) << r.error();
  r = load_document(m_dir / "absent.json");
  ASSERT_FALSE(r.has_value());
  EXPECT_NE(r.error().find("absent.json: cannot read"), std::string::npos) << r.error();
}

// ---------------------------------------------------------------------------------------
// Hostile sizes

TEST_F(SceneFiles, FileOverTheSizeCapIsRefusedBeforeReading) {
  const fs::path big = m_dir / "big.json";
  write_all(big, "{");
  fs::resize_file(big, kMaxSceneFileBytes + 1);  // sparse: no disk, and never read
  const auto r = load_document(big);
  ASSERT_FALSE(r.has_value());
  EXPECT_NE(r.error().find("big.json: the file is 268435457 bytes, more than the 256 MiB limit"),
            std::string::npos) << r.error();
}

TEST(SceneHostile, HugeArrayIsRefusedAtTheCapWhileReading) {
  // 5,000,001 fill elements: the count is refused as the elements stream in, so no tree
  // of five million values is ever built (a JSON DOM of them would be ~400 MB).
  std::string text = R"({"format":"bio-sketch-scene","version":1,"fills":[{"elements":[)";
  text.reserve(text.size() + 2 * (kMaxSceneItems + 1) + 8);
  for (std::size_t i = 0; i <= kMaxSceneItems; ++i) text += i ? ",1" : "1";
  text += "]}]}";
  const std::string e = refusal(text);
  EXPECT_NE(e.find("bad.json: fills[0].elements[4999999]: more than 5000000 items"), std::string::npos) << e;
}

TEST(SceneHostile, ManyItemsInUnknownMembersAreNotKeptOrCounted) {
  // Unknown members are skipped as they are read: 6 million values there cost nothing.
  std::string text = serialize_document(rich_document());
  std::string junk = ",\"junk\":[";
  junk.reserve(12'000'100);
  for (int i = 0; i < 6'000'000; ++i) junk += i ? ",0" : "0";
  junk += "]}";
  text.replace(text.rfind('}'), 1, junk);
  auto r = parse_document(text, "junk.json");
  ASSERT_TRUE(r.has_value()) << r.error();
  EXPECT_TRUE(documents_equal(rich_document(), *r));
}

TEST(SceneHostile, DeepNestingIsRefused) {
  std::string text = R"({"format":"bio-sketch-scene","version":1,"junk":)";
  text += std::string(100000, '[') + std::string(100000, ']') + "}";
  const std::string e = refusal(text);
  EXPECT_NE(e.find("nested deeper than 64 levels"), std::string::npos) << e;
}

TEST(SceneHostile, OversizedItemIsRefused) {
  json j = json::parse(serialize_document(rich_document()));
  j["ink"][0]["color"] = json::array();
  for (int i = 0; i < 5000; ++i) j["ink"][0]["color"].push_back(0.5);
  const std::string e = refusal(j.dump());
  EXPECT_NE(e.find("bad.json: ink[0].color["), std::string::npos) << e;
  EXPECT_NE(e.find("more than 1024 JSON values in one item"), std::string::npos) << e;
}

}  // namespace
}  // namespace bs
