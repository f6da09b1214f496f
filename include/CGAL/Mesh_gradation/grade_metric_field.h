// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_GRADATION_GRADE_METRIC_FIELD_H
#define CGAL_MESH_GRADATION_GRADE_METRIC_FIELD_H

#include <CGAL/Mesh_gradation/Edge_law_interface.h>
#include <CGAL/Mesh_gradation/Eigen_metric_kernel.h>
#include <CGAL/Mesh_gradation/Gradation_graph_traits.h>
#include <CGAL/Mesh_gradation/Gradation_report.h>
#include <CGAL/Mesh_gradation/Gradation_visitor_base.h>
#include <CGAL/Mesh_gradation/Invalid_input_error.h>
#include <CGAL/Mesh_gradation/Seed_gradation_law.h>
#include <CGAL/Mesh_gradation/internal/Graph_snapshot.h>
#include <CGAL/Mesh_gradation/internal/common_parameters.h>
#include <CGAL/Mesh_gradation/internal/error_messages.h>
#include <CGAL/Mesh_gradation/internal/exact_size_gradation.h>
#include <CGAL/Mesh_gradation/internal/worklist_gradation.h>
#include <CGAL/Mesh_gradation/parameters.h>

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Mesh_gradation {

/*!
\ingroup PkgMeshGradationRef

Grades a metric-tensor field on the vertices of `g` in place, keeping the
smaller sizes and the anisotropy: the seed paper's law (by default) is applied
to every edge, and again to the edges of every vertex that changes, until no
edge needs a change. The processing order is part of the result and is fixed by
the vertex numbering alone (edges sorted by (smaller, larger) vertex number,
then first in, first out): the same input gives the same output, bit for bit,
whatever the order in which the mesh lists its edges and wherever its elements
live in memory. The numbering follows `vertices(g)`: for a triangulation that
order reflects its history of insertions and removals.

\tparam Graph as for `grade_size_field()`.
\tparam MetricMap a `ReadWritePropertyMap` from the vertex descriptor to the
        kernel's `Metric`; with the default kernel `Eigen::Matrix2d` for 2D points,
        `Eigen::Matrix3d` for 3D points (surfaces in R^3 use 3x3 tensors).

\param np optional named parameters, those of `grade_size_field()` and:
  - `metric_kernel(k)`: a model of `MetricKernel`; default `Eigen_metric_kernel<double, d>`.
  - `gradation_law(law)`: a model of `EdgeGradationLaw`; default `Seed_gradation_law<Kernel>`.
  - `isotropy_tolerance(tau)`: relative tolerance of the shape classes, in [1e-12, 1e-5]; default 1e-6.
  - `never_coarser(bool)`: default `true`: a rebuilt follower is intersected with its previous
    tensor, so no directional size ever grows. `false`: the paper's literal law, which may
    coarsen a vertex in some direction and need not terminate (then the visit cap stops it).
  - `maximum_edge_visits(n)`: cap on edge visits; default max(10^6, 1000 x edges). When it is
    reached the run stops and `converged` is `false` (the partial result is still written).
  - `changed_vertices(range)`: local regrading (the seed's footnote 2): the vertices whose
    tensors changed since the field was graded, with the same law and parameters. Only
    their edges start in the queue (in canonical order); what their changes imply then
    propagates as usual. Isotropic and axis-aligned fields, whose fixed point is unique,
    get the result of a full grading up to rounding (1.6e-14 relative, measured); for other
    tensors, whose result depends on the order, the result meets the same invariants but
    may differ from it (by up to 8 % on random ellipsoids).
  - `visitor(v)`: a `Gradation_visitor_base`-like visitor.
  - `validate_input(bool)`: default `true`: every tensor is checked (finite, symmetric
    within 1e-10 relative to its norm, positive definite with finite sizes), and so are the
    per-vertex ratios and the keys of associative maps, as for `grade_size_field()`. `false`
    skips these per-vertex checks (one eigen-solve per vertex), for callers who vouch for
    their data; tensors are still symmetrized, and a bad tensor then gives an unspecified
    field.
  - `vertex_gradation_ratio_map`, `vertex_is_frozen_map`, `vertex_point_map`, `vertex_index_map`,
    `geom_traits`, `gradation_ratio` (default 1.5) as for `grade_size_field()`.

\throws Invalid_input_error for a tensor that is not finite, symmetric (relative
        tolerance 1e-10) and positive definite, a vertex missing from an associative map,
        an `isotropy_tolerance` outside [1e-12, 1e-5],
        and for the cases of `grade_size_field()`; the caller's map is then untouched.
*/
template <class Graph, class MetricMap, class NamedParameters = parameters::Default_named_parameters>
Gradation_report grade_metric_field(const Graph& g, MetricMap metrics,
                                    const NamedParameters& np = parameters::default_values())
{
  constexpr const char* function_name = "CGAL::Mesh_gradation::grade_metric_field";
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef internal::Graph_snapshot<Graph, NamedParameters> Snapshot;
  constexpr int D = Snapshot::dimension;

  typedef typename CGAL::internal_np::Lookup_named_param_def<
    internal_np::metric_kernel_t, NamedParameters, Eigen_metric_kernel<double, D> >::type Kernel;
  typedef typename CGAL::internal_np::Lookup_named_param_def<
    internal_np::gradation_law_t, NamedParameters, Seed_gradation_law<Kernel> >::type Law;
  typedef typename Law::Metric Metric;
  static_assert(Kernel::dimension == D,
                "grade_metric_field: the metric kernel's dimension must be that of the points");
  static_assert(std::is_convertible<typename boost::property_traits<MetricMap>::value_type, Metric>::value,
                "grade_metric_field: the metric map's values must convert to the kernel's Metric");

  // Parameters first: a bad one is reported even on an empty graph.
  const double gamma0 = internal::checked_gradation_ratio(np, function_name);
  Gradation_settings settings;
  settings.isotropy_tolerance = choose_parameter(get_parameter(np, internal_np::isotropy_tolerance), 1e-6);
  if(!(settings.isotropy_tolerance >= 1e-12 && settings.isotropy_tolerance <= 1e-5))
    throw Invalid_input_error(std::string(function_name) + ": isotropy_tolerance is " +
                                internal::describe_value(settings.isotropy_tolerance) +
                                "; it must lie in [1e-12, 1e-5]",
                              "isotropy_tolerance");
  settings.never_coarser = choose_parameter(get_parameter(np, internal_np::never_coarser), true);
  const Kernel kernel = choose_parameter<Kernel>(get_parameter(np, internal_np::metric_kernel));
  const Law law = [&]() {
    if constexpr(parameters::is_default_parameter<NamedParameters, internal_np::gradation_law_t>::value)
      return Law(kernel);
    else
      return Law(get_parameter(np, internal_np::gradation_law));
  }();
  Gradation_visitor_base default_visitor;
  auto&& visitor_parameter = parameters::get_parameter_reference(np, CGAL::internal_np::visitor);
  auto& visitor = internal::visitor_or(visitor_parameter, default_visitor);

  const bool validate = internal::validation_enabled(np);
  if(validate)
    internal::check_point_map_keys(g, np, function_name);
  const Snapshot snapshot(g, np, function_name);
  const std::size_t n = snapshot.number_of_vertices();
  const std::size_t m = snapshot.graph.number_of_edges();
  visitor.on_started(n, m);

  // Read and check every tensor before anything is written.
  if(validate)
    internal::check_keys_present(snapshot, metrics, "metrics", function_name);
  std::vector<Metric> values;
  values.reserve(n);
  for(std::size_t i = 0; i < n; ++i) {
    const Metric M = get(metrics, snapshot.vertices[i]);
    if(!validate) {
      values.push_back(M == M.transpose() ? M : Kernel::symmetrized(M));
      continue;
    }
    const std::string problem = kernel.check(M);
    if(!problem.empty())
      throw Invalid_input_error(std::string(function_name) + ": the metric of " +
                                  internal::describe_vertex(i, snapshot.graph.position[i]) + " " + problem,
                                "metrics", i,
                                {snapshot.graph.position[i].begin(), snapshot.graph.position[i].end()});
    values.push_back(M == M.transpose() ? M : Kernel::symmetrized(M));
  }
  const std::vector<unsigned char> frozen = internal::frozen_flags(snapshot, np, function_name);
  const std::vector<unsigned char> changed = internal::changed_flags(snapshot, np, function_name);
  static_assert(parameters::is_default_parameter<NamedParameters, internal_np::frozen_vertex_gradation_ratio_t>::value,
                "grade_metric_field: frozen_vertex_gradation_ratio is implemented for size fields only");
  std::vector<double> log_ratio;
  if constexpr(!parameters::is_default_parameter<NamedParameters,
                                                 internal_np::vertex_gradation_ratio_t>::value)
    log_ratio = internal::checked_vertex_log_ratios(
      snapshot, get_parameter(np, internal_np::vertex_gradation_ratio), function_name, validate);

  const std::size_t default_cap = (std::max)(std::size_t(1000000), 1000 * m);
  const std::size_t cap = choose_parameter(get_parameter(np, internal_np::maximum_edge_visits), default_cap);

  const std::vector<Metric> input = values;
  const internal::Edge_table edges = internal::make_edge_table(snapshot.graph);
  const auto progress = [&](std::size_t visits, std::size_t queued) { visitor.on_progress(visits, queued); };
  internal::Worklist_result run;
  if(log_ratio.empty())
    run = internal::run_worklist(snapshot.graph, edges, law, settings,
                                 internal::Uniform_growth_rate{std::log(gamma0)}, frozen, changed, values, cap, progress);
  else
    run = internal::run_worklist(snapshot.graph, edges, law, settings,
                                 internal::Vertex_growth_rate{&log_ratio}, frozen, changed, values, cap, progress);

  Gradation_report report;
  report.converged = run.converged;
  report.stalled_edges = run.stalled_edges;
  report.edge_visits = run.edge_visits;
  report.number_of_vertices = n;
  report.number_of_edges = m;
  // Never write garbage: a non-finite result (the tensor algebra can fail on
  // input whose sizes span some 140 orders of magnitude on one edge, e.g.
  // 1e70 next to 1e-70; found by fuzzing) is an error, with the map untouched.
  for(std::size_t i = 0; i < n; ++i)
    if(!values[i].allFinite())
      throw Invalid_input_error(std::string(function_name) + ": the graded metric of " +
                                  internal::describe_vertex(i, snapshot.graph.position[i]) +
                                  " is not finite: the tensor algebra failed on the sizes around it (too many orders"
                                  " of magnitude apart); nothing was written",
                                "metrics", i, {snapshot.graph.position[i].begin(), snapshot.graph.position[i].end()});
  // Commit: only now is the caller's map written, and only where a tensor changed.
  for(std::size_t i = 0; i < n; ++i)
    if(values[i] != input[i]) {
      put(metrics, snapshot.vertices[i], values[i]);
      visitor.on_vertex_modified(snapshot.vertices[i], input[i], values[i]);
      ++report.modified_vertices;
    }
  visitor.on_finished(report);
  return report;
}

} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_GRADE_METRIC_FIELD_H
