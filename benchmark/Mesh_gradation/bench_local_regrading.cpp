// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Benchmark of local regrading, the named parameter `changed_vertices(range)`
// of grade_metric_field() and grade_size_field() (the seed's footnote 2):
// only the edges around the changed vertices start in the queue.
//
// Protocol per case and gamma0: the input field is graded fully once (the
// "graded field"); then a fraction (default 1%) of the vertices, drawn at
// random with a fixed seed, get new values: the first half 4x finer (metric
// x16, size x0.25), the other half 4x coarser (metric /16, size x4). From a
// fresh copy of that changed field (copy not timed) the program times
//  (a) a full grading, same parameters;
//  (b) a local regrading with `changed_vertices(changed)`;
//  (c) the fixed cost of a local call: `changed_vertices` with an empty range
//      (snapshot + reading and checking every value + the worklist's O(n + m)
//      set-up + the commit loop), and, inside it, the snapshot alone;
// and compares the results of (a) and (b).
//
// Cases:
//  - cube: the structured tetrahedral cube of examples/Mesh_gradation/structured_cube_mesh.h
//    with the seed's example-1 tensors (seed law), and the scalar example-1
//    field min(hx, hy, hz) with grade_size_field();
//  - delaunay: a Delaunay_triangulation_3 of uniform random points with
//    randomly rotated ellipsoids (the field of bench_metric_field.cpp), graded
//    with Physical_space_gradation_law.
//
// Usage: bench_local_regrading [--mesh cube|delaunay|both] [--n 100]
//                              [--points 1000000] [--gammas 1.5,2]
//                              [--fraction 0.01] [--pick random,ball]
//                              [--runs 3] [--seed S]
// --pick ball changes instead the k vertices nearest to a random vertex (a
// clustered change, as after a local remeshing), for comparison.

#include "structured_cube_mesh.h"

#include "command_line.h"
#include "measurement.h"

#include <CGAL/Mesh_gradation.h>
#include <CGAL/Mesh_gradation/Triangulation_3_graph_traits.h>
#include <CGAL/Mesh_gradation/internal/Graph_snapshot.h>

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <boost/property_map/property_map.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <random>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace MG = CGAL::Mesh_gradation;
typedef Eigen::Matrix3d Metric;
using namespace measurement;

// ---------------------------------------------------------------------------
// The Delaunay triangulation (as in bench_metric_field.cpp): each vertex
// carries its input number, and the map reads and writes a vector by it.

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Triangulation_vertex_base_with_info_3<std::size_t, K> Vb;
typedef CGAL::Triangulation_data_structure_3<Vb> Tds;
typedef CGAL::Delaunay_triangulation_3<K, Tds> Delaunay;

template <class Value>
struct Info_map
{
  typedef Delaunay::Vertex_handle key_type;
  typedef Value value_type;
  typedef Value& reference;
  typedef boost::read_write_property_map_tag category;
  std::vector<Value>* values;
  friend const Value& get(const Info_map& map, key_type v) { return (*map.values)[v->info()]; }
  friend void put(const Info_map& map, key_type v, const Value& x) { (*map.values)[v->info()] = x; }
};

// ---------------------------------------------------------------------------
// Finer / coarser by a factor 4 in size, and the relative difference of two values.

void change(Metric& M, bool finer) { M *= finer ? 16. : 1. / 16.; }
void change(double& h, bool finer) { h *= finer ? 0.25 : 4.; }
double relative_difference(const Metric& a, const Metric& b) { return (a - b).norm() / b.norm(); }
double relative_difference(double a, double b) { return std::abs(a - b) / b; }

// ---------------------------------------------------------------------------

struct Options
{
  std::string mesh = "both";
  int n = 100;
  std::size_t points = 1000000;
  std::vector<double> gammas{1.5, 2.};
  double fraction = 0.01;
  std::vector<std::string> picks{"random"};
  int runs = 3;
  unsigned seed = 20260101;
};

Options parse(int argc, char** argv)
{
  Options o;
  measurement::Command_line(argc, argv,
                            "[--mesh cube|delaunay|both] [--n 100] [--points 1000000] [--gammas 1.5,2]\n"
                            "          [--fraction 0.01] [--pick random,ball] [--runs 3] [--seed S]\n"
                            "  --pick: which vertices change: random (default) and/or ball (the nearest to a random vertex)")
    .choice("--mesh", o.mesh, {"cube", "delaunay", "both"})
    .option("--n", o.n)
    .option("--points", o.points)
    .option("--fraction", o.fraction)
    .option("--pick", o.picks)
    .option("--runs", o.runs)
    .option("--seed", o.seed)
    .option("--gammas", o.gammas)
    .parse()
    .require(o.n >= 1 && o.points >= 4 && o.runs >= 1, "--n and --runs must be at least 1, --points at least 4")
    .require(o.fraction > 0 && o.fraction <= 1, "--fraction must be in (0, 1]")
    .require(std::all_of(o.picks.begin(), o.picks.end(),
                         [](const std::string& p) { return p == "random" || p == "ball"; }),
             "--pick takes random and ball");
  return o;
}

bool ok = true; // exit status

void print_header()
{
  std::printf("| case | gamma0 | changed | full grading, ms | full: visits/edge, modified | local, ms "
              "| local: visits/edge, modified | local / full | empty range (fixed cost), ms | of which snapshot, ms "
              "| of which reading + checking values, ms | local vs full |\n"
              "|---|---|---|---|---|---|---|---|---|---|---|---|\n");
}

/// Times the full and the local regrading of `changed_field` (`graded` with
/// the values of the vertices `changed` changed) and compares them.
template <class Value, class Descriptor, class Grade, class Snapshot_time, class Check_time>
void bench_changes(const char* label, double gamma0, const char* pick, std::size_t k,
                   const std::vector<Value>& graded, const std::vector<Value>& changed_field,
                   const std::vector<Descriptor>& changed, std::vector<Value>& field, Grade& grade,
                   Snapshot_time& snapshot_time, Check_time& check_time, const Options& o)
{
  const std::size_t n = graded.size();
  const std::vector<Descriptor> none;

  // Times `runs` calls from fresh copies of the changed field; the report of every run must agree.
  const auto measure = [&](auto&& call, MG::Gradation_report& report) {
    std::vector<double> times;
    for(int r = 0; r < o.runs; ++r) {
      field = changed_field;
      const auto t0 = Clock::now();
      const MG::Gradation_report rr = call();
      times.push_back(seconds_since(t0));
      if(r > 0 && (rr.edge_visits != report.edge_visits || rr.modified_vertices != report.modified_vertices)) {
        std::printf("ERROR: %s: run %d differs from run 0\n", label, r);
        ok = false;
      }
      if(!rr.converged) {
        std::printf("ERROR: %s: a run did not converge\n", label);
        ok = false;
      }
      report = rr;
    }
    return Timing(times);
  };
  MG::Gradation_report full_report, local_report, empty_report;
  const Timing full = measure([&] { return grade(MG::parameters::default_values()); }, full_report);
  const std::vector<Value> full_result = field;
  const Timing local = measure([&] { return grade(MG::parameters::changed_vertices(changed)); }, local_report);
  const std::vector<Value> local_result = field;
  const Timing empty = measure([&] { return grade(MG::parameters::changed_vertices(none)); }, empty_report);
  if(empty_report.modified_vertices != 0 || empty_report.edge_visits != 0) {
    std::printf("ERROR: %s: an empty changed_vertices range did something\n", label);
    ok = false;
  }
  std::vector<double> snapshot_times, check_times;
  for(int r = 0; r < o.runs; ++r) {
    snapshot_times.push_back(snapshot_time());
    check_times.push_back(check_time());
  }
  const Timing snapshot(snapshot_times), checks(check_times);

  std::size_t differing = 0;
  double largest = 0;
  for(std::size_t i = 0; i < n; ++i)
    if(!(local_result[i] == full_result[i])) {
      ++differing;
      largest = (std::max)(largest, relative_difference(local_result[i], full_result[i]));
    }
  char comparison[96];
  if(differing == 0)
    std::snprintf(comparison, sizeof comparison, "identical");
  else
    std::snprintf(comparison, sizeof comparison, "%zu vertices differ, max rel. %.1e", differing, largest);

  const double m = double(full_report.number_of_edges);
  std::printf("| %s | %g | %s %zu (%.1f%%) | %s | %.2f, %zu | %s | %.4f, %zu | %.1f%% | %s | %s | %s | %s |\n",
              label, gamma0,
              pick, k, 100. * double(k) / double(n), full.str().c_str(), double(full_report.edge_visits) / m,
              full_report.modified_vertices, local.str().c_str(), double(local_report.edge_visits) / m,
              local_report.modified_vertices, 100. * local.median / full.median, empty.str().c_str(),
              snapshot.str().c_str(), checks.str().c_str(), comparison);
  std::fflush(stdout);
}

/// One case: `grade(np)` grades `field` (the storage behind the caller's map)
/// in place with the named parameters `np` added to the case's own;
/// `descriptor[i]` is the vertex whose value is `field[i]`.
template <class Value, class Descriptor, class Point, class Grade, class Snapshot_time, class Check_time>
void bench_case(const char* label, double gamma0, const std::vector<Value>& input, std::vector<Value>& field,
                const std::vector<Descriptor>& descriptor, const std::vector<Point>& position, Grade&& grade,
                Snapshot_time&& snapshot_time, Check_time&& check_time, const Options& o)
{
  const std::size_t n = input.size();
  // The graded field.
  field = input;
  auto start = Clock::now();
  const MG::Gradation_report initial = grade(MG::parameters::default_values());
  const double initial_seconds = seconds_since(start);
  std::printf("%s, gamma0 = %g: initial full grading %.0f ms, %.2f visits/edge, %zu modified%s\n", label, gamma0,
              initial_seconds * 1e3, double(initial.edge_visits) / double(initial.number_of_edges),
              initial.modified_vertices, initial.converged ? "" : " (NOT converged)");
  const std::vector<Value> graded = field;
  const std::size_t k = (std::max)(std::size_t(2), std::size_t(std::llround(o.fraction * double(n))));
  for(const std::string& pick : o.picks) {
    // Change k vertices of it: the first half finer, the other half coarser.
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::mt19937_64 rng(o.seed + 1);
    std::shuffle(order.begin(), order.end(), rng); // random: the first k
    if(pick == "ball") { // the k vertices nearest to a random vertex (ties by number)
      const Point centre = position[order[0]];
      const auto distance = [&](std::size_t i) {
        double d = 0;
        for(int c = 0; c < 3; ++c)
          d += (position[i][c] - centre[c]) * (position[i][c] - centre[c]);
        return d;
      };
      std::vector<std::pair<double, std::size_t> > by_distance(n);
      for(std::size_t i = 0; i < n; ++i)
        by_distance[i] = {distance(i), i};
      std::nth_element(by_distance.begin(), by_distance.begin() + std::ptrdiff_t(k - 1), by_distance.end());
      std::sort(by_distance.begin(), by_distance.begin() + std::ptrdiff_t(k));
      std::vector<std::size_t> ball(k);
      for(std::size_t j = 0; j < k; ++j)
        ball[j] = by_distance[j].second;
      std::shuffle(ball.begin(), ball.end(), rng); // finer and coarser mixed in the ball
      std::copy(ball.begin(), ball.end(), order.begin());
    }
    std::vector<Value> changed_field = graded;
    std::vector<Descriptor> changed;
    for(std::size_t j = 0; j < k; ++j) {
      change(changed_field[order[j]], j < k / 2);
      changed.push_back(descriptor[order[j]]);
    }
    bench_changes(label, gamma0, pick.c_str(), k, graded, changed_field, changed, field, grade, snapshot_time, check_time, o);
  }
}

/// Times one construction of the snapshot (CSR graph) that every call builds.
template <class Mesh>
double snapshot_seconds(const Mesh& mesh)
{
  typedef MG::parameters::Default_named_parameters NP;
  const auto start = Clock::now();
  const MG::internal::Graph_snapshot<Mesh, NP> snapshot(mesh, MG::parameters::default_values(), "bench",
                                                        MG::internal::Row_order::as_enumerated);
  const double t = seconds_since(start);
  if(snapshot.number_of_vertices() == 0)
    std::printf("(empty snapshot)\n");
  return t;
}

/// Times what every call does first with the values: read each through the
/// map and check it (for tensors as grade_metric_field does: finite,
/// symmetric, positive definite by an eigenvalue solve), in snapshot order.
template <class Descriptors, class Map>
double check_seconds(const Descriptors& vertices, Map map)
{
  const MG::Eigen_metric_kernel<double, 3> kernel;
  std::size_t bad = 0;
  const auto start = Clock::now();
  for(const auto& v : vertices) {
    const auto x = get(map, v);
    if constexpr(std::is_same<std::decay_t<decltype(x)>, Metric>::value) {
      if(!kernel.check(x).empty())
        ++bad;
    } else if(!(x > 0) || !std::isfinite(x))
      ++bad;
  }
  const double t = seconds_since(start);
  if(bad != 0)
    std::printf("ERROR: %zu invalid values\n", bad);
  return t;
}

void bench_cube(const Options& o)
{
  const auto start = Clock::now();
  const Cube_mesh cube(o.n);
  std::vector<Metric> input;
  std::vector<double> input_sizes;
  input.reserve(cube.points.size());
  input_sizes.reserve(cube.points.size());
  for(const auto& p : cube.points) {
    const Eigen::Vector3d h = example_1_sizes(p);
    input.push_back(diagonal_metric(h));
    input_sizes.push_back(h.minCoeff());
  }
  std::vector<std::size_t> descriptor(cube.points.size());
  std::iota(descriptor.begin(), descriptor.end(), std::size_t(0));
  std::printf("cube n = %d: %zu vertices; mesh and fields built in %.2f s\n\n", o.n, cube.points.size(),
              seconds_since(start));

  std::vector<Metric> field = input;
  std::vector<double> size_field = input_sizes;
  const auto metrics = boost::make_iterator_property_map(field.begin(), boost::identity_property_map());
  const auto sizes = boost::make_iterator_property_map(size_field.begin(), boost::identity_property_map());
  const auto snapshot = [&] { return snapshot_seconds(cube); };
  const auto check_metrics = [&] { return check_seconds(descriptor, metrics); };
  const auto check_sizes = [&] { return check_seconds(descriptor, sizes); };
  print_header();
  for(double gamma0 : o.gammas)
    bench_case("cube, metric, seed law", gamma0, input, field, descriptor, cube.points,
                          [&](const auto& np) {
                            return MG::grade_metric_field(cube, metrics, np.gradation_ratio(gamma0));
                          },
                          snapshot, check_metrics, o);
  for(double gamma0 : o.gammas)
    bench_case("cube, size field", gamma0, input_sizes, size_field, descriptor, cube.points,
                          [&](const auto& np) {
                            return MG::grade_size_field(cube, sizes, np.gradation_ratio(gamma0));
                          },
                          snapshot, check_sizes, o);
  std::printf("\nprocess peak memory %.0f MiB\n\n", status_mib("VmHWM"));
}

void bench_delaunay(const Options& o)
{
  const auto start = Clock::now();
  const std::size_t number_of_points = o.points;
  // The points and the rotated ellipsoids of bench_metric_field.cpp, same seed, same draws.
  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> uniform(0, 1);
  std::normal_distribution<double> gaussian;
  std::vector<std::pair<K::Point_3, std::size_t> > points;
  points.reserve(number_of_points);
  for(std::size_t i = 0; i < number_of_points; ++i) {
    const double x = uniform(rng), y = uniform(rng), z = uniform(rng);
    points.emplace_back(K::Point_3(x, y, z), i);
  }
  std::vector<Metric> input(number_of_points);
  for(std::size_t i = 0; i < number_of_points; ++i) {
    const double h = 0.01 + 0.1 * uniform(rng);
    const double a = uniform(rng), b = uniform(rng);
    const Eigen::Vector3d size(h, h * (1 + 4 * a), h * (1 + 20 * b));
    const double qw = gaussian(rng), qx = gaussian(rng), qy = gaussian(rng), qz = gaussian(rng);
    const Metric R = Eigen::Quaterniond(qw, qx, qy, qz).normalized().toRotationMatrix();
    const Metric M = R * size.cwiseProduct(size).cwiseInverse().asDiagonal() * R.transpose();
    input[i] = 0.5 * (M + M.transpose());
  }
  const Delaunay dt(points.begin(), points.end());
  // Duplicate points (none expected) would leave input numbers without a vertex.
  if(dt.number_of_vertices() != number_of_points) {
    std::printf("ERROR: %zu vertices for %zu points\n", std::size_t(dt.number_of_vertices()), number_of_points);
    ok = false;
    return;
  }
  std::vector<K::Point_3> position(number_of_points);
  for(const auto& p : points)
    position[p.second] = p.first;
  std::vector<Delaunay::Vertex_handle> descriptor(number_of_points);
  for(auto v = dt.finite_vertices_begin(); v != dt.finite_vertices_end(); ++v)
    descriptor[v->info()] = v;
  std::printf("Delaunay_triangulation_3 of %zu random points, rotated ellipsoids; built in %.2f s\n\n",
              number_of_points, seconds_since(start));

  std::vector<Metric> field = input;
  const Info_map<Metric> metrics{&field};
  const MG::Physical_space_gradation_law<MG::Eigen_metric_kernel<double, 3> > law;
  print_header();
  for(double gamma0 : o.gammas)
    bench_case("Delaunay, metric, physical law", gamma0, input, field, descriptor, position,
                         [&](const auto& np) {
                           return MG::grade_metric_field(dt, metrics, np.gradation_ratio(gamma0).gradation_law(law));
                         },
                         [&] { return snapshot_seconds(dt); },
                         [&] {
                           std::vector<Delaunay::Vertex_handle> order; // the snapshot's: the triangulation's
                           order.reserve(number_of_points);
                           for(auto v = dt.finite_vertices_begin(); v != dt.finite_vertices_end(); ++v)
                             order.push_back(v);
                           return check_seconds(order, metrics);
                         },
                         o);
  std::printf("\nprocess peak memory %.0f MiB\n\n", status_mib("VmHWM"));
}

int main(int argc, char** argv)
{
  const Options o = parse(argc, argv);
  std::printf("bench_local_regrading: %.2f%% of the vertices changed (half 4x finer, half 4x coarser); "
              "median (min–max) of %d runs; visits/edge = edge_visits / number_of_edges "
              "(arc visits for grade_size_field)\n\n",
              100. * o.fraction, o.runs);
  if(o.mesh != "delaunay")
    bench_cube(o);
  if(o.mesh != "cube")
    bench_delaunay(o);
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
