// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Benchmark of grade_size_field() on the isotropic field of the seed paper's
// example 1, h = min(hx, hy, hz) with hx = 0.005 if |x - 0.5| <= 0.01 else
// 0.25, hy = 0.25, hz = 0.005 if |z - 0.5| <= 0.01 else 0.25, on
//  - the structured tetrahedral unit cube of structured_cube_mesh.h, as a
//    list of points and edges (edge_list_mesh.h: a user mesh type), and
//  - a Delaunay_triangulation_3 of uniform random points in the unit cube.
// For each gamma0 it measures the snapshot (CSR) construction, the full call,
// the Dijkstra alone on a prebuilt snapshot, and the paper's first-in
// first-out edge list on the same snapshot (the baseline), and checks that the
// two agree. See benchmark/README.md for the commands and the results.
//
// Usage: bench_size_field [--mesh cube|delaunay|both] [--n N] [--points P]
//                         [--runs R] [--baseline-runs B] [--gammas 1.5,2,3]
//                         [--seed S]

#include "structured_cube_mesh.h"

#include "command_line.h"
#include "edge_list_mesh.h"
#include "measurement.h"

#include <CGAL/Mesh_gradation.h>
#include <CGAL/Mesh_gradation/Triangulation_3_graph_traits.h>
#include <CGAL/Mesh_gradation/internal/Graph_snapshot.h>
#include <CGAL/Mesh_gradation/internal/exact_size_gradation.h>

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <boost/property_map/property_map.hpp>
#include <boost/range/irange.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point_3;
namespace MG = CGAL::Mesh_gradation;

// ---------------------------------------------------------------------------
// The Delaunay triangulation: each vertex carries its number in the input, and
// the size map reads and writes a vector by that number.

typedef CGAL::Triangulation_vertex_base_with_info_3<std::uint32_t, K> Vb;
typedef CGAL::Triangulation_data_structure_3<Vb> Tds;
typedef CGAL::Delaunay_triangulation_3<K, Tds> Delaunay;

struct Info_size_map
{
  typedef Delaunay::Vertex_handle key_type;
  typedef double value_type;
  typedef double& reference;
  typedef boost::read_write_property_map_tag category;
  std::vector<double>* sizes;
  friend double get(const Info_size_map& map, key_type v) { return (*map.sizes)[v->info()]; }
  friend void put(const Info_size_map& map, key_type v, double h) { (*map.sizes)[v->info()] = h; }
};

// ---------------------------------------------------------------------------
// The field of the seed paper's example 1.

double example_1_size(double x, double, double z)
{
  const double hx = std::abs(x - 0.5) <= 0.01 ? 0.005 : 0.25;
  const double hy = 0.25;
  const double hz = std::abs(z - 0.5) <= 0.01 ? 0.005 : 0.25;
  return (std::min)({hx, hy, hz});
}

// ---------------------------------------------------------------------------
// Measurement helpers.

using namespace measurement;

bool failures = false; // a check failed: exit status 1


// ---------------------------------------------------------------------------
// The baseline: the paper's first-in first-out edge list. Every edge starts in
// the queue; a popped edge is untagged first, then the per-edge law
// h_p = min(h_p, h_q + L ln(gamma0)) is applied both ways; when a vertex
// changes, each of its edges not already queued (O(1) tag) is queued again.
// It runs on the same CSR snapshot as the Dijkstra.

template <class EdgeGraph>
struct Fifo_edge_list
{
  std::vector<std::uint32_t> edge_source, edge_target; // the ends of each edge
  std::vector<double> edge_length;
  std::vector<std::uint32_t> arc_edge; // the edge of each arc (the CSR holds both directions)
  const EdgeGraph* graph;

  explicit Fifo_edge_list(const EdgeGraph& g) : graph(&g)
  {
    const std::size_t n = g.number_of_vertices();
    arc_edge.assign(g.number_of_arcs(), 0);
    for(std::size_t u = 0; u < n; ++u)
      for(std::size_t a = g.row_begin[u]; a < g.row_begin[u + 1]; ++a)
        if(u < g.arc_target[a]) {
          arc_edge[a] = std::uint32_t(edge_source.size());
          edge_source.push_back(std::uint32_t(u));
          edge_target.push_back(g.arc_target[a]);
          edge_length.push_back(g.length(u, g.arc_target[a]));
        }
    // The reverse arc v -> u (u < v) finds u in v's sorted row.
    for(std::size_t v = 0; v < n; ++v)
      for(std::size_t a = g.row_begin[v]; a < g.row_begin[v + 1]; ++a) {
        const std::uint32_t u = g.arc_target[a];
        if(u < v) {
          const auto first = g.arc_target.begin() + std::ptrdiff_t(g.row_begin[u]);
          const auto last = g.arc_target.begin() + std::ptrdiff_t(g.row_begin[u + 1]);
          arc_edge[a] = arc_edge[std::size_t(std::lower_bound(first, last, std::uint32_t(v)) -
                                             g.arc_target.begin())];
        }
      }
  }

  /// Grades h in place; returns the number of edges popped.
  std::size_t run(double log_ratio, std::vector<double>& h) const
  {
    const std::size_t m = edge_source.size();
    if(m == 0)
      return 0;
    std::vector<std::uint32_t> ring(m); // each edge is queued at most once: m slots suffice
    std::vector<unsigned char> queued(m, 1);
    for(std::size_t e = 0; e < m; ++e)
      ring[e] = std::uint32_t(e);
    std::size_t head = 0, count = m, pops = 0;
    const std::size_t* row = graph->row_begin.data();
    while(count != 0) {
      const std::uint32_t e = ring[head];
      head = head + 1 == m ? 0 : head + 1;
      --count;
      queued[e] = 0; // untagged before processing
      ++pops;
      const std::uint32_t p = edge_source[e], q = edge_target[e];
      const double c = edge_length[e] * log_ratio;
      std::uint32_t changed;
      if(h[q] + c < h[p]) {
        h[p] = h[q] + c;
        changed = p;
      } else if(h[p] + c < h[q]) {
        h[q] = h[p] + c;
        changed = q;
      } else {
        continue;
      }
      for(std::size_t a = row[changed]; a < row[changed + 1]; ++a) {
        const std::uint32_t f = arc_edge[a];
        if(!queued[f]) {
          queued[f] = 1;
          std::size_t tail = head + count;
          ring[tail >= m ? tail - m : tail] = f;
          ++count;
        }
      }
    }
    return pops;
  }
};

// ---------------------------------------------------------------------------

struct Options
{
  std::string mesh = "both";
  int n = 100;
  std::size_t points = 1000000;
  int runs = 5;
  int baseline_runs = 5;
  std::vector<double> gammas{1.5, 2., 3.};
  unsigned seed = 20260101;
};

Options parse(int argc, char** argv)
{
  Options o;
  measurement::Command_line(argc, argv,
                            "[--mesh cube|delaunay|both] [--n N] [--points P] [--runs R]\n"
                            "          [--baseline-runs B] [--gammas 1.5,2,3] [--seed S]\n"
                            "  defaults: --mesh both --n 100 --points 1000000 --runs 5 --baseline-runs 5")
    .choice("--mesh", o.mesh, {"cube", "delaunay", "both"})
    .option("--n", o.n)
    .option("--points", o.points)
    .option("--runs", o.runs)
    .option("--baseline-runs", o.baseline_runs)
    .option("--seed", o.seed)
    .option("--gammas", o.gammas)
    .parse()
    .require(o.n >= 1 && o.points >= 4 && o.runs >= 1 && o.baseline_runs >= 0,
             "--n and --runs must be at least 1, --points at least 4, --baseline-runs not negative");
  return o;
}

struct Row
{
  double gamma0;
  Timing full, dijkstra, baseline;
  double visits_per_edge, baseline_pops_per_edge;
  std::size_t modified;
  double max_relative_difference, max_bound_excess;
  double full_extra_mib, dijkstra_extra_mib, baseline_extra_mib;
};

/// Runs every measurement on one mesh. `input` is the field in the mesh's own
/// vertex order, `sizes` a size map over `field` (the caller's storage),
/// `snapshot_field` the same field in snapshot order.
template <class Mesh, class SizeMap>
void bench_mesh(const std::string& title, const Mesh& mesh, const std::vector<double>& input,
                std::vector<double>& field, SizeMap sizes, const Options& o, double build_seconds,
                double build_peak_mib)
{
  typedef MG::parameters::Default_named_parameters NP;
  typedef MG::internal::Graph_snapshot<Mesh, NP> Snapshot;
  const char* name = "bench";

  // Snapshot: median of the runs, with its rows as grade_size_field() takes
  // them (as enumerated). The one kept has sorted rows: the baseline's edge
  // list below finds each arc's edge by a binary search in its row.
  std::vector<double> snapshot_times;
  double snapshot_extra = 0;
  for(int r = 0; r < o.runs; ++r) {
    Memory_phase memory;
    const auto start = Clock::now();
    Snapshot s(mesh, MG::parameters::default_values(), name, MG::internal::Row_order::as_enumerated);
    snapshot_times.push_back(seconds_since(start));
    snapshot_extra = (std::max)(snapshot_extra, memory.extra());
  }
  const Snapshot snapshot(mesh, MG::parameters::default_values(), name);
  const auto& graph = snapshot.graph;
  const std::size_t nv = graph.number_of_vertices(), ne = graph.number_of_edges();
  const double snapshot_mib =
    (double(graph.row_begin.capacity()) * sizeof(std::size_t) +
     double(graph.arc_target.capacity()) * sizeof(std::uint32_t) +
     double(graph.position.capacity()) * sizeof(graph.position[0]) +
     double(snapshot.vertices.capacity()) * sizeof(snapshot.vertices[0])) / (1024. * 1024.);

  std::vector<double> snapshot_input(nv);
  for(std::size_t i = 0; i < nv; ++i) {
    const auto& p = graph.position[i];
    snapshot_input[i] = example_1_size(p[0], p[1], p[2]);
  }

  Memory_phase baseline_setup_memory;
  const auto start = Clock::now();
  const Fifo_edge_list<std::decay_t<decltype(graph)> > baseline(graph);
  const double baseline_setup = seconds_since(start);
  const double baseline_setup_extra = baseline_setup_memory.extra();

  std::vector<Row> rows;
  for(double gamma0 : o.gammas) {
    Row row;
    row.gamma0 = gamma0;
    const double log_ratio = std::log(gamma0);

    // The full call, on a fresh copy of the caller's field each time.
    std::vector<double> times;
    MG::Gradation_report report;
    {
      Memory_phase memory;
      for(int r = 0; r < o.runs; ++r) {
        field = input;
        const auto t0 = Clock::now();
        report = MG::grade_size_field(mesh, sizes, MG::parameters::gradation_ratio(gamma0));
        times.push_back(seconds_since(t0));
      }
      row.full_extra_mib = memory.extra();
    }
    row.full = Timing(times);
    row.visits_per_edge = double(report.edge_visits) / double(report.number_of_edges);
    row.modified = report.modified_vertices;

    // The Dijkstra alone on the prebuilt snapshot.
    times.clear();
    std::vector<double> exact;
    const std::vector<unsigned char> no_frozen;
    {
      Memory_phase memory;
      for(int r = 0; r < o.runs; ++r) {
        exact = snapshot_input;
        const auto t0 = Clock::now();
        MG::internal::grade_sizes_exactly(graph, MG::internal::Uniform_growth_rate{log_ratio},
                                          no_frozen, exact);
        times.push_back(seconds_since(t0));
      }
      row.dijkstra_extra_mib = memory.extra();
    }
    row.dijkstra = Timing(times);

    // The full call wrote the same values (its snapshot numbers vertices alike).
    std::size_t mismatches = 0;
    for(std::size_t i = 0; i < nv; ++i)
      if(get(sizes, snapshot.vertices[i]) != exact[i])
        ++mismatches;
    if(mismatches != 0) {
      std::printf("ERROR: the full call and the Dijkstra differ at %zu vertices\n", mismatches);
      failures = true;
    }

    // The bound on every arc: h(v) <= h(u) + L ln(gamma0).
    row.max_bound_excess = 0;
    for(std::size_t u = 0; u < nv; ++u)
      for(std::size_t a = graph.row_begin[u]; a < graph.row_begin[u + 1]; ++a) {
        const double excess = exact[graph.arc_target[a]] - (exact[u] + graph.length(u, graph.arc_target[a]) * log_ratio);
        row.max_bound_excess = (std::max)(row.max_bound_excess, excess / exact[u]);
      }

    // The baseline.
    times.clear();
    std::vector<double> fifo;
    std::size_t pops = 0;
    {
      Memory_phase memory;
      for(int r = 0; r < o.baseline_runs; ++r) {
        fifo = snapshot_input;
        const auto t0 = Clock::now();
        pops = baseline.run(log_ratio, fifo);
        times.push_back(seconds_since(t0));
      }
      row.baseline_extra_mib = memory.extra();
    }
    row.baseline = Timing(times);
    row.baseline_pops_per_edge = double(pops) / double(ne);
    row.max_relative_difference = 0;
    if(o.baseline_runs > 0)
      for(std::size_t i = 0; i < nv; ++i)
        row.max_relative_difference = (std::max)(row.max_relative_difference,
                                                 std::abs(fifo[i] - exact[i]) / exact[i]);
    if(row.max_relative_difference > 1e-12 || row.max_bound_excess > 1e-12)
      failures = true;
    rows.push_back(row);
    std::fflush(stdout);
  }

  // Report.
  std::printf("\n### %s\n\n", title.c_str());
  std::printf("%zu vertices, %zu edges; mesh built in %.2f s (peak %.0f MiB); "
              "snapshot (CSR) %.0f MiB\n\n", nv, ne, build_seconds, build_peak_mib, snapshot_mib);
  std::printf("snapshot time: %s ms (median (min–max) of %zu); extra peak memory %.0f MiB\n",
              Timing(snapshot_times).str().c_str(), snapshot_times.size(), snapshot_extra);
  std::printf("baseline setup (edge list from the snapshot, not in its times): %.1f ms, "
              "extra peak %.0f MiB\n\n", baseline_setup * 1e3, baseline_setup_extra);
  std::printf("| gamma0 | full call, ms | Dijkstra only, ms | edge_visits/edge | modified vertices |"
              " extra peak MiB (call / Dijkstra) |\n");
  std::printf("|---|---|---|---|---|---|\n");
  for(const Row& r : rows)
    std::printf("| %g | %s | %s | %.2f | %zu (%.1f%%) | %.0f / %.0f |\n", r.gamma0, r.full.str().c_str(),
                r.dijkstra.str().c_str(), r.visits_per_edge, r.modified, 100. * double(r.modified) / double(nv),
                r.full_extra_mib, r.dijkstra_extra_mib);
  if(o.baseline_runs > 0) {
    std::printf("\n| gamma0 | FIFO edge list, ms | edge pops/edge | arc relaxations/edge |"
                " speed-up (FIFO / Dijkstra) | max rel. difference | max bound excess | extra peak MiB |\n");
    std::printf("|---|---|---|---|---|---|---|---|\n");
    for(const Row& r : rows)
      std::printf("| %g | %s | %.2f | %.2f | %.1f | %.1e %s | %.1e | %.0f |\n", r.gamma0,
                  r.baseline.str().c_str(), r.baseline_pops_per_edge, 2 * r.baseline_pops_per_edge,
                  r.baseline.median / r.dijkstra.median, r.max_relative_difference,
                  r.max_relative_difference <= 1e-12 ? "(ok)" : "(FAIL)", r.max_bound_excess,
                  r.baseline_extra_mib);
  }
  std::printf("\nprocess peak memory (VmHWM since the last reset) %.0f MiB, RSS now %.0f MiB\n",
              status_mib("VmHWM"), status_mib("VmRSS"));
  std::fflush(stdout);
}

void bench_cube(const Options& o)
{
  Memory_phase memory;
  const auto start = Clock::now();
  const Edge_list_mesh mesh = edge_list_of_numbered(Cube_mesh(o.n));
  const double build = seconds_since(start);
  const double build_peak = memory.peak();
  std::vector<double> input(mesh.points.size());
  for(std::size_t i = 0; i < input.size(); ++i) {
    const Point_3& p = mesh.points[i];
    input[i] = example_1_size(p.x(), p.y(), p.z());
  }
  std::vector<double> field = input;
  bench_mesh("Cube, n = " + std::to_string(o.n) + " (edge list, Kuhn split)", mesh, input, field,
             boost::make_iterator_property_map(field.begin(), boost::typed_identity_property_map<std::size_t>()),
             o, build, build_peak);
}

void bench_delaunay(const Options& o)
{
  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> unit(0., 1.);
  std::vector<std::pair<Point_3, std::uint32_t> > points;
  points.reserve(o.points);
  for(std::size_t i = 0; i < o.points; ++i) {
    const double x = unit(rng), y = unit(rng), z = unit(rng);
    points.emplace_back(Point_3(x, y, z), std::uint32_t(i));
  }
  Memory_phase memory;
  const auto start = Clock::now();
  const Delaunay dt(points.begin(), points.end());
  const double build = seconds_since(start);
  const double build_peak = memory.peak();
  std::vector<double> input(o.points);
  for(const auto& p : points)
    input[p.second] = example_1_size(p.first.x(), p.first.y(), p.first.z());
  std::vector<std::pair<Point_3, std::uint32_t> >().swap(points);
  std::vector<double> field = input;
  bench_mesh("Delaunay_triangulation_3 of " + std::to_string(dt.number_of_vertices()) +
               " uniform random points",
             dt, input, field, Info_size_map{&field}, o, build, build_peak);
}

int main(int argc, char** argv)
{
  const Options o = parse(argc, argv);
#if defined(__GLIBC__)
  // Large blocks come from and go back to the system at once, as in a program
  // that grades once: per-phase peaks are then meaningful, and each run pays
  // for touching fresh memory instead of reusing the previous run's pages.
  mallopt(M_MMAP_THRESHOLD, 1 << 20);
#endif
  std::printf("bench_size_field: runs %d, baseline runs %d, gamma0 =", o.runs, o.baseline_runs);
  for(double g : o.gammas)
    std::printf(" %g", g);
  std::printf("\n");
  if(o.mesh == "cube" || o.mesh == "both")
    bench_cube(o);
  if(o.mesh == "delaunay" || o.mesh == "both")
    bench_delaunay(o);
  return failures ? 1 : 0;
}
