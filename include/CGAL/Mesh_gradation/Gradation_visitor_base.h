// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_GRADATION_GRADATION_VISITOR_BASE_H
#define CGAL_MESH_GRADATION_GRADATION_VISITOR_BASE_H

#include <CGAL/Mesh_gradation/Gradation_report.h>

#include <cstddef>

namespace CGAL {
namespace Mesh_gradation {

/// \ingroup PkgMeshGradationReports
/// A visitor whose hooks do nothing: derive from it and define only the hooks
/// you need (they are found statically, no virtual functions). Pass it with
/// `CGAL::parameters::visitor(v)`, or `visitor(std::ref(v))` to keep its state.
/// The order of the calls is described with the concept.
///
/// \cgalModels `GradationVisitor`
struct Gradation_visitor_base
{
  /// After the parameters are checked and the graph is read; `grade_size_field()`:
  /// after the sizes are checked, `grade_metric_field()`: before the metrics are
  /// checked. An `Invalid_input_error` may still follow (a bad metric or per-vertex
  /// ratio), and then no other hook is called.
  void on_started(std::size_t /*number_of_vertices*/, std::size_t /*number_of_edges*/) {}
  /// `grade_metric_field()`: after every `number_of_edges` edge visits and at the end
  /// of the traversal (not at all on a graph without edges), or, in parallel, after
  /// each phase; `grade_size_field()`: once, after the result is written.
  void on_progress(std::size_t /*edge_visits*/, std::size_t /*queued_edges*/) {}
  /// Once per modified vertex, when the result is written to the caller's map.
  template <class VertexDescriptor, class Value>
  void on_vertex_modified(const VertexDescriptor& /*v*/, const Value& /*before*/, const Value& /*after*/) {}
  /// After the result is written.
  void on_finished(const Gradation_report& /*report*/) {}
};

} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_GRADATION_VISITOR_BASE_H
