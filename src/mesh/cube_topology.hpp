#pragma once
// Marching-cubes topology with a face-consistent resolution of ambiguous faces: for a
// lattice cube, which of its 12 edges the iso-surface crosses and how those crossings
// join into closed loops on the cube's boundary (each loop then bounds one patch of the
// surface inside the cube; the polygonizer triangulates it).
//
// Corners c = x | y << 1 | z << 2 (bit set = +1 along that axis). Edge e = 4 a + k runs
// along axis a from corner lower(e) to lower(e) | 1 << a, where k's bits give the other
// two coordinates (bit 0 the lower-numbered other axis). Face f = 2 a + s is the face
// whose corners have coordinate s along axis a.
//
// A corner is inside iff its bit is set in `mask`. On a face, the crossings pair up into
// segments that separate the inside corners from the outside ones. Only a face whose
// inside corners are diagonally opposite (an ambiguous face) has two ways to do that;
// bit f of `connect` says the inside corners of face f are joined (the surface leaves an
// inside channel across the face) rather than cut off one by one. The polygonizer
// decides that bit from the face's four values alone (face_connects_inside, the
// asymptotic decider: the bilinear interpolant's value at its saddle), so the two cubes
// sharing a face always agree and the surface is closed and manifold across cubes.
//
// Orientation: every loop runs so that, seen from outside the cube, the inside corners of
// each face are on the right of its segment. Triangulating a loop keeping its order then
// gives triangles counter-clockwise seen from the outside of the surface (where the field
// is lower).
//
// The same rule decides every cube (no per-case table was typed in): loops() is built
// once from it for all 256 masks and every choice on their ambiguous faces.
#include <array>
#include <cstdint>

namespace bs::cube {

inline constexpr int kEdges = 12;
inline constexpr int kFaces = 6;

// The axis an edge runs along, and its two corners.
constexpr int edge_axis(int e) { return e >> 2; }
constexpr int edge_lower(int e) {
  const int a = e >> 2, k = e & 3;
  const int b = a == 0 ? 1 : 0, c = a == 2 ? 1 : 2;  // the other axes, in increasing order
  return ((k & 1) << b) | (((k >> 1) & 1) << c);
}
constexpr int edge_upper(int e) { return edge_lower(e) | (1 << edge_axis(e)); }

struct Loops {
  std::uint8_t count = 0;                 // 0..4 loops
  std::array<std::uint8_t, 4> size{};     // edges per loop (>= 3), loops stored one after another
  std::array<std::uint8_t, kEdges> edges{};
};

// Faces of the cube with the alternating (ambiguous) pattern under `mask`, one bit each.
unsigned ambiguous_faces(unsigned mask);

// The loops for `mask` and the choices `connect` on its ambiguous faces (other bits of
// `connect` are ignored). mask 0 and 255 have no loop.
const Loops& loops(unsigned mask, unsigned connect);

// True when edges e0 and e1 lie on a common face of the cube. A loop that visits both
// segments of an ambiguous face has two non-adjacent vertices on one face; a chord
// between them would lie in that face, where the neighbouring cube may draw the same one.
bool share_face(int e0, int e1);

// The four corners of face f in the order (u, v) = (0, 0), (1, 0), (0, 1), (1, 1) with
// u, v the face's axes (a + 1) % 3 and (a + 2) % 3: the same order in both cubes that
// share the face.
std::array<int, 4> face_corners(int f);

// The asymptotic decider on one face, values in face_corners() order (f00, f10, f01,
// f11): true when the bilinear interpolant joins the face's inside corners (its saddle
// value is above iso). Only meaningful for an ambiguous face.
inline bool face_connects_inside(double f00, double f10, double f01, double f11, double iso) {
  // saddle = (f00 f11 - f10 f01) / (f00 + f11 - f10 - f01); on an ambiguous face the
  // denominator is nonzero (one diagonal is above iso, the other at or below it).
  const double den = (f00 + f11) - (f10 + f01);
  const double num = f00 * f11 - f10 * f01;
  return den > 0.0 ? num > iso * den : num < iso * den;
}

}  // namespace bs::cube
