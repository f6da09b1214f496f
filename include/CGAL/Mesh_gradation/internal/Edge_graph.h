// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The compact snapshot of a graph on which every gradation algorithm runs:
// vertices numbered 0..n-1 in the graph's vertex enumeration, each one's
// neighbours (compressed sparse rows, both directions of each edge) and the
// vertices' coordinates. The rows may come in the order the edges were
// enumerated (the Dijkstra does not need them sorted) or sorted by number
// (sort_rows()): sorted rows give the canonical edge order for free, the arcs
// (u, v) with u < v, in row order, list the edges sorted by (smaller, larger)
// vertex number, which the traversal needs (Edge_table.h).
//
// Edge lengths are computed from the coordinates when they are needed, not
// stored: the algorithms are bound by memory traffic, and 8 more bytes per
// arc, written once and read again, cost more than the square roots.

#ifndef CGAL_MESH_GRADATION_INTERNAL_EDGE_GRAPH_H
#define CGAL_MESH_GRADATION_INTERNAL_EDGE_GRAPH_H

#include <CGAL/Mesh_gradation/internal/Large_vector.h>
#include <CGAL/Mesh_gradation/internal/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Mesh_gradation {
namespace internal {

template <int Dimension>
struct Edge_graph
{
  typedef std::uint32_t Vertex_id;
  static constexpr int dimension = Dimension;

  /// arcs of vertex u: [row_begin[u], row_begin[u+1])
  Large_vector<std::size_t> row_begin{0};
  Large_vector<Vertex_id> arc_target;
  Large_vector<std::array<double, Dimension> > position;

  std::size_t number_of_vertices() const { return row_begin.size() - 1; }
  std::size_t number_of_arcs() const { return arc_target.size(); }
  std::size_t number_of_edges() const { return arc_target.size() / 2; }

  /// The Euclidean length of the edge (u, v), in double from the coordinates:
  /// the same bits for (v, u), and for double points the same as the square
  /// root of CGAL's squared distance (the same three squares, summed in order).
  double length(std::size_t u, std::size_t v) const
  {
    double squared = 0;
    for(std::size_t i = 0; i < std::size_t(Dimension); ++i) {
      const double d = position[u][i] - position[v][i];
      squared += d * d;
    }
    return std::sqrt(squared);
  }
};

/// The scope of a serial traversal: every arc (u, v); and nobody to tell
/// when a vertex changes.
struct Every_arc
{
  bool operator()(std::uint32_t, std::uint32_t) const { return true; }
};
struct Ignore_vertex
{
  void operator()(std::uint32_t) const {}
};

/// Sorts each row of `g` by neighbour number, on several threads with `Parallel`.
template <bool Parallel, int Dimension>
void sort_rows(Edge_graph<Dimension>& g)
{
  for_each_range<Parallel>(g.number_of_vertices(), [&](std::size_t begin, std::size_t end) {
    for(std::size_t u = begin; u < end; ++u)
      std::sort(g.arc_target.begin() + std::ptrdiff_t(g.row_begin[u]),
                g.arc_target.begin() + std::ptrdiff_t(g.row_begin[u + 1]));
  });
}

/// Adds to `flags` (empty or one per vertex) the neighbours of every flagged vertex.
template <int Dimension>
void add_neighbours(const Edge_graph<Dimension>& g, std::vector<unsigned char>& flags)
{
  if(flags.empty())
    return;
  const std::vector<unsigned char> original = flags;
  for(std::size_t u = 0; u < original.size(); ++u)
    if(original[u])
      for(std::size_t a = g.row_begin[u]; a < g.row_begin[u + 1]; ++a)
        flags[g.arc_target[a]] = 1;
}

} // namespace internal
} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_INTERNAL_EDGE_GRAPH_H
