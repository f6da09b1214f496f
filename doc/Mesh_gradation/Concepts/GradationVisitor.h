/*!
\ingroup PkgMeshGradationConcepts
\cgalConcept

The concept `GradationVisitor` describes the hooks through which
`CGAL::Mesh_gradation::grade_size_field()` and
`CGAL::Mesh_gradation::grade_metric_field()` report on a run, passed with the
named parameter `visitor`. The hooks are called statically (no virtual
functions): derive from `CGAL::Mesh_gradation::Gradation_visitor_base`, whose
hooks do nothing, and define only those you need. A hook defined in the
derived class hides the base's hook of the same name, so its parameters must
accept the actual arguments (for `on_vertex_modified()`: the graph's vertex
descriptor and `double` sizes or the kernel's `Metric`), or be templates.

<b>Passing a visitor.</b> With `visitor(v)` the named-parameter chain holds a
copy of `v`, and the hooks are called on that copy: `v` itself is not
modified. With `visitor(std::ref(v))` the hooks are called on `v`, which keeps
its state after the call.

<b>Order of the calls.</b> `on_started()` once, after `gradation_ratio` (and
`isotropy_tolerance`) have been checked and the graph read; for
`grade_size_field()` after the sizes have been checked, for
`grade_metric_field()` before the metrics are checked. If an
`Invalid_input_error` is thrown after `on_started()` (a bad metric, a bad
per-vertex ratio), no other hook is called. Then:
- `grade_metric_field()`: `on_progress()` during the traversal; once the
  traversal has ended, `on_vertex_modified()` for each changed vertex in the
  order of the vertex numbers while the result is written; `on_finished()`.
- `grade_size_field()`: `on_vertex_modified()` for each changed vertex in the
  order of the vertex numbers while the result is written; then
  `on_progress()` once, with the number of edge examinations and 0;
  `on_finished()`.

All hooks are called from the calling thread, also by a parallel run.

\cgalHasModel `CGAL::Mesh_gradation::Gradation_visitor_base`
*/
class GradationVisitor
{
public:
  /// \name Hooks
  /// @{

  /// Called once before the gradation, with the number of vertices and of
  /// distinct, non-loop edges of the graph.
  void on_started(std::size_t number_of_vertices, std::size_t number_of_edges);

  /// `grade_metric_field()`: called during the traversal after every
  /// `number_of_edges` edge visits (one "sweep"), and once when the traversal
  /// ends (whether it converged or reached the visit cap), with the number of
  /// edge visits so far and the number of edges waiting in the queue; not
  /// called on a graph without edges. With a parallel concurrency tag it is
  /// called instead after each phase of the parallel traversal, with 0 queued
  /// edges (user manual, section \ref MGParallel). `grade_size_field()`: called
  /// once, after the result is written, with the number of edge examinations and 0.
  void on_progress(std::size_t edge_visits, std::size_t queued_edges);

  /// Called once for each vertex whose value changed, right after the new value
  /// `after` has been written to the caller's map; `before` is the input value.
  /// For `grade_size_field()` both are `double`; for `grade_metric_field()` they
  /// are the kernel's `Metric` (`before` symmetrized if the input was not exactly
  /// symmetric). The vertices come in the order of the graph's enumeration, with
  /// either concurrency tag.
  template <class VertexDescriptor, class Value>
  void on_vertex_modified(const VertexDescriptor& v, const Value& before, const Value& after);

  /// Called once at the end, after the result is written, with the report the
  /// function returns.
  void on_finished(const CGAL::Mesh_gradation::Gradation_report& report);

  /// @}
};
