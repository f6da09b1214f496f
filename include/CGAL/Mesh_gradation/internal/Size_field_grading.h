// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The steps of grade_size_field(), apart: read and check, grade (from given
// seeds, as often as a caller needs), commit. The entry point runs them once;
// the distributed run (distributed.h) grades several times between exchanges.

#ifndef CGAL_MESH_GRADATION_INTERNAL_SIZE_FIELD_GRADING_H
#define CGAL_MESH_GRADATION_INTERNAL_SIZE_FIELD_GRADING_H

#include <CGAL/Mesh_gradation/Gradation_report.h>
#include <CGAL/Mesh_gradation/Gradation_visitor_base.h>
#include <CGAL/Mesh_gradation/Invalid_input_error.h>
#include <CGAL/Mesh_gradation/internal/Graph_snapshot.h>
#include <CGAL/Mesh_gradation/internal/common_parameters.h>
#include <CGAL/Mesh_gradation/internal/error_messages.h>
#include <CGAL/Mesh_gradation/internal/exact_size_gradation.h>
#include <CGAL/Mesh_gradation/internal/frozen_size_bounds.h>
#include <CGAL/Mesh_gradation/internal/parallel_gradation.h>

#include <CGAL/number_utils.h>

#include <boost/property_map/property_map.hpp>

#include <cmath>
#include <string>
#include <vector>

namespace CGAL {
namespace Mesh_gradation {
namespace internal {

template <bool Parallel, class Graph, class SizeMap, class NamedParameters>
class Size_field_grading
{
public:
  typedef Graph_snapshot<Graph, NamedParameters, Parallel> Snapshot;
  typedef typename boost::property_traits<SizeMap>::value_type Size;

  /// Checks the parameters, takes the snapshot and reads every size, checked:
  /// throws `Invalid_input_error` before anything is written.
  Size_field_grading(const Graph& g, SizeMap sizes, const NamedParameters& np, const char* function_name)
    : np_(np), sizes_(sizes), function_name_(function_name),
      gamma0_(checked_gradation_ratio(np, function_name)), validate_(validation_enabled(np)),
      snapshot_(g, np, function_name, Row_order::as_enumerated),
      visitor_parameter_(CGAL::parameters::get_parameter_reference(np, CGAL::internal_np::visitor))
  {
    read_sizes();
    frozen_ = frozen_flags(snapshot_, np);
    seeds_ = changed_flags(snapshot_, np, function_name);
    add_neighbours(snapshot_.graph, seeds_);
    if constexpr(!CGAL::parameters::is_default_parameter<NamedParameters,
                                                         internal_np::frozen_vertex_gradation_ratio_t>::value) {
      const double gamma_frozen =
        checked_ratio(CGAL::parameters::get_parameter(np, internal_np::frozen_vertex_gradation_ratio),
                      "frozen_vertex_gradation_ratio", function_name);
      if(!seeds_.empty())
        throw Invalid_input_error(std::string(function_name) +
                                    ": frozen_vertex_gradation_ratio and changed_vertices cannot be combined",
                                  "frozen_vertex_gradation_ratio");
      bound_by_frozen_sizes(snapshot_.graph, frozen_, std::log(gamma_frozen), h_);
    }
    if constexpr(!CGAL::parameters::is_default_parameter<NamedParameters,
                                                         internal_np::vertex_gradation_ratio_t>::value)
      log_ratio_ = checked_vertex_log_ratios(
        snapshot_, CGAL::parameters::get_parameter(np, internal_np::vertex_gradation_ratio), function_name,
        validate_);
  }

  const Snapshot& snapshot() const { return snapshot_; }
  /// gamma0, checked.
  double gradation_ratio() const { return gamma0_; }
  /// The sizes being graded, by vertex number.
  std::vector<double>& sizes() { return h_; }
  const std::vector<double>& sizes() const { return h_; }
  /// One flag per vertex, or none: frozen vertices.
  const std::vector<unsigned char>& frozen() const { return frozen_; }
  /// ln(gamma) per vertex with a vertex_gradation_ratio_map, else empty.
  const std::vector<double>& log_ratios() const { return log_ratio_; }
  /// The sources of a first grading: none (every vertex) or the changed
  /// vertices and their neighbours.
  const std::vector<unsigned char>& initial_seeds() const { return seeds_; }

  /// The input size of vertex i, read again from the caller's map.
  double input_size(std::size_t i) const { return CGAL::to_double(get(sizes_, snapshot_.vertices[i])); }

  /// The report's counts of this graph, and the visitor's `on_started()`.
  Gradation_report start()
  {
    Gradation_report report;
    report.number_of_vertices = snapshot_.number_of_vertices();
    report.number_of_edges = snapshot_.graph.number_of_edges();
    visitor().on_started(report.number_of_vertices, report.number_of_edges);
    return report;
  }

  /// Grades the sizes from `seeds` (empty: every vertex); returns the edge visits.
  std::size_t grade(const std::vector<unsigned char>& seeds)
  {
    const auto run = [&](const auto& rate) {
      if constexpr(Parallel)
        return grade_sizes_in_parallel(snapshot_.graph, snapshot_.blocks, rate, frozen_, h_, seeds);
      else
        return grade_sizes_exactly(snapshot_.graph, rate, frozen_, h_, seeds);
    };
    if(!log_ratio_.empty())
      return run(Vertex_growth_rate{&log_ratio_});
    return run(Uniform_growth_rate{std::log(gamma0_)});
  }

  /// Writes the sizes that changed into the caller's map (the input is read
  /// again rather than kept, 8 bytes per vertex: nothing has been written
  /// yet); in a parallel call without a visitor, on several threads. Returns
  /// how many it wrote.
  std::size_t commit()
  {
    auto& hooks = visitor();
    return commit_result<Parallel, NamedParameters>(snapshot_, [&](std::size_t i) {
      const double input = input_size(i);
      if(h_[i] == input)
        return false;
      put(sizes_, snapshot_.vertices[i], Size(h_[i]));
      hooks.on_vertex_modified(snapshot_.vertices[i], input, h_[i]);
      return true;
    });
  }

  /// The visitor's last hooks.
  void finish(const Gradation_report& report)
  {
    visitor().on_progress(report.edge_visits, 0);
    visitor().on_finished(report);
  }

private:
  // The caller's visitor: a reference with `visitor(std::ref(v))`, else the
  // copy that the named parameters hold, kept here for the whole run.
  typedef decltype(CGAL::parameters::get_parameter_reference(std::declval<const NamedParameters&>(),
                                                             CGAL::internal_np::visitor)) Visitor_parameter;

  auto& visitor() { return visitor_or(visitor_parameter_, default_visitor_); }

  void read_sizes()
  {
    const std::size_t n = snapshot_.number_of_vertices();
    h_.resize(n);
    const auto bad_size = [](double x) { return !(x > 0.) || !std::isfinite(x); };
    for(std::size_t i = 0; i < n; ++i) {
      h_[i] = input_size(i);
      if(validate_ && bad_size(h_[i])) {
        const std::size_t j = snapshot_.first_in_graph(i, [&](std::size_t k) { return bad_size(input_size(k)); });
        const auto& p = snapshot_.graph.position[j];
        const std::size_t number = snapshot_.number_in_graph(j);
        throw Invalid_input_error(std::string(function_name_) + ": " + describe_vertex(number, p) + " has size " +
                                    describe_value(input_size(j)) + "; sizes must be finite and > 0",
                                  "sizes", number, {p.begin(), p.end()});
      }
    }
  }

  const NamedParameters& np_;
  SizeMap sizes_;
  const char* function_name_;
  const double gamma0_;
  const bool validate_;
  Snapshot snapshot_;
  Gradation_visitor_base default_visitor_;
  Visitor_parameter visitor_parameter_;
  std::vector<double> h_;
  std::vector<unsigned char> frozen_, seeds_;
  std::vector<double> log_ratio_;
};

} // namespace internal
} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_INTERNAL_SIZE_FIELD_GRADING_H
