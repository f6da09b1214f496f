// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The tensor algebra of anisotropic gradation, apart from any graph: a model
// of the concept `MetricKernel` on Eigen fixed-size matrices, for 2D and 3D.
// Metrics are symmetric positive definite d x d matrices M = E diag(1/h_i^2) E^T:
// h_i are the sizes along the orthonormal principal directions e_i (columns of E).

#ifndef CGAL_MESH_GRADATION_EIGEN_METRIC_KERNEL_H
#define CGAL_MESH_GRADATION_EIGEN_METRIC_KERNEL_H

#include <CGAL/Mesh_gradation/internal/metric_intersection.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <limits>
#include <numeric>
#include <string>
#include <utility>

namespace CGAL {
namespace Mesh_gradation {

/// \ingroup PkgMeshGradationLaws
/// The shape a metric's unit ball has, up to the isotropy tolerance
/// (user manual, section \ref MGShapes).
enum class Shape_class
{
  isotropic, ///< all sizes equal: a sphere (a disk in 2D)
  spheroid,  ///< 3D only: two sizes equal (the plane), one apart (the axis)
  ellipsoid  ///< all sizes distinct (every anisotropic 2D metric)
};

/// \ingroup PkgMeshGradationLaws
/// Model of `MetricKernel` with Eigen's fixed-size matrices.
/// Eigen-decompositions use Eigen's iterative `SelfAdjointEigenSolver` (QR with
/// Householder tridiagonalisation), not the closed-form `computeDirect()`,
/// whose small eigenvalues are lost at large aspect ratios. Its error is absolute
/// (about eps times the largest eigenvalue): when the smallest eigenvalue it
/// finds is below 4096 eps times the largest (aspect ratios beyond about 1e6),
/// `decompose()` and `check()` redo the decomposition with a cyclic Jacobi
/// method in long double, whose error is relative.
///
/// \tparam FT_ the number type (`double` by default).
/// \tparam D the dimension, 2 or 3 (3 by default).
///
/// \cgalModels `MetricKernel`
template <class FT_ = double, int D = 3>
class Eigen_metric_kernel
{
  static_assert(D == 2 || D == 3, "Eigen_metric_kernel: dimension 2 or 3");

public:
  /// The number type.
  typedef FT_ FT;
  /// The dimension, 2 or 3.
  static constexpr int dimension = D;
  /// A vector of `D` coordinates.
  typedef Eigen::Matrix<FT, D, 1> Vector;
  /// A symmetric `D` x `D` matrix, the metric tensor.
  typedef Eigen::Matrix<FT, D, D> Metric;
  /// Orthonormal directions, as columns.
  typedef Eigen::Matrix<FT, D, D> Frame;

  /// A metric as principal directions and sizes, sizes sorted from the
  /// largest to the smallest (`sizes[0] >= ... >= sizes[D-1]`).
  struct Spectral_form
  {
    Frame frame;                                ///< the principal directions, as columns
    Vector sizes;                               ///< the size along each column of `frame`, decreasing
    Shape_class shape = Shape_class::ellipsoid; ///< `ellipsoid` unless set by `classify()`
    /// For a spheroid, the index of the axis direction (0 or 2); else -1.
    int axis = -1;

    /// `sizes[0] / sizes[D-1]`, at least 1.
    FT aspect_ratio() const { return sizes[0] / sizes[D - 1]; }
    /// For a spheroid, the size shared by the plane directions.
    FT plane_size() const { return sizes[axis == 0 ? 1 : 0]; }
  };

  // ---------------------------------------------------------------- spectral form

  /// Eigen-decomposition of a symmetric matrix, sizes h_i = 1/sqrt(lambda_i)
  /// sorted decreasingly. Unclassified (`shape == ellipsoid`). Requires M positive definite.
  Spectral_form decompose(const Metric& M) const
  {
    Eigen::SelfAdjointEigenSolver<Metric> solver(M);
    // Eigen sorts eigenvalues increasingly: sizes come out decreasing.
    Spectral_form s;
    if(internal::beyond_solver_precision(solver.eigenvalues()[0], solver.eigenvalues()[D - 1])) {
      // A spread near 1 / eps (aspect ratios near 1e8): see internal/metric_intersection.h.
      const internal::Wide_jacobi_eigen<Metric> accurate(M);
      s.frame = accurate.eigenvectors;
      for(int i = 0; i < D; ++i)
        s.sizes[i] = FT(1) / std::sqrt(accurate.eigenvalues[i]);
      return s;
    }
    s.frame = solver.eigenvectors();
    for(int i = 0; i < D; ++i)
      s.sizes[i] = FT(1) / std::sqrt(solver.eigenvalues()[i]);
    return s;
  }

  /// M = E diag(1/h_i^2) E^T (the paper's eq. 12, with the square it misprints).
  Metric compose(const Frame& E, const Vector& sizes) const
  {
    Vector lambda;
    for(int i = 0; i < D; ++i)
      lambda[i] = FT(1) / (sizes[i] * sizes[i]);
    Metric M = E * lambda.asDiagonal() * E.transpose();
    if(!internal::beyond_solver_precision(lambda.minCoeff(), lambda.maxCoeff()))
      return symmetrized(M);
    // A spread near 1 / eps: the rounding can make the matrix indefinite.
    return internal::positive_definite_composition(E, lambda, symmetrized(M));
  }

  /// `compose(s.frame, s.sizes)`.
  Metric compose(const Spectral_form& s) const { return compose(s.frame, s.sizes); }

  /// The isotropic metric of size h: I / h^2.
  Metric isotropic(FT h) const { return Metric::Identity() / (h * h); }

  /// Writes the diagonal of `M` to `lambda`, and returns `true` if every
  /// off-diagonal entry is zero (the diagonal is then the eigenvalues along the
  /// coordinate axes).
  bool diagonal_of(const Metric& M, Vector& lambda) const
  {
    lambda = M.diagonal();
    for(int i = 0; i < D; ++i)
      for(int j = 0; j < D; ++j)
        if(i != j && M(i, j) != FT(0))
          return false;
    return true;
  }

  /// The diagonal metric diag(lambda).
  Metric diagonal_metric(const Vector& lambda) const { return lambda.asDiagonal(); }

  /// Classifies with the relative tolerance `tau` and snaps: an isotropic
  /// metric's sizes become its smallest size, a spheroid's plane sizes the
  /// smaller of the two near-equal ones. Snapping only refines.
  Spectral_form classify(Spectral_form s, FT tau) const
  {
    const FT smallest = s.sizes[D - 1];
    if(s.sizes[0] / smallest - 1 <= tau) {
      s.sizes.setConstant(smallest);
      s.shape = Shape_class::isotropic;
      s.axis = -1;
      return s;
    }
    if constexpr(D == 3) {
      const FT upper = s.sizes[0] / s.sizes[1] - 1, lower = s.sizes[1] / s.sizes[2] - 1;
      if(upper <= tau || lower <= tau) {
        s.shape = Shape_class::spheroid;
        if(upper <= tau && (lower > tau || upper <= lower)) {
          s.sizes[0] = s.sizes[1]; // plane = directions 0, 1; axis 2 (the smallest size)
          s.axis = 2;
        } else {
          s.sizes[1] = s.sizes[2]; // plane = directions 1, 2; axis 0 (the largest size)
          s.axis = 0;
        }
        return s;
      }
    }
    s.shape = Shape_class::ellipsoid;
    s.axis = -1;
    return s;
  }

  // ---------------------------------------------------------------- sizes

  /// Size along a unit direction v (eq. 2): 1 / sqrt(v^T M v).
  FT directional_size(const Metric& M, const Vector& v) const
  {
    return FT(1) / std::sqrt(v.dot(M * v));
  }

  /// The same from a spectral form: 1 / sqrt(sum_i (v.e_i)^2 / h_i^2).
  FT directional_size(const Spectral_form& s, const Vector& v) const
  {
    FT q = 0;
    for(int i = 0; i < D; ++i) {
      const FT c = v.dot(s.frame.col(i)) / s.sizes[i];
      q += c * c;
    }
    return FT(1) / std::sqrt(q);
  }

  /// Anisotropy respect ratio (eq. 9), with R_leader >= R_follower >= 1:
  /// alpha = (R_f - 1) R_l / ((R_l - 1) R_f), 0 for an isotropic follower, 1 for equal ratios.
  FT anisotropy_respect_ratio(FT leader_ratio, FT follower_ratio) const
  {
    if(follower_ratio <= 1)
      return 0;
    if(follower_ratio >= leader_ratio)
      return 1;
    return (follower_ratio - 1) * leader_ratio / ((leader_ratio - 1) * follower_ratio);
  }

  // ---------------------------------------------------------------- frames

  /// Figure 8: pairs each direction i of `leader` with direction pi(i) of
  /// `follower`, by the permutation that minimises the largest angle between
  /// paired lines (ties: the first permutation in lexicographic order), and
  /// flips signs so that every paired angle is at most 90 degrees. Returns the
  /// follower's directions reordered: column i is paired with leader column i.
  Frame pair_directions(const Frame& leader, const Frame& follower,
                        std::array<int, D>* permutation = nullptr) const
  {
    const Frame cosines = leader.transpose() * follower; // (i, j) = e_l,i . e_f,j
    std::array<int, D> p;
    std::iota(p.begin(), p.end(), 0);
    std::array<int, D> best = p;
    FT best_worst = -1;
    do {
      FT worst = std::numeric_limits<FT>::infinity(); // the largest angle: smallest |cos|
      for(int i = 0; i < D; ++i)
        worst = (std::min)(worst, std::abs(cosines(i, p[i])));
      if(worst > best_worst) {
        best_worst = worst;
        best = p;
      }
    } while(std::next_permutation(p.begin(), p.end()));
    Frame paired;
    for(int i = 0; i < D; ++i) {
      paired.col(i) = follower.col(best[i]);
      if(cosines(i, best[i]) < 0)
        paired.col(i) = -paired.col(i);
    }
    if(permutation)
      *permutation = best;
    return paired;
  }

  /// Figure 9 (3D): gives a spheroid of axis `axis` the frame fixed by the
  /// other tensor's `directions`: the axis is paired with the closest of them
  /// (ties: the first), the other two are projected onto the spheroid's plane
  /// and replaced by the closest orthonormal pair, U (U^T U)^-1/2. Column j of
  /// the result is paired with column j of `directions`, signs agreeing.
  Frame complete_spheroid_frame(const Vector& axis, const Frame& directions,
                                int* axis_column = nullptr) const
  {
    static_assert(D == 3, "spheroids exist in 3D only");
    int closest = 0;
    for(int j = 1; j < D; ++j)
      if(std::abs(axis.dot(directions.col(j))) > std::abs(axis.dot(directions.col(closest))))
        closest = j;
    Eigen::Matrix<FT, 3, 2> U;
    int others[2], k = 0;
    for(int j = 0; j < D; ++j)
      if(j != closest) {
        others[k] = j;
        U.col(k++) = directions.col(j) - axis.dot(directions.col(j)) * axis;
      }
    // (U^T U)^-1/2 from the 2x2 spectrum (Eigen has no thin SVD of fixed-size matrices).
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix<FT, 2, 2> > gram(U.transpose() * U);
    const Eigen::Matrix<FT, 2, 2> inverse_root = gram.eigenvectors() *
                                                 gram.eigenvalues().cwiseSqrt().cwiseInverse().asDiagonal() *
                                                 gram.eigenvectors().transpose();
    const Eigen::Matrix<FT, 3, 2> W = U * inverse_root;
    if(axis_column)
      *axis_column = closest;
    Frame completed;
    completed.col(closest) = axis.dot(directions.col(closest)) < 0 ? Vector(-axis) : axis;
    for(int i = 0; i < 2; ++i)
      completed.col(others[i]) = W.col(i).dot(directions.col(others[i])) < 0 ? Vector(-W.col(i))
                                                                            : Vector(W.col(i));
    return completed;
  }

  /// Two spheroids whose axes are 45 degrees or more apart complete each
  /// other: each plane gets the projection of the other's axis and the cross
  /// product. Returns the two frames, paired column by column: (a, proj of b, cross)
  /// for the first, (proj of a, b, cross) for the second.
  std::pair<Frame, Frame> complete_spheroid_pair(const Vector& a, const Vector& b) const
  {
    static_assert(D == 3, "spheroids exist in 3D only");
    const Vector b_in_a_plane = (b - a.dot(b) * a).normalized();
    const Vector a_in_b_plane = (a - a.dot(b) * b).normalized();
    Frame first, second;
    first.col(0) = a;
    first.col(1) = b_in_a_plane;
    first.col(2) = a.cross(b_in_a_plane);
    second.col(0) = a_in_b_plane;
    second.col(1) = b;
    second.col(2) = a_in_b_plane.cross(b);
    if(first.col(2).dot(second.col(2)) < 0)
      second.col(2) = -second.col(2);
    return {first, second};
  }

  /// Eq. 10 applied to paired frames, e_f' = (1 - alpha) e_l + alpha e_f, then
  /// the closest orthonormal frame (polar decomposition): the blended vectors
  /// are not orthonormal and the paper is silent; this choice is deterministic
  /// and independent of the frames' orientation.
  Frame blend_frames(const Frame& leader, const Frame& follower_paired, FT alpha) const
  {
    if(alpha == 0)
      return leader;
    if(alpha == 1 || leader == follower_paired)
      return follower_paired;
    return closest_orthonormal_frame((1 - alpha) * leader + alpha * follower_paired);
  }

  /// The orthonormal frame closest to B in the Frobenius norm: the orthogonal
  /// factor of the polar decomposition B = U H, by Newton's iteration
  /// U <- (U + U^-T) / 2, which converges quadratically (B is nonsingular here:
  /// a blend of two frames whose paired directions are at most 90 degrees apart).
  /// Far cheaper than an SVD, deterministic, and rotation-equivariant.
  Frame closest_orthonormal_frame(const Frame& B) const
  {
    Frame U = B;
    for(int iteration = 0; iteration < 30; ++iteration) {
      const Frame next = (U + U.inverse().transpose()) / 2;
      const FT change = (next - U).cwiseAbs().maxCoeff();
      U = next;
      if(change <= 4 * std::numeric_limits<FT>::epsilon())
        break;
    }
    return U;
  }

  /// An orthonormal frame whose column `index` is the unit vector `axis`.
  Frame frame_with_axis(const Vector& axis, int index) const
  {
    Frame E;
    E.col(index) = axis;
    if constexpr(D == 2) {
      E.col(1 - index) = Vector(-axis[1], axis[0]);
    } else {
      // The coordinate axis least aligned with `axis` gives a well-conditioned complement.
      int k = 0;
      for(int j = 1; j < 3; ++j)
        if(std::abs(axis[j]) < std::abs(axis[k]))
          k = j;
      const Vector u = axis.cross(Vector::Unit(k)).normalized();
      E.col((index + 1) % 3) = u;
      E.col((index + 2) % 3) = axis.cross(u);
    }
    return E;
  }

  // ---------------------------------------------------------------- whole metrics

  /// Intersection by simultaneous reduction: a minimal upper bound of A and B
  /// in the Loewner order (no least one exists), in the symmetric form
  /// A^1/2 Q max(1, L) Q^T A^1/2 with A^-1/2 B A^-1/2 = Q L Q^T. Conservative in
  /// floating point: the result is >= A and >= B along every direction also
  /// for eigenvalues spread over twelve orders of magnitude (relative shortfall
  /// below 1e-7 there; see internal/metric_intersection.h for how and at what cost).
  Metric intersect(const Metric& A, const Metric& B) const
  {
    return internal::conservative_intersection(A, B);
  }

  /// The same with A given by its spectral form, A = E diag(1/h_i^2) E^T.
  Metric intersect(const Frame& E, const Vector& sizes, const Metric& B) const
  {
    return internal::conservative_intersection(compose(E, sizes), B);
  }

  /// Whether B is finer than A along some direction by more than the
  /// relative size `tolerance`, beyond what rounding can decide: the largest
  /// eigenvalue of A^-1/2 B A^-1/2 exceeds (1 + tolerance)^2 by more than a
  /// rounding bound, which grows with the spreads of A and B and with
  /// lambda_max(B) / lambda_min(A), and covers the shortfall that intersect()
  /// can leave. Laws use it so that a field they have graded is an exact fixed
  /// point: no change is ever made on rounding noise.
  bool is_finer_somewhere(const Spectral_form& B, const Spectral_form& A, FT tolerance) const
  {
    // A^-1/2 B A^-1/2 = W W^T with W = A^-1/2 E_B diag(1/h_B): no cancellation in forming it.
    const Frame W = A.frame * A.sizes.asDiagonal() * A.frame.transpose() * B.frame *
                    B.sizes.cwiseInverse().asDiagonal();
    const Metric C = W * W.transpose();
    const auto spread = [](const Spectral_form& s) { // lambda_max / lambda_min
      const FT r = s.sizes[0] / s.sizes[D - 1];
      return r * r;
    };
    const auto ratio = [](FT larger_size, FT smaller_size) { // lambda_max(X) / lambda_min(Y)
      const FT r = larger_size / smaller_size;
      return r * r;
    };
    const FT eps = std::numeric_limits<FT>::epsilon();
    const FT wide_eps = FT(std::numeric_limits<internal::Intersection_number_type<FT> >::epsilon());
    const FT rounding = 32 * D * (eps * (spread(A) + ratio(A.sizes[0], B.sizes[D - 1])) +
                                  wide_eps * (spread(B) + ratio(B.sizes[0], A.sizes[D - 1])));
    const FT threshold = (1 + tolerance) * (1 + tolerance) + rounding;
    // Most visits change nothing: an upper bound of the largest eigenvalue of
    // C (positive semi-definite) below the threshold decides them without the
    // eigensolver, and gives the same answer. The bounds: the largest absolute
    // row sum (Gershgorin), and the trace, each rounded up by a relative 8 D eps.
    FT trace = 0, row_bound = 0;
    for(int i = 0; i < D; ++i) {
      trace += C(i, i);
      row_bound = (std::max)(row_bound, FT(C.row(i).cwiseAbs().sum()));
    }
    if((std::min)(trace, row_bound) * (1 + 8 * D * eps) <= threshold)
      return false;
    Eigen::SelfAdjointEigenSolver<Metric> c(C, Eigen::EigenvaluesOnly);
    return c.eigenvalues()[D - 1] > threshold;
  }

  /// Matrix logarithm of a symmetric positive definite matrix, via the spectrum.
  Metric log(const Metric& M) const
  {
    Eigen::SelfAdjointEigenSolver<Metric> s(M);
    return symmetrized(s.eigenvectors() * s.eigenvalues().array().log().matrix().asDiagonal() *
                       s.eigenvectors().transpose());
  }
  /// Matrix exponential of a symmetric matrix, via the spectrum.
  Metric exp(const Metric& S) const
  {
    Eigen::SelfAdjointEigenSolver<Metric> s(S);
    return symmetrized(s.eigenvectors() * s.eigenvalues().array().exp().matrix().asDiagonal() *
                       s.eigenvectors().transpose());
  }

  /// Log-Euclidean interpolation exp(sum_i w_i log M_i) over a range of
  /// (weight, metric) pairs; weights should sum to 1.
  template <class WeightedMetricRange>
  Metric interpolate(const WeightedMetricRange& weighted_metrics) const
  {
    Metric S = Metric::Zero();
    for(const auto& wm : weighted_metrics)
      S += FT(wm.first) * log(wm.second);
    return exp(S);
  }

  /// Log-Euclidean interpolation between two metrics: t = 0 gives A, t = 1 gives B.
  Metric interpolate(const Metric& A, const Metric& B, FT t) const
  {
    return exp((1 - t) * log(A) + t * log(B));
  }

  // ---------------------------------------------------------------- checks

  /// Empty if M is a valid metric (finite, symmetric within `symmetry_tolerance`
  /// relative to its norm, positive definite, its eigenvalues between the
  /// square roots of the smallest normal and of the largest `FT`: sizes within
  /// 1e-77 and 1e77 for `double`); else the reason. The range is what the
  /// tensor algebra needs to multiply two metrics without overflow or
  /// denormals (fuzzing found NaN results from eigenvalues of 1e-315).
  std::string check(const Metric& M, FT symmetry_tolerance = FT(1e-10)) const
  {
    if(!M.allFinite())
      return "has a non-finite entry";
    const FT norm = M.norm();
    if((M - M.transpose()).norm() > symmetry_tolerance * norm)
      return "is not symmetric";
    Vector ev;
    if(diagonal_of(M, ev)) { // the eigenvalues, exactly
      std::sort(ev.data(), ev.data() + D);
    } else {
      Eigen::SelfAdjointEigenSolver<Metric> s(symmetrized(M), Eigen::EigenvaluesOnly);
      ev = s.eigenvalues();
      if(internal::beyond_solver_precision(ev[0], ev[D - 1])) // decide as decompose() reads it
        ev = internal::Wide_jacobi_eigen<Metric>(symmetrized(M)).eigenvalues;
    }
    if(!(ev[0] > 0)) {
      char value[32]; // %g, not std::to_string's %f: 200 digits for -1e200, "-0.000000" for -1e-9
      std::snprintf(value, sizeof(value), "%.6g", double(ev[0]));
      return "is not positive definite (smallest eigenvalue " + std::string(value) + ")";
    }
    const FT lowest = std::sqrt((std::numeric_limits<FT>::min)()), highest = std::sqrt((std::numeric_limits<FT>::max)());
    if(!(ev[0] >= lowest) || !(ev[dimension - 1] <= highest)) {
      char range[96];
      std::snprintf(range, sizeof(range), "[%.3g, %.3g]", double(lowest), double(highest));
      return "has an eigenvalue outside " + std::string(range) +
             " (sizes beyond about 1e77 or below 1e-77 cannot be multiplied in the tensor algebra)";
    }
    return {};
  }

  /// \f$ (M + M^T)/2 \f$.
  static Metric symmetrized(const Metric& M) { return (M + M.transpose()) / 2; }
};

} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_EIGEN_METRIC_KERNEL_H
