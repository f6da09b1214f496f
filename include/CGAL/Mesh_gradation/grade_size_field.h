// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_GRADATION_GRADE_SIZE_FIELD_H
#define CGAL_MESH_GRADATION_GRADE_SIZE_FIELD_H

#include <CGAL/license/Mesh_gradation.h>

#include <CGAL/Mesh_gradation/Gradation_graph_traits.h>
#include <CGAL/Mesh_gradation/Gradation_report.h>
#include <CGAL/Mesh_gradation/Gradation_visitor_base.h>
#include <CGAL/Mesh_gradation/Invalid_input_error.h>
#include <CGAL/Mesh_gradation/internal/Graph_snapshot.h>
#include <CGAL/Mesh_gradation/internal/common_parameters.h>
#include <CGAL/Mesh_gradation/internal/error_messages.h>
#include <CGAL/Mesh_gradation/internal/exact_size_gradation.h>
#include <CGAL/Mesh_gradation/internal/frozen_size_bounds.h>
#include <CGAL/Mesh_gradation/internal/parallel_gradation.h>
#include <CGAL/Mesh_gradation/parameters.h>

#include <CGAL/number_utils.h>

#include <boost/property_map/property_map.hpp>

#include <cmath>
#include <string>
#include <vector>

namespace CGAL {
namespace Mesh_gradation {


/*!
\ingroup PkgMeshGradationFunctions

\brief grades a scalar size field on the vertices of `g` in place.

Afterwards every edge \f$ pq \f$ of length \f$ L \f$ satisfies
\f$ |h(p) - h(q)| \le L \ln\gamma_0 \f$ (the gradation measure
\f$ \gamma = \exp(|h(p) - h(q)| / L) \f$ is at most \f$ \gamma_0 \f$), except next to a
frozen vertex; sizes are only ever reduced, and the result is the largest such field
below the input,
\f$ h(v) = \min_u \big( h_0(u) + \ln\gamma_0 \, \mathrm{dist}_G(u, v) \big) \f$, computed
exactly by a multi-source Dijkstra (each vertex settled once). The result does not depend
on any order (user manual, section \ref MGScalar).

\tparam ConcurrencyTag `CGAL::Sequential_tag` (the default), `CGAL::Parallel_tag` or
        `CGAL::Parallel_if_available_tag`, given as the first explicit template argument:
        `grade_size_field<CGAL::Parallel_tag>(g, sizes, np)`. A parallel run needs \tbb
        (`CGAL_LINKED_WITH_TBB`; `CGAL::Parallel_tag` without it does not compile,
        `CGAL::Parallel_if_available_tag` then runs sequentially). Its result equals the
        sequential one bit for bit (user manual, section \ref MGParallel). It reads the points
        on several threads: `get()` of the point map may be called from several threads at
        once (for different vertices). Without a visitor, `put()` too is called from several
        threads at once, for different vertices; with one, `put()` and the visitor's hooks are
        only called from the calling thread.
\tparam Graph a type with a model of `GradationGraphTraits`: any graph with
        Boost graph traits, a CGAL 3D triangulation, a `Mesh_complex_3_in_triangulation_3`,
        an `IO::Medit_mesh`, or a user type with a specialization of `Gradation_graph_traits`.
\tparam SizeMap a model of `ReadWritePropertyMap` from the vertex descriptor to a number
        type convertible to and from `double`.
\tparam NamedParameters a sequence of named parameters (section \ref MGParameters).

\param g the graph; only finite vertices and edges of triangulations take part.
\param sizes the size field, graded in place. Written only where a size changed, and
       left untouched if an exception is thrown.
\param np an optional sequence of named parameters among the ones listed below.
\cgalNamedParamsBegin
  \cgalParamNBegin{gradation_ratio}
    \cgalParamDescription{the ratio \f$ \gamma_0 \f$: afterwards \f$ |h(p) - h(q)| \le L \ln\gamma_0 \f$ on every edge}
    \cgalParamType{`double`, finite and \f$ > 1 \f$}
    \cgalParamDefault{`1.5`}
    \cgalParamExtra{Checked even when `vertex_gradation_ratio_map` replaces it, and on an empty graph.}
  \cgalParamNEnd

  \cgalParamNBegin{vertex_gradation_ratio_map}
    \cgalParamDescription{a ratio per vertex that replaces \f$ \gamma_0 \f$; an edge uses the
      smaller ratio of its two ends, so that each vertex's bound holds on all its edges}
    \cgalParamType{a model of `ReadablePropertyMap` with the vertex descriptor as key type and
      a number type as value type (each value finite and \f$ > 1 \f$)}
    \cgalParamDefault{\f$ \gamma_0 \f$ on every edge}
  \cgalParamNEnd

  \cgalParamNBegin{vertex_is_frozen_map}
    \cgalParamDescription{the vertices whose size must not change. A frozen vertex keeps its
      size and still acts as a source for its neighbours; nothing propagates through it, so an
      edge next to it may keep \f$ \gamma > \gamma_0 \f$}
    \cgalParamType{a model of `ReadablePropertyMap` with the vertex descriptor as key type and
      `bool` as value type}
    \cgalParamDefault{no vertex is frozen}
  \cgalParamNEnd

  \cgalParamNBegin{frozen_vertex_gradation_ratio}
    \cgalParamDescription{required sizes that propagate both ways (MMG's `-hgradreq`): before
      the gradation, every other vertex \f$ v \f$ is brought into
      \f$ [\max_f (h_f - d(f, v) \ln\gamma_f), \min_f (h_f + d(f, v) \ln\gamma_f)] \f$ over the
      frozen vertices \f$ f \f$, with \f$ d \f$ the graph distance along paths that do not pass
      through another frozen vertex (where the bounds cross, the upper one wins); the lower bound
      may <i>enlarge</i> a size. Then the usual gradation with \f$ \gamma_0 \f$ runs
      (section \ref MGRequired)}
    \cgalParamType{`double` \f$ \gamma_f \f$, finite and \f$ > 1 \f$}
    \cgalParamDefault{frozen sizes propagate one way only, by the gradation itself}
    \cgalParamExtra{Cannot be combined with `changed_vertices` (an `Invalid_input_error`).
      `grade_metric_field()` does not take it (a compile-time error).}
  \cgalParamNEnd

  \cgalParamNBegin{changed_vertices}
    \cgalParamDescription{local regrading (the seed paper's footnote 2): the vertices whose
      sizes changed since the field was graded with the same parameters. Only their region is
      regraded, starting from them and their neighbours, and the result equals a full grading
      of the current field, bit for bit (section \ref MGLocal)}
    \cgalParamType{a range of vertex descriptors (any order, repeats allowed)}
    \cgalParamDefault{every vertex (a full grading)}
    \cgalParamExtra{The rest of the field must be graded already; if it is not, it stays as it is.
      A descriptor that is not a vertex of `g` is an error.}
  \cgalParamNEnd

  \cgalParamNBegin{vertex_point_map}
    \cgalParamDescription{the point of each vertex; its dimension (2 or 3) is that of the edge
      lengths. Weights of weighted points are ignored}
    \cgalParamType{a model of `ReadablePropertyMap` with the vertex descriptor as key type and
      the `Point_2`, `Point_3`, `Weighted_point_2` or `Weighted_point_3` of a \cgal kernel as
      value type}
    \cgalParamDefault{`Gradation_graph_traits<Graph>::vertex_point_map(g)`: for BGL graphs
      `get(CGAL::vertex_point, g)`}
    \cgalParamExtra{Every point must be finite.}
  \cgalParamNEnd

  \cgalParamNBegin{vertex_index_map}
    \cgalParamDescription{distinct integers, used only to find a vertex's number fast; the
      numbering itself is always the order of `Gradation_graph_traits<Graph>::vertices(g)`}
    \cgalParamType{a model of `ReadablePropertyMap` with the vertex descriptor as key type and an
      integer type as value type}
    \cgalParamDefault{the descriptor itself if it converts to `std::size_t`, else the element's
      address for handles, else a hash map (see `GradationGraphTraits`)}
    \cgalParamExtra{Two vertices with the same index are an error.}
  \cgalParamNEnd

  \cgalParamNBegin{geom_traits}
    \cgalParamDescription{extracts bare points (`Construct_point_2` or `_3`), whose
      coordinates converted to `double` give the edge lengths: for `double` coordinates these
      are the square roots of `Compute_squared_distance_2` or `_3`, bit for bit; with an exact
      kernel, those of the rounded points}
    \cgalParamType{a model of `Kernel`}
    \cgalParamDefault{the kernel of the point type, `CGAL::Kernel_traits<Point>::Kernel`}
  \cgalParamNEnd

  \cgalParamNBegin{visitor}
    \cgalParamDescription{receives the hooks of the run: `on_started()`, then
      `on_vertex_modified()` with the sizes before and after for each changed vertex, then
      `on_progress()` once, with the number of edge examinations and 0, and `on_finished()`}
    \cgalParamType{a model of `GradationVisitor`; `visitor(std::ref(v))` calls the hooks on `v`
      itself, `visitor(v)` on a copy}
    \cgalParamDefault{`CGAL::Mesh_gradation::Gradation_visitor_base` (does nothing)}
  \cgalParamNEnd

  \cgalParamNBegin{validate_input}
    \cgalParamDescription{whether the per-vertex values are checked: every size finite and
      \f$ > 0 \f$, every vertex ratio finite and \f$ > 1 \f$, and every associative property map
      (`boost::associative_property_map`, `boost::const_associative_property_map`) given for the
      sizes, the points, the ratios or the frozen flags holding every vertex (reading a missing
      key would insert one into the caller's container)}
    \cgalParamType{`bool`}
    \cgalParamDefault{`true`}
    \cgalParamExtra{`false` is for callers who vouch for their data: a bad value then gives an
      unspecified field, never a crash; \f$ \gamma_0 \f$, the other parameters and the
      finiteness of the points are still checked.}
  \cgalParamNEnd
\cgalNamedParamsEnd

\returns a `Gradation_report`: always `converged`; with the sequential traversal two
         `edge_visits` per edge (fewer with `changed_vertices`); the parallel traversal may
         examine an edge more often.
\throws Invalid_input_error for \f$ \gamma_0 \f$ or a vertex ratio that is not finite and
        \f$ > 1 \f$, a size that is not finite and \f$ > 0 \f$, a vertex missing from an
        associative map, a non-finite point, inconsistent vertex indices,
        a `changed_vertices` descriptor that is not a vertex of `g`, or
        `frozen_vertex_gradation_ratio` with `changed_vertices`.
        An empty graph is not an error: nothing to do.

\sa `grade_metric_field()`
\sa \ref Mesh_gradation/grade_size_field_2.cpp
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class Graph, class SizeMap,
          class NamedParameters = parameters::Default_named_parameters>
Gradation_report grade_size_field(const Graph& g, SizeMap sizes,
                                  const NamedParameters& np = parameters::default_values())
{
  constexpr const char* function_name = "CGAL::Mesh_gradation::grade_size_field";
  typedef typename boost::property_traits<SizeMap>::value_type Size;

  constexpr bool parallel = internal::parallel_traversal<ConcurrencyTag>();
  const double gamma0 = internal::checked_gradation_ratio(np, function_name);
  Gradation_visitor_base default_visitor;
  auto&& visitor_parameter = parameters::get_parameter_reference(np, CGAL::internal_np::visitor);
  auto& visitor = internal::visitor_or(visitor_parameter, default_visitor);
  const bool validate = internal::validation_enabled(np);
  const internal::Graph_snapshot<Graph, NamedParameters, parallel> snapshot(g, np, function_name,
                                                                          internal::Row_order::as_enumerated);
  const std::size_t n = snapshot.number_of_vertices();

  std::vector<double> h;
  h.resize(n);
  const auto bad_size = [](double x) { return !(x > 0.) || !std::isfinite(x); };
  for(std::size_t i = 0; i < n; ++i) {
    h[i] = CGAL::to_double(get(sizes, snapshot.vertices[i]));
    if(validate && bad_size(h[i])) {
      const std::size_t j = snapshot.first_in_graph(
        i, [&](std::size_t k) { return bad_size(CGAL::to_double(get(sizes, snapshot.vertices[k]))); });
      const auto& p = snapshot.graph.position[j];
      const std::size_t number = snapshot.number_in_graph(j);
      throw Invalid_input_error(std::string(function_name) + ": " + internal::describe_vertex(number, p) +
                                  " has size " +
                                  internal::describe_value(CGAL::to_double(get(sizes, snapshot.vertices[j]))) +
                                  "; sizes must be finite and > 0",
                                "sizes", number, {p.begin(), p.end()});
    }
  }
  const std::vector<unsigned char> frozen = internal::frozen_flags(snapshot, np);
  std::vector<unsigned char> seeds = internal::changed_flags(snapshot, np, function_name);
  internal::add_neighbours(snapshot.graph, seeds);
  if constexpr(!parameters::is_default_parameter<NamedParameters,
                                                 internal_np::frozen_vertex_gradation_ratio_t>::value) {
    const double gamma_frozen = internal::checked_ratio(
      parameters::get_parameter(np, internal_np::frozen_vertex_gradation_ratio), "frozen_vertex_gradation_ratio",
      function_name);
    if(!seeds.empty())
      throw Invalid_input_error(std::string(function_name) +
                                  ": frozen_vertex_gradation_ratio and changed_vertices cannot be combined",
                                "frozen_vertex_gradation_ratio");
    internal::bound_by_frozen_sizes(snapshot.graph, frozen, std::log(gamma_frozen), h);
  }

  Gradation_report report;
  report.number_of_vertices = n;
  report.number_of_edges = snapshot.graph.number_of_edges();
  visitor.on_started(n, report.number_of_edges);
  const auto grade = [&](const auto& rate) {
    if constexpr(parallel)
      return internal::grade_sizes_in_parallel(snapshot.graph, snapshot.blocks, rate, frozen, h, seeds);
    else
      return internal::grade_sizes_exactly(snapshot.graph, rate, frozen, h, seeds);
  };
  if constexpr(!parameters::is_default_parameter<NamedParameters,
                                                 internal_np::vertex_gradation_ratio_t>::value) {
    const std::vector<double> log_ratio = internal::checked_vertex_log_ratios(
      snapshot, parameters::get_parameter(np, internal_np::vertex_gradation_ratio), function_name, validate);
    report.edge_visits = grade(internal::Vertex_growth_rate{&log_ratio});
  } else {
    report.edge_visits = grade(internal::Uniform_growth_rate{std::log(gamma0)});
  }

  // Commit: only now is the caller's map written, and only where a size
  // changed. The input is read again rather than kept (8 bytes per vertex):
  // nothing has been written yet. In a parallel call without a visitor, on
  // several threads.
  report.modified_vertices = internal::commit_result<parallel, NamedParameters>(snapshot, [&](std::size_t i) {
    const double input = CGAL::to_double(get(sizes, snapshot.vertices[i]));
    if(h[i] == input)
      return false;
    put(sizes, snapshot.vertices[i], Size(h[i]));
    visitor.on_vertex_modified(snapshot.vertices[i], input, h[i]);
    return true;
  });
  visitor.on_progress(report.edge_visits, 0);
  visitor.on_finished(report);
  return report;
}

} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_GRADE_SIZE_FIELD_H
