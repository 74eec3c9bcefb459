// End-to-end replays of the app binary, headless. Goldens: tests/replay/golden/NAME.png
// for every trace tests/replay/traces/NAME.json (plus the bundled demo); regenerate them
// with BIOSKETCH_UPDATE_GOLDEN=1 after an intended visual change, and look at them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "core/rng.hpp"
#include "render/png_io.hpp"
#include "util/image_compare.hpp"
#include "util/run_process.hpp"

namespace bs {
namespace {

namespace fs = std::filesystem;
using test::run_process;
using test::shell_quote;

const fs::path kOut = BIOSKETCH_REPLAY_OUT;

fs::path out_path(const std::string& name) {
  fs::create_directories(kOut);
  return kOut / name;
}

test::ProcessResult replay(const fs::path& trace, const fs::path& screenshot, const std::string& extra = "") {
  return run_process(shell_quote(BIOSKETCH_APP) + " --headless --replay " + shell_quote(trace.string()) +
                     " --screenshot " + shell_quote(screenshot.string()) + " " + extra);
}

RgbaImage must_load(const fs::path& p) {
  auto img = load_png(p);
  EXPECT_TRUE(img) << (img ? "" : img.error());
  return img ? *img : RgbaImage{};
}

float luminance(const RgbaImage& img, int x, int y) {
  x = std::clamp(x, 0, img.width - 1);
  y = std::clamp(y, 0, img.height - 1);
  const auto* p = &img.pixels[(std::size_t(y) * img.width + x) * 4];
  return 0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2];
}

float darkest_near(const RgbaImage& img, int x, int y, int r) {
  float m = 255;
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx) m = std::min(m, luminance(img, x + dx, y + dy));
  return m;
}

void check_golden(const std::string& name, const fs::path& trace, const std::string& extra = "") {
  const fs::path shot = out_path(name + ".png");
  const auto r = replay(trace, shot, extra);
  ASSERT_EQ(r.exit_status, 0) << r.output;
  const fs::path golden = fs::path(BIOSKETCH_REPLAY_DIR) / "golden" / (name + ".png");
  if (const char* u = std::getenv("BIOSKETCH_UPDATE_GOLDEN"); u && std::string(u) == "1") {
    fs::copy_file(shot, golden, fs::copy_options::overwrite_existing);
    GTEST_SKIP() << "golden updated: " << golden;
  }
  ASSERT_TRUE(fs::exists(golden)) << "no golden " << golden << " (run with BIOSKETCH_UPDATE_GOLDEN=1)";
  test::ImageCompareSettings s;
  // Same Mesa, same pixels; the tolerance absorbs rasteriser rounding across Mesa versions.
  s.channel_threshold = 10;
  s.max_differing_fraction = 0.002;
  s.max_mean_abs_error = 0.5;
  s.diff_path = out_path(name + ".diff.png");
  const auto res = test::compare_images(must_load(shot), must_load(golden), s);
  EXPECT_TRUE(res.passed) << name << ": " << res.message << " (diff image: " << s.diff_path << ")";
}

TEST(ReplayGolden, BundledDemo) { check_golden("demo", fs::path(BIOSKETCH_CONTENT) / "traces" / "demo.json"); }

// Shaded shapes: the branching vessel with cells inside it, partly transparent.
TEST(ReplayGolden, CaseStudy) { check_golden("case_study", fs::path(BIOSKETCH_CONTENT) / "traces" / "case_study.json"); }

// A frame in the middle of the played story: the case study's trace, then its story played
// from 0 for 0.5 s in play mode (the toolbox shows only what play needs, no arrows drawn):
// the white cell halfway along its arrow (drawn in 1 s), fast out of the vessel, the
// bacteria wandering.
TEST(ReplayGolden, CaseStudyMidPlay) {
  check_golden("case_study_mid_play", fs::path(BIOSKETCH_CONTENT) / "traces" / "case_study.json",
               "--play 0.5 --play-from 0");
}

TEST(ReplayGolden, FibreField) {
  check_golden("fibre_field", fs::path(BIOSKETCH_CONTENT) / "traces" / "fibre_field.json");
}

TEST(ReplayGolden, EveryTraceInTheRepo) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(fs::path(BIOSKETCH_REPLAY_DIR) / "traces")) {
    if (e.path().extension() != ".json") continue;
    SCOPED_TRACE(e.path().filename().string());
    check_golden(e.path().stem().string(), e.path());
    ++n;
  }
  EXPECT_GE(n, 1);
}

TEST(Replay, IsDeterministic) {
  const fs::path trace = fs::path(BIOSKETCH_CONTENT) / "traces" / "demo.json";
  const auto a = out_path("det_a.png"), b = out_path("det_b.png");
  ASSERT_EQ(replay(trace, a).exit_status, 0);
  ASSERT_EQ(replay(trace, b).exit_status, 0);
  const auto ia = must_load(a), ib = must_load(b);
  ASSERT_EQ(ia.width, ib.width);
  EXPECT_TRUE(ia.pixels == ib.pixels) << "two replays of the same trace gave different pixels";
}

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The same trace gives the same story, bit for bit, on 1 and 4 worker threads: the digests
// of every element's state at each simulated second (the replay, then 6 s of play), the
// last frame's pixels and the glTF export's bytes. The case study's clones come from the
// filling's job and its meshes from the meshing jobs, so both run on the pool.
TEST(Replay, StoryIsTheSameOnOneAndFourThreads) {
  const fs::path trace = fs::path(BIOSKETCH_CONTENT) / "traces" / "case_study.json";
  std::string digests[2], glbs[2];
  RgbaImage shots[2];
  const unsigned threads[2] = {1, 4};
  for (int k = 0; k < 2; ++k) {
    const std::string tag = "threads_" + std::to_string(threads[k]);
    const fs::path shot = out_path(tag + ".png"), digest = out_path(tag + ".digest"), glb = out_path(tag + ".glb");
    const auto r = replay(trace, shot,
                          "--threads " + std::to_string(threads[k]) + " --play 6 --story-digest " +
                              shell_quote(digest.string()) + " --export-gltf " + shell_quote(glb.string()));
    ASSERT_EQ(r.exit_status, 0) << r.output;
    digests[k] = read_file(digest);
    glbs[k] = read_file(glb);
    shots[k] = must_load(shot);
  }
  // One line a simulated second (the replay is ~20 s, then 6 s of play).
  EXPECT_GE(std::count(digests[0].begin(), digests[0].end(), '\n'), 20);
  EXPECT_EQ(digests[0], digests[1]);
  EXPECT_TRUE(shots[0].pixels == shots[1].pixels) << "1 and 4 threads gave different pixels";
  EXPECT_FALSE(glbs[0].empty());
  EXPECT_TRUE(glbs[0] == glbs[1]) << "1 and 4 threads gave different glTF exports";
}

// A trace that is not in the repo: seeded random pen strokes. The ink must be where the
// pen went and nowhere else.
TEST(Replay, InkIsWhereThePenWent) {
  Rng rng(20261213);
  const int w = 1280, h = 800;
  std::vector<std::vector<glm::vec2>> strokes;
  std::ostringstream js;
  js << "{\"version\":1,\"view\":[" << w << "," << h << "],\"events\":[";
  double t = 0.1;
  bool first = true;
  for (int s = 0; s < 4; ++s) {
    std::vector<glm::vec2> pts;
    glm::vec2 p{float(rng.uniform(0.2, 0.8)), float(rng.uniform(0.15, 0.8))};
    const float a0 = float(rng.uniform(0, 6.283));
    for (int i = 0; i < 40; ++i) {
      const float a = a0 + 0.04f * i;
      p += glm::vec2(std::cos(a), std::sin(a)) * 0.006f;
      p = glm::clamp(p, glm::vec2(0.12f, 0.05f), glm::vec2(0.95f, 0.88f));
      pts.push_back(p);
      const char* phase = i == 0 ? "down" : i == 39 ? "up" : "move";
      js << (first ? "" : ",") << "{\"t\":" << t << ",\"type\":\"pen\",\"phase\":\"" << phase << "\",\"x\":" << p.x
         << ",\"y\":" << p.y << ",\"p\":" << rng.uniform(0.4, 1.0) << ",\"id\":" << s << "}";
      first = false;
      t += 1.0 / 100;
    }
    strokes.push_back(pts);
    t += 0.3;
  }
  js << "]}";
  const fs::path trace = out_path("random_strokes.json");
  std::ofstream(trace) << js.str();
  const fs::path shot = out_path("random_strokes.png");
  const auto r = replay(trace, shot);
  ASSERT_EQ(r.exit_status, 0) << r.output;
  const auto img = must_load(shot);
  ASSERT_EQ(img.width, w);
  ASSERT_EQ(img.height, h);

  const float paper = luminance(img, int(0.97 * w), int(0.5 * h));
  ASSERT_GT(paper, 180) << "the paper should be light";
  for (const auto& pts : strokes)
    for (std::size_t i = 1; i + 1 < pts.size(); ++i) {
      const int x = int(pts[i].x * w), y = int(pts[i].y * h);
      EXPECT_LT(darkest_near(img, x, y, 2), paper - 60) << "no ink at " << x << "," << y;
    }
  // Far from every stroke (and away from the toolbox and timeline), only paper.
  int checked = 0;
  for (int k = 0; k < 4000 && checked < 400; ++k) {
    const glm::vec2 q{float(rng.uniform(0.12, 0.95)), float(rng.uniform(0.05, 0.88))};
    bool near = false;
    for (const auto& pts : strokes)
      for (const auto& p : pts) near = near || std::hypot((p.x - q.x) * w, (p.y - q.y) * h) < 25;
    if (near) continue;
    ++checked;
    EXPECT_GT(luminance(img, int(q.x * w), int(q.y * h)), paper - 40) << "ink where no pen went: " << q.x << "," << q.y;
  }
  EXPECT_GT(checked, 100);
}

TEST(Replay, BadTracesExitWithStatus2AndSayWhere) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(fs::path(BIOSKETCH_TEST_DATA) / "traces")) {
    const auto name = e.path().filename().string();
    if (!name.starts_with("bad_")) continue;
    SCOPED_TRACE(name);
    const auto r = replay(e.path(), out_path("never.png"));
    EXPECT_EQ(r.exit_status, 2) << r.output;
    EXPECT_NE(r.output.find(name), std::string::npos) << "the message should name the file: " << r.output;
    ++n;
  }
  EXPECT_GE(n, 8);
  const auto missing = replay(out_path("no_such_trace.json"), out_path("never.png"));
  EXPECT_EQ(missing.exit_status, 2);
  EXPECT_NE(missing.output.find("no_such_trace.json"), std::string::npos) << missing.output;
}

TEST(Replay, EventIndexIsInTheMessage) {
  const fs::path trace = out_path("nan_at_2.json");
  std::ofstream(trace) << R"({"version":1,"view":[640,400],"events":[)"
                          R"({"t":0,"type":"pen","phase":"down","x":0.5,"y":0.5,"id":0},)"
                          R"({"t":0.1,"type":"pen","phase":"move","x":0.6,"y":0.5,"id":0},)"
                          R"({"t":0.2,"type":"pen","phase":"move","x":1e999,"y":0.5,"id":0}]})";
  const auto r = replay(trace, out_path("never.png"));
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.output.find("nan_at_2.json: events[2].x: the number 1e999 is too large for a double"), std::string::npos)
      << r.output;
}

TEST(Replay, FramesAreWrittenOnTheSimulationClock) {
  const fs::path dir = out_path("frames");
  fs::remove_all(dir);
  const auto r = replay(fs::path(BIOSKETCH_TEST_DATA) / "traces" / "good_line.json", out_path("frames_last.png"),
                        "--frames " + shell_quote(dir.string()) + " --fps 10");
  ASSERT_EQ(r.exit_status, 0) << r.output;
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) n += e.path().extension() == ".png";
  EXPECT_GE(n, 5);
  EXPECT_TRUE(fs::exists(dir / "frame_00000.png"));
}

TEST(Replay, RecordingAReplayReproducesIt) {
  const fs::path trace = fs::path(BIOSKETCH_REPLAY_DIR) / "traces" / "eraser.json";
  const auto rec = out_path("recorded.json");
  const auto a = out_path("rec_a.png"), b = out_path("rec_b.png");
  ASSERT_EQ(replay(trace, a, "--record " + shell_quote(rec.string())).exit_status, 0);
  ASSERT_TRUE(fs::exists(rec));
  const auto r = replay(rec, b);
  ASSERT_EQ(r.exit_status, 0) << r.output;
  EXPECT_TRUE(must_load(a).pixels == must_load(b).pixels);
}

// The recording of a mouse session keeps its buttons and modifiers (trace version 2): the
// recorded right and middle drags replay as navigation again, not as ink.
TEST(Replay, RecordingAMouseSessionKeepsItsButtons) {
  const fs::path trace = fs::path(BIOSKETCH_REPLAY_DIR) / "traces" / "mouse_navigation.json";
  const auto rec = out_path("recorded_mouse.json");
  const auto a = out_path("rec_mouse_a.png"), b = out_path("rec_mouse_b.png");
  ASSERT_EQ(replay(trace, a, "--record " + shell_quote(rec.string())).exit_status, 0);
  std::ifstream in(rec);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_TRUE(text.str().starts_with("{\"version\":2,")) << text.str().substr(0, 80);
  EXPECT_NE(text.str().find("\"buttons\":2"), std::string::npos);
  EXPECT_NE(text.str().find("\"buttons\":4"), std::string::npos);
  EXPECT_NE(text.str().find("\"modifiers\":1"), std::string::npos);
  const auto r = replay(rec, b);
  ASSERT_EQ(r.exit_status, 0) << r.output;
  EXPECT_TRUE(must_load(a).pixels == must_load(b).pixels);
}

TEST(Bench, JsonListsItsSteps) {
  const auto r = run_process(shell_quote(BIOSKETCH_APP) + " bench --json --runs 1 2>/dev/null");
  ASSERT_EQ(r.exit_status, 0) << r.output;
  EXPECT_NE(r.output.find("{\"steps\":{"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("\"canvas frame 1280x800 (ink)\":{\"median_ms\":"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("\"runs\":1"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace bs
