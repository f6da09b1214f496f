// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The parallel traversal (CGAL::Parallel_tag) against the serial one, measured
// in the same run, on meshes of about a million vertices:
//  - the structured cube of examples/Mesh_gradation/structured_cube_mesh.h, n = 32..128,
//  - a Delaunay_triangulation_3 of uniform random points,
//  - a Mesh_3 mesh of a polyhedral domain (--mesh3 file.off),
// and three fields: the isotropic min-size field (grade_size_field), the
// seed's example 1 on the mesh's bounding box (a Mesh_3 mesh: its domain's)
// scaled to the unit cube, and randomly rotated ellipsoids (both
// grade_metric_field, seed law).
// The Delaunay and Mesh_3 meshes are copied into a plain edge list (points and
// vertex pairs, in the triangulation's vertex order, whose traits list the
// edges in parts) so that both runs time the gradation, not CGAL's traversal
// of a triangulation; the snapshot of the triangulation itself is timed apart.
//
// For each case: median (min–max) of --runs calls on a fresh copy of the
// field, serial and parallel, their ratio, edge visits per edge, modified
// vertices, extra peak memory; scalar results compared bit for bit with the
// serial ones; tensor results compared bit for bit between 1 thread and all
// threads (determinism), and checked for SPD and never coarser.
//
// Usage: bench_parallel [--n 32,64,100,128] [--points 1000000] [--mesh3 file.off]
//                       [--mesh3-size s] [--fields size,example1,ellipsoids]
//                       [--gamma 1.5] [--runs 5] [--seed S] [--heap cold|warm]
// --heap cold (the default) gives the heap's free pages back to the system
// before each timed call (malloc_trim) and measures its memory; --heap warm
// times the calls on the heap the earlier calls left, as in a loop that grades
// again and again, and measures the memory on one more, untimed, cold call.

#include "structured_cube_mesh.h"

#include "edge_list_mesh.h"
#include "command_line.h"
#include "measurement.h"
#include "mesh_3_of_polyhedron.h"
#include "random_fields.h"

#include <CGAL/Mesh_gradation.h>

#include <CGAL/Bbox_3.h>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <boost/property_map/property_map.hpp>
#include <boost/range/irange.hpp>

#include <tbb/task_arena.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <type_traits>
#include <unordered_map>
#include <utility>
#include <vector>

namespace MG = CGAL::Mesh_gradation;
typedef Eigen::Matrix3d Metric;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
using namespace measurement;

// ---------------------------------------------------------------------------

struct Options
{
  std::vector<double> n{32, 64, 100, 128};
  std::vector<double> points{1000000};
  std::string mesh3;
  double mesh3_size = 0.004;
  std::vector<std::string> fields{"size", "example1", "ellipsoids"};
  double gamma0 = 1.5;
  int runs = 5;
  unsigned seed = 20261214;
  bool warm_heap = false;
};

Options parse(int argc, char** argv)
{
  Options o;
  std::string heap = "cold";
  Command_line(argc, argv,
               "[--n 32,64,100,128] [--points 1000000] [--mesh3 file.off] [--mesh3-size s]\n"
               "          [--fields size,example1,ellipsoids] [--gamma 1.5] [--runs 5] [--seed S]\n"
               "          [--heap cold|warm]\n"
               "  --n 0 / --points 0: no cube / no Delaunay; --mesh3-size: Mesh_3's cell size,\n"
               "  relative to the domain's bounding-box diagonal")
    .option("--n", o.n)
    .option("--points", o.points)
    .option("--mesh3", o.mesh3)
    .option("--mesh3-size", o.mesh3_size)
    .option("--fields", o.fields)
    .option("--gamma", o.gamma0)
    .option("--runs", o.runs)
    .option("--seed", o.seed)
    .choice("--heap", heap, {"cold", "warm"})
    .parse()
    .require(o.gamma0 > 1, "--gamma must be greater than 1")
    .require(o.runs >= 1, "--runs must be at least 1")
    .require(o.mesh3_size > 0, "--mesh3-size must be positive")
    .require(std::all_of(o.fields.begin(), o.fields.end(),
                         [](const std::string& f) { return f == "size" || f == "example1" || f == "ellipsoids"; }),
             "--fields takes size, example1 and ellipsoids");
  o.warm_heap = heap == "warm";
  return o;
}

// ---------------------------------------------------------------------------
// Fields, by vertex number.

// The seed's example 1 on `frame` scaled to the unit cube.
template <class Point>
std::vector<Metric> example_1_field(const std::vector<Point>& points, const CGAL::Bbox_3& frame)
{
  std::vector<Metric> M;
  M.reserve(points.size());
  for(const Point& p : points) {
    double x[3];
    for(int i = 0; i < 3; ++i)
      x[i] = (CGAL::to_double(p[i]) - frame.min(i)) / (frame.max(i) - frame.min(i));
    M.push_back(diagonal_metric(example_1_sizes(Cube_mesh::Point(x[0], x[1], x[2]))));
  }
  return M;
}


std::vector<double> min_sizes(const std::vector<Metric>& M)
{
  std::vector<double> h(M.size());
  for(std::size_t i = 0; i < M.size(); ++i)
    h[i] = 1 / std::sqrt(Eigen::SelfAdjointEigenSolver<Metric>(M[i], Eigen::EigenvaluesOnly).eigenvalues()[2]);
  return h;
}

// ---------------------------------------------------------------------------

struct Side
{
  Timing time;
  MG::Gradation_report report;
  double extra_mib = 0;
};

/// Times `call(field)` on fresh copies of `input`; the last result stays in
/// `field`. On a cold heap each timed call is measured for memory; on a warm
/// heap, one more call is, untimed (Memory_phase gives the heap's free pages
/// back to the system first, and the next call then faults its pages in).
template <class Value, class Call>
Side time_runs(const std::vector<Value>& input, std::vector<Value>& field, int runs, bool warm_heap,
               const Call& call)
{
  Side side;
  std::vector<double> times;
  for(int r = 0; r < runs + (warm_heap ? 1 : 0); ++r) {
    field = input;
    if(warm_heap && r < runs) {
      const auto start = Clock::now();
      side.report = call();
      times.push_back(seconds_since(start));
      continue;
    }
    Memory_phase memory;
    const auto start = Clock::now();
    side.report = call();
    if(!warm_heap)
      times.push_back(seconds_since(start));
    side.extra_mib = (std::max)(side.extra_mib, memory.extra());
  }
  side.time = Timing(times);
  return side;
}

void print_row(const char* field, const Side& s, const Side& p, const std::string& check)
{
  const double m = double(s.report.number_of_edges);
  std::printf("| %s | %s | %s | **%.2f** | %.2f / %.2f | %zu / %zu | %.0f / %.0f | %s |\n", field,
              s.time.str().c_str(), p.time.str().c_str(), s.time.median / p.time.median,
              double(s.report.edge_visits) / m, double(p.report.edge_visits) / m, s.report.modified_vertices,
              p.report.modified_vertices, s.extra_mib, p.extra_mib, check.c_str());
  std::fflush(stdout);
}

/// Times the snapshot of `mesh` (its copy into compressed rows, which every
/// call takes first, with rows as enumerated), serial and parallel
/// alternating, --runs each.
template <class Mesh>
void print_snapshot_times(const Mesh& mesh, const char* what, const Options& o)
{
  const auto np = MG::parameters::gradation_ratio(o.gamma0);
  typedef std::decay_t<decltype(np)> NP;
  const auto as_enumerated = MG::internal::Row_order::as_enumerated;
  std::vector<double> serial, parallel;
  for(int r = 0; r < o.runs; ++r) {
    auto start = Clock::now();
    { const MG::internal::Graph_snapshot<Mesh, NP> snapshot(mesh, np, "bench_parallel", as_enumerated); }
    serial.push_back(seconds_since(start));
    start = Clock::now();
    { const MG::internal::Graph_snapshot<Mesh, NP, true> snapshot(mesh, np, "bench_parallel", as_enumerated); }
    parallel.push_back(seconds_since(start));
  }
  std::printf("%s: serial %s ms, parallel %s ms\n\n", what, Timing(serial).str().c_str(),
              Timing(parallel).str().c_str());
}

// `frame`: the box that example 1 is scaled from.
template <class Mesh, class Points>
bool bench_mesh(const Mesh& mesh, const Points& points, const CGAL::Bbox_3& frame, const Options& o)
{
  const std::size_t n = points.size();
  const auto identity = boost::typed_identity_property_map<std::size_t>();
  const auto np = MG::parameters::gradation_ratio(o.gamma0);
  print_snapshot_times(mesh, "the snapshot", o);
  std::printf("| field | serial, ms | parallel, ms | speed-up | visits/edge (serial / parallel) "
              "| modified vertices (s / p) | extra peak MiB (s / p) | check |\n"
              "|---|---|---|---|---|---|---|---|\n");
  bool ok = true;
  const std::vector<Metric> ellipsoids = ellipsoid_field(n, o.seed);
  for(const std::string& f : o.fields) {
    if(f == "size") {
      const std::vector<double> input = min_sizes(ellipsoids);
      std::vector<double> field, serial;
      const Side s = time_runs(input, field, o.runs, o.warm_heap, [&] {
        return MG::grade_size_field(mesh, boost::make_iterator_property_map(field.begin(), identity), np);
      });
      serial = field;
      const Side p = time_runs(input, field, o.runs, o.warm_heap, [&] {
        return MG::grade_size_field<CGAL::Parallel_tag>(mesh, boost::make_iterator_property_map(field.begin(), identity),
                                                        np);
      });
      const bool equal = field == serial;
      ok = ok && equal;
      print_row("min size (ellipsoids)", s, p, equal ? "equal bit for bit" : "**DIFFERENT**");
    } else {
      const std::vector<Metric> input = f == "example1" ? example_1_field(points, frame) : ellipsoids;
      std::vector<Metric> field;
      const Side s = time_runs(input, field, o.runs, o.warm_heap, [&] {
        return MG::grade_metric_field(mesh, boost::make_iterator_property_map(field.begin(), identity), np);
      });
      const std::vector<Metric> serial = field;
      const Side p = time_runs(input, field, o.runs, o.warm_heap, [&] {
        return MG::grade_metric_field<CGAL::Parallel_tag>(mesh, boost::make_iterator_property_map(field.begin(), identity),
                                                          np);
      });
      // Determinism: one thread gives the same tensors.
      std::vector<Metric> single = input;
      tbb::task_arena(1).execute([&] {
        MG::grade_metric_field<CGAL::Parallel_tag>(mesh, boost::make_iterator_property_map(single.begin(), identity), np);
      });
      std::size_t not_spd = 0, coarser = 0, differ = 0;
      for(std::size_t i = 0; i < n; ++i) {
        const Eigen::SelfAdjointEigenSolver<Metric> e(field[i], Eigen::EigenvaluesOnly);
        not_spd += !(field[i].allFinite() && e.eigenvalues()[0] > 0);
        // Never coarser: M_out - M_in >= 0, relative to M_in's largest eigenvalue.
        const double scale = Eigen::SelfAdjointEigenSolver<Metric>(input[i], Eigen::EigenvaluesOnly).eigenvalues()[2];
        coarser += Eigen::SelfAdjointEigenSolver<Metric>(field[i] - input[i], Eigen::EigenvaluesOnly).eigenvalues()[0] <
                   -1e-9 * scale;
        differ += !(field[i] == serial[i]);
      }
      const bool deterministic = single == field;
      ok = ok && deterministic && not_spd == 0 && coarser == 0 && p.report.converged;
      char check[160];
      std::snprintf(check, sizeof check, "%s; not SPD %zu, coarser %zu; %zu differ from serial",
                    deterministic ? "1 thread = 2 threads" : "**1 thread != 2 threads**", not_spd, coarser, differ);
      print_row(f == "example1" ? "seed example 1" : "rotated ellipsoids", s, p, check);
    }
  }
  std::printf("\n");
  return ok;
}

bool bench_cube(int n, const Options& o)
{
  const Cube_mesh cube(n);
  std::printf("### Cube, n = %d: %zu vertices, %zu blocks\n\n", n, cube.points.size(),
              MG::internal::Vertex_blocks::count_for(cube.points.size()));
  return bench_mesh(cube, cube.points, CGAL::bbox_3(cube.points.begin(), cube.points.end()), o);
}

bool bench_delaunay(std::size_t number_of_points, const Options& o)
{
  std::mt19937_64 rng(o.seed + 1);
  std::uniform_real_distribution<double> uniform(0, 1);
  std::vector<K::Point_3> points;
  for(std::size_t i = 0; i < number_of_points; ++i) {
    const double x = uniform(rng), y = uniform(rng), z = uniform(rng);
    points.emplace_back(x, y, z);
  }
  Edge_list_mesh mesh;
  {
    // Freed before the calls, as the temporary triangulation was before it was timed itself.
    const auto start = Clock::now();
    const CGAL::Delaunay_triangulation_3<K> dt(points.begin(), points.end());
    const double seconds = seconds_since(start);
    mesh = edge_list_of(dt);
    std::printf("### Delaunay_triangulation_3 of %zu random points: %zu edges, %zu blocks (built in %.1f s)\n\n",
                mesh.points.size(), mesh.edges.size(), MG::internal::Vertex_blocks::count_for(mesh.points.size()),
                seconds);
    print_snapshot_times(dt, "the snapshot of the triangulation itself (the calls below take the edge list)", o);
  }
  return bench_mesh(mesh, mesh.points, CGAL::bbox_3(mesh.points.begin(), mesh.points.end()), o);
}

bool bench_mesh_3(const Options& o)
{
  bool ok = true;
  const auto start = Clock::now();
  return mesh_3_of_polyhedron<CGAL::Parallel_tag>(o.mesh3, o.mesh3_size, [&](const auto& c3t3, const CGAL::Bbox_3& box) {
    const Edge_list_mesh mesh = edge_list_of(c3t3.triangulation());
    std::printf("### Mesh_3 of %s, cell size %g x diagonal: %zu vertices, %zu edges, %zu blocks (meshed in %.1f s)\n\n",
                o.mesh3.c_str(), o.mesh3_size, mesh.points.size(), mesh.edges.size(),
                MG::internal::Vertex_blocks::count_for(mesh.points.size()), seconds_since(start));
    // Example 1 is scaled from the domain's box, not the points': the
    // triangulation of a parallel Mesh_3 run may keep some of the far points it
    // inserts, which stretched the points' box and moved or emptied the slabs.
    const CGAL::Bbox_3 points_box = CGAL::bbox_3(mesh.points.begin(), mesh.points.end());
    const std::size_t outside = std::size_t(std::count_if(mesh.points.begin(), mesh.points.end(), [&](const auto& p) {
      return !CGAL::do_overlap(box, p.bbox());
    }));
    std::printf("vertices outside the domain's box: %zu; their box: [%g, %g] x [%g, %g] x [%g, %g]\n\n", outside,
                points_box.xmin(), points_box.xmax(), points_box.ymin(), points_box.ymax(), points_box.zmin(),
                points_box.zmax());
    print_snapshot_times(c3t3, "the snapshot of the complex itself (the calls below take the edge list)", o);
    ok = bench_mesh(mesh, mesh.points, box, o);
  }) && ok;
}

int main(int argc, char** argv)
{
  const Options o = parse(argc, argv);
  std::printf("bench_parallel: gamma0 %g, %d runs on a %s heap, %d threads available\n\n", o.gamma0, o.runs,
              o.warm_heap ? "warm" : "cold", tbb::this_task_arena::max_concurrency());
  bool ok = true;
  for(double n : o.n)
    if(n > 0)
      ok = bench_cube(int(n), o) && ok;
  for(double p : o.points)
    if(p > 0)
      ok = bench_delaunay(std::size_t(p), o) && ok;
  if(!o.mesh3.empty())
    ok = bench_mesh_3(o) && ok;
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
