// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Gradation on CGAL's 3D triangulations, which have no Boost graph traits:
// `Triangulation_3`, `Delaunay_triangulation_3`, `Regular_triangulation_3`
// (and any class derived from `Triangulation_3`), and complexes that expose
// one through `triangulation()`, such as `Mesh_complex_3_in_triangulation_3`.
// Only finite vertices and finite edges take part; the vertex descriptor is
// `Vertex_handle`; a weighted point contributes its bare point.

#ifndef CGAL_MESH_GRADATION_TRIANGULATION_3_GRAPH_TRAITS_H
#define CGAL_MESH_GRADATION_TRIANGULATION_3_GRAPH_TRAITS_H

#include <CGAL/Mesh_gradation/Gradation_graph_traits.h>

#include <CGAL/Triangulation_3.h>
#include <CGAL/property_map.h>

#include <cstddef>
#include <functional>
#include <iterator>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_gradation {
namespace internal {

// A 3D triangulation: cells, and finite vertices and edges to enumerate.
// (Template arguments cannot be matched: Triangulation_3<K> and its base
// spelled with resolved defaults are different types.)
template <class T, class = void>
struct Is_triangulation_3 : std::false_type {};

template <class T>
struct Is_triangulation_3<T, std::void_t<typename T::Cell_handle,
                                         typename T::Vertex_handle,
                                         decltype(std::declval<const T&>().finite_edges()),
                                         decltype(std::declval<const T&>().finite_vertex_handles()),
                                         decltype(std::declval<const T&>().infinite_vertex())> >
  : std::true_type
{};

template <class T, class = void>
struct Is_complex_of_triangulation_3 : std::false_type {};

template <class T>
struct Is_complex_of_triangulation_3<T, std::void_t<decltype(std::declval<const T&>().triangulation())> >
  : Is_triangulation_3<std::decay_t<decltype(std::declval<const T&>().triangulation())> >
{};

/// Reads `v->point()`: a `Point_3`, or a `Weighted_point_3` whose bare point
/// the geometric traits extract.
template <class Triangulation>
struct Triangulation_3_vertex_point_map
{
  typedef typename Triangulation::Vertex_handle key_type;
  typedef typename Triangulation::Point value_type;
  typedef const value_type& reference;
  typedef boost::readable_property_map_tag category;

  friend reference get(const Triangulation_3_vertex_point_map&, const key_type& v)
  {
    return v->point();
  }
};

template <class Triangulation>
struct Triangulation_3_graph_traits_base
{
  typedef typename Triangulation::Vertex_handle vertex_descriptor;

  static auto vertices(const Triangulation& tr) { return tr.finite_vertex_handles(); }

  // Every finite edge at least once (the snapshot drops repeats). In dimension
  // 3 the cells are scanned once: the cells around an edge form a ring, and a
  // cell reports its edge ij when its address is below those of its two ring
  // neighbours, the cells across its faces that contain ij. Every ring has such
  // a local minimum; a ring of r cells has about r/3, so each edge comes about
  // 1.6 times. This is one pass over the cells, where finite_edges()'s
  // iterator turns around every edge to pick the cell that reports it, and the
  // adjacent vertices of each vertex need a search of its incident cells.
  // Lower dimensions use the adjacent vertices.
  template <class EdgeFunction>
  static void for_each_edge(const Triangulation& tr, EdgeFunction&& f)
  {
    if(tr.dimension() == 3) {
      const vertex_descriptor infinite = tr.infinite_vertex();
      for(const auto c : tr.all_cell_handles())
        report_edges_of_cell(c, infinite, f);
      return;
    }
    const std::less<const void*> below;
    std::vector<vertex_descriptor> adjacent;
    for(vertex_descriptor v : tr.finite_vertex_handles()) {
      adjacent.clear();
      tr.finite_adjacent_vertices(v, std::back_inserter(adjacent));
      for(vertex_descriptor w : adjacent)
        if(below(&*v, &*w))
          f(v, w);
    }
  }

  // The same scan cut into `parts` runs of consecutive cells, for a parallel
  // snapshot. Each run is walked from the nearer end of the container, so that
  // two parts start at the two ends at no cost (more parts first step over the
  // cells before theirs). Lower dimensions come whole in part 0.
  template <class EdgeFunction>
  static void for_each_edge_in_part(const Triangulation& tr, std::size_t part, std::size_t parts,
                                    EdgeFunction&& f)
  {
    if(tr.dimension() != 3) {
      if(part == 0)
        for_each_edge(tr, f);
      return;
    }
    const vertex_descriptor infinite = tr.infinite_vertex();
    const std::size_t count = tr.number_of_cells(); // the infinite ones too
    const std::size_t first = part * count / parts, last = (part + 1) * count / parts;
    const auto cells = tr.all_cell_handles();
    if(first <= count - last) {
      auto c = std::next(cells.begin(), std::ptrdiff_t(first));
      for(std::size_t i = first; i < last; ++i, ++c)
        report_edges_of_cell(*c, infinite, f);
    } else {
      auto c = std::prev(cells.end(), std::ptrdiff_t(count - last));
      for(std::size_t i = last; i > first; --i)
        report_edges_of_cell(*--c, infinite, f);
    }
  }

  // The finite edges that cell c reports (see for_each_edge()).
  template <class CellHandle, class EdgeFunction>
  static void report_edges_of_cell(const CellHandle& c, const vertex_descriptor& infinite, EdgeFunction& f)
  {
    // The vertices i < j of each edge, then the other two, k < l.
    static constexpr int edge_vertices[6][4] = {{0, 1, 2, 3}, {0, 2, 1, 3}, {0, 3, 1, 2},
                                                {1, 2, 0, 3}, {1, 3, 0, 2}, {2, 3, 0, 1}};
    const std::less<const void*> below;
    bool lowest[4];
    for(int m = 0; m < 4; ++m)
      lowest[m] = below(&*c, &*c->neighbor(m));
    for(const auto& e : edge_vertices) {
      if(!lowest[e[2]] || !lowest[e[3]])
        continue;
      const vertex_descriptor u = c->vertex(e[0]), v = c->vertex(e[1]);
      if(u != infinite && v != infinite)
        f(u, v);
    }
  }

  static Triangulation_3_vertex_point_map<Triangulation> vertex_point_map(const Triangulation&)
  {
    return {};
  }
};

} // namespace internal

/// \ingroup PkgMeshGradationMeshAccess
/// Model of `GradationGraphTraits` for CGAL's 3D triangulations: `Triangulation_3`,
/// `Delaunay_triangulation_3`, `Regular_triangulation_3` and any class derived from
/// `Triangulation_3` (a type with `Cell_handle`, `Vertex_handle`, `finite_edges()`,
/// `finite_vertex_handles()` and `infinite_vertex()`). Only finite vertices and finite edges
/// take part; the vertex descriptor is `Vertex_handle`; the default point map reads
/// `v->point()`, and a `Weighted_point_3` contributes its bare point.
/// Its members are those of the concept.
///
/// \tparam Triangulation the triangulation type.
///
/// \cgalModels `GradationGraphTraits`
template <class Triangulation>
struct Gradation_graph_traits<Triangulation,
                              std::enable_if_t<internal::Is_triangulation_3<Triangulation>::value> >
  : internal::Triangulation_3_graph_traits_base<Triangulation>
{};

/// \ingroup PkgMeshGradationMeshAccess
/// Model of `GradationGraphTraits` for a complex holding a 3D triangulation,
/// such as `Mesh_complex_3_in_triangulation_3` (a type whose `triangulation()`
/// returns one): it grades the finite vertices and edges of `c.triangulation()`,
/// as the model for 3D triangulations does.
///
/// \tparam Complex the complex type.
///
/// \cgalModels `GradationGraphTraits`
template <class Complex>
struct Gradation_graph_traits<Complex,
                              std::enable_if_t<internal::Is_complex_of_triangulation_3<Complex>::value> >
{
  /// The type of `c.triangulation()`.
  typedef std::decay_t<decltype(std::declval<const Complex&>().triangulation())> Triangulation;
  /// \cond SKIP_IN_MANUAL
  typedef internal::Triangulation_3_graph_traits_base<Triangulation> Base;
  /// \endcond
  /// `Triangulation::Vertex_handle`.
  typedef typename Base::vertex_descriptor vertex_descriptor;

  /// The finite vertices of `c.triangulation()`.
  static auto vertices(const Complex& c) { return Base::vertices(c.triangulation()); }

  /// Calls `f(u, v)` at least once per finite edge of `c.triangulation()` (repeats are dropped).
  template <class EdgeFunction>
  static void for_each_edge(const Complex& c, EdgeFunction&& f)
  {
    Base::for_each_edge(c.triangulation(), f);
  }

  /// Part `part` of `parts` of those edges; parts may be enumerated at the same time.
  template <class EdgeFunction>
  static void for_each_edge_in_part(const Complex& c, std::size_t part, std::size_t parts, EdgeFunction&& f)
  {
    Base::for_each_edge_in_part(c.triangulation(), part, parts, f);
  }

  /// A readable property map from `vertex_descriptor` to `v->point()`.
  static auto vertex_point_map(const Complex& c) { return Base::vertex_point_map(c.triangulation()); }
};

} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_TRIANGULATION_3_GRAPH_TRAITS_H
