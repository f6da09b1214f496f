// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The edges of an Edge_graph numbered 0..m-1 in canonical order, sorted by
// (smaller, larger) end, as the traversal needs them: both ends of an edge,
// and the edges of a vertex. Edge e is the e-th arc (u, v) with u < v in row
// order. Each row holds its lower arcs (v < u) first, so the upper arcs of a
// vertex are a run of consecutive edges, and only the lower arcs need their
// edge stored: 12 bytes per edge and 4 per vertex, where an edge per arc took
// 16 per edge (27 MiB less on a million-vertex cube).
//
// Measured and rejected: reading the larger end from the graph (the arc at
// e + the lower arcs up to the first end's row) instead of storing it saves 4
// more bytes per edge, but the traversal then waits for two dependent loads
// per visit: 7-14% slower on a million-vertex cube with rotated ellipsoids.

#ifndef CGAL_MESH_GRADATION_INTERNAL_EDGE_TABLE_H
#define CGAL_MESH_GRADATION_INTERNAL_EDGE_TABLE_H

#include <CGAL/Mesh_gradation/internal/Edge_graph.h>

#include <CGAL/assertions.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Mesh_gradation {
namespace internal {

/// Requires fewer than 2^32 edges. The graph's rows must outlive the table.
class Edge_table
{
public:
  typedef std::uint32_t Id;

  Edge_table() = default;

  template <int Dimension>
  explicit Edge_table(const Edge_graph<Dimension>& g) : row_(g.row_begin.data())
  {
    const Id* target = g.arc_target.data();
    const std::size_t n = g.number_of_vertices();
    lower_before_.assign(n + 1, 0);
    for(std::size_t u = 0; u < n; ++u) {
      const Id* row = target + row_[u];
      const std::size_t lower = std::size_t(std::lower_bound(row, target + row_[u + 1], Id(u)) - row);
      lower_before_[u + 1] = lower_before_[u] + Id(lower);
    }
    CGAL_assertion(lower_before_[n] == g.number_of_edges());
    first_.reserve(g.number_of_edges());
    second_.reserve(g.number_of_edges());
    lower_edge_.resize(g.number_of_edges());
    // As u increases, the arc v -> u of an edge (u, v), u < v, is the next
    // unfilled lower arc of row v: rows are sorted.
    std::vector<Id> cursor(lower_before_.begin(), lower_before_.end() - 1);
    for(std::size_t u = 0; u < n; ++u)
      for(std::size_t a = row_[u] + (lower_before_[u + 1] - lower_before_[u]); a < row_[u + 1]; ++a) {
        lower_edge_[cursor[target[a]]++] = Id(first_.size());
        first_.push_back(Id(u));
        second_.push_back(target[a]);
      }
  }

  std::size_t size() const { return first_.size(); }
  Id first(std::size_t e) const { return first_[e]; }
  Id second(std::size_t e) const { return second_[e]; }

  /// Calls f(e) for each edge of w, in the order of their other end's number.
  template <class F>
  void for_each_edge_of(Id w, const F& f) const
  {
    for(std::size_t c = lower_before_[w]; c < lower_before_[w + 1]; ++c)
      f(lower_edge_[c]);
    for(std::size_t e = row_[w] - lower_before_[w]; e < row_[w + 1] - lower_before_[w + 1]; ++e)
      f(Id(e));
  }

private:
  std::vector<Id> first_, second_; // smaller and larger end of each edge
  std::vector<Id> lower_edge_;     // edge of each lower arc, in row order
  std::vector<Id> lower_before_;   // lower arcs in the rows before each vertex's (n + 1)
  const std::size_t* row_ = nullptr;
};

} // namespace internal
} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_INTERNAL_EDGE_TABLE_H
