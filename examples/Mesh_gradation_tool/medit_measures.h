// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What the command-line tool reports of a field on a Medit mesh (shared with
// test/test_io.cpp):
//  - the gradation measure of an edge pq of length L, the seed paper's
//    gamma = exp(|h_p - h_q| / L) (the manual, section MGMeasure); for tensors h is the directional size along
//    the edge, h(u) = 1 / sqrt(u^T M u) with u the unit edge direction (as
//    examples/compare_gradation_laws.cpp reads it);
//  - for tensors, the measure each law bounds by gamma0 (law_gammas()): the
//    seed law compares sizes along pairs of matched principal directions, the
//    isotropic law the smallest sizes, the span-and-intersect laws bound the
//    whole tensor (the smallest gamma at which the law would change nothing);
//  - the metric complexity, sum over vertices of sqrt(det M) times the vertex's
//    control volume (a third of its triangles' areas in 2D, a quarter of its
//    tetrahedra's volumes in 3D; a 3D mesh without tetrahedra uses its
//    triangles); for a size h in dimension d, sqrt(det M) = h^-d.

#ifndef MESH_GRADATION_EXAMPLES_MEDIT_MEASURES_H
#define MESH_GRADATION_EXAMPLES_MEDIT_MEASURES_H

#include <CGAL/Mesh_gradation/Edge_law_interface.h>
#include <CGAL/Mesh_gradation/Eigen_metric_kernel.h>
#include <CGAL/Mesh_gradation/IO/Medit_mesh.h>
#include <CGAL/Mesh_gradation/Isotropic_gradation_law.h>
#include <CGAL/Mesh_gradation/Metric_intersection_gradation_law.h>
#include <CGAL/Mesh_gradation/Seed_gradation_law.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace medit_measures {

typedef std::vector<std::array<std::size_t, 2> > Edge_list;

template <int D>
Eigen::Matrix<double, D, 1> point(const CGAL::Mesh_gradation::IO::Medit_mesh& m, std::size_t v)
{
  Eigen::Matrix<double, D, 1> p;
  for(int k = 0; k < D; ++k)
    p[k] = m.points[v][k];
  return p;
}

/// gamma of each edge, for a size field.
inline std::vector<double> edge_gammas(const CGAL::Mesh_gradation::IO::Medit_mesh& m, const Edge_list& edges,
                                       const std::vector<double>& h)
{
  std::vector<double> g;
  g.reserve(edges.size());
  for(const auto& e : edges) {
    const double L = (point<3>(m, e[1]) - point<3>(m, e[0])).norm();
    g.push_back(std::exp(std::abs(h[e[0]] - h[e[1]]) / L));
  }
  return g;
}

/// gamma of each edge, for a metric field: directional sizes along the edge.
template <int D>
std::vector<double> edge_gammas(const CGAL::Mesh_gradation::IO::Medit_mesh& m, const Edge_list& edges,
                                const std::vector<Eigen::Matrix<double, D, D> >& M)
{
  std::vector<double> g;
  g.reserve(edges.size());
  for(const auto& e : edges) {
    const Eigen::Matrix<double, D, 1> d = point<D>(m, e[1]) - point<D>(m, e[0]);
    const double L = d.norm();
    const Eigen::Matrix<double, D, 1> u = d / L;
    const double hp = 1 / std::sqrt(u.dot(M[e[0]] * u)), hq = 1 / std::sqrt(u.dot(M[e[1]] * u));
    g.push_back(std::exp(std::abs(hp - hq) / L));
  }
  return g;
}

// ---------------------------------------------------------------- what each law bounds

/// ln gamma of the seed law on the edge pq of length L: the largest
/// |h_leader,k - h_follower,k| / L over the pairs of directions the law compares
/// (Seed_gradation_law::operator(), steps 1-4: the leader's principal directions
/// with its sizes, the follower's paired directions turned toward them by alpha,
/// with the follower's sizes along them), with the law's own kernel functions.
/// `p_first`: p has the smaller vertex number (it leads on an exact tie).
template <int D>
double seed_log_gamma(const Eigen::Matrix<double, D, D>& Mp, const Eigen::Matrix<double, D, D>& Mq, bool p_first,
                      double L, double tau)
{
  typedef CGAL::Mesh_gradation::Eigen_metric_kernel<double, D> K;
  typedef typename K::Vector Vector;
  typedef typename K::Frame Frame;
  using CGAL::Mesh_gradation::Shape_class;
  const K k;
  const auto sp = k.classify(k.decompose(Mp), tau), sq = k.classify(k.decompose(Mq), tau);
  if(sp.shape == Shape_class::isotropic && sq.shape == Shape_class::isotropic)
    return std::abs(sp.sizes[0] - sq.sizes[0]) / L;
  const double rp = sp.aspect_ratio(), rq = sq.aspect_ratio();
  const bool p_leads = rp > rq || (rp == rq && p_first);
  const auto& sl = p_leads ? sp : sq;
  const auto& sf = p_leads ? sq : sp;
  const double alpha =
    sf.shape == Shape_class::isotropic ? 0. : k.anisotropy_respect_ratio(sl.aspect_ratio(), sf.aspect_ratio());
  Vector hl, hf;
  if(sf.shape == Shape_class::isotropic) {
    hl = sl.sizes;
    hf.setConstant(sf.sizes[0]);
  } else {
    Frame L_frame, follower_paired;
    bool spheroid_pair = false;
    if constexpr(D == 3) {
      const bool l_spheroid = sl.shape == Shape_class::spheroid, f_spheroid = sf.shape == Shape_class::spheroid;
      if(l_spheroid && f_spheroid) {
        const Vector a = sl.frame.col(sl.axis), b = sf.frame.col(sf.axis);
        hl = Vector(sl.sizes[sl.axis], sl.plane_size(), sl.plane_size());
        if(std::abs(a.dot(b)) > std::sqrt(0.5)) {
          spheroid_pair = true;
          const Vector b_signed = a.dot(b) < 0 ? Vector(-b) : b;
          const Vector axis = ((1 - alpha) * a + alpha * b_signed).normalized();
          hf = Vector(k.directional_size(sf, axis), sf.plane_size(), sf.plane_size());
        } else {
          const auto frames = k.complete_spheroid_pair(a, b);
          L_frame = frames.first;
          follower_paired = frames.second;
        }
      } else if(l_spheroid) {
        int axis_column;
        L_frame = k.complete_spheroid_frame(sl.frame.col(sl.axis), sf.frame, &axis_column);
        follower_paired = sf.frame;
        for(int c = 0; c < D; ++c) {
          hl[c] = c == axis_column ? sl.sizes[sl.axis] : sl.plane_size();
          if(L_frame.col(c).dot(follower_paired.col(c)) < 0)
            follower_paired.col(c) = -follower_paired.col(c);
        }
      } else if(f_spheroid) {
        L_frame = sl.frame;
        hl = sl.sizes;
        follower_paired = k.complete_spheroid_frame(sf.frame.col(sf.axis), sl.frame);
      } else {
        L_frame = sl.frame;
        hl = sl.sizes;
        follower_paired = k.pair_directions(L_frame, sf.frame);
      }
    } else {
      L_frame = sl.frame;
      hl = sl.sizes;
      follower_paired = k.pair_directions(L_frame, sf.frame);
    }
    if(!spheroid_pair) {
      const Frame F = k.blend_frames(L_frame, follower_paired, alpha);
      for(int c = 0; c < D; ++c)
        hf[c] = k.directional_size(sf, Vector(F.col(c)));
    }
  }
  return (hl - hf).cwiseAbs().maxCoeff() / L;
}

/// What a law bounds by gamma0 on each edge, after grading (up to its change tolerance).
template <int D>
std::vector<double> law_gammas(const CGAL::Mesh_gradation::IO::Medit_mesh& m, const Edge_list& edges,
                               const std::vector<Eigen::Matrix<double, D, D> >& M,
                               const CGAL::Mesh_gradation::Seed_gradation_law<
                                 CGAL::Mesh_gradation::Eigen_metric_kernel<double, D> >&,
                               double isotropy_tolerance, double /* gamma0 */)
{
  std::vector<double> g;
  g.reserve(edges.size());
  for(const auto& e : edges) {
    const double L = (point<D>(m, e[1]) - point<D>(m, e[0])).norm();
    g.push_back(std::exp(seed_log_gamma<D>(M[e[0]], M[e[1]], true, L, isotropy_tolerance)));
  }
  return g;
}

/// The isotropic law: gamma of the smallest sizes.
template <int D>
std::vector<double> law_gammas(const CGAL::Mesh_gradation::IO::Medit_mesh& m, const Edge_list& edges,
                               const std::vector<Eigen::Matrix<double, D, D> >& M,
                               const CGAL::Mesh_gradation::Isotropic_gradation_law<
                                 CGAL::Mesh_gradation::Eigen_metric_kernel<double, D> >&,
                               double, double /* gamma0 */)
{
  const CGAL::Mesh_gradation::Eigen_metric_kernel<double, D> k;
  std::vector<double> smallest(M.size()), g;
  for(std::size_t v = 0; v < M.size(); ++v)
    smallest[v] = k.decompose(M[v]).sizes[D - 1];
  g.reserve(edges.size());
  for(const auto& e : edges) {
    const double L = (point<D>(m, e[1]) - point<D>(m, e[0])).norm();
    g.push_back(std::exp(std::abs(smallest[e[0]] - smallest[e[1]]) / L));
  }
  return g;
}

/// The span-and-intersect laws: the smallest gamma whose span of each end, carried to
/// the other end, is nowhere finer than the other end's tensor (the law's own test, with
/// its change tolerance), found by bisection on ln gamma to a relative 1e-7. Whether it
/// is at most `gamma0` is decided by the law's test at gamma0 itself, so that a value at
/// the bound is not pushed above it by the bisection's precision.
template <int D>
std::vector<double> law_gammas(const CGAL::Mesh_gradation::IO::Medit_mesh& m, const Edge_list& edges,
                               const std::vector<Eigen::Matrix<double, D, D> >& M,
                               const CGAL::Mesh_gradation::Metric_intersection_gradation_law<
                                 CGAL::Mesh_gradation::Eigen_metric_kernel<double, D> >& law,
                               double, double gamma0)
{
  typedef CGAL::Mesh_gradation::Eigen_metric_kernel<double, D> K;
  const K k;
  const double ctol = CGAL::Mesh_gradation::Gradation_settings().change_tolerance;
  std::vector<typename K::Spectral_form> s(M.size());
  for(std::size_t v = 0; v < M.size(); ++v)
    s[v] = k.decompose(M[v]);
  std::vector<double> g;
  g.reserve(edges.size());
  for(const auto& e : edges) {
    const typename K::Vector d = point<D>(m, e[1]) - point<D>(m, e[0]);
    const double L = d.norm();
    const auto& sp = s[e[0]];
    const auto& sq = s[e[1]];
    auto unchanged = [&](double beta) {
      return !k.is_finer_somewhere(law.span(sp, d, L, beta), sq, ctol) &&
             !k.is_finer_somewhere(law.span(sq, d, L, beta), sp, ctol);
    };
    if(unchanged(0)) {
      g.push_back(1);
      continue;
    }
    const double beta0 = std::log(gamma0);
    double lo = 0, hi = beta0;
    while(!unchanged(hi) && hi < 1e3)
      lo = hi, hi *= 2;
    while(hi - lo > 1e-7 * hi) {
      const double mid = (lo + hi) / 2;
      (unchanged(mid) ? hi : lo) = mid;
    }
    g.push_back(hi == beta0 ? gamma0 : std::exp(hi));
  }
  return g;
}

/// The number of values above `bound`.
inline std::size_t count_above(const std::vector<double>& v, double bound)
{
  return std::size_t(std::count_if(v.begin(), v.end(), [bound](double x) { return x > bound; }));
}

inline double largest(const std::vector<double>& v)
{
  double x = 1; // gamma of a constant field
  for(double y : v)
    x = y > x ? y : x;
  return x;
}

/// The control volume of each vertex, and the dimension of the cells it comes from (0: none).
inline std::vector<double> vertex_volumes(const CGAL::Mesh_gradation::IO::Medit_mesh& m, int& cell_dimension)
{
  std::vector<double> w(m.points.size(), 0.);
  cell_dimension = 0;
  if(!m.tetrahedra.empty()) {
    cell_dimension = 3;
    for(const auto& t : m.tetrahedra) {
      const Eigen::Vector3d a = point<3>(m, t.vertices[0]);
      Eigen::Matrix3d E;
      for(int k = 0; k < 3; ++k)
        E.col(k) = point<3>(m, t.vertices[k + 1]) - a;
      const double share = std::abs(E.determinant()) / 6 / 4;
      for(std::size_t v : t.vertices)
        w[v] += share;
    }
  } else if(!m.triangles.empty()) {
    cell_dimension = 2;
    for(const auto& t : m.triangles) {
      const Eigen::Vector3d a = point<3>(m, t.vertices[0]);
      const double share = (point<3>(m, t.vertices[1]) - a).cross(point<3>(m, t.vertices[2]) - a).norm() / 2 / 3;
      for(std::size_t v : t.vertices)
        w[v] += share;
    }
  }
  return w;
}

inline double complexity(const std::vector<double>& volumes, int cell_dimension, const std::vector<double>& h)
{
  double c = 0;
  for(std::size_t v = 0; v < h.size(); ++v)
    c += volumes[v] * std::pow(h[v], -cell_dimension);
  return c;
}

template <int D>
double complexity(const std::vector<double>& volumes, int, const std::vector<Eigen::Matrix<double, D, D> >& M)
{
  double c = 0;
  for(std::size_t v = 0; v < M.size(); ++v)
    c += volumes[v] * std::sqrt(M[v].determinant());
  return c;
}

} // namespace medit_measures

#endif // MESH_GRADATION_EXAMPLES_MEDIT_MEASURES_H
