#include "io/scene_export.hpp"

#include <algorithm>
#include <array>
#include <map>

#include <glm/gtc/quaternion.hpp>

#include "derive/fibre_service.hpp"
#include "derive/fill_service.hpp"
#include "io/gltf_export.hpp"
#include "io/story_animation.hpp"

namespace bs {

namespace {

// A stroke whose points are all one point (a dot tapped into the exemplar).
bool is_dot(const synth::Stroke3D& s) {
  return !s.points.empty() &&
         std::all_of(s.points.begin(), s.points.end(), [&](const glm::vec3& p) { return p == s.points.front(); });
}

void add_fibres(ExportScene& scene, const FibreGeometry& g) {
  // One line set (and one point set, for dots) per distinct colour: a glTF primitive has
  // one material.
  std::map<std::array<float, 4>, std::size_t> lines_of, points_of;
  const std::string prefix = "fibres " + std::to_string(g.id) + " ";
  auto world = [&](const glm::vec3& p) { return glm::vec3(g.field_to_world * glm::vec4(p, 1.0f)); };
  for (const synth::Stroke3D& s : g.strokes) {
    if (s.points.empty()) continue;
    const std::array<float, 4> key{s.color.r, s.color.g, s.color.b, s.color.a};
    const glm::vec4 color = glm::clamp(s.color, glm::vec4(0.0f), glm::vec4(1.0f));
    if (is_dot(s)) {
      auto [it, inserted] = points_of.try_emplace(key, scene.points.size());
      if (inserted) scene.points.push_back({prefix + "dots " + std::to_string(points_of.size() - 1), {}, color});
      scene.points[it->second].positions.push_back(world(s.points.front()));
      continue;
    }
    auto [it, inserted] = lines_of.try_emplace(key, scene.lines.size());
    if (inserted) scene.lines.push_back({prefix + std::to_string(lines_of.size() - 1), {}, {}, color});
    ExportLines& lines = scene.lines[it->second];
    const auto first = std::uint32_t(lines.positions.size());
    for (const glm::vec3& p : s.points) lines.positions.push_back(world(p));
    for (std::uint32_t i = 0; i + 1 < s.points.size(); ++i) {
      lines.indices.push_back(first + i);
      lines.indices.push_back(first + i + 1);
    }
  }
}

}  // namespace

std::expected<void, std::string> export_scene_glb(const std::filesystem::path& path, const Document& doc,
                                                  const SceneGeometry& geometry) {
  if (const auto dir = path.parent_path(); !dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) return std::unexpected("cannot create the folder " + dir.string() + ": " + ec.message());
  }
  ExportScene scene;
  scene.unit_to_metres = kSceneUnitToMetres;
  std::map<std::uint32_t, std::size_t> mesh_index;  // shape id -> scene.meshes index
  for (const auto& shape : doc.shapes) {
    const TriMesh* mesh = geometry.mesh_of ? geometry.mesh_of(shape.id) : nullptr;
    if (!mesh || mesh->empty()) continue;
    ExportMesh m;
    m.name = std::string(category_info(shape.category).name) + " " + std::to_string(shape.id);
    m.mesh = mesh;
    m.color = shape.color;
    // Transparent membranes are seen from inside too (cells in a vessel).
    m.double_sided = shape.color.a < 1.0f;
    mesh_index[shape.id] = scene.meshes.size();
    scene.meshes.push_back(std::move(m));
  }
  for (const FibreGeometry& g : geometry.fibres) add_fibres(scene, g);

  const StoryAnimation story = sample_story_animation(geometry.story, doc.events);
  std::map<ElementRef, const ElementTrack*> track_of;
  for (const ElementTrack& t : story.elements) track_of[t.ref] = &t;
  ExportAnimation animation;
  animation.name = "story";

  // One node for an element at rest, else the moving node and its mesh under it (see the
  // header). `placement` is where the mesh sits when at rest (a clone's model).
  auto place = [&](const ElementRef& ref, std::string name, std::size_t mesh, const glm::mat4& placement) {
    auto it = track_of.find(ref);
    ExportNode node;
    node.kind = ExportGeometry::mesh;
    node.index = mesh;
    // Placements are rigid (clones: a turn about the skeleton plane's normal and a move).
    node.translation = glm::vec3(placement[3]);
    node.rotation = glm::quat_cast(glm::mat3(placement));
    if (it == track_of.end()) {
      node.name = std::move(name);
      scene.nodes.push_back(std::move(node));
      return;
    }
    const ElementTrack& t = *it->second;
    const std::size_t mover = scene.nodes.size();
    ExportNode moving;
    moving.name = name;
    moving.kind = ExportGeometry::none;
    moving.translation = t.translation;
    moving.rotation = t.rotation;
    moving.scale = glm::vec3(t.scale);
    scene.nodes.push_back(std::move(moving));
    node.name = name + " mesh";
    node.translation -= t.rest_centre;
    node.parent = int(mover);
    scene.nodes.push_back(std::move(node));
    if (!t.translation_times.empty())
      animation.channels.push_back({mover, ExportPath::translation, t.translation_times, t.translations, {}});
    if (!t.rotation_times.empty())
      animation.channels.push_back({mover, ExportPath::rotation, t.rotation_times, {}, t.rotations});
    if (!t.scale_times.empty()) {
      std::vector<glm::vec3> scales;
      for (float s : t.scales) scales.push_back(glm::vec3(s));
      animation.channels.push_back({mover, ExportPath::scale, t.scale_times, std::move(scales), {}});
    }
  };

  // Explicit nodes: the order (shapes, fibres, clones) and names are those the implicit
  // one-node-per-geometry rule gives, so a still scene comes out as it always has.
  for (const auto& shape : doc.shapes)
    if (auto it = mesh_index.find(shape.id); it != mesh_index.end())
      place({shape.id, 0, 0}, scene.meshes[it->second].name, it->second, glm::mat4(1.0f));
  for (std::size_t i = 0; i < scene.lines.size(); ++i)
    scene.nodes.push_back({scene.lines[i].name, ExportGeometry::lines, i});
  for (std::size_t i = 0; i < scene.points.size(); ++i)
    scene.nodes.push_back({scene.points[i].name, ExportGeometry::points, i});
  for (const FillGeometry& f : geometry.fills) {
    for (std::size_t n = 0; n < f.clones.size(); ++n) {
      const CloneInstance& c = f.clones[n];
      auto it = mesh_index.find(c.source);
      if (it == mesh_index.end()) continue;  // its source has no mesh yet
      place({c.source, f.id, std::uint32_t(n)},
            "clone " + std::to_string(f.id) + "." + std::to_string(n) + " of " + std::to_string(c.source), it->second,
            c.model);
    }
  }
  if (!animation.channels.empty()) scene.animations.push_back(std::move(animation));
  return export_glb(path, scene);
}

}  // namespace bs
