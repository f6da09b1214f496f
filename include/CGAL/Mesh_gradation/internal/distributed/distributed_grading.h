// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The distributed run (user manual, section MGDistributed): each process
// grades its part as a sequential call does, then the processes exchange the
// values of the vertices they share and merge them (the smaller size; for
// tensors the intersection of the copies, in process order), and the parts
// are graded again from the vertices that the merge changed, until no merge
// changes anything on any process.

#ifndef CGAL_MESH_GRADATION_INTERNAL_DISTRIBUTED_DISTRIBUTED_GRADING_H
#define CGAL_MESH_GRADATION_INTERNAL_DISTRIBUTED_DISTRIBUTED_GRADING_H

#include <CGAL/Mesh_gradation/Gradation_graph_traits.h>
#include <CGAL/Mesh_gradation/Gradation_report.h>
#include <CGAL/Mesh_gradation/Invalid_input_error.h>
#include <CGAL/Mesh_gradation/internal/Metric_field_grading.h>
#include <CGAL/Mesh_gradation/internal/Size_field_grading.h>
#include <CGAL/Mesh_gradation/internal/distributed/Vertex_copies.h>
#include <CGAL/Mesh_gradation/internal/distributed/collective_errors.h>
#include <CGAL/Mesh_gradation/internal/distributed/mpi_exchange.h>
#include <CGAL/Mesh_gradation/internal/error_messages.h>
#include <CGAL/Mesh_gradation/parameters.h>

#include <boost/mpi/communicator.hpp>
#include <boost/property_map/property_map.hpp>

#include <array>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace CGAL {
namespace Mesh_gradation {
namespace internal {
namespace distributed {

/// What every distributed call resolves first: the communicator, the id map,
/// and how an error names a vertex.
template <class Graph, class NamedParameters>
struct Distributed_call
{
  static_assert(!CGAL::parameters::is_default_parameter<NamedParameters, internal_np::vertex_global_id_t>::value,
                "a call with communicator() needs vertex_global_id_map(): the global id of each vertex");
  static_assert(CGAL::parameters::is_default_parameter<NamedParameters,
                                                       internal_np::frozen_vertex_gradation_ratio_t>::value,
                "frozen_vertex_gradation_ratio is not implemented for distributed runs");
  typedef std::decay_t<decltype(CGAL::parameters::get_parameter(std::declval<const NamedParameters&>(),
                                                                internal_np::vertex_global_id))> Id_map;

  const Graph& g;
  boost::mpi::communicator world;
  MPI_Comm comm;
  Id_map ids;
  int rank, processes;

  Distributed_call(const Graph& graph, const NamedParameters& np)
    : g(graph), world(CGAL::parameters::get_parameter(np, internal_np::communicator)), comm(world),
      ids(CGAL::parameters::get_parameter(np, internal_np::vertex_global_id)), rank(world.rank()),
      processes(world.size())
  {}

  std::string where() const
  {
    return "process " + std::to_string(rank) + " of " + std::to_string(processes);
  }

  /// Runs `step()` collectively (collective_errors.h); an error that names
  /// a vertex by its number in this part's graph names it by its global id too.
  template <class Step>
  void collectively(const Step& step) const
  {
    distributed::collectively(comm, step, [this](std::size_t number, Failure& f) {
      const std::string local = "vertex " + std::to_string(number) + " ";
      std::string global = "the vertex of process " + std::to_string(rank) + " of " + std::to_string(processes);
      std::size_t k = 0;
      for(const auto& v : Gradation_graph_traits<Graph>::vertices(g))
        if(k++ == number) {
          try {
            const std::uint64_t id = std::uint64_t(get(ids, v));
            global = "vertex with global id " + std::to_string(id) + " (" + where() + ", its vertex " +
                     std::to_string(number) + ") ";
            f.vertex = id;
          } catch(...) {
            global = "vertex " + std::to_string(number) + " of " + where() + " ";
          }
          break;
        }
      const std::size_t at = f.message.find(local);
      if(at != std::string::npos)
        f.message.replace(at, local.size(), global);
      else
        f.message += " (" + global + ")";
    });
  }

  /// The global id of each vertex of a snapshot, checked: readable, not the
  /// value reserved for none, distinct on this process. A local step; sets
  /// `by_id` to the vertices in increasing id.
  template <class Snapshot>
  std::vector<std::uint64_t> global_ids(const Snapshot& s, const char* function_name,
                                        std::vector<std::uint32_t>& by_id) const
  {
    const std::size_t n = s.number_of_vertices();
    std::vector<std::uint64_t> id(n);
    const auto missing = [&](std::size_t i, const std::string& why) {
      const auto& p = s.graph.position[i];
      return Invalid_input_error(std::string(function_name) + ": " + describe_vertex(s.number_in_graph(i), p) +
                                   " has no global id in vertex_global_id_map (" + why + ")",
                                 "vertex_global_id_map", s.number_in_graph(i), {p.begin(), p.end()});
    };
    for(std::size_t i = 0; i < n; ++i) {
      try {
        id[i] = std::uint64_t(get(ids, s.vertices[i]));
      } catch(const std::exception& e) {
        throw missing(i, std::string("reading it threw: ") + e.what());
      }
      if(id[i] == (std::numeric_limits<std::uint64_t>::max)())
        throw missing(i, "its value is 2^64 - 1, which stands for none");
    }
    by_id = order_by_id(id);
    for(std::size_t k = 1; k < n; ++k)
      if(id[by_id[k]] == id[by_id[k - 1]]) {
        // The first two of the vertices with this id, in the graph's order.
        std::vector<std::size_t> same{by_id[k - 1]};
        for(std::size_t j = k; j < n && id[by_id[j]] == id[by_id[k]]; ++j)
          same.push_back(by_id[j]);
        std::sort(same.begin(), same.end(),
                  [&](std::size_t a, std::size_t b) { return s.number_in_graph(a) < s.number_in_graph(b); });
        const std::size_t first = same[0], second = same[1];
        const auto& p = s.graph.position[second];
        throw Invalid_input_error(
          std::string(function_name) + ": " + describe_vertex(s.number_in_graph(second), p) + " and " +
            describe_vertex(s.number_in_graph(first), s.graph.position[first]) + " have the same global id " +
            std::to_string(id[second]) + " in vertex_global_id_map; the ids on one process must be distinct" +
            (id[second] == 0 ? " (reading a missing key of an associative map gives 0)" : ""),
          "vertex_global_id_map", s.number_in_graph(second), {p.begin(), p.end()});
      }
    return id;
  }

  /// Collective: every process must grade with the same gamma0.
  void check_same_ratio(double gamma0, const char* function_name) const
  {
    double range[2] = {gamma0, -gamma0}, all[2];
    MPI_Allreduce(range, all, 2, MPI_DOUBLE, MPI_MIN, comm);
    if(all[0] != -all[1])
      throw Invalid_input_error(std::string(function_name) + ": gradation_ratio differs between processes (from " +
                                  describe_value(all[0]) + " to " + describe_value(-all[1]) +
                                  "); every process must pass the same parameters",
                                "gradation_ratio");
  }

  /// Exchanges `value(i)` of the shared vertices with the neighbours: the
  /// values of the copies, by neighbour, in the order of `c.shared`.
  template <class T, class Value>
  std::vector<std::vector<T> > exchange(const Vertex_copies& c, const Value& value, std::uint64_t& bytes) const
  {
    std::vector<std::vector<T> > out(c.neighbours.size()), in(c.neighbours.size());
    for(std::size_t k = 0; k < c.neighbours.size(); ++k) {
      out[k].reserve(c.shared[k].size());
      for(const std::uint32_t i : c.shared[k])
        out[k].push_back(value(i));
      in[k].resize(c.shared[k].size());
    }
    bytes += exchange_with(comm, c.neighbours, out, in);
    return in;
  }

  /// Checks that the copies of every shared vertex agree on `record(i)` (its
  /// point and input, as bytes); `explain(i, mine, theirs, process)` throws
  /// the error for a pair that does not. Collective.
  template <class Record, class Make, class Explain>
  void check_copies(const Vertex_copies& c, const Make& record, const Explain& explain) const
  {
    std::uint64_t bytes = 0;
    const std::vector<std::vector<Record> > theirs = exchange<Record>(c, record, bytes);
    collectively([&] {
      for(std::size_t k = 0; k < c.neighbours.size(); ++k)
        for(std::size_t j = 0; j < c.shared[k].size(); ++j) {
          const Record mine = record(c.shared[k][j]);
          if(std::memcmp(&mine, &theirs[k][j], sizeof(Record)) != 0)
            explain(c.shared[k][j], mine, theirs[k][j], c.neighbours[k]);
        }
    });
  }
};

template <class T>
bool same_bits(const T& a, const T& b)
{
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

/// The per-vertex input that copies must share, as bytes: the point, the
/// value, the vertex ratio and the frozen flag.
template <int D, int Values>
struct Copy_record
{
  std::array<double, D> point;
  std::array<double, Values> value;
  double log_ratio;
  double frozen;
};

/// The error for copies that differ.
template <int D, int Values, class Snapshot>
[[noreturn]] void throw_copies_differ(const Snapshot& s, std::size_t i, const Copy_record<D, Values>& mine,
                                      const Copy_record<D, Values>& theirs, int process, int rank,
                                      const char* function_name, const char* value_parameter)
{
  const auto& p = s.graph.position[i];
  std::string what, parameter;
  if(std::memcmp(&mine.point, &theirs.point, sizeof mine.point) != 0) {
    what = "its point is (";
    for(int d = 0; d < D; ++d)
      what += (d ? ", " : "") + describe_value(theirs.point[std::size_t(d)]);
    what += ") there";
    parameter = "vertex_point_map";
  } else if(std::memcmp(&mine.value, &theirs.value, sizeof mine.value) != 0) {
    what = Values == 1 ? "its size is " + describe_value(theirs.value[0]) + " there, " +
                           describe_value(mine.value[0]) + " here"
                       : std::string("its input metric differs");
    parameter = value_parameter;
  } else if(mine.log_ratio != theirs.log_ratio) {
    what = "its gradation ratio differs";
    parameter = "vertex_gradation_ratio_map";
  } else {
    what = "it is frozen on one process only";
    parameter = "vertex_is_frozen_map";
  }
  throw Invalid_input_error(std::string(function_name) + ": the copies of " + describe_vertex(s.number_in_graph(i), p) +
                              " differ between process " + std::to_string(rank) + " and process " +
                              std::to_string(process) + ": " + what +
                              "; copies of a vertex must have the same point and the same input",
                            parameter, s.number_in_graph(i), {p.begin(), p.end()});
}

template <int D, int Values, class Snapshot, class Value>
Copy_record<D, Values> copy_record(const Snapshot& s, std::size_t i, const Value& value,
                                   const std::vector<double>& log_ratio, const std::vector<unsigned char>& frozen)
{
  Copy_record<D, Values> r;
  std::memset(&r, 0, sizeof r);
  r.point = s.graph.position[i];
  r.value = value;
  r.log_ratio = log_ratio.empty() ? 0. : log_ratio[i];
  r.frozen = !frozen.empty() && frozen[i] ? 1. : 0.;
  return r;
}

/// The report of the whole mesh, the same on every process: vertices and edges
/// counted once, modified vertices counted once (at the lowest process that
/// holds them), visits summed.
inline void make_global(MPI_Comm comm, Gradation_report& report, std::uint64_t owned_modified,
                        std::uint64_t distinct_ids, std::uint64_t distinct_edges)
{
  const std::vector<std::uint64_t> sums = sum_over_processes(
    comm, {owned_modified, distinct_ids, report.edge_visits, report.stalled_edges, report.converged ? 0u : 1u,
           report.visit_cap_reached ? 1u : 0u, report.exchanged_bytes, report.cycling_edges});
  report.modified_vertices = std::size_t(sums[0]);
  report.number_of_vertices = std::size_t(sums[1]);
  report.number_of_edges = std::size_t(distinct_edges);
  report.edge_visits = std::size_t(sums[2]);
  report.stalled_edges = std::size_t(sums[3]);
  report.converged = sums[4] == 0;
  report.visit_cap_reached = sums[5] != 0;
  report.exchanged_bytes = std::size_t(sums[6]);
  report.cycling_edges = std::size_t(sums[7]);
}

template <class ConcurrencyTag, class Graph, class SizeMap, class NamedParameters>
Gradation_report grade_sizes(const Graph& g, SizeMap sizes, const NamedParameters& np)
{
  constexpr const char* function_name = "CGAL::Mesh_gradation::grade_size_field";
  typedef Size_field_grading<parallel_traversal<ConcurrencyTag>(), Graph, SizeMap, NamedParameters> Grading;
  constexpr int D = Grading::Snapshot::dimension;
  const Distributed_call<Graph, NamedParameters> call(g, np);

  std::optional<Grading> grading;
  std::vector<std::uint64_t> id;
  std::vector<std::uint32_t> by_id;
  call.collectively([&] {
    grading.emplace(g, sizes, np, function_name);
    id = call.global_ids(grading->snapshot(), function_name, by_id);
  });
  call.check_same_ratio(grading->gradation_ratio(), function_name);
  const auto& s = grading->snapshot();
  const Vertex_copies copies = find_vertex_copies(call.comm, id, by_id);
  const std::uint64_t edges = count_distinct_edges(call.comm, s.graph, id, copies);
  std::vector<double>& h = grading->sizes();
  typedef Copy_record<D, 1> Record;
  call.template check_copies<Record>(
    copies,
    [&](std::size_t i) {
      return copy_record<D, 1>(s, i, std::array<double, 1>{grading->input_size(i)}, grading->log_ratios(),
                               grading->frozen());
    },
    [&](std::size_t i, const Record& mine, const Record& theirs, int q) {
      throw_copies_differ(s, i, mine, theirs, q, call.rank, function_name, "sizes");
    });

  Gradation_report report = grading->start();
  std::vector<unsigned char> seeds = grading->initial_seeds();
  for(;;) {
    report.edge_visits += grading->grade(seeds);
    ++report.exchange_rounds;
    const auto theirs = call.template exchange<double>(copies, [&](std::size_t i) { return h[i]; },
                                                       report.exchanged_bytes);
    seeds.assign(h.size(), 0);
    bool lowered = false;
    for(std::size_t k = 0; k < copies.neighbours.size(); ++k)
      for(std::size_t j = 0; j < copies.shared[k].size(); ++j) {
        const std::uint32_t i = copies.shared[k][j];
        if(theirs[k][j] < h[i]) {
          h[i] = theirs[k][j];
          seeds[i] = 1;
          lowered = true;
        }
      }
    if(!any_of_processes(call.comm, lowered))
      break;
  }

  std::uint64_t owned_modified = 0;
  for(std::size_t i = 0; i < h.size(); ++i)
    owned_modified += copies.owned[i] && h[i] != grading->input_size(i) ? 1 : 0;
  grading->commit();
  make_global(call.comm, report, owned_modified, copies.ids_at_home, edges);
  grading->finish(report);
  return report;
}

template <class ConcurrencyTag, class Graph, class MetricMap, class NamedParameters>
Gradation_report grade_metrics(const Graph& g, MetricMap metrics, const NamedParameters& np)
{
  constexpr const char* function_name = "CGAL::Mesh_gradation::grade_metric_field";
  typedef Metric_field_grading<parallel_traversal<ConcurrencyTag>(), Graph, MetricMap, NamedParameters> Grading;
  typedef typename Grading::Metric Metric;
  constexpr int D = Grading::D;
  typedef std::array<double, std::size_t(D * D)> Entries;
  const auto entries = [](const Metric& M) {
    Entries e;
    for(int a = 0; a < D; ++a)
      for(int b = 0; b < D; ++b)
        e[std::size_t(a * D + b)] = double(M(a, b));
    return e;
  };
  const Distributed_call<Graph, NamedParameters> call(g, np);

  std::optional<Grading> grading;
  bool per_axis = false;
  call.collectively([&] {
    grading.emplace(g, metrics, np, function_name);
    per_axis = grading->read_and_check() || grading->snapshot().number_of_vertices() == 0;
  });
  call.check_same_ratio(grading->gradation_ratio(), function_name);
  // One path for all: the exact per-axis path only if every part is diagonal.
  per_axis = all_of_processes(call.comm, per_axis);
  std::vector<std::uint64_t> id;
  std::vector<std::uint32_t> by_id;
  call.collectively([&] {
    grading->prepare(per_axis);
    id = call.global_ids(grading->snapshot(), function_name, by_id);
  });
  const auto& s = grading->snapshot();
  const Vertex_copies copies = find_vertex_copies(call.comm, id, by_id);
  const std::uint64_t edges = count_distinct_edges(call.comm, s.graph, id, copies);
  typedef Copy_record<D, D * D> Record;
  call.template check_copies<Record>(
    copies,
    [&](std::size_t i) {
      return copy_record<D, D * D>(s, i, entries(grading->input_metric(i)), grading->log_ratios(),
                                   grading->frozen());
    },
    [&](std::size_t i, const Record& mine, const Record& theirs, int q) {
      throw_copies_differ(s, i, mine, theirs, q, call.rank, function_name, "metrics");
    });

  Gradation_report report = grading->start();
  std::vector<unsigned char> changed = grading->initial_changes();
  const std::size_t cap = grading->visit_cap();
  std::vector<Metric>& values = grading->metrics();
  auto& axes = grading->axis_sizes();
  for(;;) {
    const Traversal_result run =
      grading->grade(changed, cap > report.edge_visits ? cap - report.edge_visits : 0);
    Grading::record(run, report);
    ++report.exchange_rounds;
    changed.assign(s.number_of_vertices(), 0);
    bool merged = false;
    if(per_axis) {
      // Each axis is a size field: the smaller size, exactly as for sizes.
      typedef std::array<double, std::size_t(D)> Sizes;
      const auto theirs = call.template exchange<Sizes>(
        copies,
        [&](std::size_t i) {
          Sizes h;
          for(int k = 0; k < D; ++k)
            h[std::size_t(k)] = axes.size[std::size_t(k)][i];
          return h;
        },
        report.exchanged_bytes);
      for(std::size_t k = 0; k < copies.neighbours.size(); ++k)
        for(std::size_t j = 0; j < copies.shared[k].size(); ++j) {
          const std::uint32_t i = copies.shared[k][j];
          for(int d = 0; d < D; ++d)
            if(theirs[k][j][std::size_t(d)] < axes.size[std::size_t(d)][i]) {
              axes.size[std::size_t(d)][i] = theirs[k][j][std::size_t(d)];
              changed[i] = 1;
              merged = true;
            }
        }
    } else {
      const auto theirs = call.template exchange<Entries>(copies, [&](std::size_t i) { return entries(values[i]); },
                                                          report.exchanged_bytes);
      // The intersection of all copies, in process order: the same bits on
      // every process. Copies that are equal already are left as they are.
      for(std::size_t v = 0; v < copies.shared_vertices.size(); ++v) {
        const std::uint32_t i = copies.shared_vertices[v];
        const Entries mine = entries(values[i]);
        bool all_equal = true;
        for(std::size_t c = copies.copy_begin[v]; c < copies.copy_begin[v + 1]; ++c)
          all_equal = all_equal && same_bits(theirs[copies.copy[c].first][copies.copy[c].second], mine);
        if(all_equal)
          continue;
        const auto metric_of = [&](const Entries& e) {
          Metric M = values[i];
          for(int a = 0; a < D; ++a)
            for(int b = 0; b < D; ++b)
              M(a, b) = e[std::size_t(a * D + b)];
          return M;
        };
        std::optional<Metric> merged_metric;
        const auto add = [&](const Metric& M) {
          merged_metric = merged_metric ? grading->kernel().intersect(*merged_metric, M) : M;
        };
        bool mine_added = false;
        for(std::size_t c = copies.copy_begin[v]; c < copies.copy_begin[v + 1]; ++c) {
          const auto [k, j] = copies.copy[c];
          if(!mine_added && copies.neighbours[k] > call.rank) {
            add(values[i]);
            mine_added = true;
          }
          add(metric_of(theirs[k][j]));
        }
        if(!mine_added)
          add(values[i]);
        if(!same_bits(entries(*merged_metric), mine)) {
          values[i] = *merged_metric;
          changed[i] = 1;
          merged = true;
        }
      }
    }
    // A run that reached its cap stops; the copies are equal all the same.
    if(!any_of_processes(call.comm, merged) || any_of_processes(call.comm, run.capped))
      break;
  }

  call.collectively([&] { grading->check_finite(); });
  std::uint64_t owned_modified = 0;
  for(std::size_t i = 0; i < s.number_of_vertices(); ++i)
    if(copies.owned[i]) {
      const Metric input = grading->input_metric(i);
      owned_modified += same_bits(entries(grading->graded_metric(i, input)), entries(input)) ? 0 : 1;
    }
  grading->commit();
  make_global(call.comm, report, owned_modified, copies.ids_at_home, edges);
  grading->finish(report);
  return report;
}

} // namespace distributed

template <class ConcurrencyTag, class Graph, class SizeMap, class NamedParameters>
Gradation_report grade_size_field_distributed(const Graph& g, SizeMap sizes, const NamedParameters& np)
{
  return distributed::grade_sizes<ConcurrencyTag>(g, sizes, np);
}

template <class ConcurrencyTag, class Graph, class MetricMap, class NamedParameters>
Gradation_report grade_metric_field_distributed(const Graph& g, MetricMap metrics, const NamedParameters& np)
{
  return distributed::grade_metrics<ConcurrencyTag>(g, metrics, np);
}

} // namespace internal
} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_INTERNAL_DISTRIBUTED_DISTRIBUTED_GRADING_H
