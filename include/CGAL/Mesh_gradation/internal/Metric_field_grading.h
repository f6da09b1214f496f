// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The steps of grade_metric_field(), apart: check the parameters and take the
// snapshot; read and check every tensor; choose the exact per-axis path or the
// traversal; grade (from given changes, as often as a caller needs); check the
// result; commit. The entry point runs them once; the distributed run
// (distributed.h) agrees on the path with the other processes and grades
// several times between exchanges.

#ifndef CGAL_MESH_GRADATION_INTERNAL_METRIC_FIELD_GRADING_H
#define CGAL_MESH_GRADATION_INTERNAL_METRIC_FIELD_GRADING_H

#include <CGAL/Mesh_gradation/Edge_law_interface.h>
#include <CGAL/Mesh_gradation/Eigen_metric_kernel.h>
#include <CGAL/Mesh_gradation/Gradation_report.h>
#include <CGAL/Mesh_gradation/Gradation_visitor_base.h>
#include <CGAL/Mesh_gradation/Invalid_input_error.h>
#include <CGAL/Mesh_gradation/Seed_gradation_law.h>
#include <CGAL/Mesh_gradation/internal/Edge_table.h>
#include <CGAL/Mesh_gradation/internal/Graph_snapshot.h>
#include <CGAL/Mesh_gradation/internal/common_parameters.h>
#include <CGAL/Mesh_gradation/internal/error_messages.h>
#include <CGAL/Mesh_gradation/internal/exact_size_gradation.h>
#include <CGAL/Mesh_gradation/internal/parallel_for.h>
#include <CGAL/Mesh_gradation/internal/parallel_gradation.h>
#include <CGAL/Mesh_gradation/internal/per_axis_gradation.h>
#include <CGAL/Mesh_gradation/internal/sweep_traversal.h>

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
namespace internal {

template <bool Parallel, class Graph, class MetricMap, class NamedParameters>
class Metric_field_grading
{
public:
  typedef Graph_snapshot<Graph, NamedParameters, Parallel> Snapshot;
  static constexpr int D = Snapshot::dimension;
  typedef typename CGAL::internal_np::Lookup_named_param_def<internal_np::metric_kernel_t, NamedParameters,
                                                             Eigen_metric_kernel<double, D> >::type Kernel;
  typedef typename CGAL::internal_np::Lookup_named_param_def<internal_np::gradation_law_t, NamedParameters,
                                                             Seed_gradation_law<Kernel> >::type Law;
  typedef typename Law::Metric Metric;
  static_assert(Kernel::dimension == D,
                "grade_metric_field: the metric kernel's dimension must be that of the points");
  static_assert(std::is_convertible<typename boost::property_traits<MetricMap>::value_type, Metric>::value,
                "grade_metric_field: the metric map's values must convert to the kernel's Metric");
  static_assert(CGAL::parameters::is_default_parameter<NamedParameters,
                                                       internal_np::frozen_vertex_gradation_ratio_t>::value,
                "grade_metric_field: frozen_vertex_gradation_ratio is implemented for size fields only");

  /// Checks the parameters (a bad one is reported even on an empty graph) and
  /// takes the snapshot.
  Metric_field_grading(const Graph& g, MetricMap metrics, const NamedParameters& np, const char* function_name)
    : np_(np), metrics_(metrics), function_name_(function_name),
      gamma0_(checked_gradation_ratio(np, function_name)), settings_(checked_settings(np, function_name)),
      kernel_(CGAL::parameters::choose_parameter<Kernel>(
        CGAL::parameters::get_parameter(np, internal_np::metric_kernel))),
      law_(make_law(np, kernel_)), validate_(validation_enabled(np)),
      // Rows sorted only if the traversal runs (prepare()): the Dijkstra of
      // diagonal fields does not need them.
      snapshot_(g, np, function_name, Row_order::as_enumerated),
      visitor_parameter_(CGAL::parameters::get_parameter_reference(np, CGAL::internal_np::visitor))
  {}

  const Snapshot& snapshot() const { return snapshot_; }
  /// gamma0, checked.
  double gradation_ratio() const { return gamma0_; }
  const Kernel& kernel() const { return kernel_; }
  const Law& law() const { return law_; }
  const Gradation_settings& settings() const { return settings_; }
  /// Whether prepare() chose the exact per-axis path.
  bool per_axis() const { return per_axis_; }
  /// The tensors being graded by the traversal, by vertex number.
  std::vector<Metric>& metrics() { return values_; }
  /// The sizes being graded by the per-axis path.
  Axis_sizes<D>& axis_sizes() { return axes_; }
  /// One flag per vertex, or none: frozen vertices (read by prepare()).
  const std::vector<unsigned char>& frozen() const { return frozen_; }
  /// ln(gamma) per vertex with a vertex_gradation_ratio_map, else empty (read by prepare()).
  const std::vector<double>& log_ratios() const { return log_ratio_; }
  /// The changed vertices of `changed_vertices` (local regrading), or none.
  const std::vector<unsigned char>& initial_changes() const { return changed_; }

  /// The cap on edge visits. The literal law need not settle, and on random
  /// fields it does not: its default cap bounds the time a user waits for an
  /// answer that may not come.
  std::size_t visit_cap() const
  {
    const std::size_t m = snapshot_.graph.number_of_edges();
    const std::size_t default_cap =
      (std::max)(std::size_t(1000000), (settings_.never_coarser ? 1000 : 10) * m);
    return CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np_, internal_np::maximum_edge_visits),
                                              default_cap);
  }

  /// The report's counts of this graph, and the visitor's `on_started()`.
  Gradation_report start()
  {
    Gradation_report report;
    report.number_of_vertices = snapshot_.number_of_vertices();
    report.number_of_edges = snapshot_.graph.number_of_edges();
    visitor().on_started(report.number_of_vertices, report.number_of_edges);
    return report;
  }

  /// The input tensor of vertex i, read again from the caller's map, symmetric.
  Metric input_metric(std::size_t i) const { return symmetric(get(metrics_, snapshot_.vertices[i])); }

  /// Reads and checks every tensor before anything is written, on several
  /// threads in a parallel call (the map is only read). Returns whether the
  /// field may take the exact per-axis path: diagonal everywhere (section
  /// MGDiagonal), with a cap that lets it make its d visits per edge. Only
  /// the d sizes per vertex of such a field are kept; a field that is not
  /// diagonal at its first vertex takes no room for sizes. An error names the
  /// first bad vertex by number, whatever the threads.
  bool read_and_check()
  {
    const std::size_t n = snapshot_.number_of_vertices();
    const std::size_t m = snapshot_.graph.number_of_edges();
    const std::size_t none = axes_.none;
    std::array<double, D> first_sizes;
    bool per_axis = visit_cap() >= std::size_t(D) * m && law_grades_per_axis(kernel_, law_) && n > 0 &&
                    axes_.sizes_of(kernel_, symmetric(get(metrics_, snapshot_.vertices[0])), first_sizes);
    if(per_axis)
      axes_.resize(n);
    std::atomic<std::size_t> first_invalid(none), first_not_diagonal(none);
    for_each_range<Parallel>(validate_ || per_axis ? n : 0, [&](std::size_t begin, std::size_t end) {
      for(std::size_t i = begin; i < end && i < first_invalid.load(); ++i) {
        if(!validate_ && !(per_axis && i < first_not_diagonal.load()))
          break; // nothing left to do in this range
        const Metric M = get(metrics_, snapshot_.vertices[i]);
        if(validate_ && !kernel_.check(M).empty())
          keep_smallest(first_invalid, i);
        else if(per_axis && i < first_not_diagonal.load() && !axes_.set(i, kernel_, symmetric(M)))
          keep_smallest(first_not_diagonal, i);
      }
    });
    if(first_invalid != none)
      throw invalid_metric_error(first_invalid);
    return per_axis && first_not_diagonal == none;
  }

  /// Sets the path: the exact per-axis one if `per_axis` (read_and_check()
  /// must have allowed it), else the traversal, on the Hilbert numbering
  /// (section MGTraversal) and with the full tensors. Then reads the
  /// per-vertex maps by number.
  void prepare(bool per_axis)
  {
    per_axis_ = per_axis;
    const std::size_t n = snapshot_.number_of_vertices();
    if(!per_axis_) {
      axes_ = Axis_sizes<D>();
      // The traversal names edges by arc positions, in 32 bits.
      if(2 * snapshot_.graph.number_of_edges() > std::size_t((std::numeric_limits<std::uint32_t>::max)()))
        throw Invalid_input_error(std::string(function_name_) + ": more than 2^31 - 1 edges are not supported",
                                  "graph");
      snapshot_.renumber_along_hilbert_curve();
      values_.reserve(n);
      for(std::size_t i = 0; i < n; ++i)
        values_.push_back(input_metric(i));
    }
    frozen_ = frozen_flags(snapshot_, np_);
    changed_ = changed_flags(snapshot_, np_, function_name_);
    if constexpr(!CGAL::parameters::is_default_parameter<NamedParameters,
                                                         internal_np::vertex_gradation_ratio_t>::value)
      log_ratio_ = checked_vertex_log_ratios(
        snapshot_, CGAL::parameters::get_parameter(np_, internal_np::vertex_gradation_ratio), function_name_,
        validate_);
    if(!per_axis_) {
      edges_ = Edge_table(snapshot_.graph);
      if constexpr(!Parallel)
        orders_ = Sweep_orders<D>(snapshot_.graph);
    }
  }

  /// Grades from the vertices flagged in `changed` (empty: every vertex),
  /// with at most `cap` edge visits.
  Traversal_result grade(const std::vector<unsigned char>& changed, std::size_t cap)
  {
    const auto progress = [this](std::size_t visits, std::size_t queued) { visitor().on_progress(visits, queued); };
    const auto run = [&](const auto& rate) {
      if(per_axis_) {
        std::vector<unsigned char> seeds = changed;
        add_neighbours(snapshot_.graph, seeds);
        Traversal_result exact;
        exact.edge_visits = grade_per_axis<Parallel>(snapshot_.graph, snapshot_.blocks, rate, frozen_, seeds, axes_);
        visitor().on_progress(exact.edge_visits, 0);
        return exact;
      }
      const Traversal_input<Law, D, std::decay_t<decltype(rate)> > input{
        snapshot_.graph, edges_, law_, settings_, rate, frozen_, values_};
      if constexpr(Parallel)
        return run_sweep_traversal_in_parallel(input, snapshot_.blocks, changed, cap, progress);
      else
        return run_sweep_traversal(input, orders_, changed, cap, progress);
    };
    return log_ratio_.empty() ? run(Uniform_growth_rate{std::log(gamma0_)})
                              : run(Vertex_growth_rate{&log_ratio_});
  }

  /// Adds what `run` did to the report.
  static void record(const Traversal_result& run, Gradation_report& report)
  {
    report.converged = report.converged && run.converged;
    report.visit_cap_reached = report.visit_cap_reached || run.capped;
    report.stalled_edges += run.stalled_edges;
    report.cycling_edges += run.cycling_edges;
    report.edge_visits += run.edge_visits;
  }

  /// Never write garbage: a non-finite result is an error, with the map
  /// untouched. (Sizes spanning more than about 1e19 on one edge can make the
  /// tensor algebra fail.)
  void check_finite() const
  {
    const std::size_t n = snapshot_.number_of_vertices();
    const auto not_finite = [&](std::size_t i) { return per_axis_ ? !axes_.finite_metric(i) : !values_[i].allFinite(); };
    std::size_t i = first_index<Parallel>(n, not_finite);
    if(i == n)
      return;
    i = snapshot_.first_in_graph(i, not_finite);
    const auto& p = snapshot_.graph.position[i];
    const std::size_t number = snapshot_.number_in_graph(i);
    throw Invalid_input_error(std::string(function_name_) + ": the graded metric of " + describe_vertex(number, p) +
                                " is not finite: the tensor algebra failed on the sizes around it (too many orders"
                                " of magnitude apart); nothing was written",
                              "metrics", number, {p.begin(), p.end()});
  }

  /// The graded tensor of vertex i whose input is `input`.
  Metric graded_metric(std::size_t i, const Metric& input) const
  {
    return per_axis_ ? axes_.graded_metric(kernel_, input, i, settings_.change_tolerance) : values_[i];
  }

  /// Writes the tensors that changed into the caller's map (the input is read
  /// again rather than kept, 72 bytes per vertex: nothing has been written
  /// yet); in a parallel call without a visitor, on several threads. Returns
  /// how many it wrote.
  std::size_t commit()
  {
    auto& hooks = visitor();
    return commit_result<Parallel, NamedParameters>(snapshot_, [&](std::size_t i) {
      const Metric input = input_metric(i);
      const Metric graded = graded_metric(i, input);
      if(graded == input)
        return false;
      put(metrics_, snapshot_.vertices[i], graded);
      hooks.on_vertex_modified(snapshot_.vertices[i], input, graded);
      return true;
    });
  }

  /// The visitor's last hook.
  void finish(const Gradation_report& report) { visitor().on_finished(report); }

  /// The error for vertex `found` or an earlier bad one in the graph's order.
  Invalid_input_error invalid_metric_error(std::size_t found) const
  {
    const std::size_t i = snapshot_.first_in_graph(
      found, [&](std::size_t j) { return !kernel_.check(get(metrics_, snapshot_.vertices[j])).empty(); });
    const std::string problem = kernel_.check(get(metrics_, snapshot_.vertices[i]));
    if(problem.empty())
      return Invalid_input_error(std::string(function_name_) +
                                   ": the metric kernel's check() gave two answers for one tensor",
                                 "metric_kernel");
    const auto& p = snapshot_.graph.position[i];
    const std::size_t number = snapshot_.number_in_graph(i);
    return Invalid_input_error(std::string(function_name_) + ": the metric of " + describe_vertex(number, p) + " " +
                                 problem,
                               "metrics", number, {p.begin(), p.end()});
  }

private:
  static Metric symmetric(const Metric& M) { return M == M.transpose() ? M : Kernel::symmetrized(M); }

  static Gradation_settings checked_settings(const NamedParameters& np, const char* function_name)
  {
    Gradation_settings settings;
    settings.isotropy_tolerance = CGAL::parameters::choose_parameter(
      CGAL::parameters::get_parameter(np, internal_np::isotropy_tolerance), 1e-6);
    if(!(settings.isotropy_tolerance >= 1e-12 && settings.isotropy_tolerance <= 1e-5))
      throw Invalid_input_error(std::string(function_name) + ": isotropy_tolerance is " +
                                  describe_value(settings.isotropy_tolerance) + "; it must lie in [1e-12, 1e-5]",
                                "isotropy_tolerance");
    settings.never_coarser =
      CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, internal_np::never_coarser), true);
    return settings;
  }

  static Law make_law(const NamedParameters& np, const Kernel& kernel)
  {
    if constexpr(CGAL::parameters::is_default_parameter<NamedParameters, internal_np::gradation_law_t>::value)
      return Law(kernel);
    else
      return Law(CGAL::parameters::get_parameter(np, internal_np::gradation_law));
  }

  // The caller's visitor: a reference with `visitor(std::ref(v))`, else the
  // copy that the named parameters hold, kept here for the whole run.
  typedef decltype(CGAL::parameters::get_parameter_reference(std::declval<const NamedParameters&>(),
                                                             CGAL::internal_np::visitor)) Visitor_parameter;

  auto& visitor() { return visitor_or(visitor_parameter_, default_visitor_); }

  const NamedParameters& np_;
  MetricMap metrics_;
  const char* function_name_;
  const double gamma0_;
  const Gradation_settings settings_;
  const Kernel kernel_;
  const Law law_;
  const bool validate_;
  Snapshot snapshot_;
  Gradation_visitor_base default_visitor_;
  Visitor_parameter visitor_parameter_;
  bool per_axis_ = false;
  Axis_sizes<D> axes_;
  std::vector<Metric> values_;
  std::vector<unsigned char> frozen_, changed_;
  std::vector<double> log_ratio_;
  Edge_table edges_;
  Sweep_orders<D> orders_;
};

} // namespace internal
} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_INTERNAL_METRIC_FIELD_GRADING_H
