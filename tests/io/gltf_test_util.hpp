#pragma once
// Test helpers for the glTF exporter/importer: small closed meshes, a scratch folder, and
// GLB pack/unpack so that hostile files can be made from a valid export by patching.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <system_error>
#include <vector>

#include <unistd.h>

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <nlohmann/json.hpp>

#include "mesh/tri_mesh.hpp"

namespace bs::gltf_test {

// Axis-aligned cube [lo, hi]^3: 8 shared vertices, 12 CCW-outward triangles, no normals.
inline TriMesh cube(float lo = -1.0f, float hi = 1.0f) {
  TriMesh m;
  for (int i = 0; i < 8; ++i)
    m.positions.push_back({(i & 1) ? hi : lo, (i & 2) ? hi : lo, (i & 4) ? hi : lo});
  m.indices = {0, 2, 3, 0, 3, 1,   // -z
               4, 5, 7, 4, 7, 6,   // +z
               0, 1, 5, 0, 5, 4,   // -y
               2, 6, 7, 2, 7, 3,   // +y
               0, 4, 6, 0, 6, 2,   // -x
               1, 3, 7, 1, 7, 5};  // +x
  return m;
}

// UV sphere with exact unit normals; `rings` x `segments` quads, poles shared.
inline TriMesh sphere(float radius, int rings, int segments, glm::vec3 centre = glm::vec3(0.0f)) {
  TriMesh m;
  m.positions.push_back(centre + glm::vec3(0, 0, radius));
  m.normals.push_back({0, 0, 1});
  for (int r = 1; r < rings; ++r) {
    const float theta = glm::pi<float>() * static_cast<float>(r) / static_cast<float>(rings);
    for (int s = 0; s < segments; ++s) {
      const float phi = glm::two_pi<float>() * static_cast<float>(s) / static_cast<float>(segments);
      const glm::vec3 n(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
      m.positions.push_back(centre + radius * n);
      m.normals.push_back(n);
    }
  }
  m.positions.push_back(centre + glm::vec3(0, 0, -radius));
  m.normals.push_back({0, 0, -1});
  const auto ring = [&](int r, int s) {
    return static_cast<std::uint32_t>(1 + (r - 1) * segments + (s % segments));
  };
  const auto south = static_cast<std::uint32_t>(m.positions.size() - 1);
  for (int s = 0; s < segments; ++s) m.indices.insert(m.indices.end(), {0u, ring(1, s), ring(1, s + 1)});
  for (int r = 1; r + 1 < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const std::uint32_t a = ring(r, s), b = ring(r + 1, s), c = ring(r + 1, s + 1), d = ring(r, s + 1);
      m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
    }
  for (int s = 0; s < segments; ++s)
    m.indices.insert(m.indices.end(), {south, ring(rings - 1, s + 1), ring(rings - 1, s)});
  return m;
}

// A fresh folder under the system temp dir, removed on destruction.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& name) {
    m_path = std::filesystem::temp_directory_path() /
             ("bs_gltf_" + name + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(m_path);
    std::filesystem::create_directories(m_path);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(m_path, ec);
  }
  const std::filesystem::path& path() const { return m_path; }
  std::filesystem::path operator/(const std::string& f) const { return m_path / f; }

 private:
  std::filesystem::path m_path;
};

inline std::vector<unsigned char> read_bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline void write_bytes(const std::filesystem::path& p, const std::vector<unsigned char>& b) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
}

inline void write_text(const std::filesystem::path& p, const std::string& s) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << s;
}

inline std::uint32_t get_u32(const std::vector<unsigned char>& b, std::size_t at) {
  std::uint32_t v;
  std::memcpy(&v, b.data() + at, 4);
  return v;
}

inline void put_u32(std::vector<unsigned char>& b, std::size_t at, std::uint32_t v) {
  std::memcpy(b.data() + at, &v, 4);
}

// A well-formed GLB split into its JSON and BIN payload (assumes a valid input).
struct Glb {
  nlohmann::json json;
  std::vector<unsigned char> bin;
};

inline Glb unpack(const std::vector<unsigned char>& file) {
  Glb g;
  const std::uint32_t json_len = get_u32(file, 12);
  g.json = nlohmann::json::parse(file.begin() + 20, file.begin() + 20 + json_len);
  const std::size_t bin_at = 20 + json_len;
  if (bin_at + 8 <= file.size()) {
    const std::uint32_t bin_len = get_u32(file, bin_at);
    g.bin.assign(file.begin() + static_cast<long>(bin_at + 8), file.begin() + static_cast<long>(bin_at + 8 + bin_len));
  }
  return g;
}

// Packs JSON + BIN into a correctly framed GLB; lies are then patched into the bytes.
inline std::vector<unsigned char> pack(const nlohmann::json& json, const std::vector<unsigned char>& bin) {
  std::string text = json.dump();
  while (text.size() % 4 != 0) text += ' ';
  std::vector<unsigned char> bin_padded = bin;
  while (bin_padded.size() % 4 != 0) bin_padded.push_back(0);
  std::vector<unsigned char> out(12);
  auto push32 = [&](std::uint32_t v) {
    const std::size_t at = out.size();
    out.resize(at + 4);
    put_u32(out, at, v);
  };
  push32(static_cast<std::uint32_t>(text.size()));
  push32(0x4E4F534Au);
  out.insert(out.end(), text.begin(), text.end());
  if (!bin_padded.empty()) {
    push32(static_cast<std::uint32_t>(bin_padded.size()));
    push32(0x004E4942u);
    out.insert(out.end(), bin_padded.begin(), bin_padded.end());
  }
  put_u32(out, 0, 0x46546C67u);
  put_u32(out, 4, 2);
  put_u32(out, 8, static_cast<std::uint32_t>(out.size()));
  return out;
}

inline std::string base64(const std::vector<unsigned char>& data) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < data.size(); i += 3) {
    const std::uint32_t b0 = data[i];
    const std::uint32_t b1 = i + 1 < data.size() ? data[i + 1] : 0;
    const std::uint32_t b2 = i + 2 < data.size() ? data[i + 2] : 0;
    const std::uint32_t v = (b0 << 16) | (b1 << 8) | b2;
    out += k[(v >> 18) & 63];
    out += k[(v >> 12) & 63];
    out += i + 1 < data.size() ? k[(v >> 6) & 63] : '=';
    out += i + 2 < data.size() ? k[v & 63] : '=';
  }
  return out;
}

}  // namespace bs::gltf_test
