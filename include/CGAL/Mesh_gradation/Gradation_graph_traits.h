// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// How gradation reads a mesh: its vertices, its edges and its points. The
// primary template serves every graph with Boost graph traits (Surface_mesh,
// Polyhedron_3, the Triangulation_2 family, Linear_cell_complex,
// boost::adjacency_list, ...). CGAL's 3D triangulations have their own
// specialization in <CGAL/Mesh_gradation/Triangulation_3_graph_traits.h>, and a
// user's own mesh type gets one by specializing this template (see the concept
// `GradationGraphTraits` and examples/user_mesh_type.cpp).

#ifndef CGAL_MESH_GRADATION_GRADATION_GRAPH_TRAITS_H
#define CGAL_MESH_GRADATION_GRADATION_GRAPH_TRAITS_H

#include <CGAL/boost/graph/properties.h>
#include <CGAL/Iterator_range.h>

#include <boost/graph/graph_traits.hpp>

namespace CGAL {
namespace Mesh_gradation {

namespace internal {
// Free helpers, so that argument-dependent lookup finds the graph's own
// `vertices()`, `edges()`, `source()`, `target()` and `get()` (in namespace
// CGAL for CGAL's graphs, in namespace boost for Boost's).
template <class Graph>
auto bgl_vertices(const Graph& g)
{
  return CGAL::make_range(vertices(g));
}

template <class Graph, class EdgeFunction>
void bgl_for_each_edge(const Graph& g, EdgeFunction&& f)
{
  for(const auto& e : CGAL::make_range(edges(g)))
    f(source(e, g), target(e, g));
}

template <class Graph>
auto bgl_vertex_point_map(const Graph& g)
{
  using boost::get;
  return get(CGAL::vertex_point, g);
}
} // namespace internal

/// \ingroup PkgMeshGradationMeshAccess
/// How gradation reads a mesh: its vertices, its edges and its points. The
/// primary template is the model of `GradationGraphTraits` for every graph with
/// Boost graph traits (`Surface_mesh`, `Polyhedron_3`, the `Triangulation_2`
/// family with CGAL's `graph_traits_*_2.h` headers, `Linear_cell_complex`,
/// `boost::adjacency_list` given a `vertex_point_map`, ...): it uses
/// `vertices(g)`, `edges(g)`, `source()`, `target()` and `get(CGAL::vertex_point, g)`.
/// The package specializes it for CGAL's 3D triangulations
/// (`<CGAL/Mesh_gradation/Triangulation_3_graph_traits.h>`) and for
/// `IO::Medit_mesh`; specialize it for a mesh type of your own
/// (\ref Mesh_gradation/user_mesh_type.cpp).
///
/// \tparam Graph the mesh type.
/// \tparam Enable `void`; lets a specialization be selected by a condition
///         (`std::enable_if_t<...>`), as those of the 3D triangulations are.
///
/// \cgalModels `GradationGraphTraits`
template <class Graph, class Enable = void>
struct Gradation_graph_traits
{
  /// `boost::graph_traits<Graph>::vertex_descriptor`.
  typedef typename boost::graph_traits<Graph>::vertex_descriptor vertex_descriptor;

  /// The vertices, in the order that numbers them: `vertices(g)`.
  static auto vertices(const Graph& g) { return internal::bgl_vertices(g); }

  /// Calls `f(source(e, g), target(e, g))` once per edge `e` of `edges(g)`.
  template <class EdgeFunction>
  static void for_each_edge(const Graph& g, EdgeFunction&& f)
  {
    internal::bgl_for_each_edge(g, f);
  }

  /// The graph's own point map (`boost::vertex_point`); only instantiated when
  /// the caller passes no `vertex_point_map`.
  static auto vertex_point_map(const Graph& g) { return internal::bgl_vertex_point_map(g); }
};

} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_GRADATION_GRAPH_TRAITS_H
