// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The edges of an Edge_graph as the traversal needs them: both ends of an
// edge, the edges of a vertex, all edges in canonical order (sorted by
// (smaller, larger) end). An edge is named by the position of its upper arc
// (u, v), u < v, among the graph's arcs: rows are sorted, so canonical order
// is the names' order, the larger end is the arc's target, and a lower arc
// (v, u) finds its edge by a binary search for v in the row of u. The smaller
// end is found by a binary search among a few row offsets, from the row of
// every 64th arc: the only thing stored, 1/16 byte per edge. Names run over
// the arcs: per-name flags take twice the room of per-edge ones.
//
// Measured against a table of both ends and of each lower arc's edge (12
// bytes per edge and 4 per vertex), rotated ellipsoids: 75 MiB less and the
// same time on a million-vertex cube; 5-8% slower on a million-point Delaunay
// triangulation, whose neighbours' rows are random accesses (benchmark/README.md).

#ifndef CGAL_MESH_GRADATION_INTERNAL_EDGE_TABLE_H
#define CGAL_MESH_GRADATION_INTERNAL_EDGE_TABLE_H

#include <CGAL/Mesh_gradation/internal/Edge_graph.h>

#include <CGAL/assertions.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace CGAL {
namespace Mesh_gradation {
namespace internal {

/// Requires fewer than 2^32 arcs and rows sorted without repeats (sort_rows()
/// on a snapshot). The graph must outlive the table.
class Edge_table
{
public:
  typedef std::uint32_t Id;

  Edge_table() = default;

  template <int Dimension>
  explicit Edge_table(const Edge_graph<Dimension>& g)
    : row_(g.row_begin.data()), target_(g.arc_target.data()), vertices_(g.number_of_vertices()),
      edges_(g.number_of_edges())
  {
    const std::size_t n = vertices_, arcs = g.number_of_arcs();
    CGAL_precondition(arcs <= std::size_t(Id(-1)));
    CGAL_precondition_code(bool increasing = true; for(std::size_t u = 0; u < n; ++u) increasing =
                             increasing && std::adjacent_find(target_ + row_[u], target_ + row_[u + 1],
                                                              std::greater_equal<Id>()) == target_ + row_[u + 1];)
    CGAL_precondition(increasing);
    row_of_block_.resize((arcs + block - 1) / block + 1, Id(n == 0 ? 0 : n - 1));
    for(std::size_t u = 0; u < n; ++u)
      for(std::size_t b = (row_[u] + block - 1) / block; b * block < row_[u + 1]; ++b)
        row_of_block_[b] = Id(u);
  }

  /// The number of edges.
  std::size_t size() const { return edges_; }
  /// Names are below this bound (the number of arcs).
  std::size_t name_bound() const { return 2 * edges_; }

  /// The smaller end of edge e.
  Id first(Id e) const
  {
    // The row of e lies between the rows of the blocks' first arcs around it.
    const std::size_t* from = row_ + row_of_block_[e / block];
    const std::size_t* to = row_ + row_of_block_[e / block + 1] + 1;
    return Id(std::upper_bound(from, to, std::size_t(e)) - row_ - 1);
  }
  /// The larger end of edge e.
  Id second(Id e) const { return target_[e]; }

  /// Calls f(e, u, v) for each edge e = (u, v), u < v, in canonical order.
  template <class F>
  void for_each_edge(const F& f) const
  {
    for(std::size_t u = 0; u < vertices_; ++u)
      for(std::size_t a = row_[u]; a < row_[u + 1]; ++a)
        if(target_[a] > u)
          f(Id(a), Id(u), target_[a]);
  }

  /// Calls f(e, v) for each edge e = (w, v) of w, by increasing v.
  template <class F>
  void for_each_edge_of(Id w, const F& f) const
  {
    for(std::size_t a = row_[w]; a < row_[w + 1]; ++a) {
      const Id v = target_[a];
      if(v < w) // the edge is named by the arc w in the row of v
        f(Id(std::lower_bound(target_ + row_[v], target_ + row_[v + 1], w) - target_), v);
      else
        f(Id(a), v);
    }
  }

  /// The arc (y, x) of the arc a = (x, y) of x's row.
  Id reverse_arc(Id x, std::size_t a) const
  {
    const Id y = target_[a];
    return Id(std::lower_bound(target_ + row_[y], target_ + row_[y + 1], x) - target_);
  }

private:
  static constexpr std::size_t block = 64;

  const std::size_t* row_ = nullptr;
  const Id* target_ = nullptr;
  std::size_t vertices_ = 0, edges_ = 0;
  std::vector<Id> row_of_block_; // the row of arc b * block; the last row at the end
};

} // namespace internal
} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_INTERNAL_EDGE_TABLE_H
