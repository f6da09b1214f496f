// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What the command-line tool reports of a field on a Medit mesh (shared with
// test/test_io.cpp):
//  - the gradation measure of an edge pq of length L, the seed paper's
//    gamma = exp(|h_p - h_q| / L) (the manual, section MGMeasure); for tensors h is the
//    directional size along the edge, h(u) = 1 / sqrt(u^T M u) with u the unit
//    edge direction (as examples/compare_gradation_laws.cpp reads it);
//  - the metric complexity, sum over vertices of sqrt(det M) times the vertex's
//    control volume (a third of its triangles' areas in 2D, a quarter of its
//    tetrahedra's volumes in 3D; a 3D mesh without tetrahedra uses its
//    triangles); for a size h in dimension d, sqrt(det M) = h^-d.

#ifndef MESH_GRADATION_EXAMPLES_MEDIT_MEASURES_H
#define MESH_GRADATION_EXAMPLES_MEDIT_MEASURES_H

#include <CGAL/Mesh_gradation/IO/Medit_mesh.h>

#include <Eigen/Dense>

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
