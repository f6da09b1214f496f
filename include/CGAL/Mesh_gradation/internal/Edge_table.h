// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The edges of an Edge_graph as the traversal needs them: an edge is named by
// the position of its upper arc (u, v), u < v, among the graph's arcs (per-name
// flags take twice the room of per-edge ones); rows are sorted, so the larger
// end is the arc's target and an arc's reverse is found by a binary search in
// the other end's row.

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
    : row_(g.row_begin.data()), target_(g.arc_target.data()), edges_(g.number_of_edges())
  {
    CGAL_precondition(g.number_of_arcs() <= std::size_t(Id(-1)));
    CGAL_precondition_code(bool increasing = true; for(std::size_t u = 0; u < g.number_of_vertices(); ++u) increasing =
                             increasing && std::adjacent_find(target_ + row_[u], target_ + row_[u + 1],
                                                              std::greater_equal<Id>()) == target_ + row_[u + 1];)
    CGAL_precondition(increasing);
  }

  /// The number of edges.
  std::size_t size() const { return edges_; }
  /// Names are below this bound (the number of arcs).
  std::size_t name_bound() const { return 2 * edges_; }

  /// The larger end of edge e.
  Id second(Id e) const { return target_[e]; }

  /// The arc (y, x) of the arc a = (x, y) of x's row.
  Id reverse_arc(Id x, std::size_t a) const
  {
    const Id y = target_[a];
    return Id(std::lower_bound(target_ + row_[y], target_ + row_[y + 1], x) - target_);
  }

private:
  const std::size_t* row_ = nullptr;
  const Id* target_ = nullptr;
  std::size_t edges_ = 0;
};

} // namespace internal
} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_INTERNAL_EDGE_TABLE_H
