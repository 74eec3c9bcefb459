#pragma once
// The quadrature of a segment primitive's support window (primitive.hpp), shared by the
// one-point evaluation (primitive.cpp) and the batch one (primitive_batch.cpp), which
// must give the same bits.
namespace bs::quadrature {

// 4-point Gauss-Legendre on [-1, 1].
inline constexpr double kGaussX[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563,
                                      0.8611363115940526};
inline constexpr double kGaussW[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461,
                                      0.3478548451374538};
// A piece of the support interval spans at most this radius ratio.
inline constexpr double kPieceRatio = 1.3;
inline constexpr int kMaxPieces = 48;

}  // namespace bs::quadrature
