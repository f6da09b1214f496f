// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_GRADATION_GRADE_SIZE_FIELD_H
#define CGAL_MESH_GRADATION_GRADE_SIZE_FIELD_H

#include <CGAL/Mesh_gradation/Gradation_graph_traits.h>
#include <CGAL/Mesh_gradation/Gradation_report.h>
#include <CGAL/Mesh_gradation/Gradation_visitor_base.h>
#include <CGAL/Mesh_gradation/Invalid_input_error.h>
#include <CGAL/Mesh_gradation/internal/Graph_snapshot.h>
#include <CGAL/Mesh_gradation/internal/common_parameters.h>
#include <CGAL/Mesh_gradation/internal/error_messages.h>
#include <CGAL/Mesh_gradation/internal/exact_size_gradation.h>
#include <CGAL/Mesh_gradation/internal/frozen_size_bounds.h>
#include <CGAL/Mesh_gradation/parameters.h>

#include <CGAL/number_utils.h>

#include <boost/property_map/property_map.hpp>

#include <cmath>
#include <string>
#include <vector>

namespace CGAL {
namespace Mesh_gradation {


/*!
\ingroup PkgMeshGradationRef

Grades a scalar size field on the vertices of `g` in place: afterwards every
edge `pq` of length `L` satisfies `|h(p) - h(q)| <= L ln(gamma0)` (the
gradation measure `gamma = exp(|h(p) - h(q)| / L)` is at most `gamma0`), sizes
are only ever reduced, and the result is the largest such field below the
input: `h(v) = min_u h0(u) + ln(gamma0) dist_G(u, v)`, computed exactly by
multi-source Dijkstra (each vertex settled once).

\tparam Graph a type with a model of `GradationGraphTraits`: any graph with
        Boost graph traits, a CGAL 3D triangulation, a `Mesh_complex_3_in_triangulation_3`,
        or a user type with a specialization of `Gradation_graph_traits`.
\tparam SizeMap a model of `ReadWritePropertyMap` from the vertex descriptor to a number.

\param g the graph; only finite vertices and edges of triangulations take part.
\param sizes the size field, graded in place. Left untouched if an exception is thrown.
\param np optional named parameters among:
  - `gradation_ratio(double)`: gamma0, finite and > 1; default 1.5.
  - `vertex_gradation_ratio_map(map)`: a per-vertex gamma (finite, > 1) that replaces
    gamma0; an edge uses the smaller ratio of its two ends.
  - `vertex_is_frozen_map(map)`: vertex -> bool; a frozen vertex keeps its size and
    still acts as a source; nothing propagates through it.
  - `vertex_point_map(map)`: vertex -> point; default: the graph's own points.
  - `vertex_index_map(map)`: vertex -> distinct integer in [0, n); only used to find
    vertices fast; default: the graph's own indices or handles.
  - `geom_traits(traits)`: computes edge lengths; default: the point's kernel.
  - `changed_vertices(range)`: local regrading (the seed's footnote 2). The vertices
    whose sizes changed since the field was graded, with the same parameters; only
    their region is regraded, and the result equals a full grading of the current
    field. If the rest of the field is not graded, it stays as it is.
  - `frozen_vertex_gradation_ratio(gamma_f)`: required sizes that propagate both
    ways (MMG's `-hgradreq`): before the gradation, every vertex at graph distance
    `d` from a frozen vertex `f` is brought into [h_f - d ln(gamma_f), h_f + d ln(gamma_f)]
    (the lower bound, where positive, may *enlarge* it); then the usual gradation runs.
    Not through other frozen vertices. Cannot be combined with `changed_vertices`.
  - `visitor(v)`: a `Gradation_visitor_base`-like visitor (`on_started`, `on_vertex_modified`
    with the sizes before and after, `on_progress` once at the end, `on_finished`).
  - `validate_input(bool)`: default `true`: every size must be finite and > 0, every
    vertex ratio finite and > 1, and an associative property map
    (`boost::associative_property_map`, `boost::const_associative_property_map`) given for
    the sizes, the points, the ratios or the frozen flags must hold every vertex (reading a
    missing key would insert one into the caller's container). `false` skips these
    per-vertex checks, for callers who vouch for their data (a bad value then gives an
    unspecified field, never a crash); gamma0, the other parameters and the finiteness
    of the points are still checked.

\returns a `Gradation_report` (always `converged`; two `edge_visits` per edge, fewer
         with `changed_vertices`).
\throws Invalid_input_error for gamma0 or a vertex ratio that is not finite and > 1,
        a size that is not finite and > 0, a vertex missing from an associative map,
        a non-finite point, inconsistent vertex indices,
        a `changed_vertices` descriptor that is not a vertex of `g`.
        An empty graph is not an error: nothing to do.
*/
template <class Graph, class SizeMap, class NamedParameters = parameters::Default_named_parameters>
Gradation_report grade_size_field(const Graph& g, SizeMap sizes,
                                  const NamedParameters& np = parameters::default_values())
{
  constexpr const char* function_name = "CGAL::Mesh_gradation::grade_size_field";
  typedef typename boost::property_traits<SizeMap>::value_type Size;

  const double gamma0 = internal::checked_gradation_ratio(np, function_name);
  Gradation_visitor_base default_visitor;
  auto&& visitor_parameter = parameters::get_parameter_reference(np, CGAL::internal_np::visitor);
  auto& visitor = internal::visitor_or(visitor_parameter, default_visitor);
  const bool validate = internal::validation_enabled(np);
  if(validate)
    internal::check_point_map_keys(g, np, function_name);
  const internal::Graph_snapshot<Graph, NamedParameters> snapshot(g, np, function_name);
  const std::size_t n = snapshot.number_of_vertices();

  if(validate)
    internal::check_keys_present(snapshot, sizes, "sizes", function_name);
  std::vector<double> h(n);
  for(std::size_t i = 0; i < n; ++i) {
    h[i] = CGAL::to_double(get(sizes, snapshot.vertices[i]));
    if(validate && (!(h[i] > 0.) || !std::isfinite(h[i])))
      throw Invalid_input_error(std::string(function_name) + ": " +
                                  internal::describe_vertex(i, snapshot.graph.position[i]) +
                                  " has size " + internal::describe_value(h[i]) +
                                  "; sizes must be finite and > 0",
                                "sizes", i,
                                {snapshot.graph.position[i].begin(), snapshot.graph.position[i].end()});
  }
  const std::vector<double> input = h;
  const std::vector<unsigned char> frozen = internal::frozen_flags(snapshot, np, function_name);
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
  if constexpr(!parameters::is_default_parameter<NamedParameters,
                                                 internal_np::vertex_gradation_ratio_t>::value) {
    const std::vector<double> log_ratio = internal::checked_vertex_log_ratios(
      snapshot, parameters::get_parameter(np, internal_np::vertex_gradation_ratio), function_name, validate);
    report.edge_visits = internal::grade_sizes_exactly(
      snapshot.graph, internal::Vertex_growth_rate{&log_ratio}, frozen, h, seeds);
  } else {
    report.edge_visits = internal::grade_sizes_exactly(
      snapshot.graph, internal::Uniform_growth_rate{std::log(gamma0)}, frozen, h, seeds);
  }

  // Commit: only now is the caller's map written, and only where a size changed.
  for(std::size_t i = 0; i < n; ++i)
    if(h[i] != input[i]) {
      put(sizes, snapshot.vertices[i], Size(h[i]));
      visitor.on_vertex_modified(snapshot.vertices[i], input[i], h[i]);
      ++report.modified_vertices;
    }
  visitor.on_progress(report.edge_visits, 0);
  visitor.on_finished(report);
  return report;
}

} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_GRADE_SIZE_FIELD_H
