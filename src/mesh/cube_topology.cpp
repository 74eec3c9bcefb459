#include "mesh/cube_topology.hpp"

#include <bit>
#include <cstdlib>
#include <vector>

namespace bs::cube {
namespace {

int edge_between(int c0, int c1) {
  const int a = std::countr_zero(unsigned(c0 ^ c1));
  const int lo = c0 & c1;
  const int b = a == 0 ? 1 : 0, c = a == 2 ? 1 : 2;
  return 4 * a + (((lo >> b) & 1) | (((lo >> c) & 1) << 1));
}

// Face f's corners in counter-clockwise order seen from outside the cube: with
// u = (a + 1) % 3, v = (a + 2) % 3 (u x v = +axis a), (0,0) (1,0) (1,1) (0,1) for the
// +a face, reversed for the -a face.
std::array<int, 4> face_cycle(int f) {
  const int a = f >> 1, s = f & 1, u = (a + 1) % 3, v = (a + 2) % 3;
  auto corner = [&](int du, int dv) { return (s << a) | (du << u) | (dv << v); };
  if (s == 1) return {corner(0, 0), corner(1, 0), corner(1, 1), corner(0, 1)};
  return {corner(0, 0), corner(0, 1), corner(1, 1), corner(1, 0)};
}

struct Table {
  std::array<std::uint8_t, 256> ambiguous{};
  std::array<std::uint32_t, 256> first{};  // index of the mask's first entry in `loops`
  std::vector<Loops> loops;
  std::array<std::array<bool, kEdges>, kEdges> shared{};

  Table() {
    for (int f = 0; f < kFaces; ++f) {
      const auto q = face_cycle(f);
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
          const int ei = edge_between(q[i], q[(i + 1) % 4]), ej = edge_between(q[j], q[(j + 1) % 4]);
          shared[std::size_t(ei)][std::size_t(ej)] = true;
        }
    }
    for (unsigned mask = 0; mask < 256; ++mask) {
      unsigned amb = 0;
      for (int f = 0; f < kFaces; ++f) {
        const auto q = face_cycle(f);
        const bool in0 = (mask >> q[0]) & 1, in1 = (mask >> q[1]) & 1, in2 = (mask >> q[2]) & 1,
                   in3 = (mask >> q[3]) & 1;
        if (in0 == in2 && in1 == in3 && in0 != in1) amb |= 1u << f;
      }
      ambiguous[mask] = std::uint8_t(amb);
      first[mask] = std::uint32_t(loops.size());
      const int n = std::popcount(amb);
      for (unsigned choice = 0; choice < (1u << n); ++choice) {
        // Spread the choice bits over the ambiguous faces, lowest face first.
        unsigned connect = 0;
        for (int f = 0, k = 0; f < kFaces; ++f)
          if ((amb >> f) & 1) connect |= ((choice >> k++) & 1u) << f;
        loops.push_back(build(mask, connect));
      }
    }
  }

  static Loops build(unsigned mask, unsigned connect) {
    std::array<int, kEdges> next;
    next.fill(-1);
    for (int f = 0; f < kFaces; ++f) {
      const auto q = face_cycle(f);
      struct Crossing {
        int edge;
        bool entry;  // outside -> inside along the cycle
      };
      Crossing c[4];
      int n = 0;
      for (int i = 0; i < 4; ++i) {
        const bool a = (mask >> q[i]) & 1, b = (mask >> q[(i + 1) % 4]) & 1;
        if (a != b) c[n++] = {edge_between(q[i], q[(i + 1) % 4]), b};
      }
      // A segment runs from an entry to an exit and cuts off the inside corners between
      // them (the next exit along the cycle), or, on an ambiguous face whose inside
      // corners are joined, the outside corner before it (the previous exit).
      const bool join = n == 4 && ((connect >> f) & 1);
      for (int i = 0; i < n; ++i) {
        if (!c[i].entry) continue;
        const int j = join ? (i + n - 1) % n : (i + 1) % n;
        next[std::size_t(c[i].edge)] = c[j].edge;
      }
    }
    Loops out;
    std::array<bool, kEdges> seen{};
    int at = 0;
    for (int e = 0; e < kEdges; ++e) {
      if (next[std::size_t(e)] < 0 || seen[std::size_t(e)]) continue;
      int len = 0;
      for (int cur = e; !seen[std::size_t(cur)]; cur = next[std::size_t(cur)]) {
        seen[std::size_t(cur)] = true;
        // Each edge is seen once, so the loops hold at most kEdges entries in all.
        const std::size_t slot = std::size_t(at + len++);
        if (slot >= out.edges.size()) std::abort();
        out.edges[slot] = std::uint8_t(cur);
      }
      // Every crossing edge is an entry on one of its faces and an exit on the other, so
      // `next` is a permutation of the crossing edges: the walk closes where it began.
      if (len < 3 || out.count == 4) std::abort();
      out.size[out.count++] = std::uint8_t(len);
      at += len;
    }
    return out;
  }
};

const Table& table() {
  static const Table t;
  return t;
}

}  // namespace

unsigned ambiguous_faces(unsigned mask) { return table().ambiguous[mask & 255u]; }

const Loops& loops(unsigned mask, unsigned connect) {
  const Table& t = table();
  mask &= 255u;
  const unsigned amb = t.ambiguous[mask];
  unsigned choice = 0;
  for (int f = 0, k = 0; f < kFaces; ++f)
    if ((amb >> f) & 1) choice |= ((connect >> f) & 1u) << k++;
  return t.loops[t.first[mask] + choice];
}

bool share_face(int e0, int e1) { return table().shared[std::size_t(e0)][std::size_t(e1)]; }

std::array<int, 4> face_corners(int f) {
  const int a = f >> 1, s = f & 1, u = (a + 1) % 3, v = (a + 2) % 3;
  auto corner = [&](int du, int dv) { return (s << a) | (du << u) | (dv << v); };
  return {corner(0, 0), corner(1, 0), corner(0, 1), corner(1, 1)};
}

}  // namespace bs::cube
