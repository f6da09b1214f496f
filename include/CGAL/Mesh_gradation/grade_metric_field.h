// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_GRADATION_GRADE_METRIC_FIELD_H
#define CGAL_MESH_GRADATION_GRADE_METRIC_FIELD_H

#include <CGAL/license/Mesh_gradation.h>

#include <CGAL/Mesh_gradation/Edge_law_interface.h>
#include <CGAL/Mesh_gradation/Eigen_metric_kernel.h>
#include <CGAL/Mesh_gradation/Gradation_graph_traits.h>
#include <CGAL/Mesh_gradation/Gradation_report.h>
#include <CGAL/Mesh_gradation/Gradation_visitor_base.h>
#include <CGAL/Mesh_gradation/Invalid_input_error.h>
#include <CGAL/Mesh_gradation/Seed_gradation_law.h>
#include <CGAL/Mesh_gradation/internal/Edge_table.h>
#include <CGAL/Mesh_gradation/internal/Graph_snapshot.h>
#include <CGAL/Mesh_gradation/internal/common_parameters.h>
#include <CGAL/Mesh_gradation/internal/error_messages.h>
#include <CGAL/Mesh_gradation/internal/exact_size_gradation.h>
#include <CGAL/Mesh_gradation/internal/huge_pages.h>
#include <CGAL/Mesh_gradation/internal/parallel_for.h>
#include <CGAL/Mesh_gradation/internal/parallel_gradation.h>
#include <CGAL/Mesh_gradation/internal/per_axis_gradation.h>
#include <CGAL/Mesh_gradation/internal/sweep_traversal.h>
#include <CGAL/Mesh_gradation/parameters.h>

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Mesh_gradation {

/*!
\ingroup PkgMeshGradationFunctions

\brief grades a metric-tensor field on the vertices of `g` in place, keeping the smaller
sizes and the anisotropy.

The per-edge law (by default the seed paper's, `Seed_gradation_law`, section \ref MGSeedLaw)
is applied to every edge, and again to the edges of every vertex that changes, until no
edge needs a change or the visit cap is reached. The processing order is part of the
result and is fixed by the points alone (vertices numbered along a Hilbert curve of their
points, passes along four diagonal directions, forwards and backwards; section
\ref MGTraversal): the same input gives the same output, bit for bit, whatever the order
in which the mesh lists its vertices and edges and wherever its elements live in memory
(vertices at equal points are ordered by their position in
`Gradation_graph_traits<Graph>::vertices(g)`). Along every pair of directions the seed law compares
on an edge, a converged result satisfies \f$ |h_p - h_q| \le L \ln\gamma_0 \f$ (up to the
change tolerance \f$ 10^{-12} \f$, relative), except where the reduction would fall on a
frozen vertex; in the default mode no directional size ever grows.

A diagonal field (every tensor diagonal in the coordinate axes, as in the seed paper's
example 1) graded by a law that acts on diagonal tensors axis by axis (`Seed_gradation_law`,
`Physical_space_gradation_law`) has a unique fixed point, and is graded exactly instead, axis
by axis, by the algorithm of `grade_size_field()` (section \ref MGDiagonal): the result is
\f$ d \f$ independent scalar gradations, in \f$ d \f$ edge visits per edge.

\tparam ConcurrencyTag `CGAL::Sequential_tag` (the default), `CGAL::Parallel_tag` or
        `CGAL::Parallel_if_available_tag`, given as the first explicit template argument:
        `grade_metric_field<CGAL::Parallel_tag>(g, metrics, np)`. A parallel run needs \tbb
        (`CGAL_LINKED_WITH_TBB`; `CGAL::Parallel_tag` without it does not compile,
        `CGAL::Parallel_if_available_tag` then runs sequentially). It processes the edges in
        another order, which depends only on the points: its result is
        deterministic (independent of the number of threads and of the scheduling) and meets
        the same invariants, but for general tensors it may differ from the sequential result
        (user manual, section \ref MGParallel). It also reads the points and reads and checks
        the tensors on several threads: `get()` of the point and metric maps, and the kernel's
        and the law's member functions, may be called from several threads at once (for
        different vertices). Without a visitor, `put()` too is called from several threads at
        once, for different vertices; with one, `put()` and the visitor's hooks are only called
        from the calling thread.
\tparam Graph as for `grade_size_field()`.
\tparam MetricMap a model of `ReadWritePropertyMap` from the vertex descriptor to the
        kernel's `Metric` (or a type that converts to it); with the default kernel
        `Eigen::Matrix2d` for 2D points, `Eigen::Matrix3d` for 3D points (surfaces in
        \f$ R^3 \f$ use 3x3 tensors).
\tparam NamedParameters a sequence of named parameters (section \ref MGParameters).

\param g the graph; only finite vertices and edges of triangulations take part.
\param metrics the metric field, graded in place. Written only where a tensor changed,
       and left untouched if an exception is thrown.
\param np an optional sequence of named parameters among the ones listed below.

\cgalNamedParamsBegin
  \cgalParamNBegin{gradation_ratio}
    \cgalParamDescription{the ratio \f$ \gamma_0 \f$ of the law}
    \cgalParamType{`double`, finite and \f$ > 1 \f$}
    \cgalParamDefault{`1.5`}
    \cgalParamExtra{Checked even when `vertex_gradation_ratio_map` replaces it, and on an empty graph.}
  \cgalParamNEnd

  \cgalParamNBegin{vertex_gradation_ratio_map}
    \cgalParamDescription{a ratio per vertex that replaces \f$ \gamma_0 \f$; an edge uses the
      smaller ratio of its two ends (`Edge_view::log_ratio`)}
    \cgalParamType{a model of `ReadablePropertyMap` with the vertex descriptor as key type and
      a number type as value type (each value finite and \f$ > 1 \f$)}
    \cgalParamDefault{\f$ \gamma_0 \f$ on every edge}
  \cgalParamNEnd

  \cgalParamNBegin{vertex_is_frozen_map}
    \cgalParamDescription{the vertices whose tensor must not change. A frozen vertex keeps its
      tensor and still acts as a source for its neighbours; the law never changes it}
    \cgalParamType{a model of `ReadablePropertyMap` with the vertex descriptor as key type and
      `bool` as value type}
    \cgalParamDefault{no vertex is frozen}
  \cgalParamNEnd

  \cgalParamNBegin{metric_kernel}
    \cgalParamDescription{the tensor algebra; default constructed if not given}
    \cgalParamType{a model of `MetricKernel` whose `dimension` is that of the points}
    \cgalParamDefault{`CGAL::Mesh_gradation::Eigen_metric_kernel<double, d>`, with `d` the
      dimension of the points}
  \cgalParamNEnd

  \cgalParamNBegin{gradation_law}
    \cgalParamDescription{the per-edge law; copied}
    \cgalParamType{a model of `EdgeGradationLaw`}
    \cgalParamDefault{`CGAL::Mesh_gradation::Seed_gradation_law<Kernel>`, constructed from the
      kernel}
    \cgalParamExtra{The package also offers `Isotropic_gradation_law`,
      `Physical_space_gradation_law`, `Metric_space_gradation_law`,
      `Mixed_space_gradation_law` and `Metric_intersection_gradation_law`; section
      \ref MGOtherLaws says when to pick which.}
  \cgalParamNEnd

  \cgalParamNBegin{isotropy_tolerance}
    \cgalParamDescription{the relative tolerance \f$ \tau \f$ under which sizes count as equal
      in the shape classes (section \ref MGShapes), passed to the law in
      `Gradation_settings::isotropy_tolerance`}
    \cgalParamType{`double` in \f$ [10^{-12}, 10^{-5}] \f$}
    \cgalParamDefault{`1e-6`}
  \cgalParamNEnd

  \cgalParamNBegin{never_coarser}
    \cgalParamDescription{`true`: every rebuilt follower is intersected with its previous
      tensor, so that no directional size ever grows. `false`: the paper's literal law, which
      may coarsen a vertex in some direction and need not terminate (section \ref MGDeviations).
      Passed to the law in `Gradation_settings::never_coarser`}
    \cgalParamType{`bool`}
    \cgalParamDefault{`true`}
    \cgalParamExtra{With `false`, always check `Gradation_report::converged`: the visit cap may
      stop the run.}
  \cgalParamNEnd

  \cgalParamNBegin{maximum_edge_visits}
    \cgalParamDescription{the cap on edge visits. When it is reached the run stops, the partial
      result is written and the report has `converged == false`}
    \cgalParamType{`std::size_t`}
    \cgalParamDefault{\f$ \max(10^6, 1000\,|E|) \f$, with \f$ |E| \f$ the number of edges;
      \f$ \max(10^6, 10\,|E|) \f$ with `never_coarser(false)`, whose literal law on random fields
      does not settle (the default mode needs 2 to 5 visits per edge)}
    \cgalParamExtra{A parallel run may pass the cap by the visits of the scopes that run at the
      same time as the one that reaches it. A diagonal field is graded axis by axis
      (section \ref MGDiagonal) only if the cap is at least \f$ d \, |E| \f$.}
  \cgalParamNEnd

  \cgalParamNBegin{changed_vertices}
    \cgalParamDescription{local regrading (the seed paper's footnote 2): the vertices whose
      tensors changed since the field was graded with the same law and parameters. Only their
      edges start dirty (then swept as in a full grading); what their changes imply then propagates
      as usual (section \ref MGLocal)}
    \cgalParamType{a range of vertex descriptors (any order, repeats allowed)}
    \cgalParamDefault{every vertex (a full grading)}
    \cgalParamExtra{Isotropic and axis-aligned fields, whose fixed point is unique, get the
      result of a full grading up to rounding (1.6e-14 relative, measured); other tensors,
      whose result depends on the order, get a result that meets the same invariants but may
      differ from it (by up to 8 % on random ellipsoids). A descriptor that is not a vertex of
      `g` is an error.}
  \cgalParamNEnd

  \cgalParamNBegin{vertex_point_map}
    \cgalParamDescription{the point of each vertex; its dimension selects 2D or 3D tensors.
      Weights of weighted points are ignored}
    \cgalParamType{a model of `ReadablePropertyMap` with the vertex descriptor as key type and
      the `Point_2`, `Point_3`, `Weighted_point_2` or `Weighted_point_3` of a \cgal kernel as
      value type}
    \cgalParamDefault{`Gradation_graph_traits<Graph>::vertex_point_map(g)`: for BGL graphs
      `get(CGAL::vertex_point, g)`}
    \cgalParamExtra{Every point must be finite.}
  \cgalParamNEnd

  \cgalParamNBegin{vertex_index_map}
    \cgalParamDescription{distinct integers, used only to find a vertex's number fast; the
      numbering, and so the result, is always the order of
      `Gradation_graph_traits<Graph>::vertices(g)`}
    \cgalParamType{a model of `ReadablePropertyMap` with the vertex descriptor as key type and an
      integer type as value type}
    \cgalParamDefault{the descriptor itself if it converts to `std::size_t`, else the element's
      address for handles, else a hash map (see `GradationGraphTraits`)}
    \cgalParamExtra{Two vertices with the same index are an error.}
  \cgalParamNEnd

  \cgalParamNBegin{geom_traits}
    \cgalParamDescription{extracts bare points, whose coordinates give the edge lengths and
      vectors (as for `grade_size_field()`)}
    \cgalParamType{a model of `Kernel`}
    \cgalParamDefault{the kernel of the point type, `CGAL::Kernel_traits<Point>::Kernel`}
  \cgalParamNEnd

  \cgalParamNBegin{visitor}
    \cgalParamDescription{receives the hooks of the run: `on_started()`, `on_progress()` during
      the traversal, then, once the traversal has ended, `on_vertex_modified()` with the tensors
      before and after for each changed vertex, and `on_finished()`}
    \cgalParamType{a model of `GradationVisitor`; `visitor(std::ref(v))` calls the hooks on `v`
      itself, `visitor(v)` on a copy}
    \cgalParamDefault{`CGAL::Mesh_gradation::Gradation_visitor_base` (does nothing)}
  \cgalParamNEnd

  \cgalParamNBegin{validate_input}
    \cgalParamDescription{whether the per-vertex values are checked: every tensor with
      `MetricKernel::check()` (finite, symmetric within \f$ 10^{-10} \f$ relative to its norm,
      positive definite, eigenvalues in the range the kernel can multiply), and the per-vertex
      ratios and the keys of associative maps as for `grade_size_field()`}
    \cgalParamType{`bool`}
    \cgalParamDefault{`true`}
    \cgalParamExtra{`false` skips these checks (one eigen-solve per vertex), for callers who
      vouch for their data; tensors are still symmetrized, and a bad tensor then gives an
      unspecified field.}
  \cgalParamNEnd
\cgalNamedParamsEnd

\returns a `Gradation_report`: `converged` is `false` if the visit cap stopped the run
         (`visit_cap_reached`) or if edges stalled (`stalled_edges`); `edge_visits` counts the queue visits (for a diagonal
         field graded axis by axis, each edge once per axis; possibly more in parallel, whose
         rounds may examine an edge again: section \ref MGParallel).
\throws Invalid_input_error for a tensor that is not valid for the kernel (finite, symmetric
        within \f$ 10^{-10} \f$ relative, positive definite, eigenvalues in range), an
        `isotropy_tolerance` outside \f$ [10^{-12}, 10^{-5}] \f$, a graded tensor that is not
        finite (the tensor algebra failed on sizes too many orders of magnitude apart), a
        graph of \f$ 2^{31} \f$ edges or more when the field is not diagonal (the traversal
        names edges in 32 bits), and for the cases of `grade_size_field()`; the caller's map
        is then untouched.

\sa `grade_size_field()`
\sa \ref Mesh_gradation/seed_example_1.cpp, \ref Mesh_gradation/compare_gradation_laws.cpp
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class Graph, class MetricMap,
          class NamedParameters = parameters::Default_named_parameters>
Gradation_report grade_metric_field(const Graph& g, MetricMap metrics,
                                    const NamedParameters& np = parameters::default_values())
{
  constexpr const char* function_name = "CGAL::Mesh_gradation::grade_metric_field";
  using parameters::choose_parameter;
  using parameters::get_parameter;
  constexpr bool parallel = internal::parallel_traversal<ConcurrencyTag>();
  typedef internal::Graph_snapshot<Graph, NamedParameters, parallel> Snapshot;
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
  // Rows sorted only if the traversal runs (below): the Dijkstra of diagonal fields does not need them.
  Snapshot snapshot(g, np, function_name, internal::Row_order::as_enumerated);
  const std::size_t n = snapshot.number_of_vertices();
  const std::size_t m = snapshot.graph.number_of_edges();
  visitor.on_started(n, m);

  // The literal law need not settle, and on random fields it does not: its
  // default cap bounds the time a user waits for an answer that may not come.
  const std::size_t default_cap = (std::max)(std::size_t(1000000), (settings.never_coarser ? 1000 : 10) * m);
  const std::size_t cap = choose_parameter(get_parameter(np, internal_np::maximum_edge_visits), default_cap);

  // Read and check every tensor before anything is written, on several
  // threads in a parallel call (the map is only read). A diagonal field has a
  // unique fixed point, found exactly axis by axis (section MGDiagonal), and
  // only its d sizes per vertex are kept; it needs d visits per edge, so a
  // smaller cap keeps the worklist, which stops at the cap. A field that is
  // not diagonal everywhere is then read as full tensors (nothing has been
  // written); one not diagonal at its first vertex takes no room for sizes.
  // An error names the first bad vertex by number, whatever the threads.
  const auto symmetric = [](const Metric& M) { return M == M.transpose() ? M : Kernel::symmetrized(M); };
  internal::Axis_sizes<D> axes;
  const std::size_t none = axes.none;
  std::array<double, D> first_sizes;
  bool per_axis = cap >= std::size_t(D) * m && internal::law_grades_per_axis(kernel, law) && n > 0 &&
                  axes.sizes_of(kernel, symmetric(get(metrics, snapshot.vertices[0])), first_sizes);
  if(per_axis) {
    axes.resize(n);
    // The threads below write the sizes all over their arrays at once: their
    // pages are faulted in first, on this thread (huge_pages.h; on a
    // million-vertex cube, the reading took 12 ms against 18).
    if constexpr(parallel)
      for(auto& sizes : axes.size)
        internal::populate_pages(sizes.data(), sizes.size() * sizeof(double));
  }
  std::atomic<std::size_t> first_invalid(none), first_not_diagonal(none);
  internal::for_each_range<parallel>(validate || per_axis ? n : 0, [&](std::size_t begin, std::size_t end) {
    for(std::size_t i = begin; i < end && i < first_invalid.load(); ++i) {
      if(!validate && !(per_axis && i < first_not_diagonal.load()))
        break; // nothing left to do in this range
      const Metric M = get(metrics, snapshot.vertices[i]);
      if(validate && !kernel.check(M).empty())
        internal::keep_smallest(first_invalid, i);
      else if(per_axis && i < first_not_diagonal.load() && !axes.set(i, kernel, symmetric(M)))
        internal::keep_smallest(first_not_diagonal, i);
    }
  });
  if(first_invalid != none) {
    const std::size_t i = snapshot.first_in_graph(
      first_invalid, [&](std::size_t j) { return !kernel.check(get(metrics, snapshot.vertices[j])).empty(); });
    const std::string problem = kernel.check(get(metrics, snapshot.vertices[i]));
    if(problem.empty())
      throw Invalid_input_error(std::string(function_name) +
                                  ": the metric kernel's check() gave two answers for one tensor",
                                "metric_kernel");
    const auto& p = snapshot.graph.position[i];
    const std::size_t number = snapshot.number_in_graph(i);
    throw Invalid_input_error(std::string(function_name) + ": the metric of " + internal::describe_vertex(number, p) +
                                " " + problem,
                              "metrics", number, {p.begin(), p.end()});
  }
  if(first_not_diagonal != none) {
    per_axis = false;
    axes = internal::Axis_sizes<D>();
  }
  // The traversal names edges by arc positions, in 32 bits.
  if(!per_axis && 2 * m > std::size_t((std::numeric_limits<std::uint32_t>::max)()))
    throw Invalid_input_error(std::string(function_name) + ": more than 2^31 - 1 edges are not supported", "graph");
  // The traversal's numbering (section MGTraversal), before anything is read by number.
  if(!per_axis)
    snapshot.renumber_along_hilbert_curve();
  std::vector<Metric> values;
  if(!per_axis) {
    internal::reserve_on_huge_pages(values, n);
    for(std::size_t i = 0; i < n; ++i)
      values.push_back(symmetric(get(metrics, snapshot.vertices[i])));
  }
  const std::vector<unsigned char> frozen = internal::frozen_flags(snapshot, np);
  const std::vector<unsigned char> changed = internal::changed_flags(snapshot, np, function_name);
  static_assert(parameters::is_default_parameter<NamedParameters, internal_np::frozen_vertex_gradation_ratio_t>::value,
                "grade_metric_field: frozen_vertex_gradation_ratio is implemented for size fields only");
  std::vector<double> log_ratio;
  if constexpr(!parameters::is_default_parameter<NamedParameters,
                                                 internal_np::vertex_gradation_ratio_t>::value)
    log_ratio = internal::checked_vertex_log_ratios(
      snapshot, get_parameter(np, internal_np::vertex_gradation_ratio), function_name, validate);

  const internal::Edge_table edges = per_axis ? internal::Edge_table() : internal::Edge_table(snapshot.graph);
  const auto progress = [&](std::size_t visits, std::size_t queued) { visitor.on_progress(visits, queued); };
  const auto grade = [&](const auto& rate) {
    if(per_axis) {
      std::vector<unsigned char> seeds = changed;
      internal::add_neighbours(snapshot.graph, seeds);
      internal::Traversal_result exact;
      exact.edge_visits =
        internal::grade_per_axis<parallel>(snapshot.graph, snapshot.blocks, rate, frozen, seeds, axes);
      visitor.on_progress(exact.edge_visits, 0);
      return exact;
    }
    const internal::Traversal_input<Law, D, std::decay_t<decltype(rate)> > input{
      snapshot.graph, edges, law, settings, rate, frozen, values};
    if constexpr(parallel)
      return internal::run_sweep_traversal_in_parallel(input, snapshot.blocks, changed, cap, progress);
    else
      return internal::run_sweep_traversal(input, internal::Sweep_orders<D>(snapshot.graph), changed, cap, progress);
  };
  const internal::Traversal_result run = log_ratio.empty() ? grade(internal::Uniform_growth_rate{std::log(gamma0)})
                                                          : grade(internal::Vertex_growth_rate{&log_ratio});

  Gradation_report report;
  report.converged = run.converged;
  report.visit_cap_reached = run.capped;
  report.stalled_edges = run.stalled_edges;
  report.cycling_edges = run.cycling_edges;
  report.edge_visits = run.edge_visits;
  report.number_of_vertices = n;
  report.number_of_edges = m;
  // Never write garbage: a non-finite result is an error, with the map
  // untouched. (Fuzzing once reached it with an indefinite input that the
  // double eigen-solver called positive; check() now decides such tensors in
  // long double. Sizes spanning more than about 1e19 on one edge can still.)
  const auto not_finite = [&](std::size_t i) { return per_axis ? !axes.finite_metric(i) : !values[i].allFinite(); };
  std::size_t non_finite = internal::first_index<parallel>(n, not_finite);
  if(non_finite < n) {
    non_finite = snapshot.first_in_graph(non_finite, not_finite);
    const auto& p = snapshot.graph.position[non_finite];
    const std::size_t number = snapshot.number_in_graph(non_finite);
    throw Invalid_input_error(std::string(function_name) + ": the graded metric of " +
                                internal::describe_vertex(number, p) +
                                " is not finite: the tensor algebra failed on the sizes around it (too many orders"
                                " of magnitude apart); nothing was written",
                              "metrics", number, {p.begin(), p.end()});
  }
  // Commit: only now is the caller's map written, and only where a tensor
  // changed. The input is read again rather than kept (72 bytes per vertex):
  // nothing has been written yet. In a parallel call without a visitor, on
  // several threads.
  report.modified_vertices = internal::commit_result<parallel, NamedParameters>(snapshot, [&](std::size_t i) {
    const Metric input = symmetric(get(metrics, snapshot.vertices[i]));
    const Metric graded = per_axis ? axes.graded_metric(kernel, input, i, settings.change_tolerance) : values[i];
    if(graded == input)
      return false;
    put(metrics, snapshot.vertices[i], graded);
    visitor.on_vertex_modified(snapshot.vertices[i], input, graded);
    return true;
  });
  visitor.on_finished(report);
  return report;
}

} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_GRADE_METRIC_FIELD_H
