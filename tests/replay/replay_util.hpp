#pragma once
// For the end-to-end tests: traces written in the test (never in the repo) - pen strokes,
// actions and pauses on a clock, as a person at the table would make them - and the app
// binary replaying one headless into a screenshot and a glTF export.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <gtest/gtest.h>

#include "util/run_process.hpp"

namespace bs {

// A trace being written: pen strokes with the brush, actions, pauses.
class TraceWriter {
public:
  void action(const std::string& name, const std::string& value = "") {
    sep();
    m_out << "{\"t\":" << m_t << ",\"type\":\"action\",\"name\":\"" << name << "\"";
    if (!value.empty()) m_out << ",\"value\":\"" << value << "\"";
    m_out << "}";
    m_t += 0.1;
  }
  void stroke(const std::vector<glm::vec2>& pts, float pressure = 1.0f) {
    for (std::size_t i = 0; i < pts.size(); ++i) {
      sep();
      const char* phase = i == 0 ? "down" : i + 1 == pts.size() ? "up" : "move";
      m_out << "{\"t\":" << m_t << ",\"type\":\"pen\",\"phase\":\"" << phase << "\",\"x\":" << pts[i].x
            << ",\"y\":" << pts[i].y << ",\"p\":" << pressure << ",\"id\":" << m_id << "}";
      m_t += 1.0 / 120;
    }
    ++m_id;
    m_t += 0.1;
  }
  void pause(double s) { m_t += s; }
  std::string json() const { return "{\"version\":1,\"view\":[1280,800],\"events\":[" + m_out.str() + "]}"; }

private:
  void sep() {
    if (m_any) m_out << ",";
    m_any = true;
  }
  std::ostringstream m_out;
  double m_t = 0.1;
  int m_id = 0;
  bool m_any = false;
};

inline std::vector<glm::vec2> line(glm::vec2 a, glm::vec2 b, int n = 60) {
  std::vector<glm::vec2> p;
  for (int i = 0; i < n; ++i) p.push_back(a + (b - a) * (float(i) / float(n - 1)));
  return p;
}

// Replays `w` with the app into BIOSKETCH_REPLAY_OUT/<folder>/<name>.{json,png,glb}
// (screenshot and glTF export); returns the .glb path. A failed run fails the test.
inline std::filesystem::path replay_to_glb(const std::string& folder, const std::string& name, const TraceWriter& w) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(BIOSKETCH_REPLAY_OUT) / folder;
  fs::create_directories(dir);
  const fs::path trace = dir / (name + ".json"), glb = dir / (name + ".glb"), png = dir / (name + ".png");
  std::ofstream(trace) << w.json();
  const auto r = test::run_process(test::shell_quote(BIOSKETCH_APP) + " --headless --replay " +
                                   test::shell_quote(trace.string()) + " --screenshot " + test::shell_quote(png.string()) +
                                   " --export-gltf " + test::shell_quote(glb.string()));
  EXPECT_EQ(r.exit_status, 0) << r.output;
  return glb;
}

}  // namespace bs
