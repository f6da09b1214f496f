// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Resolves the graph-related named parameters (vertex_point_map,
// vertex_index_map, geom_traits) against the graph's GradationGraphTraits and
// takes the snapshot the algorithms run on.

#ifndef CGAL_MESH_GRADATION_INTERNAL_GRAPH_SNAPSHOT_H
#define CGAL_MESH_GRADATION_INTERNAL_GRAPH_SNAPSHOT_H

#include <CGAL/Mesh_gradation/Gradation_graph_traits.h>
#include <CGAL/Mesh_gradation/internal/Edge_graph.h>
#include <CGAL/Mesh_gradation/internal/Vertex_blocks.h>
#include <CGAL/Mesh_gradation/internal/Vertex_numbering.h>
#include <CGAL/Mesh_gradation/internal/build_edge_graph.h>
#include <CGAL/Mesh_gradation/internal/point_access.h>
#include <CGAL/Mesh_gradation/parameters.h>

#include <CGAL/Kernel_traits.h>
#include <CGAL/Named_function_parameters.h>

#include <boost/property_map/property_map.hpp>

#include <type_traits>
#include <vector>

namespace CGAL {
namespace Mesh_gradation {
namespace internal {

template <class Graph, class NamedParameters>
struct Graph_parameters
{
  typedef Gradation_graph_traits<Graph> Traits;
  typedef typename Traits::vertex_descriptor vertex_descriptor;

  // Pitfall: looking up the graph's own point map when the caller passed one
  // instantiates it, which fails for graphs that have none (adjacency_list).
  static auto vertex_point_map(const Graph& g, const NamedParameters& np)
  {
    if constexpr(!CGAL::parameters::is_default_parameter<NamedParameters,
                                                         CGAL::internal_np::vertex_point_t>::value)
      return CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_point);
    else
      return Traits::vertex_point_map(g);
  }

  typedef decltype(vertex_point_map(std::declval<const Graph&>(),
                                    std::declval<const NamedParameters&>())) Vertex_point_map;
  typedef typename boost::property_traits<Vertex_point_map>::value_type Point;
  typedef typename CGAL::Kernel_traits<Point>::Kernel Default_geom_traits;
  typedef typename CGAL::internal_np::Lookup_named_param_def<CGAL::internal_np::geom_traits_t,
                                                             NamedParameters,
                                                             Default_geom_traits>::type Geom_traits;
  static constexpr int dimension = Point_dimension<Point, Geom_traits>::value;

  static constexpr bool has_index_map =
    !CGAL::parameters::is_default_parameter<NamedParameters, CGAL::internal_np::vertex_index_t>::value;
  typedef std::conditional_t<has_index_map,
                             typename CGAL::internal_np::Lookup_named_param_def<
                               CGAL::internal_np::vertex_index_t, NamedParameters, int>::type,
                             void> Vertex_index_map;
};

/// The snapshot of a graph, with the descriptors of its vertices by number.
/// With `Parallel`, its arcs are placed and its rows sorted on several
/// threads (same result), and its vertices cut into the blocks of the
/// parallel traversal beside the edge pass (13 ms of a 270 ms call on the
/// million-vertex cube).
template <class Graph, class NamedParameters, bool Parallel = false>
struct Graph_snapshot
{
  typedef Graph_parameters<Graph, NamedParameters> Parameters;
  typedef typename Parameters::Traits Traits;
  typedef typename Parameters::vertex_descriptor vertex_descriptor;
  typedef typename Parameters::Geom_traits Geom_traits;
  static constexpr int dimension = Parameters::dimension;

  Edge_graph<dimension> graph;
  Mapped_vector<vertex_descriptor> vertices;
  Vertex_blocks blocks; // with Parallel only

  Graph_snapshot(const Graph& g, const NamedParameters& np, const char* function_name)
  {
    const auto vpm = Parameters::vertex_point_map(g, np);
    const Geom_traits gt = CGAL::parameters::choose_parameter<Geom_traits>(
      CGAL::parameters::get_parameter(np, CGAL::internal_np::geom_traits));
    typedef Vertex_numbering<vertex_descriptor, typename Parameters::Vertex_index_map> Numbering;
    const auto cut_blocks = [this] {
      if constexpr(Parallel)
        blocks = Vertex_blocks(graph.position);
    };
    if constexpr(Parameters::has_index_map) {
      Numbering numbering(CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_index));
      build_edge_graph<dimension, Traits, Parallel>(g, vpm, gt, numbering, function_name, vertices, graph,
                                                    cut_blocks);
    } else {
      Numbering numbering;
      build_edge_graph<dimension, Traits, Parallel>(g, vpm, gt, numbering, function_name, vertices, graph,
                                                    cut_blocks);
    }
  }

  std::size_t number_of_vertices() const { return vertices.size(); }
};

} // namespace internal
} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_INTERNAL_GRAPH_SNAPSHOT_H
