#pragma once
// Test helper: plays the node animation of a GLB the way a glTF viewer does (LINEAR:
// vectors interpolated linearly, rotations spherically along the shorter arc; before the
// first key the first value, after the last the last) and gives each node's world matrix
// at a time. Written from the glTF 2.0 specification, independently of the exporter.
// Assumes a valid file (the validator test checks that): float accessors, tightly packed.
#include <cmath>
#include <cstring>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <nlohmann/json.hpp>

#include "io/gltf_test_util.hpp"

namespace bs::gltf_test {

class AnimationReader {
 public:
  struct Track {
    std::vector<double> times;
    std::vector<std::vector<double>> values;  // 3 or 4 numbers a key
    std::string interpolation;
  };

  explicit AnimationReader(const Glb& glb, std::size_t animation = 0) : m_json(glb.json), m_bin(glb.bin) {
    const auto& nodes = m_json.value("nodes", nlohmann::json::array());
    m_parent.assign(nodes.size(), -1);
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      m_by_name[nodes[i].value("name", std::string())] = int(i);
      for (const auto& c : nodes[i].value("children", nlohmann::json::array())) m_parent[c.get<std::size_t>()] = int(i);
    }
    if (!m_json.contains("animations") || animation >= m_json["animations"].size()) return;
    const auto& a = m_json["animations"][animation];
    for (const auto& ch : a["channels"]) {
      const auto& s = a["samplers"][ch["sampler"].get<std::size_t>()];
      Track t;
      t.interpolation = s.value("interpolation", std::string("LINEAR"));
      for (const auto& v : floats(s["input"].get<std::size_t>())) t.times.push_back(v[0]);
      t.values = floats(s["output"].get<std::size_t>());
      m_tracks[{ch["target"]["node"].get<int>(), ch["target"]["path"].get<std::string>()}] = std::move(t);
    }
  }

  // -1 when no node has that name.
  int node(const std::string& name) const {
    auto it = m_by_name.find(name);
    return it == m_by_name.end() ? -1 : it->second;
  }
  int parent(int node) const { return m_parent[std::size_t(node)]; }
  std::size_t node_count() const { return m_parent.size(); }
  const Track* track(int node, const std::string& path) const {
    auto it = m_tracks.find({node, path});
    return it == m_tracks.end() ? nullptr : &it->second;
  }
  std::size_t channel_count() const { return m_tracks.size(); }
  bool drives(int node) const {
    return track(node, "translation") || track(node, "rotation") || track(node, "scale");
  }

  // The node's local TRS at time t (seconds): animated where a channel drives it.
  glm::dvec3 translation(int n, double t) const { return vec3(n, "translation", t, glm::dvec3(0.0)); }
  glm::dvec3 scale(int n, double t) const { return vec3(n, "scale", t, glm::dvec3(1.0)); }
  glm::dquat rotation(int n, double t) const {
    glm::dquat q(1.0, 0.0, 0.0, 0.0);
    const auto& node = m_json["nodes"][std::size_t(n)];
    if (node.contains("rotation")) {
      const auto& r = node["rotation"];
      q = glm::dquat(r[3].get<double>(), r[0].get<double>(), r[1].get<double>(), r[2].get<double>());
    }
    if (const Track* tr = track(n, "rotation")) {
      auto at = [&](std::size_t k) {
        const auto& v = tr->values[k];
        return glm::dquat(v[3], v[0], v[1], v[2]);
      };
      const auto [i, u] = segment(*tr, t);
      if (u <= 0.0) return at(i);
      glm::dquat a = at(i), b = at(i + 1);
      double d = glm::dot(a, b);
      if (d < 0.0) b = -b, d = -d;
      if (d > 1.0 - 1e-12) return glm::normalize(a * (1.0 - u) + b * u);
      const double theta = std::acos(d);
      return a * (std::sin((1.0 - u) * theta) / std::sin(theta)) + b * (std::sin(u * theta) / std::sin(theta));
    }
    return q;
  }

  glm::dmat4 local(int n, double t) const {
    glm::dmat4 m = glm::translate(glm::dmat4(1.0), translation(n, t));
    m = m * glm::mat4_cast(rotation(n, t));
    return glm::scale(m, scale(n, t));
  }
  glm::dmat4 world(int n, double t) const {
    glm::dmat4 m = local(n, t);
    for (int p = parent(n); p >= 0; p = parent(p)) m = local(p, t) * m;
    return m;
  }

 private:
  // The key before t and the weight of the one after (0: exactly that key, or clamped).
  static std::pair<std::size_t, double> segment(const Track& tr, double t) {
    if (t <= tr.times.front()) return {0, 0.0};
    if (t >= tr.times.back()) return {tr.times.size() - 1, 0.0};
    std::size_t i = 0;
    while (tr.times[i + 1] <= t) ++i;
    return {i, (t - tr.times[i]) / (tr.times[i + 1] - tr.times[i])};
  }

  glm::dvec3 vec3(int n, const char* path, double t, glm::dvec3 fallback) const {
    const auto& node = m_json["nodes"][std::size_t(n)];
    if (node.contains(path)) {
      const auto& v = node[path];
      fallback = {v[0].get<double>(), v[1].get<double>(), v[2].get<double>()};
    }
    const Track* tr = track(n, path);
    if (!tr) return fallback;
    const auto [i, u] = segment(*tr, t);
    auto at = [&](std::size_t k) { return glm::dvec3(tr->values[k][0], tr->values[k][1], tr->values[k][2]); };
    return u <= 0.0 ? at(i) : at(i) * (1.0 - u) + at(i + 1) * u;
  }

  std::vector<std::vector<double>> floats(std::size_t accessor) const {
    const auto& a = m_json["accessors"][accessor];
    const auto& view = m_json["bufferViews"][a["bufferView"].get<std::size_t>()];
    const std::size_t at = view.value("byteOffset", std::size_t(0)) + a.value("byteOffset", std::size_t(0));
    const std::string type = a["type"];
    const std::size_t width = type == "SCALAR" ? 1 : type == "VEC3" ? 3 : 4;
    std::vector<std::vector<double>> out(a["count"].get<std::size_t>(), std::vector<double>(width));
    for (std::size_t k = 0; k < out.size(); ++k)
      for (std::size_t c = 0; c < width; ++c) {
        float f;
        std::memcpy(&f, m_bin.data() + at + 4 * (k * width + c), 4);
        out[k][c] = f;
      }
    return out;
  }

  nlohmann::json m_json;
  std::vector<unsigned char> m_bin;
  std::vector<int> m_parent;
  std::map<std::string, int> m_by_name;
  std::map<std::pair<int, std::string>, Track> m_tracks;
};

}  // namespace bs::gltf_test
