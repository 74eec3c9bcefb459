#include "mesh/mesh_topology.hpp"

#include <algorithm>
#include <limits>
#include <numeric>

namespace bs {
namespace {

struct UnionFind {
  std::vector<std::uint32_t> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
  std::uint32_t find(std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(std::uint32_t a, std::uint32_t b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

bool valid(const TriMesh& mesh) {
  for (std::uint32_t i : mesh.indices)
    if (i >= mesh.positions.size()) return false;
  return true;
}

}  // namespace

MeshComponents connected_components(const TriMesh& mesh) {
  MeshComponents out;
  const std::uint32_t none = std::numeric_limits<std::uint32_t>::max();
  out.vertex_component.assign(mesh.positions.size(), none);
  if (!valid(mesh)) return out;
  UnionFind uf(mesh.positions.size());
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    uf.unite(mesh.indices[t], mesh.indices[t + 1]);
    uf.unite(mesh.indices[t], mesh.indices[t + 2]);
  }
  std::vector<std::uint32_t> root_id(mesh.positions.size(), none);
  for (std::uint32_t i : mesh.indices) {
    const std::uint32_t r = uf.find(i);
    if (root_id[r] == none) root_id[r] = std::uint32_t(out.count++);
    out.vertex_component[i] = root_id[r];
  }
  return out;
}

long euler_characteristic(const TriMesh& mesh) {
  if (!valid(mesh)) return 0;
  std::vector<bool> used(mesh.positions.size(), false);
  long v = 0;
  for (std::uint32_t i : mesh.indices)
    if (!used[i]) {
      used[i] = true;
      ++v;
    }
  std::vector<std::uint64_t> edges;
  edges.reserve(mesh.indices.size());
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    for (int e = 0; e < 3; ++e) {
      std::uint64_t a = mesh.indices[t + e], b = mesh.indices[t + (e + 1) % 3];
      if (a > b) std::swap(a, b);
      edges.push_back(a << 32 | b);
    }
  }
  std::sort(edges.begin(), edges.end());
  const long e = long(std::unique(edges.begin(), edges.end()) - edges.begin());
  const long f = long(mesh.indices.size() / 3);
  return v - e + f;
}

long genus(const TriMesh& mesh) {
  const long c = long(connected_components(mesh).count);
  return (2 * c - euler_characteristic(mesh)) / 2;
}

}  // namespace bs
