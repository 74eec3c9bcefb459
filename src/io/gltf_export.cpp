#include "io/gltf_export.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <exception>
#include <limits>
#include <map>
#include <sstream>
#include <tuple>

#include <glm/geometric.hpp>
#include <tiny_gltf.h>

#include "biosketch_version.hpp"
#include "core/atomic_file.hpp"

namespace bs {

namespace {

using Fail = std::unexpected<std::string>;

// Vertex counts at or above this would need the UNSIGNED_INT restart value 0xFFFFFFFF as an
// index, which glTF forbids; GLB itself caps the file at 4 GiB anyway.
constexpr std::size_t kMaxVertices = 0xFFFFFFFEu;
constexpr std::uint64_t kMaxGlbBytes = 0xFFFFFFF0u;

std::string quoted(const std::string& s) { return "'" + s + "'"; }

std::string describe(const char* kind, const char* array, std::size_t i, const std::string& name) {
  return std::string(kind) + " " + quoted(name) + " (" + array + "[" + std::to_string(i) + "])";
}

// glTF JSON must be UTF-8, and the serialiser throws on anything else; a name is only a
// label, so a stray byte becomes '?' instead of failing the export.
std::string utf8_name(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  std::size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    std::size_t len = 0;
    std::uint32_t cp = 0;
    if (c < 0x80) { len = 1; cp = c; }
    else if ((c & 0xE0) == 0xC0) { len = 2; cp = c & 0x1F; }
    else if ((c & 0xF0) == 0xE0) { len = 3; cp = c & 0x0F; }
    else if ((c & 0xF8) == 0xF0) { len = 4; cp = c & 0x07; }
    bool ok = len > 0 && i + len <= s.size();
    for (std::size_t k = 1; ok && k < len; ++k) {
      const auto d = static_cast<unsigned char>(s[i + k]);
      ok = (d & 0xC0) == 0x80;
      cp = (cp << 6) | (d & 0x3F);
    }
    // Overlong forms, surrogates and code points past U+10FFFF are not UTF-8 either.
    static constexpr std::uint32_t kMin[] = {0, 0, 0x80, 0x800, 0x10000};
    ok = ok && cp >= kMin[len] && cp <= 0x10FFFF && !(cp >= 0xD800 && cp <= 0xDFFF);
    if (ok) {
      out.append(s, i, len);
      i += len;
    } else {
      out += '?';
      ++i;
    }
  }
  return out;
}

bool finite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite(glm::vec4 v) { return finite(glm::vec3(v)) && std::isfinite(v.w); }

// Appends raw bytes so that the next view starts 4-byte aligned (glTF requires accessor
// offsets to be multiples of the component size; 4 covers every type we write).
std::size_t append_aligned(std::vector<unsigned char>& bin, const void* data, std::size_t bytes) {
  while (bin.size() % 4 != 0) bin.push_back(0);
  const std::size_t offset = bin.size();
  const auto* p = static_cast<const unsigned char*>(data);
  bin.insert(bin.end(), p, p + bytes);
  return offset;
}

// target 0: none (animation data, which is never a vertex or index buffer).
int add_view(tinygltf::Model& model, std::vector<unsigned char>& bin, const void* data,
             std::size_t bytes, int target) {
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = append_aligned(bin, data, bytes);
  view.byteLength = bytes;
  view.target = target;
  model.bufferViews.push_back(std::move(view));
  return static_cast<int>(model.bufferViews.size() - 1);
}

int add_accessor(tinygltf::Model& model, int view, int component_type, int type, std::size_t count) {
  tinygltf::Accessor acc;
  acc.bufferView = view;
  acc.byteOffset = 0;
  acc.componentType = component_type;
  acc.type = type;
  acc.count = count;
  model.accessors.push_back(std::move(acc));
  return static_cast<int>(model.accessors.size() - 1);
}

// Positions in metres as float, with the exact float min/max (validators compare the
// declared bounds against the stored floats, so they must come from the same values).
int add_positions(tinygltf::Model& model, std::vector<unsigned char>& bin,
                  const std::vector<glm::vec3>& metres) {
  const int view = add_view(model, bin, metres.data(), metres.size() * sizeof(glm::vec3),
                            TINYGLTF_TARGET_ARRAY_BUFFER);
  const int acc = add_accessor(model, view, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3,
                               metres.size());
  glm::vec3 lo = metres.front();
  glm::vec3 hi = metres.front();
  for (const glm::vec3& p : metres) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  model.accessors[acc].minValues = {lo.x, lo.y, lo.z};
  model.accessors[acc].maxValues = {hi.x, hi.y, hi.z};
  return acc;
}

int add_indices(tinygltf::Model& model, std::vector<unsigned char>& bin,
                const std::vector<std::uint32_t>& indices, std::size_t vertex_count) {
  int view = -1;
  int component = 0;
  if (vertex_count < 0xFFFFu) {
    std::vector<std::uint16_t> small(indices.begin(), indices.end());
    view = add_view(model, bin, small.data(), small.size() * sizeof(std::uint16_t),
                    TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    component = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
  } else {
    view = add_view(model, bin, indices.data(), indices.size() * sizeof(std::uint32_t),
                    TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    component = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
  }
  return add_accessor(model, view, component, TINYGLTF_TYPE_SCALAR, indices.size());
}

// Scales to metres and refuses what a viewer cannot draw: a non-finite coordinate, also one
// that only overflows once scaled.
std::expected<std::vector<glm::vec3>, std::string> to_metres(const std::vector<glm::vec3>& pos,
                                                             double unit, const std::string& who) {
  std::vector<glm::vec3> out(pos.size());
  for (std::size_t v = 0; v < pos.size(); ++v) {
    const glm::vec3 p = pos[v];
    const glm::vec3 m{static_cast<float>(p.x * unit), static_cast<float>(p.y * unit),
                      static_cast<float>(p.z * unit)};
    if (!finite(p) || !finite(m)) {
      std::ostringstream s;
      s << who << ": vertex " << v << " has a non-finite position (" << p.x << ", " << p.y << ", "
        << p.z << ")";
      return Fail(s.str());
    }
    out[v] = m;
  }
  return out;
}

std::expected<void, std::string> check_indices(const std::vector<std::uint32_t>& indices,
                                               std::size_t vertex_count, std::size_t arity,
                                               const char* what, const std::string& who) {
  if (indices.size() % arity != 0)
    return Fail(who + ": " + std::to_string(indices.size()) + " indices is not a whole number of " +
                what);
  for (std::size_t i = 0; i < indices.size(); ++i) {
    if (indices[i] >= vertex_count)
      return Fail(who + ": index " + std::to_string(i) + " is " + std::to_string(indices[i]) +
                  " but there are only " + std::to_string(vertex_count) + " vertices");
  }
  return {};
}

// Unit normals: the given ones normalised; missing, zero or non-finite ones replaced by the
// area-weighted average of the adjacent face normals (the cross product's length is twice
// the area, so summing unnormalised cross products weights by area for free).
std::vector<glm::vec3> unit_normals(const TriMesh& mesh) {
  const std::size_t n = mesh.positions.size();
  std::vector<glm::vec3> out(n, glm::vec3(0.0f));
  std::vector<bool> need(n, true);
  bool any_needed = false;
  for (std::size_t v = 0; v < n; ++v) {
    if (v < mesh.normals.size()) {
      const glm::vec3 g = mesh.normals[v];
      const float len = glm::length(g);
      if (finite(g) && std::isfinite(len) && len > 1e-20f) {
        out[v] = g / len;
        need[v] = false;
        continue;
      }
    }
    any_needed = true;
  }
  if (!any_needed) return out;

  std::vector<glm::dvec3> acc(n, glm::dvec3(0.0));
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const std::uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
    const glm::dvec3 pa(mesh.positions[a]), pb(mesh.positions[b]), pc(mesh.positions[c]);
    const glm::dvec3 face = glm::cross(pb - pa, pc - pa);
    acc[a] += face;
    acc[b] += face;
    acc[c] += face;
  }
  for (std::size_t v = 0; v < n; ++v) {
    if (!need[v]) continue;
    const double len = glm::length(acc[v]);
    // A vertex that only touches degenerate faces has no direction; +Z keeps the accessor
    // valid (unit length) and such a vertex covers no pixels anyway.
    out[v] = (std::isfinite(len) && len > 0.0) ? glm::vec3(acc[v] / len) : glm::vec3(0, 0, 1);
  }
  return out;
}

struct MaterialKey {
  float r, g, b, a;
  bool double_sided;
  auto tie() const { return std::tie(r, g, b, a, double_sided); }
  bool operator<(const MaterialKey& o) const { return tie() < o.tie(); }
};

class MaterialTable {
 public:
  explicit MaterialTable(tinygltf::Model& model) : m_model(model) {}

  std::expected<int, std::string> get(glm::vec4 color, bool double_sided, const std::string& who) {
    if (!finite(color)) return Fail(who + ": colour is not finite");
    color = glm::clamp(color, glm::vec4(0.0f), glm::vec4(1.0f));
    const MaterialKey key{color.r, color.g, color.b, color.a, double_sided};
    if (auto it = m_index.find(key); it != m_index.end()) return it->second;

    tinygltf::Material mat;
    mat.name = "material_" + std::to_string(m_model.materials.size());
    mat.pbrMetallicRoughness.baseColorFactor = {color.r, color.g, color.b, color.a};
    // Matte, non-metal: the paper's look is lit paper and ink, not shiny plastic.
    mat.pbrMetallicRoughness.metallicFactor = 0.0;
    mat.pbrMetallicRoughness.roughnessFactor = 1.0;
    mat.alphaMode = color.a < 1.0f ? "BLEND" : "OPAQUE";
    mat.doubleSided = double_sided;
    m_model.materials.push_back(std::move(mat));
    const int index = static_cast<int>(m_model.materials.size() - 1);
    m_index.emplace(key, index);
    return index;
  }

 private:
  tinygltf::Model& m_model;
  std::map<MaterialKey, int> m_index;
};

// Builds the glTF mesh for one geometry; returns -1 for geometry with nothing to draw.
std::expected<int, std::string> add_mesh(tinygltf::Model& model, std::vector<unsigned char>& bin,
                                         MaterialTable& materials, const ExportMesh& m,
                                         std::size_t i, double unit, bool build) {
  const std::string who = describe("mesh", "meshes", i, m.name);
  if (m.mesh == nullptr) return Fail(who + ": no TriMesh given");
  const TriMesh& mesh = *m.mesh;
  if (mesh.positions.size() > kMaxVertices)
    return Fail(who + ": too many vertices for glTF (" + std::to_string(mesh.positions.size()) + ")");
  if (!mesh.normals.empty() && mesh.normals.size() != mesh.positions.size())
    return Fail(who + ": " + std::to_string(mesh.normals.size()) + " normals for " +
                std::to_string(mesh.positions.size()) + " positions");
  auto metres = to_metres(mesh.positions, unit, who);
  if (!metres) return Fail(metres.error());
  if (auto ok = check_indices(mesh.indices, mesh.positions.size(), 3, "triangles", who); !ok)
    return Fail(ok.error());
  if (!finite(m.color)) return Fail(who + ": colour is not finite");
  if (!build || mesh.indices.empty()) return -1;
  auto material = materials.get(m.color, m.double_sided, who);
  if (!material) return Fail(material.error());

  const std::vector<glm::vec3> normals = unit_normals(mesh);
  tinygltf::Primitive prim;
  prim.mode = TINYGLTF_MODE_TRIANGLES;
  prim.attributes["POSITION"] = add_positions(model, bin, *metres);
  const int nview = add_view(model, bin, normals.data(), normals.size() * sizeof(glm::vec3),
                             TINYGLTF_TARGET_ARRAY_BUFFER);
  prim.attributes["NORMAL"] =
      add_accessor(model, nview, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, normals.size());
  prim.indices = add_indices(model, bin, mesh.indices, mesh.positions.size());
  prim.material = *material;

  tinygltf::Mesh out;
  out.name = utf8_name(m.name);
  out.primitives.push_back(std::move(prim));
  model.meshes.push_back(std::move(out));
  return static_cast<int>(model.meshes.size() - 1);
}

std::expected<int, std::string> add_lines(tinygltf::Model& model, std::vector<unsigned char>& bin,
                                          MaterialTable& materials, const ExportLines& l,
                                          std::size_t i, double unit, bool build) {
  const std::string who = describe("lines", "lines", i, l.name);
  if (l.positions.size() > kMaxVertices) return Fail(who + ": too many vertices for glTF");
  auto metres = to_metres(l.positions, unit, who);
  if (!metres) return Fail(metres.error());
  if (auto ok = check_indices(l.indices, l.positions.size(), 2, "segments", who); !ok)
    return Fail(ok.error());
  if (!finite(l.color)) return Fail(who + ": colour is not finite");
  if (!build || l.indices.empty()) return -1;
  auto material = materials.get(l.color, false, who);
  if (!material) return Fail(material.error());

  tinygltf::Primitive prim;
  prim.mode = TINYGLTF_MODE_LINE;
  prim.attributes["POSITION"] = add_positions(model, bin, *metres);
  prim.indices = add_indices(model, bin, l.indices, l.positions.size());
  prim.material = *material;
  tinygltf::Mesh out;
  out.name = utf8_name(l.name);
  out.primitives.push_back(std::move(prim));
  model.meshes.push_back(std::move(out));
  return static_cast<int>(model.meshes.size() - 1);
}

std::expected<int, std::string> add_points(tinygltf::Model& model, std::vector<unsigned char>& bin,
                                           MaterialTable& materials, const ExportPoints& p,
                                           std::size_t i, double unit, bool build) {
  const std::string who = describe("points", "points", i, p.name);
  if (p.positions.size() > kMaxVertices) return Fail(who + ": too many vertices for glTF");
  auto metres = to_metres(p.positions, unit, who);
  if (!metres) return Fail(metres.error());
  if (!finite(p.color)) return Fail(who + ": colour is not finite");
  if (!build || p.positions.empty()) return -1;
  auto material = materials.get(p.color, false, who);
  if (!material) return Fail(material.error());

  tinygltf::Primitive prim;
  prim.mode = TINYGLTF_MODE_POINTS;
  prim.attributes["POSITION"] = add_positions(model, bin, *metres);
  prim.material = *material;
  tinygltf::Mesh out;
  out.name = utf8_name(p.name);
  out.primitives.push_back(std::move(prim));
  model.meshes.push_back(std::move(out));
  return static_cast<int>(model.meshes.size() - 1);
}

std::expected<tinygltf::Node, std::string> make_node(const ExportNode& n, std::size_t i, int mesh,
                                                     double unit) {
  const std::string who = describe("node", "nodes", i, n.name);
  const glm::vec3 t = n.translation;
  const glm::dvec3 tm = glm::dvec3(t) * unit;
  if (!finite(t) || !std::isfinite(tm.x) || !std::isfinite(tm.y) || !std::isfinite(tm.z))
    return Fail(who + ": translation is not finite");
  if (!finite(n.scale)) return Fail(who + ": scale is not finite");
  const glm::dquat q(n.rotation);
  const double qlen = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  if (!std::isfinite(qlen) || qlen < 1e-12) return Fail(who + ": rotation is not a valid quaternion");

  tinygltf::Node node;
  node.name = utf8_name(n.name);
  node.mesh = mesh;
  // Identity parts stay implicit: smaller file, and the defaults are exact.
  if (tm != glm::dvec3(0.0)) node.translation = {tm.x, tm.y, tm.z};
  const glm::dquat u = q / qlen;
  if (!(u.x == 0.0 && u.y == 0.0 && u.z == 0.0)) node.rotation = {u.x, u.y, u.z, u.w};
  if (n.scale != glm::vec3(1.0f)) node.scale = {n.scale.x, n.scale.y, n.scale.z};
  return node;
}

const char* path_name(ExportPath p) {
  switch (p) {
    case ExportPath::translation: return "translation";
    case ExportPath::rotation: return "rotation";
    case ExportPath::scale: return "scale";
  }
  return "unknown";
}

// Checks one channel and gives its values as written: translations in metres, unit
// quaternions (x, y, z, w), scales as they are.
std::expected<std::vector<float>, std::string> channel_values(const ExportChannel& c, const std::string& who,
                                                              double unit) {
  if (c.times.empty()) return Fail(who + ": no keys");
  for (std::size_t k = 0; k < c.times.size(); ++k) {
    const float t = c.times[k];
    if (!std::isfinite(t) || t < 0.0f)
      return Fail(who + ": key " + std::to_string(k) + " has the time " + std::to_string(t) +
                  ", not a finite time >= 0");
    if (k > 0 && !(t > c.times[k - 1]))
      return Fail(who + ": key times must strictly increase (key " + std::to_string(k) + ")");
  }
  const bool rotation = c.path == ExportPath::rotation;
  const std::size_t count = rotation ? c.rotations.size() : c.vectors.size();
  if (count != c.times.size())
    return Fail(who + ": " + std::to_string(count) + " values for " + std::to_string(c.times.size()) + " keys");
  std::vector<float> out;
  out.reserve(count * (rotation ? 4 : 3));
  for (std::size_t k = 0; k < count; ++k) {
    if (rotation) {
      const glm::dquat q(c.rotations[k]);
      const double len = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
      if (!std::isfinite(len) || len < 1e-12)
        return Fail(who + ": key " + std::to_string(k) + " is not a valid quaternion");
      const glm::dquat u = q / len;
      out.insert(out.end(), {float(u.x), float(u.y), float(u.z), float(u.w)});
      continue;
    }
    const double f = c.path == ExportPath::translation ? unit : 1.0;
    const glm::dvec3 v = glm::dvec3(c.vectors[k]) * f;
    const glm::vec3 written(v);
    if (!finite(c.vectors[k]) || !finite(written))
      return Fail(who + ": key " + std::to_string(k) + " has a non-finite value");
    out.insert(out.end(), {written.x, written.y, written.z});
  }
  return out;
}

// One animation: a LINEAR sampler per channel; key times stored once per distinct list.
// Channels that drive a node left out of the file are left out; so is an animation with
// no channel left.
std::expected<void, std::string> add_animation(tinygltf::Model& model, std::vector<unsigned char>& bin,
                                               const ExportAnimation& a, std::size_t ai,
                                               const std::vector<int>& node_of, std::size_t node_count,
                                               double unit) {
  tinygltf::Animation out;
  out.name = utf8_name(a.name);
  std::map<std::vector<float>, int> times_accessor;
  std::map<std::pair<std::size_t, ExportPath>, std::size_t> driven;  // (node, path) -> channel
  const std::string anim_who = describe("animation", "animations", ai, a.name);
  for (std::size_t ci = 0; ci < a.channels.size(); ++ci) {
    const ExportChannel& c = a.channels[ci];
    const std::string who = anim_who + " channel " + std::to_string(ci);
    if (c.node >= node_count)
      return Fail(who + ": drives node " + std::to_string(c.node) + ", which does not exist");
    if (auto [it, inserted] = driven.emplace(std::pair(c.node, c.path), ci); !inserted)
      return Fail(who + ": node " + std::to_string(c.node) + "'s " + path_name(c.path) +
                  " is already driven by channel " + std::to_string(it->second));
    auto values = channel_values(c, who, unit);
    if (!values) return Fail(values.error());
    if (node_of[c.node] < 0) continue;

    auto [t, fresh] = times_accessor.try_emplace(c.times, -1);
    if (fresh) {
      const int view = add_view(model, bin, c.times.data(), c.times.size() * sizeof(float), 0);
      t->second = add_accessor(model, view, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR, c.times.size());
      // The spec requires the bounds of animation inputs.
      model.accessors[std::size_t(t->second)].minValues = {c.times.front()};
      model.accessors[std::size_t(t->second)].maxValues = {c.times.back()};
    }
    const bool rotation = c.path == ExportPath::rotation;
    const int view = add_view(model, bin, values->data(), values->size() * sizeof(float), 0);
    const int output = add_accessor(model, view, TINYGLTF_COMPONENT_TYPE_FLOAT,
                                    rotation ? TINYGLTF_TYPE_VEC4 : TINYGLTF_TYPE_VEC3, c.times.size());
    tinygltf::AnimationSampler sampler;
    sampler.input = t->second;
    sampler.output = output;
    sampler.interpolation = "LINEAR";
    out.samplers.push_back(std::move(sampler));
    tinygltf::AnimationChannel channel;
    channel.sampler = static_cast<int>(out.samplers.size() - 1);
    channel.target_node = node_of[c.node];
    channel.target_path = path_name(c.path);
    out.channels.push_back(std::move(channel));
  }
  if (!out.channels.empty()) model.animations.push_back(std::move(out));
  return {};
}

std::expected<std::string, std::string> build_glb(const ExportScene& scene) {
  const double unit = scene.unit_to_metres;
  if (!std::isfinite(unit) || unit <= 0.0)
    return Fail("unit_to_metres must be a finite positive number, got " + std::to_string(unit));

  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = std::string("Bio-Sketch ") + BIOSKETCH_VERSION;
  tinygltf::Value::Object info;
  info["scene_unit_to_metres"] = tinygltf::Value(unit);
  info["positions"] = tinygltf::Value(std::string("metres"));
  tinygltf::Value::Object extras;
  extras["biosketch"] = tinygltf::Value(std::move(info));
  model.asset.extras = tinygltf::Value(std::move(extras));

  // The nodes first: they decide which geometry goes into the file. Geometry that no node
  // places is still checked (bad data is a bug worth reporting) but not written, since no
  // viewer would ever show it.
  std::vector<ExportNode> nodes = scene.nodes;
  if (nodes.empty()) {
    auto implicit = [&](ExportGeometry kind, std::size_t count, auto name_of) {
      for (std::size_t i = 0; i < count; ++i) {
        ExportNode n;
        n.name = name_of(i);
        n.kind = kind;
        n.index = i;
        nodes.push_back(n);
      }
    };
    implicit(ExportGeometry::mesh, scene.meshes.size(), [&](std::size_t i) { return scene.meshes[i].name; });
    implicit(ExportGeometry::lines, scene.lines.size(), [&](std::size_t i) { return scene.lines[i].name; });
    implicit(ExportGeometry::points, scene.points.size(), [&](std::size_t i) { return scene.points[i].name; });
  }
  std::vector<bool> mesh_used(scene.meshes.size()), lines_used(scene.lines.size()),
      points_used(scene.points.size());
  auto used_flag = [&](ExportGeometry kind) -> std::pair<std::vector<bool>*, const char*> {
    switch (kind) {
      case ExportGeometry::mesh: return {&mesh_used, "meshes"};
      case ExportGeometry::lines: return {&lines_used, "lines"};
      case ExportGeometry::points: return {&points_used, "points"};
      case ExportGeometry::none: return {nullptr, "none"};
    }
    return {nullptr, "unknown geometry"};
  };
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const int parent = nodes[i].parent;
    if (parent != -1 && !(parent >= 0 && std::size_t(parent) < i))
      return Fail(describe("node", "nodes", i, nodes[i].name) + ": its parent " + std::to_string(parent) +
                  " is not an earlier node");
    if (nodes[i].kind == ExportGeometry::none) continue;
    auto [flags, array] = used_flag(nodes[i].kind);
    if (flags == nullptr || nodes[i].index >= flags->size())
      return Fail(describe("node", "nodes", i, nodes[i].name) + ": references " + array + "[" +
                  std::to_string(nodes[i].index) + "], which does not exist");
    (*flags)[nodes[i].index] = true;
  }

  std::vector<unsigned char> bin;
  MaterialTable materials(model);
  // glTF mesh index per geometry; -1 = not written (unused or nothing to draw).
  std::vector<int> mesh_of, lines_of, points_of;
  for (std::size_t i = 0; i < scene.meshes.size(); ++i) {
    auto r = add_mesh(model, bin, materials, scene.meshes[i], i, unit, mesh_used[i]);
    if (!r) return Fail(r.error());
    mesh_of.push_back(*r);
  }
  for (std::size_t i = 0; i < scene.lines.size(); ++i) {
    auto r = add_lines(model, bin, materials, scene.lines[i], i, unit, lines_used[i]);
    if (!r) return Fail(r.error());
    lines_of.push_back(*r);
  }
  for (std::size_t i = 0; i < scene.points.size(); ++i) {
    auto r = add_points(model, bin, materials, scene.points[i], i, unit, points_used[i]);
    if (!r) return Fail(r.error());
    points_of.push_back(*r);
  }

  tinygltf::Scene gscene;
  gscene.name = "scene";
  std::vector<int> node_of(nodes.size(), -1);  // glTF node per ExportNode; -1 = left out
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const ExportNode& n = nodes[i];
    int mesh = -1;
    if (n.kind != ExportGeometry::none) {
      const std::vector<int>& table = n.kind == ExportGeometry::mesh    ? mesh_of
                                      : n.kind == ExportGeometry::lines ? lines_of
                                                                        : points_of;
      mesh = table[n.index];
    }
    auto node = make_node(n, i, mesh, unit);
    if (!node) return Fail(node.error());
    if (n.kind != ExportGeometry::none && mesh < 0) continue;  // empty geometry: nothing to place
    if (n.parent >= 0 && node_of[std::size_t(n.parent)] < 0) continue;  // its parent was left out
    model.nodes.push_back(std::move(*node));
    const int index = static_cast<int>(model.nodes.size() - 1);
    node_of[i] = index;
    if (n.parent >= 0)
      model.nodes[std::size_t(node_of[std::size_t(n.parent)])].children.push_back(index);
    else
      gscene.nodes.push_back(index);
  }
  model.scenes.push_back(std::move(gscene));
  model.defaultScene = 0;

  for (std::size_t a = 0; a < scene.animations.size(); ++a)
    if (auto ok = add_animation(model, bin, scene.animations[a], a, node_of, nodes.size(), unit); !ok)
      return Fail(ok.error());

  if (bin.size() > kMaxGlbBytes) return Fail("the scene is too large for one GLB file (4 GiB)");
  if (!bin.empty()) {
    while (bin.size() % 4 != 0) bin.push_back(0);
    tinygltf::Buffer buffer;
    buffer.data = std::move(bin);
    model.buffers.push_back(std::move(buffer));
  }

  tinygltf::TinyGLTF writer;
  std::ostringstream out;
  try {
    if (!writer.WriteGltfSceneToStream(&model, out, /*prettyPrint=*/false, /*writeBinary=*/true))
      return Fail("tinygltf could not serialise the scene");
  } catch (const std::exception& e) {
    return Fail(std::string("tinygltf could not serialise the scene: ") + e.what());
  }
  std::string bytes = std::move(out).str();
  if (bytes.size() > kMaxGlbBytes) return Fail("the scene is too large for one GLB file (4 GiB)");
  return bytes;
}

}  // namespace

std::expected<void, std::string> export_glb(const std::filesystem::path& path,
                                            const ExportScene& scene) {
  auto bytes = build_glb(scene);
  if (!bytes) return Fail("cannot export " + path.string() + ": " + bytes.error());
  // The writer's message names the path already ("cannot write x.glb: ...").
  return write_file_atomic(path, *bytes);
}

}  // namespace bs
