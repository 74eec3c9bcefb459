// Writes a small but complete sample scene with export_glb, for the Khronos validator test:
// a translucent vessel-like capsule, an opaque cell mesh instanced three times (one clone
// mirrored), a large mesh that needs 32-bit indices, flow lines and bacteria points.
//
// The file is read back with our own importer before the validator sees it: the six
// placed triangle meshes (a vessel, three cell instances, a box, the big mesh) must come
// back, or the program fails (exit 1) and so does the test that runs it.
//
//   gltf_export_sample OUT.glb
#include <cstdio>

#include "io/gltf_export.hpp"
#include "io/gltf_import.hpp"
#include "io/gltf_test_util.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: gltf_export_sample OUT.glb\n");
    return 2;
  }
  using namespace bs;
  const TriMesh vessel = gltf_test::sphere(40.0f, 24, 48);   // micrometres
  const TriMesh cell = gltf_test::sphere(6.0f, 10, 16);
  TriMesh box = gltf_test::cube(-2.0f, 2.0f);                  // normals recomputed on export
  const TriMesh big = gltf_test::sphere(10.0f, 260, 260);      // > 65535 vertices

  ExportScene scene;
  scene.unit_to_metres = 1e-6;
  scene.meshes.push_back({"vessel", &vessel, {0.85f, 0.3f, 0.3f, 0.4f}, true});
  scene.meshes.push_back({"cell", &cell, {0.9f, 0.8f, 0.2f, 1.0f}, false});
  scene.meshes.push_back({"box", &box, {0.2f, 0.4f, 0.9f, 1.0f}, false});
  scene.meshes.push_back({"big", &big, {0.5f, 0.5f, 0.5f, 1.0f}, false});

  ExportLines flow;
  flow.name = "flow";
  for (int i = 0; i <= 20; ++i) flow.positions.push_back({-40.0f + 4.0f * static_cast<float>(i), 0.0f, 0.0f});
  for (std::uint32_t i = 0; i < 20; ++i) flow.indices.insert(flow.indices.end(), {i, i + 1});
  flow.color = {0.1f, 0.1f, 0.1f, 1.0f};
  scene.lines.push_back(flow);

  ExportPoints bacteria;
  bacteria.name = "bacteria";
  for (int i = 0; i < 10; ++i) bacteria.positions.push_back({static_cast<float>(i), 5.0f, -3.0f});
  bacteria.color = {0.2f, 0.7f, 0.2f, 1.0f};
  scene.points.push_back(bacteria);

  auto node = [](std::string name, ExportGeometry kind, std::size_t index, glm::vec3 t,
                 glm::quat r = glm::quat(1, 0, 0, 0), glm::vec3 s = glm::vec3(1.0f)) {
    return ExportNode{std::move(name), kind, index, t, r, s};
  };
  scene.nodes = {
      node("vessel", ExportGeometry::mesh, 0, {0, 0, 0}),
      node("cell_0", ExportGeometry::mesh, 1, {-20, 0, 0}),
      node("cell_1", ExportGeometry::mesh, 1, {0, 10, 5}, glm::angleAxis(0.7f, glm::vec3(0, 0, 1))),
      node("cell_2", ExportGeometry::mesh, 1, {20, 0, 0}, glm::quat(1, 0, 0, 0), {-1.0f, 1.2f, 0.8f}),
      node("box", ExportGeometry::mesh, 2, {0, -25, 0}),
      node("big", ExportGeometry::mesh, 3, {0, 0, 80}),
      node("flow", ExportGeometry::lines, 0, {0, 0, 0}),
      node("bacteria", ExportGeometry::points, 0, {0, 0, 0}),
  };
  if (auto ok = export_glb(argv[1], scene); !ok) {
    std::fprintf(stderr, "%s\n", ok.error().c_str());
    return 1;
  }
  auto back = import_gltf(argv[1]);
  if (!back) {
    std::fprintf(stderr, "CHECK failed: the sample does not import back: %s\n", back.error().message().c_str());
    return 1;
  }
  if (back->meshes.size() != 6) {
    std::fprintf(stderr, "CHECK failed: %zu placed triangle meshes read back, 6 written\n", back->meshes.size());
    return 1;
  }
  std::printf("wrote %s\n", argv[1]);
  return 0;
}
