// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The invariants of a graded tensor field (the manual, section MGInvariants), as functions
// shared by test/test_robustness.cpp and the libFuzzer targets of test/fuzz/:
// finite and SPD (decided exactly), never coarser (M_out - M_in positive semi-definite,
// decided exactly; and the same relative measure in long double), and the law's own gamma0 bound: on every edge the law, applied to
// the final tensors, changes nothing (for the seed law: along each pair of
// matched principal directions the sizes differ by at most L ln(gamma0), up to
// the change tolerance). In 2D the seed law's measure is also computed
// explicitly (as examples/draw_metric_ellipses.cpp does).

#ifndef MESH_GRADATION_TEST_FUZZ_INVARIANT_CHECKS_H
#define MESH_GRADATION_TEST_FUZZ_INVARIANT_CHECKS_H

#include <CGAL/Mesh_gradation/Edge_law_interface.h>
#include <CGAL/Mesh_gradation/Eigen_metric_kernel.h>

#include <CGAL/Exact_rational.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

namespace invariant_checks {

/// Finite entries, symmetric, and positive definite, decided exactly: every
/// pivot of Gaussian elimination (the leading principal minors' ratios) > 0,
/// in exact rationals. An eigen-solver in double has an error of about eps
/// lambda_max, which flips the sign of lambda_min at aspect ratios near 1e8
/// (fuzzing: an exactly SPD literal-mode result, pivots 9e11, 4e11 and 1e-4,
/// had an eigenvalue of -2.3e-5 in double).
template <class Metric>
bool is_finite_spd(const Metric& M)
{
  if(!M.allFinite() || M != M.transpose())
    return false;
  constexpr int D = Metric::RowsAtCompileTime;
  typedef CGAL::Exact_rational Q;
  Q a[D][D];
  for(int i = 0; i < D; ++i)
    for(int j = 0; j < D; ++j)
      a[i][j] = Q(M(i, j));
  for(int k = 0; k < D; ++k) {
    if(!(a[k][k] > 0))
      return false;
    for(int i = k + 1; i < D; ++i)
      for(int j = k + 1; j < D; ++j)
        a[i][j] -= a[i][k] * a[k][j] / a[k][k];
  }
  return true;
}

/// Whether M_out is nowhere coarser than M_in, decided exactly on the stored
/// entries: M_out - M_in, formed in exact rationals, is positive
/// semi-definite (every principal minor >= 0). The package promises this in
/// the default mode, with no tolerance (the manual, section MGInvariants).
template <class Metric>
bool is_exactly_not_coarser(const Metric& in, const Metric& out)
{
  constexpr int D = Metric::RowsAtCompileTime;
  typedef CGAL::Exact_rational Q;
  Q d[D][D];
  for(int i = 0; i < D; ++i)
    for(int j = 0; j < D; ++j)
      d[i][j] = Q(out(i, j)) - Q(in(i, j));
  for(int i = 0; i < D; ++i)
    if(d[i][i] < 0)
      return false;
  for(int i = 0; i < D; ++i)
    for(int j = i + 1; j < D; ++j)
      if(d[i][i] * d[j][j] - d[i][j] * d[j][i] < 0)
        return false;
  if constexpr(D == 3) {
    const Q det = d[0][0] * (d[1][1] * d[2][2] - d[1][2] * d[2][1]) - d[0][1] * (d[1][0] * d[2][2] - d[1][2] * d[2][0]) +
                  d[0][2] * (d[1][0] * d[2][1] - d[1][1] * d[2][0]);
    if(det < 0)
      return false;
  }
  return true;
}

/// The most negative eigenvalue of M_in^{-1/2} (M_out - M_in) M_in^{-1/2}:
/// >= 0 when M_out is nowhere coarser than M_in (the same measure as
/// graph_helpers::worst_coarsening).
/// Computed in long double: accepted inputs reach sizes of 1e157 (eigenvalues
/// of 1e-315, denormal), where M_in^{-1/2} overflows in double (fuzzing);
/// the eigen-solver's rounding is added.
template <class Metric>
double worst_coarsening(const Metric& in, const Metric& out)
{
  typedef Eigen::Matrix<long double, Metric::RowsAtCompileTime, Metric::ColsAtCompileTime> Wide;
  const Wide in_wide = in.template cast<long double>(), out_wide = out.template cast<long double>();
  Eigen::SelfAdjointEigenSolver<Wide> s(in_wide);
  const Wide root_inv = s.eigenvectors() * s.eigenvalues().cwiseSqrt().cwiseInverse().asDiagonal() *
                        s.eigenvectors().transpose();
  const Wide S = root_inv * (out_wide - in_wide) * root_inv;
  const auto ev = Eigen::SelfAdjointEigenSolver<Wide>((S + S.transpose()) / 2, Eigen::EigenvaluesOnly).eigenvalues();
  // Plus the solver's own rounding, relative to the largest eigenvalue (S
  // spans 1e300 when the input's eigenvalues are denormal).
  const long double noise = 64 * std::numeric_limits<long double>::epsilon() * ev.cwiseAbs().maxCoeff();
  return double(ev[0] + noise);
}

/// Number of edges (p, q) on which `law`, applied to the final tensors with
/// the traversal's own views, would still change an end to another value:
/// the law's own gamma0 bound (a converged run leaves none).
template <class Law, class Point, class Edges>
std::size_t law_bound_violations(const Law& law, const std::vector<Point>& points, const Edges& edges,
                                 const std::vector<typename Law::Metric>& M, double gamma0,
                                 const CGAL::Mesh_gradation::Gradation_settings& settings =
                                   CGAL::Mesh_gradation::Gradation_settings())
{
  namespace MG = CGAL::Mesh_gradation;
  typedef typename Law::Metric Metric;
  typedef typename Law::Vector Vector;
  typedef typename Law::Vertex_cache Cache;
  std::size_t violated = 0;
  for(const auto& e : edges) {
    std::size_t p = std::size_t(e.first), q = std::size_t(e.second);
    if(p == q)
      continue;
    if(q < p)
      std::swap(p, q); // the traversal hands (smaller, larger)
    Vector x;
    for(int i = 0; i < Law::dimension; ++i)
      x[i] = points[q][i] - points[p][i];
    const MG::Edge_view<double, Vector> view{x.norm(), std::log(gamma0), x};
    const Cache cp = law.make_cache(M[p], settings), cq = law.make_cache(M[q], settings);
    const MG::Vertex_view<Metric, Cache> vp{M[p], cp, p, false};
    const MG::Vertex_view<Metric, Cache> vq{M[q], cq, q, false};
    Metric np = M[p], nq = M[q];
    // As the traversal does: a result equal to the current value is no change.
    const unsigned outcome = law(view, vp, vq, np, nq, settings);
    violated += ((outcome & MG::first_end_changed) && !(np == M[p])) ||
                ((outcome & MG::second_end_changed) && !(nq == M[q]));
  }
  return violated;
}

/// The seed law's measure on the edge pq in 2D, ln gamma along the law's
/// paired directions: max_k |h_leader(k) - h_follower(k)| / L.
/// `p_first`: p has the smaller vertex number (it leads on an exact tie).
inline double seed_law_log_gamma_2(const Eigen::Matrix2d& Mp, const Eigen::Matrix2d& Mq, bool p_first, double L,
                                   double isotropy_tolerance = 1e-6)
{
  namespace MG = CGAL::Mesh_gradation;
  typedef MG::Eigen_metric_kernel<double, 2> Kernel;
  const Kernel kernel;
  const auto sp = kernel.classify(kernel.decompose(Mp), isotropy_tolerance);
  const auto sq = kernel.classify(kernel.decompose(Mq), isotropy_tolerance);
  if(sp.shape == MG::Shape_class::isotropic && sq.shape == MG::Shape_class::isotropic)
    return std::abs(sp.sizes[0] - sq.sizes[0]) / L;
  const double rp = sp.aspect_ratio(), rq = sq.aspect_ratio();
  const bool p_leads = rp > rq || (rp == rq && p_first);
  const auto& leader = p_leads ? sp : sq;
  const auto& follower = p_leads ? sq : sp;
  Eigen::Vector2d hf;
  if(follower.shape == MG::Shape_class::isotropic)
    hf.setConstant(follower.sizes[0]);
  else {
    const double alpha = kernel.anisotropy_respect_ratio(leader.aspect_ratio(), follower.aspect_ratio());
    const Eigen::Matrix2d F =
      kernel.blend_frames(leader.frame, kernel.pair_directions(leader.frame, follower.frame), alpha);
    for(int k = 0; k < 2; ++k)
      hf[k] = kernel.directional_size(follower, Eigen::Vector2d(F.col(k)));
  }
  return (leader.sizes - hf).cwiseAbs().maxCoeff() / L;
}

/// The largest size of the two ends in the seed law's pairing (for a tolerance
/// relative to the sizes: the law leaves differences up to change_tolerance * h).
inline double largest_size_2(const Eigen::Matrix2d& Mp, const Eigen::Matrix2d& Mq)
{
  const double lp = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(Mp, Eigen::EigenvaluesOnly).eigenvalues()[0];
  const double lq = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(Mq, Eigen::EigenvaluesOnly).eigenvalues()[0];
  return 1 / std::sqrt((std::min)(lp, lq));
}

} // namespace invariant_checks

#endif // MESH_GRADATION_TEST_FUZZ_INVARIANT_CHECKS_H
