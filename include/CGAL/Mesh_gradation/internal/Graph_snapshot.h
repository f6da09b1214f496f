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
#include <CGAL/Mesh_gradation/internal/Hilbert_numbering.h>
#include <CGAL/Mesh_gradation/internal/Vertex_blocks.h>
#include <CGAL/Mesh_gradation/internal/Vertex_numbering.h>
#include <CGAL/Mesh_gradation/internal/build_edge_graph.h>
#include <CGAL/Mesh_gradation/internal/point_access.h>
#include <CGAL/Mesh_gradation/parameters.h>

#include <CGAL/Kernel_traits.h>
#include <CGAL/Named_function_parameters.h>

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <utility>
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

/// Whether a snapshot's rows are sorted by neighbour number (the traversal's
/// canonical edge order needs it) or left in the order of the edges'
/// enumeration (the Dijkstra's results do not depend on it).
enum class Row_order
{
  sorted,
  as_enumerated
};

/// The snapshot of a graph, with the descriptors of its vertices by number.
/// With `Parallel`, its arcs are placed, its repeats dropped and its rows
/// sorted (if asked) on several threads (the same rows; unsorted, their
/// order may depend on the threads where the traits enumerate the edges in
/// parts), and its vertices cut into the blocks of the parallel traversal
/// beside the edge pass, which needs only the points. Where the graph's
/// numbering does not follow the blocks, the vertices are then numbered block
/// after block, so that each block's data lie together (each thread then
/// works in its own part of every array); `graph_number` keeps the graph's
/// numbers, which errors name and visitors see in order.
template <class Graph, class NamedParameters, bool Parallel = false>
struct Graph_snapshot
{
  typedef Graph_parameters<Graph, NamedParameters> Parameters;
  typedef typename Parameters::Traits Traits;
  typedef typename Parameters::vertex_descriptor vertex_descriptor;
  typedef typename Parameters::Geom_traits Geom_traits;
  static constexpr int dimension = Parameters::dimension;

  Edge_graph<dimension> graph;
  Large_vector<vertex_descriptor> vertices;
  Vertex_blocks blocks; // with Parallel only
  // The number in the graph's enumeration, by number, where the snapshot
  // renumbered the vertices block after block; empty where it did not.
  Large_vector<std::uint32_t> graph_number;

  Graph_snapshot(const Graph& g, const NamedParameters& np, const char* function_name,
                 Row_order order = Row_order::sorted)
  {
    const auto vpm = Parameters::vertex_point_map(g, np);
    const Geom_traits gt = CGAL::parameters::choose_parameter<Geom_traits>(
      CGAL::parameters::get_parameter(np, CGAL::internal_np::geom_traits));
    typedef Vertex_numbering<vertex_descriptor, typename Parameters::Vertex_index_map> Numbering;
    const auto cut_blocks = [this] {
      if constexpr(Parallel)
        blocks = Vertex_blocks(graph.position);
      else
        (void)this; // clang's -Wunused-lambda-capture in a sequential instantiation
    };
    const auto renumber = [this]() -> const Large_vector<std::uint32_t>& {
      if constexpr(Parallel)
        if(!blocks.numbering_follows_blocks())
          graph_number = blocks.renumber_block_after_block();
      return graph_number;
    };
    if constexpr(Parameters::has_index_map) {
      Numbering numbering(CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_index));
      build_edge_graph<dimension, Traits, Parallel>(g, vpm, gt, numbering, function_name, vertices, graph,
                                                    cut_blocks, renumber);
    } else {
      Numbering numbering;
      build_edge_graph<dimension, Traits, Parallel>(g, vpm, gt, numbering, function_name, vertices, graph,
                                                    cut_blocks, renumber);
    }
    if(order == Row_order::sorted)
      sort_rows<Parallel>(graph);
  }

  std::size_t number_of_vertices() const { return vertices.size(); }

  /// Renumbers the vertices along a Hilbert curve of their points, equal
  /// points by their number in the graph (Hilbert_numbering.h), and sorts the
  /// rows: the numbering of the tensor traversal. A function of the points and
  /// the graph's enumeration only, so the same whatever the threads.
  void renumber_along_hilbert_curve()
  {
    const std::size_t n = number_of_vertices();
    struct Graph_numbers
    {
      const Graph_snapshot* s;
      std::size_t operator[](std::size_t i) const { return s->number_in_graph(i); }
    } tie{this};
    const std::vector<std::uint32_t> order = hilbert_order<dimension>(graph.position, tie);
    std::vector<std::uint32_t> new_number(n);
    for(std::size_t k = 0; k < n; ++k)
      new_number[order[k]] = std::uint32_t(k);

    Edge_graph<dimension> renumbered;
    renumbered.row_begin.resize(n + 1);
    renumbered.row_begin[0] = 0;
    for(std::size_t k = 0; k < n; ++k)
      renumbered.row_begin[k + 1] =
        renumbered.row_begin[k] + (graph.row_begin[order[k] + 1] - graph.row_begin[order[k]]);
    renumbered.arc_target.resize(graph.number_of_arcs()); // filled below
    renumbered.position.resize(n);
    Large_vector<vertex_descriptor> renumbered_vertices;
    renumbered_vertices.reserve(n);
    Large_vector<std::uint32_t> renumbered_graph_number(n);
    for(std::size_t k = 0; k < n; ++k) {
      const std::size_t u = order[k];
      std::size_t a = renumbered.row_begin[k];
      for(std::size_t b = graph.row_begin[u]; b < graph.row_begin[u + 1]; ++b)
        renumbered.arc_target[a++] = new_number[graph.arc_target[b]];
      std::sort(renumbered.arc_target.begin() + std::ptrdiff_t(renumbered.row_begin[k]),
                renumbered.arc_target.begin() + std::ptrdiff_t(a));
      renumbered.position[k] = graph.position[u];
      renumbered_vertices.push_back(vertices[u]);
      renumbered_graph_number[k] = std::uint32_t(number_in_graph(u));
    }
    graph = std::move(renumbered);
    vertices = std::move(renumbered_vertices);
    graph_number = std::move(renumbered_graph_number);
    if constexpr(Parallel)
      blocks = Vertex_blocks(graph.position);
  }

  /// The number of vertex i in the graph's enumeration, as errors name it.
  std::size_t number_in_graph(std::size_t i) const { return graph_number.empty() ? i : graph_number[i]; }

  /// Of `found` and the vertices for which `bad(i)` holds, the first in the
  /// graph's enumeration: an error names the vertex a sequential call names.
  template <class Bad>
  std::size_t first_in_graph(std::size_t found, const Bad& bad) const
  {
    for(std::size_t i = 0; i < graph_number.size(); ++i)
      if(graph_number[i] < graph_number[found] && bad(i))
        found = i;
    return found;
  }

  /// The vertices, by number, in the order of the graph's enumeration, where
  /// the snapshot renumbered them; empty where it did not.
  Large_vector<std::uint32_t> graph_order() const
  {
    Large_vector<std::uint32_t> order(graph_number.size());
    for(std::size_t i = 0; i < order.size(); ++i)
      order[graph_number[i]] = std::uint32_t(i);
    return order;
  }

  /// Calls `f(i)` for every vertex, in the order of the graph's enumeration.
  template <class F>
  void for_each_in_graph_order(const F& f) const
  {
    const Large_vector<std::uint32_t> order = graph_order();
    for(std::size_t j = 0; j < number_of_vertices(); ++j)
      f(order.empty() ? j : std::size_t(order[j]));
  }
};

} // namespace internal
} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_INTERNAL_GRAPH_SNAPSHOT_H
