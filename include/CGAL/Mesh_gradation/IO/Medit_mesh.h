// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A mesh as a Medit `.mesh` file holds it (vertices, edges, triangles,
// tetrahedra, each with its reference label), and its access for gradation:
// a `Gradation_graph_traits` specialization, so that `grade_size_field()` and
// `grade_metric_field()` run on it directly. Reading and writing the files is
// in <CGAL/Mesh_gradation/IO/Medit.h>.
//
// Dimension: a `Medit_mesh` knows its dimension only at run time, the
// gradation functions need it at compile time (from the point type). The
// default point map gives 3D points (z = 0 for a 2D mesh); for a 2D mesh
// graded with `Eigen::Matrix2d` metrics, pass the 2D point map:
//
//   MG::grade_metric_field(mesh, metrics2,
//       MG::parameters::vertex_point_map(MG::IO::medit_point_map<2>(mesh)));

#ifndef CGAL_MESH_GRADATION_IO_MEDIT_MESH_H
#define CGAL_MESH_GRADATION_IO_MEDIT_MESH_H

#include <CGAL/Mesh_gradation/Gradation_graph_traits.h>

#include <CGAL/Simple_cartesian.h>

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <array>
#include <cstddef>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_gradation {
namespace IO {

/// \ingroup PkgMeshGradationIO
/// An element of a Medit mesh: its vertices (numbered from 0, unlike the file,
/// which numbers them from 1) and its reference label.
/// \tparam N the number of vertices: 2 (edge), 3 (triangle) or 4 (tetrahedron).
template <std::size_t N>
struct Medit_element
{
  std::array<std::size_t, N> vertices{}; ///< the vertex numbers, from 0
  long reference = 0;                    ///< the reference label of the file

  friend bool operator==(const Medit_element& a, const Medit_element& b)
  {
    return a.vertices == b.vertices && a.reference == b.reference;
  }
};

/// \ingroup PkgMeshGradationIO
/// A section of a `.mesh` file that the package does not interpret
/// (Corners, Ridges, RequiredVertices, Quadrilaterals, Hexahedra, ...): kept
/// verbatim, token by token, so that writing the mesh back loses nothing.
struct Medit_other_section
{
  std::string keyword;               ///< the section's keyword, e.g. `"Corners"`
  std::size_t count = 0;             ///< number of entries
  std::size_t tokens_per_entry = 0;  ///< numbers per entry
  std::vector<std::string> tokens;   ///< count * tokens_per_entry numbers, as written in the file

  friend bool operator==(const Medit_other_section& a, const Medit_other_section& b)
  {
    return a.keyword == b.keyword && a.count == b.count && a.tokens_per_entry == b.tokens_per_entry &&
           a.tokens == b.tokens;
  }
};

/// \ingroup PkgMeshGradationIO
/// A Medit mesh in memory. Vertex `i` of the file is `points[i - 1]`.
/// `grade_size_field()` and `grade_metric_field()` take it directly (its
/// `Gradation_graph_traits` specialization).
/// \sa `read_medit_mesh()`, `write_medit_mesh()`
struct Medit_mesh
{
  int dimension = 3;                          ///< 2 or 3
  int version = 2;                            ///< MeshVersionFormatted: 1 (float) or 2 (double), kept on writing
  std::vector<std::array<double, 3> > points; ///< z = 0 in 2D
  std::vector<long> point_references;         ///< one per point
  std::vector<Medit_element<2> > edges;        ///< the section Edges
  std::vector<Medit_element<3> > triangles;    ///< the section Triangles
  std::vector<Medit_element<4> > tetrahedra;   ///< the section Tetrahedra
  std::vector<Medit_other_section> other_sections; ///< in file order, written after the tetrahedra

  /// `points.size()`.
  std::size_t number_of_vertices() const { return points.size(); }

  friend bool operator==(const Medit_mesh& a, const Medit_mesh& b)
  {
    return a.dimension == b.dimension && a.version == b.version && a.points == b.points &&
           a.point_references == b.point_references && a.edges == b.edges && a.triangles == b.triangles &&
           a.tetrahedra == b.tetrahedra && a.other_sections == b.other_sections;
  }
};

/// \ingroup PkgMeshGradationIO
/// Each distinct undirected edge of the mesh once, as (smaller, larger) vertex
/// numbers, sorted: the edges of its Edges, Triangles and Tetrahedra. Vertices
/// must be in range (the reader checks it).
inline std::vector<std::array<std::size_t, 2> > unique_edges(const Medit_mesh& m)
{
  std::vector<std::array<std::size_t, 2> > e;
  e.reserve(m.edges.size() + 3 * m.triangles.size() + 6 * m.tetrahedra.size());
  auto add = [&e](std::size_t a, std::size_t b) {
    if(a != b) // a degenerate element gives no loop
      e.push_back({(std::min)(a, b), (std::max)(a, b)});
  };
  for(const auto& s : m.edges)
    add(s.vertices[0], s.vertices[1]);
  for(const auto& t : m.triangles)
    for(int i = 0; i < 3; ++i)
      add(t.vertices[i], t.vertices[(i + 1) % 3]);
  for(const auto& t : m.tetrahedra)
    for(int i = 0; i < 4; ++i)
      for(int j = i + 1; j < 4; ++j)
        add(t.vertices[i], t.vertices[j]);
  std::sort(e.begin(), e.end());
  e.erase(std::unique(e.begin(), e.end()), e.end());
  return e;
}

/// \ingroup PkgMeshGradationIO
/// The points of a `Medit_mesh` as `Point_2` (D = 2, z ignored) or `Point_3` (D = 3)
/// of `Simple_cartesian<double>`, keyed by vertex number: the `vertex_point_map`
/// with which a 2D mesh is graded with 2x2 metrics.
/// \tparam D the dimension of the points, 2 or 3.
/// \cgalModels `ReadablePropertyMap`
template <int D>
struct Medit_point_map
{
  static_assert(D == 2 || D == 3, "Medit_point_map: D is 2 or 3");
  /// `CGAL::Simple_cartesian<double>`.
  typedef CGAL::Simple_cartesian<double> Kernel;
  /// The vertex number.
  typedef std::size_t key_type;
  /// `Kernel::Point_2` or `Kernel::Point_3`.
  typedef std::conditional_t<D == 2, Kernel::Point_2, Kernel::Point_3> value_type;
  /// Points are returned by value.
  typedef value_type reference;
  /// `boost::readable_property_map_tag`.
  typedef boost::readable_property_map_tag category;

  /// The mesh whose points are read.
  const Medit_mesh* mesh = nullptr;

  friend value_type get(const Medit_point_map& map, std::size_t v)
  {
    const std::array<double, 3>& p = map.mesh->points[v];
    if constexpr(D == 2)
      return value_type(p[0], p[1]);
    else
      return value_type(p[0], p[1], p[2]);
  }
};

/// \ingroup PkgMeshGradationIO
/// The point map of dimension `D` of the mesh `m`.
template <int D>
Medit_point_map<D> medit_point_map(const Medit_mesh& m)
{
  return Medit_point_map<D>{&m};
}

} // namespace IO

/// \ingroup PkgMeshGradationMeshAccess
/// Gradation access to a `Medit_mesh`: vertices 0 ... n-1, each distinct edge
/// of its Edges, Triangles and Tetrahedra once, 3D points by default (pass
/// `vertex_point_map(IO::medit_point_map<2>(mesh))` for 2D).
/// \cgalModels `GradationGraphTraits`
template <>
struct Gradation_graph_traits<IO::Medit_mesh>
{
  /// The vertex number, from 0.
  typedef std::size_t vertex_descriptor;

  /// 0, 1, ..., n-1.
  static std::vector<std::size_t> vertices(const IO::Medit_mesh& m)
  {
    std::vector<std::size_t> all(m.points.size());
    for(std::size_t i = 0; i < all.size(); ++i)
      all[i] = i;
    return all;
  }

  /// Builds the edge list once per call (one sort), then calls `f(u, v)` per edge.
  template <class EdgeFunction>
  static void for_each_edge(const IO::Medit_mesh& m, EdgeFunction&& f)
  {
    for(const auto& e : IO::unique_edges(m))
      f(e[0], e[1]);
  }

  /// `IO::medit_point_map<3>(m)`.
  static IO::Medit_point_map<3> vertex_point_map(const IO::Medit_mesh& m) { return IO::medit_point_map<3>(m); }
};

} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_IO_MEDIT_MESH_H
