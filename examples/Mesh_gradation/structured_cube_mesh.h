// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The structured tetrahedral unit cube of the seed's example 1 as a user mesh
// type: (n+1)^3 grid vertices, n^3 cubes split into 6 tetrahedra each
// (Freudenthal: the edges join a vertex to its 7 neighbours in the positive
// octant), and the seed's example-1 fields.

#ifndef MESH_GRADATION_EXAMPLES_STRUCTURED_CUBE_MESH_H
#define MESH_GRADATION_EXAMPLES_STRUCTURED_CUBE_MESH_H

#include <CGAL/Mesh_gradation/Gradation_graph_traits.h>
#include <CGAL/Mesh_gradation/IO/Medit_mesh.h>

#include <CGAL/Simple_cartesian.h>

#include <boost/property_map/property_map.hpp>
#include <boost/range/irange.hpp>

#include <Eigen/Dense>

#include <cmath>
#include <cstddef>
#include <vector>

struct Cube_mesh
{
  typedef CGAL::Simple_cartesian<double>::Point_3 Point;
  int n;
  std::vector<Point> points;

  explicit Cube_mesh(int cells) : n(cells)
  {
    for(int k = 0; k <= n; ++k)
      for(int j = 0; j <= n; ++j)
        for(int i = 0; i <= n; ++i)
          points.emplace_back(double(i) / n, double(j) / n, double(k) / n);
  }
  std::size_t index(int i, int j, int k) const { return std::size_t((k * (n + 1) + j) * (n + 1) + i); }

  /// The control volume of a vertex (a cell of the dual grid): interior 1/n^3, halved per boundary.
  double vertex_volume(std::size_t v) const
  {
    double w = 1;
    for(double c : {points[v].x(), points[v].y(), points[v].z()})
      w *= (c == 0 || c == 1) ? 0.5 / n : 1.0 / n;
    return w;
  }
};

struct Cube_point_map
{
  typedef std::size_t key_type;
  typedef Cube_mesh::Point value_type;
  typedef const Cube_mesh::Point& reference;
  typedef boost::readable_property_map_tag category;
  const Cube_mesh* mesh;
  friend reference get(const Cube_point_map& m, std::size_t v) { return m.mesh->points[v]; }
};

namespace CGAL {
namespace Mesh_gradation {
template <>
struct Gradation_graph_traits<Cube_mesh>
{
  typedef std::size_t vertex_descriptor;
  // A range of numbers, not a vector of them: a million-vertex vector, built
  // at each call, cost 20-45 ms of page faults per gradation call.
  static boost::integer_range<std::size_t> vertices(const Cube_mesh& m)
  {
    return boost::irange(std::size_t(0), m.points.size());
  }
  template <class F>
  static void for_each_edge(const Cube_mesh& m, F&& f)
  {
    for(int k = 0; k <= m.n; ++k)
      for(int j = 0; j <= m.n; ++j)
        for(int i = 0; i <= m.n; ++i)
          for(int d = 1; d < 8; ++d) {
            const int a = i + (d & 1), b = j + ((d >> 1) & 1), c = k + ((d >> 2) & 1);
            if(a <= m.n && b <= m.n && c <= m.n)
              f(m.index(i, j, k), m.index(a, b, c));
          }
  }
  static Cube_point_map vertex_point_map(const Cube_mesh& m) { return Cube_point_map{&m}; }
};
} // namespace Mesh_gradation
} // namespace CGAL

/// Seed example 1 (eq. 13-16): sizes along x, y, z.
inline Eigen::Vector3d example_1_sizes(const Cube_mesh::Point& p)
{
  return Eigen::Vector3d(std::abs(p.x() - 0.5) <= 0.01 ? 0.005 : 0.25, 0.25,
                         std::abs(p.z() - 0.5) <= 0.01 ? 0.005 : 0.25);
}

inline Eigen::Matrix3d diagonal_metric(const Eigen::Vector3d& h)
{
  return Eigen::Vector3d(1 / (h[0] * h[0]), 1 / (h[1] * h[1]), 1 / (h[2] * h[2])).asDiagonal();
}

/// The cube as a Medit mesh: the same vertex numbering, 6 Kuhn tetrahedra per
/// cell, whose edges are exactly the 7 offsets of Cube_mesh's edges.
inline CGAL::Mesh_gradation::IO::Medit_mesh cube_as_medit(const Cube_mesh& c)
{
  CGAL::Mesh_gradation::IO::Medit_mesh m;
  m.dimension = 3;
  for(const auto& p : c.points)
    m.points.push_back({p.x(), p.y(), p.z()});
  m.point_references.assign(m.points.size(), 0);
  const int axis_orders[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for(int k = 0; k < c.n; ++k)
    for(int j = 0; j < c.n; ++j)
      for(int i = 0; i < c.n; ++i)
        for(const auto& order : axis_orders) {
          int x[3] = {i, j, k};
          CGAL::Mesh_gradation::IO::Medit_element<4> t;
          t.vertices[0] = c.index(x[0], x[1], x[2]);
          for(int s = 0; s < 3; ++s) {
            ++x[order[s]];
            t.vertices[s + 1] = c.index(x[0], x[1], x[2]);
          }
          t.reference = 1;
          m.tetrahedra.push_back(t);
        }
  return m;
}

#endif // MESH_GRADATION_EXAMPLES_STRUCTURED_CUBE_MESH_H
