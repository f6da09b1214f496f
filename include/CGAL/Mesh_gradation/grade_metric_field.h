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
#include <CGAL/Mesh_gradation/internal/Metric_field_grading.h>
#include <CGAL/Mesh_gradation/internal/distributed_entry.h>
#include <CGAL/Mesh_gradation/internal/parallel_for.h>
#include <CGAL/Mesh_gradation/parameters.h>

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
    \cgalParamExtra{Checked even when `vertex_gradation_ratio_map` replaces it, and on an empty graph.
      No upper bound: up to the largest double; the seed, isotropic and physical-space laws clamp
      the growth \f$ L \ln\gamma_0 \f$ where it exceeds every size of an edge, which changes no
      result (user manual, section \ref MGSeedLaw).}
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
  if constexpr(internal::is_distributed<NamedParameters>())
    return internal::grade_metric_field_distributed<ConcurrencyTag>(g, metrics, np);
  else {
    internal::Metric_field_grading<internal::parallel_traversal<ConcurrencyTag>(), Graph, MetricMap, NamedParameters>
      grading(g, metrics, np, "CGAL::Mesh_gradation::grade_metric_field");
    Gradation_report report = grading.start();
    grading.prepare(grading.read_and_check());
    grading.record(grading.grade(grading.initial_changes(), grading.visit_cap()), report);
    grading.check_finite();
    // Only now is the caller's map written, and only where a tensor changed.
    report.modified_vertices = grading.commit();
    grading.finish(report);
    return report;
  }
}

} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_GRADE_METRIC_FIELD_H
