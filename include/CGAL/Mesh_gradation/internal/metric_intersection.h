// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Intersection of two metrics by simultaneous reduction, made conservative
// for badly conditioned inputs (the kernel's `intersect()`).
//
// The symmetric form R = A^1/2 max(1, eig(A^-1/2 B A^-1/2)) A^1/2 is >= A by
// construction, but R >= B only up to the eigensolver's error on a matrix
// whose spread is that of A times that of B: in double, with eigenvalues
// spread over twelve orders of magnitude, R fell short of B by 2.4 % along
// some direction (10^4 random rotated pairs, measured in long double). Three
// measures, each measured on the same pairs:
//  1. two passes, each adding what R still lacks against one input along that
//     input's generalized directions (a positive semi-definite term, so what
//     the first pass gave is kept): shortfall 3.3e-4 in double;
//  2. both passes in a wider type (long double: 64-bit mantissa on x86-64):
//     1.4e-6;
//  3. the result, rounded back, gets a margin of 4 eps (sum_j |R_ij|) on its
//     diagonal, which covers the rounding of every entry along any direction:
//     3e-8, which is the precision of the measurement itself.
// Over six orders of magnitude the shortfall is 9e-14. The result is finer
// than the minimal one by at most 6e-5 along its coarsest direction at twelve
// orders (that direction's own precision in a double matrix, eps times the
// spread). Cost: 1 to 3 us per call, against 0.1 to 0.4 us for one pass in
// double, which made the seed law 1.25 to 1.4 times slower on random
// ellipsoids (benchmark/README.md); laws call it only to apply a change, never
// to test for one. Two diagonal inputs take an exact shortcut.
// (Where long double is double, as with MSVC, measure 2 alone applies.)

#ifndef CGAL_MESH_GRADATION_INTERNAL_METRIC_INTERSECTION_H
#define CGAL_MESH_GRADATION_INTERNAL_METRIC_INTERSECTION_H

#include <Eigen/Dense>

#include <limits>
#include <type_traits>

namespace CGAL {
namespace Mesh_gradation {
namespace internal {

/// The type the intersection is computed in: long double for float and double.
template <class FT>
using Intersection_number_type =
  std::conditional_t<std::is_same<FT, float>::value || std::is_same<FT, double>::value, long double, FT>;

template <class Matrix>
Matrix symmetric_part(const Matrix& M)
{
  return (M + M.transpose()) / 2;
}

/// Square root and inverse square root of a symmetric positive definite matrix.
template <class Matrix>
struct Matrix_roots
{
  Matrix root, inverse_root;

  explicit Matrix_roots(const Matrix& M)
  {
    Eigen::SelfAdjointEigenSolver<Matrix> s(M);
    const auto r = s.eigenvalues().cwiseSqrt();
    root = s.eigenvectors() * r.asDiagonal() * s.eigenvectors().transpose();
    inverse_root = s.eigenvectors() * r.cwiseInverse().asDiagonal() * s.eigenvectors().transpose();
  }
};

/// Adds to R what it lacks to be >= B: B^1/2 Q max(0, 1 - eig) Q^T B^1/2 with
/// B^-1/2 R B^-1/2 = Q eig Q^T. The first pass (R = A) is the symmetric form.
template <class Matrix>
Matrix raise_to(const Matrix& R, const Matrix& B)
{
  typedef typename Matrix::Scalar T;
  const Matrix_roots<Matrix> b(B);
  Eigen::SelfAdjointEigenSolver<Matrix> c(symmetric_part(Matrix(b.inverse_root * R * b.inverse_root)));
  const auto deficit = (T(1) - c.eigenvalues().array()).cwiseMax(T(0)).matrix();
  if(deficit.maxCoeff() == T(0))
    return R;
  return symmetric_part(Matrix(R + b.root * c.eigenvectors() * deficit.asDiagonal() *
                                       c.eigenvectors().transpose() * b.root));
}

/// A minimal upper bound of A and B in the Loewner order, conservative in
/// floating point (see the file comment).
template <class Metric>
Metric conservative_intersection(const Metric& A, const Metric& B)
{
  typedef typename Metric::Scalar FT;
  // Both diagonal (axis-aligned fields, every tensor of the seed's example 1):
  // the intersection is exact, entry by entry, at no cost.
  if(A.isDiagonal(FT(0)) && B.isDiagonal(FT(0)))
    return Metric(A.diagonal().cwiseMax(B.diagonal()).asDiagonal());
  typedef Intersection_number_type<FT> T;
  typedef Eigen::Matrix<T, Metric::RowsAtCompileTime, Metric::ColsAtCompileTime> Wide;
  const Wide a = A.template cast<T>(), b = B.template cast<T>();
  const Wide R = raise_to(raise_to(a, b), a);
  Metric result = symmetric_part(Metric(R.template cast<FT>()));
  const auto row_sums = result.cwiseAbs().rowwise().sum();
  for(int i = 0; i < Metric::RowsAtCompileTime; ++i)
    result(i, i) += 4 * std::numeric_limits<FT>::epsilon() * row_sums[i];
  return result;
}

} // namespace internal
} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_INTERNAL_METRIC_INTERSECTION_H
