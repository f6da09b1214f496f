// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Intersection of two metrics by simultaneous reduction, made conservative
// for badly conditioned inputs (the kernel's `intersect()`); and the accurate
// eigenvalues the kernel falls back on where Eigen's solver loses the smallest
// (spreads near 1 / eps: `decompose()`, `compose()`, `check()`).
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
// spread). Cost: several times one pass in double (benchmark/README.md has
// the figures), so laws call it only to apply a change, never to test for
// one. Two diagonal inputs take an exact shortcut.
// (Where long double is double, as with MSVC, measure 2 alone applies.)

#ifndef CGAL_MESH_GRADATION_INTERNAL_METRIC_INTERSECTION_H
#define CGAL_MESH_GRADATION_INTERNAL_METRIC_INTERSECTION_H

#include <CGAL/Exact_rational.h>
#include <CGAL/FPU.h>
#include <CGAL/Interval_nt.h>
#ifdef CGAL_USE_GMP
#include <CGAL/Mpzf.h>
#endif

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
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

// ---------------------------------------------------------------- accurate eigenvalues
//
// Eigen's SelfAdjointEigenSolver (Householder tridiagonalisation, then QR)
// computes eigenvalues to about eps * lambda_max in absolute terms, so a
// metric's smallest eigenvalue is lost as its spread lambda_max / lambda_min
// nears 1 / eps (aspect ratios near 1e8), even when the matrix determines it
// to full precision: measured on 2000 tensors per aspect ratio (sizes 1e-6 to
// 1e2, rotated by less than 1e-8 radians), against 100-digit arithmetic, the
// relative error of lambda_min was 5e-8 at an aspect ratio of 1e4, 5e-4 at
// 1e6, 0.44 at 3e7, and at 1e8 3 % of the smallest eigenvalues came out
// negative, depending on the order of the rows (fuzzing: a literal-mode
// follower with pivots 9e11, 4e11 and 1e-4 in its exact LDL^T came out with
// -2.3e-5, the tensor algebra then read a NaN size). The cyclic Jacobi method
// with a relative stopping test is accurate on such graded matrices (Demmel and
// Veselic, 1992): relative error 4e-16 on the same tensors. In long double it
// also has eleven more bits on randomly rotated tensors: relative error 1.6e-3
// at 1e8 (Eigen's solver: up to 15, and 5 % negative), none negative. 2 to 4
// sweeps of D(D-1)/2 rotations.

/// Whether Eigen's solver may get the smallest eigenvalue `smallest` of a
/// symmetric matrix whose largest is `largest` wrong by more than about 1e-3
/// (relative): `smallest` is below 2^12 eps `largest` (aspect ratios beyond
/// 1e6), or not a number. Wide_jacobi_eigen decides then.
template <class FT>
bool beyond_solver_precision(FT smallest, FT largest)
{
  return !(smallest > 4096 * std::numeric_limits<FT>::epsilon() * largest);
}

/// Eigenvalues (increasing) and eigenvectors (columns, orthonormal) of the
/// symmetric matrix whose lower triangle is that of M, by the cyclic Jacobi
/// method in the wide type, each rotation skipped once |a_pq| <= eps
/// sqrt(|a_pp a_qq|) (the relative test that keeps small eigenvalues of graded
/// matrices). Deterministic; ties sorted by index.
template <class Metric>
struct Wide_jacobi_eigen
{
  typedef typename Metric::Scalar FT;
  static constexpr int D = Metric::RowsAtCompileTime;
  Eigen::Matrix<FT, D, 1> eigenvalues;
  Metric eigenvectors;

  explicit Wide_jacobi_eigen(const Metric& M)
  {
    typedef Intersection_number_type<FT> T;
    typedef Eigen::Matrix<T, D, D> Wide;
    const T eps = std::numeric_limits<T>::epsilon();
    Wide A = Wide(M.template cast<T>().template selfadjointView<Eigen::Lower>());
    Wide V = Wide::Identity();
    for(int sweep = 0; sweep < 32; ++sweep) {
      bool rotated = false;
      for(int p = 0; p + 1 < D; ++p)
        for(int q = p + 1; q < D; ++q) {
          const T apq = A(p, q);
          if(apq == 0 || std::abs(apq) <= eps * std::sqrt(std::abs(A(p, p) * A(q, q))))
            continue;
          rotated = true;
          // The rotation that zeroes a_pq (Golub and Van Loan, sym.schur2).
          const T theta = (A(q, q) - A(p, p)) / (2 * apq);
          const T t = std::abs(theta) > 1 / eps ? 1 / (2 * theta)
                                                : (theta >= 0 ? T(1) : T(-1)) / (std::abs(theta) + std::sqrt(1 + theta * theta));
          const T c = 1 / std::sqrt(1 + t * t), s = t * c;
          A(p, p) -= t * apq;
          A(q, q) += t * apq;
          A(p, q) = A(q, p) = 0;
          for(int r = 0; r < D; ++r) {
            if(r != p && r != q) {
              const T arp = A(r, p), arq = A(r, q);
              A(r, p) = A(p, r) = c * arp - s * arq;
              A(r, q) = A(q, r) = s * arp + c * arq;
            }
            const T vrp = V(r, p), vrq = V(r, q);
            V(r, p) = c * vrp - s * vrq;
            V(r, q) = s * vrp + c * vrq;
          }
        }
      if(!rotated)
        break;
    }
    int order[D];
    for(int i = 0; i < D; ++i)
      order[i] = i;
    std::stable_sort(order, order + D, [&A](int i, int j) { return A(i, i) < A(j, j); });
    for(int i = 0; i < D; ++i) {
      eigenvalues[i] = FT(A(order[i], order[i]));
      eigenvectors.col(i) = V.col(order[i]).template cast<FT>();
    }
  }
};

/// M = E diag(lambda) E^T as rounded, for a spread of lambda near 1 / eps:
/// the rounding of the entries (about eps lambda_max) can make it indefinite.
/// If it did (Wide_jacobi_eigen decides, as the kernel reads it), add to the
/// diagonal a bound of that rounding, 4 eps sum_j (|E| diag(lambda) |E|^T)_ij:
/// diagonally dominant over the error, so that M >= E diag(lambda) E^T.
template <class Frame, class Vector, class Metric>
Metric positive_definite_composition(const Frame& E, const Vector& lambda, Metric M)
{
  typedef typename Metric::Scalar FT;
  if(M.isDiagonal(FT(0)) || Wide_jacobi_eigen<Metric>(M).eigenvalues[0] > 0)
    return M; // diagonal: exact
  const Metric bound = E.cwiseAbs() * lambda.asDiagonal() * E.cwiseAbs().transpose();
  for(int i = 0; i < Metric::RowsAtCompileTime; ++i)
    M(i, i) += 4 * std::numeric_limits<FT>::epsilon() * bound.row(i).sum();
  return M;
}

// ---------------------------------------------------------------- exact upper bounds
//
// "Never coarser" is decided on the stored numbers: C >= B means that the
// matrix C - B, formed exactly from the two double matrices, is positive
// semi-definite. Rounding anywhere in the tensor algebra (the eigensolver, the
// reduction, the composition) moves C by about eps times its largest
// eigenvalue, which along the weak directions of a tensor of aspect ratio r is
// eps r^2 relative: 2e-4 at r = 1e6, and whole orders of magnitude where the
// two tensors' scales differ by 1e10 (measured: up to 1.85e-6 relative short of
// B, 0.04 at gamma0 = 1e300 with aspect ratios of 1e8). No tolerance stated
// in terms of the inputs holds everywhere, so the result is certified
// instead: C - B is tested exactly, and while the test fails C's diagonal is
// raised by a margin that doubles (it starts at 4 eps sum_j |C_ij|, what
// covers the rounding of C's own entries). Where C ends, C - B is positive
// definite exactly, or C == B.
//
// The test: the leading principal minors of C - B are > 0 (Sylvester). They
// are computed in interval arithmetic first, and only where an interval holds
// 0 in exact rationals (nearly singular differences: a C that equals B along
// some direction up to the margin).

/// Whether FT's values convert exactly to CGAL::Exact_rational (the certified
/// bounds need it; for other number types they keep the first margin only).
template <class FT>
constexpr bool has_exact_differences()
{
  return std::is_same<FT, double>::value || std::is_same<FT, float>::value;
}

/// The sign of the leading principal minors of the symmetric D (lower
/// triangle read): 1 if all > 0, -1 if one is <= 0, 0 if undecided (NT
/// intervals that hold 0).
template <class NT, int Dimension>
int leading_minors_sign(const NT (&d)[3][3])
{
  const auto decided = [](const NT& x) -> int { // 1: > 0, -1: <= 0, 0: undecided
    if(CGAL::certainly(x > 0))
      return 1;
    if(CGAL::certainly(x <= 0))
      return -1;
    return 0;
  };
  int result = 1;
  const NT m1 = d[0][0];
  const NT m2 = d[0][0] * d[1][1] - d[1][0] * d[1][0];
  NT minors[3] = {m1, m2, m2};
  if constexpr(Dimension == 3)
    minors[2] = d[0][0] * (d[1][1] * d[2][2] - d[2][1] * d[2][1]) - d[1][0] * (d[1][0] * d[2][2] - d[2][1] * d[2][0]) +
                d[2][0] * (d[1][0] * d[2][1] - d[1][1] * d[2][0]);
  for(int k = 0; k < Dimension; ++k) {
    const int s = decided(minors[k]);
    if(s < 0)
      return -1;
    if(s == 0)
      result = 0;
  }
  return result;
}

/// Whether C - B, formed exactly from the stored entries, is positive definite.
template <class Metric>
bool difference_is_positive_definite(const Metric& C, const Metric& B)
{
  constexpr int D = Metric::RowsAtCompileTime;
  if(!C.allFinite() || !B.allFinite())
    return false; // nothing to certify (and no exact value to form)
  {
    typedef CGAL::Interval_nt<false> I;
    CGAL::Protect_FPU_rounding<true> rounding_toward_infinity;
    I d[3][3];
    for(int i = 0; i < D; ++i)
      for(int j = 0; j <= i; ++j)
        d[i][j] = I(double(C(i, j))) - I(double(B(i, j)));
    const int s = leading_minors_sign<I, D>(d);
    if(s != 0)
      return s > 0;
  }
  // Sums and products of doubles only: Mpzf (no normalisation by gcd) where
  // GMP has it, else rationals.
#ifdef CGAL_HAS_MPZF
  typedef CGAL::Mpzf Q;
#else
  typedef CGAL::Exact_rational Q;
#endif
  Q d[3][3];
  for(int i = 0; i < D; ++i)
    for(int j = 0; j <= i; ++j)
      d[i][j] = Q(double(C(i, j))) - Q(double(B(i, j)));
  return leading_minors_sign<Q, D>(d) > 0;
}

/// Whether C >= B exactly on the stored entries, as far as the test decides:
/// C == B, or C - B positive definite.
template <class Metric>
bool is_certified_above(const Metric& C, const Metric& B)
{
  return C == B || difference_is_positive_definite(C, B);
}

/// Writes to `raised` C with its diagonal raised by the smallest of the margins
/// 4 eps sum_j |C_ij| times 2^k, k < attempts (k = -1: C itself), that makes it
/// certified above each of `below`; returns false if none does.
template <class Metric, std::size_t N>
bool raise_above(const Metric& C, const std::array<const Metric*, N>& below, int attempts, Metric& raised)
{
  typedef typename Metric::Scalar FT;
  constexpr int D = Metric::RowsAtCompileTime;
  const auto certified = [&below](const Metric& X) {
    for(const Metric* B : below)
      if(!is_certified_above(X, *B))
        return false;
    return true;
  };
  if(certified(C)) {
    raised = C;
    return true;
  }
  Eigen::Matrix<FT, D, 1> margin = 4 * std::numeric_limits<FT>::epsilon() * C.cwiseAbs().rowwise().sum();
  for(int attempt = 0; attempt < attempts; ++attempt, margin *= 2) {
    raised = C;
    for(int i = 0; i < D; ++i)
      raised(i, i) += margin[i];
    if(certified(raised))
      return true;
  }
  return false;
}

/// C, its diagonal raised until it is certified above each of `below` (a C
/// short of them by rounding gains a few units of its last place; see above).
/// For number types without exact differences, C unchanged.
template <class Metric, std::size_t N>
Metric raised_above(const Metric& C, const std::array<const Metric*, N>& below)
{
  if constexpr(has_exact_differences<typename Metric::Scalar>()) {
    // A non-finite C (the algebra failed on sizes too far apart) is left as
    // it is: grade_metric_field() reports it.
    if(!C.allFinite())
      return C;
    Metric raised;
    // 2^60 times the first margin exceeds C itself.
    if(raise_above(C, below, 60, raised))
      return raised;
    // Not reached by any input met so far (C short of a bound by far more
    // than rounding): the sum of C and the bounds, raised.
    Metric sum = C;
    for(const Metric* B : below)
      sum += *B;
    if(sum.allFinite() && raise_above(sum, below, 60, raised))
      return raised;
    return sum;
  } else {
    return C;
  }
}

/// An upper bound of A and B in the Loewner order, exactly on the stored
/// entries (for double and float), and a minimal one up to the margins (see
/// the file comment).
template <class Metric>
Metric conservative_intersection(const Metric& A, const Metric& B)
{
  typedef typename Metric::Scalar FT;
  // Both diagonal (axis-aligned fields, every tensor of the seed's example 1):
  // the intersection is exact, entry by entry, at no cost.
  if(A.isDiagonal(FT(0)) && B.isDiagonal(FT(0)))
    return Metric(A.diagonal().cwiseMax(B.diagonal()).asDiagonal());
  if constexpr(has_exact_differences<FT>()) {
    // One input above the other, or above it up to rounding (a leader whose
    // sizes only shrank, against its previous tensor): that one, raised by
    // at most 4 margins, is a minimal upper bound; no reduction needed.
    if(is_certified_above(A, B))
      return A;
    if(is_certified_above(B, A))
      return B;
    const auto with_margin = [](Metric X) {
      const auto row_sums = X.cwiseAbs().rowwise().sum();
      for(int i = 0; i < Metric::RowsAtCompileTime; ++i)
        X(i, i) += 16 * std::numeric_limits<FT>::epsilon() * row_sums[i];
      return X;
    };
    const Metric raised_A = with_margin(A);
    if(is_certified_above(raised_A, B))
      return raised_A;
    const Metric raised_B = with_margin(B);
    if(is_certified_above(raised_B, A))
      return raised_B;
  }
  typedef Intersection_number_type<FT> T;
  typedef Eigen::Matrix<T, Metric::RowsAtCompileTime, Metric::ColsAtCompileTime> Wide;
  const Wide a = A.template cast<T>(), b = B.template cast<T>();
  const Wide R = raise_to(raise_to(a, b), a);
  Metric result = symmetric_part(Metric(R.template cast<FT>()));
  const auto row_sums = result.cwiseAbs().rowwise().sum();
  for(int i = 0; i < Metric::RowsAtCompileTime; ++i)
    result(i, i) += 4 * std::numeric_limits<FT>::epsilon() * row_sums[i];
  return raised_above(result, std::array<const Metric*, 2>{&A, &B});
}

} // namespace internal
} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_INTERNAL_METRIC_INTERSECTION_H
