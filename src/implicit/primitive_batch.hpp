#pragma once
// One primitive evaluated at many points (or over many boxes) at once: what the mesher
// needs at lattice corners, vertices and octree nodes. Each function gives, for every
// entry, exactly the bits of the one-point form in primitive.hpp, so callers may use
// either (the mesher relies on it: a corner's value must not depend on how it was
// computed). Inputs are structure-of-arrays; `n` entries, any n (0 included).
//
// Why: the one-point form branches on the support window and the radius pieces; here two
// points at a time go through the same arithmetic in one vector register (SSE2 on x86-64,
// NEON on ARM64, through the GCC/Clang vector extension), mostly without branches
// (measured: 1.8x faster per point-primitive pair in isolation, the case-study vessel's
// meshing 20% less CPU). The one cone whose window equation degenerates (1 - (3 dr/dt)^2
// within 1e-12 of 0) and the caps of free ends (few, one per end) go through the one-point
// form.
//
// Points outside the primitive's support add nothing (an exact zero), so callers need not
// filter them by the primitive's box first.
#include <cstddef>

#include "implicit/primitive.hpp"

namespace bs {

// sum[i] += primitive_value(prim, p_i), p_i = (x[i], y[i], z[i]).
void add_primitive_values(const Primitive& prim, std::size_t n, const double* x, const double* y,
                          const double* z, double* sum);

// sum[i] += primitive_value_gradient(prim, p_i, g_i), g_i = (gx[i], gy[i], gz[i]).
void add_primitive_value_gradients(const Primitive& prim, std::size_t n, const double* x, const double* y,
                                   const double* z, double* sum, double* gx, double* gy, double* gz);

// primitive_bounds(prim, box_lo_i, box_hi_i, lo[i], hi[i]), box i = [lo{x,y,z}[i], hi{x,y,z}[i]].
void add_primitive_bounds(const Primitive& prim, std::size_t n, const double* lox, const double* loy,
                          const double* loz, const double* hix, const double* hiy, const double* hiz, double* lo,
                          double* hi);

}  // namespace bs
