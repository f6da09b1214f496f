// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_GRADATION_GRADATION_REPORT_H
#define CGAL_MESH_GRADATION_GRADATION_REPORT_H

#include <cstddef>

namespace CGAL {
namespace Mesh_gradation {

/// \ingroup PkgMeshGradationReports
/// What a gradation run did. Returned by `grade_size_field()` and `grade_metric_field()`.
struct Gradation_report
{
  /// `true` when the run reached the law's fixed point: no edge needs a change
  /// (up to the change tolerance; an edge next to a frozen vertex may stay beyond
  /// the bound). `false` when the cap on edge visits stopped the run, or when
  /// edges stalled (`stalled_edges > 0`).
  bool converged = true;
  /// `true` when the cap on edge visits (`maximum_edge_visits`) stopped the run
  /// before it converged; the partial result is written all the same.
  bool visit_cap_reached = false;
  /// Tensor laws: the number of edges set aside, on which the law asked for a
  /// change that left both tensors as they were, bit for bit (rounding, with
  /// extreme anisotropy, can keep the never-coarser intersection from making
  /// it), or that `cycling_edges` counts. Such an edge is not visited again
  /// unless an end changes; it may stay beyond the bound. Always 0 for
  /// `grade_size_field()`.
  std::size_t stalled_edges = 0;
  /// Of the stalled edges, those set aside because the change they asked for
  /// would have returned a vertex to a tensor it held before (the changes of
  /// several edges undoing each other, as the literal law can: user manual,
  /// section \ref MGTraversal); such a change is not made. Always 0 for
  /// `grade_size_field()`.
  std::size_t cycling_edges = 0;
  /// Number of edge examinations. For `grade_size_field()` each edge is examined
  /// once from each end (two per edge); for tensors, once per queue visit, and
  /// for a diagonal field graded axis by axis once per axis (user manual,
  /// section \ref MGDiagonal). Parallel runs may examine an edge more often.
  std::size_t edge_visits = 0;
  /// Number of vertices whose value was changed.
  std::size_t modified_vertices = 0;
  /// Number of vertices of the graph.
  std::size_t number_of_vertices = 0;
  /// Number of distinct non-loop edges of the graph.
  std::size_t number_of_edges = 0;
  /// Distributed runs (`<CGAL/Mesh_gradation/distributed.h>`): the number of
  /// rounds, each a grading of every part followed by one exchange of the
  /// shared vertices' values; 0 for a call without a communicator.
  std::size_t exchange_rounds = 0;
  /// Distributed runs: the bytes of values sent by all processes in all
  /// rounds (the setup's messages not included); 0 without a communicator.
  std::size_t exchanged_bytes = 0;
};

} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_GRADATION_REPORT_H
