// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Benchmark of grade_metric_field() with the default (seed) law, on
//  - the structured tetrahedral cube of examples/Mesh_gradation/structured_cube_mesh.h with
//    the seed's example-1 tensor field diag(1/hx^2, 1/hy^2, 1/hz^2), and
//  - a Delaunay_triangulation_3 of uniform random points with randomly
//    rotated ellipsoids: h = 0.01 + 0.1 u, sizes (h, h(1 + 4u'), h(1 + 20u''))
//    along the axes of a random rotation (normalised Gaussian quaternion).
// For each gamma0 it times the full call on a fresh copy of the input field
// (median and min–max of --runs), reports edge visits per edge, modified
// vertices, convergence and peak memory, and for context times the scalar
// grade_size_field() on the isotropic min-size field of the same mesh
// (ratio tensor / scalar). See benchmark/README.md for the commands and the results.
//
// Usage: bench_metric_field [--mesh cube|delaunay|both] [--n 32,64,100]
//                           [--points 100000,1000000] [--gammas 1.5,2,3]
//                           [--runs R] [--scalar-runs S] [--seed S]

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
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace MG = CGAL::Mesh_gradation;
typedef Eigen::Matrix3d Metric;

// ---------------------------------------------------------------------------
// The Delaunay triangulation: each vertex carries its input number, and the
// maps read and write vectors by that number (negligible map cost).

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
// Measurement helpers (as in bench_size_field.cpp).

using namespace measurement;


// ---------------------------------------------------------------------------

struct Options
{
  std::string mesh = "both";
  std::vector<double> n{32, 64, 100};
  std::vector<double> points{100000, 1000000};
  std::vector<double> gammas{1.5, 2., 3.};
  int runs = 0;        // 0: 3 for a mesh of 1M vertices or more, 5 otherwise
  int scalar_runs = -1; // -1: as runs; 0 skips the scalar comparison
  unsigned seed = 20260101;
};

Options parse(int argc, char** argv)
{
  Options o;
  measurement::Command_line(argc, argv,
                            "[--mesh cube|delaunay|both] [--n 32,64,100] [--points 100000,1000000]\n"
                            "          [--gammas 1.5,2,3] [--runs R] [--scalar-runs S] [--seed S]\n"
                            "  --runs 0 (default): 3 runs for meshes of >= 1M vertices, 5 otherwise\n"
                            "  --scalar-runs: runs of the scalar grade_size_field (default: as --runs; 0 skips)")
    .choice("--mesh", o.mesh, {"cube", "delaunay", "both"})
    .option("--n", o.n)
    .option("--points", o.points)
    .option("--gammas", o.gammas)
    .option("--runs", o.runs)
    .option("--scalar-runs", o.scalar_runs)
    .option("--seed", o.seed)
    .parse()
    .require(o.runs >= 0, "--runs must not be negative")
    .require(std::all_of(o.n.begin(), o.n.end(), [](double n) { return n >= 1; }), "--n must be at least 1")
    .require(std::all_of(o.points.begin(), o.points.end(), [](double p) { return p >= 4; }),
             "--points must be at least 4");
  return o;
}

/// Runs every measurement on one mesh. `input` / `input_sizes` are the tensor
/// field and its isotropic min-size field, stored where `metrics` / `sizes`
/// expect them: `field` / `size_field` are the storage the maps work on.
template <class Mesh, class MetricMap, class SizeMap>
bool bench_mesh(const Mesh& mesh, const std::vector<Metric>& input, std::vector<Metric>& field, MetricMap metrics,
                const std::vector<double>& input_sizes, std::vector<double>& size_field, SizeMap sizes,
                const Options& o)
{
  bool ok = true;
  const int runs = o.runs > 0 ? o.runs : (input.size() >= 1000000 ? 3 : 5);
  const int scalar_runs = o.scalar_runs >= 0 ? o.scalar_runs : runs;

  // For context: the part of every call that builds the CSR snapshot (one construction).
  {
    typedef MG::parameters::Default_named_parameters NP;
    const auto start = Clock::now();
    const MG::internal::Graph_snapshot<Mesh, NP> snapshot(mesh, MG::parameters::default_values(), "bench");
    std::printf("snapshot (CSR) construction, included in every call below: %.0f ms (one run)\n\n",
                seconds_since(start) * 1e3);
  }

  std::printf("| gamma0 | grade_metric_field, ms | edge visits/edge | modified vertices | converged "
              "| extra peak MiB | grade_size_field (min size), ms | tensor / scalar |\n"
              "|---|---|---|---|---|---|---|---|\n");
  for(double gamma0 : o.gammas) {
    std::vector<double> times;
    MG::Gradation_report report, first;
    double extra = 0;
    for(int r = 0; r < runs; ++r) {
      field = input; // a fresh copy of the input field, not timed
      Memory_phase memory;
      const auto start = Clock::now();
      report = MG::grade_metric_field(mesh, metrics, MG::parameters::gradation_ratio(gamma0));
      times.push_back(seconds_since(start));
      extra = (std::max)(extra, memory.extra());
      if(r == 0)
        first = report;
      else if(report.edge_visits != first.edge_visits || report.modified_vertices != first.modified_vertices) {
        std::printf("ERROR: run %d differs from run 0 (the order is deterministic)\n", r);
        ok = false;
      }
    }
    ok = ok && report.converged;

    std::vector<double> scalar_times;
    for(int r = 0; r < scalar_runs; ++r) {
      size_field = input_sizes;
      const auto start = Clock::now();
      MG::grade_size_field(mesh, sizes, MG::parameters::gradation_ratio(gamma0));
      scalar_times.push_back(seconds_since(start));
    }
    const Timing t(times), s(scalar_times);
    std::string scalar = "–", ratio = "–";
    if(scalar_runs > 0) {
      char buffer[32];
      std::snprintf(buffer, sizeof buffer, "%.1f", t.median / s.median);
      scalar = s.str();
      ratio = buffer;
    }
    std::printf("| %g | %s | %.2f | %zu (%.1f%%) | %s | %.0f | %s | %s |\n", gamma0, t.str().c_str(),
                double(report.edge_visits) / double(report.number_of_edges), report.modified_vertices,
                100. * double(report.modified_vertices) / double(report.number_of_vertices),
                report.converged ? "yes" : "NO", extra, scalar.c_str(), ratio.c_str());
    std::fflush(stdout);
  }
  std::printf("\nprocess peak memory (VmHWM since the last reset) %.0f MiB, RSS now %.0f MiB\n\n",
              status_mib("VmHWM"), status_mib("VmRSS"));
  return ok;
}

bool bench_cube(int n, const Options& o)
{
  Memory_phase memory;
  const auto start = Clock::now();
  const Cube_mesh cube(n);
  std::vector<Metric> input;
  std::vector<double> input_sizes;
  input.reserve(cube.points.size());
  input_sizes.reserve(cube.points.size());
  for(const auto& p : cube.points) {
    const Eigen::Vector3d h = example_1_sizes(p);
    input.push_back(diagonal_metric(h));
    input_sizes.push_back(h.minCoeff());
  }
  const double build = seconds_since(start);
  std::printf("### Cube, n = %d (structured_cube_mesh.h), seed example-1 tensors\n\n", n);
  std::printf("%zu vertices; mesh and fields built in %.2f s (peak %.0f MiB)\n", cube.points.size(), build,
              memory.peak());

  std::vector<Metric> field = input;
  std::vector<double> size_field = input_sizes;
  const auto metrics = boost::make_iterator_property_map(field.begin(), boost::identity_property_map());
  const auto sizes = boost::make_iterator_property_map(size_field.begin(), boost::identity_property_map());
  return bench_mesh(cube, input, field, metrics, input_sizes, size_field, sizes, o);
}

bool bench_delaunay(std::size_t number_of_points, const Options& o)
{
  Memory_phase memory;
  const auto start = Clock::now();
  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> uniform(0, 1);
  std::normal_distribution<double> gaussian;
  std::vector<std::pair<K::Point_3, std::size_t> > points;
  points.reserve(number_of_points);
  for(std::size_t i = 0; i < number_of_points; ++i) {
    const double x = uniform(rng), y = uniform(rng), z = uniform(rng);
    points.emplace_back(K::Point_3(x, y, z), i);
  }
  // Randomly rotated ellipsoids, by input number.
  std::vector<Metric> input(number_of_points);
  std::vector<double> input_sizes(number_of_points);
  for(std::size_t i = 0; i < number_of_points; ++i) {
    const double h = 0.01 + 0.1 * uniform(rng);
    const double a = uniform(rng), b = uniform(rng);
    const Eigen::Vector3d size(h, h * (1 + 4 * a), h * (1 + 20 * b));
    const double qw = gaussian(rng), qx = gaussian(rng), qy = gaussian(rng), qz = gaussian(rng);
    const Metric R = Eigen::Quaterniond(qw, qx, qy, qz).normalized().toRotationMatrix();
    const Metric M = R * size.cwiseProduct(size).cwiseInverse().asDiagonal() * R.transpose();
    input[i] = 0.5 * (M + M.transpose());
    input_sizes[i] = h; // the smallest of the three sizes
  }
  const Delaunay dt(points.begin(), points.end());
  const double build = seconds_since(start);
  std::printf("### Delaunay_triangulation_3 of %zu uniform random points, rotated ellipsoids\n\n",
              number_of_points);
  std::printf("%zu vertices; triangulation and fields built in %.2f s (peak %.0f MiB)\n",
              std::size_t(dt.number_of_vertices()), build, memory.peak());

  std::vector<Metric> field = input;
  std::vector<double> size_field = input_sizes;
  return bench_mesh(dt, input, field, Info_map<Metric>{&field}, input_sizes, size_field,
                    Info_map<double>{&size_field}, o);
}

int main(int argc, char** argv)
{
  const Options o = parse(argc, argv);
  std::printf("bench_metric_field: seed law, default mode; gamma0 =");
  for(double g : o.gammas)
    std::printf(" %g", g);
  std::printf("; runs %s\n\n", o.runs > 0 ? std::to_string(o.runs).c_str() : "3 (>= 1M vertices) / 5");
  bool ok = true;
  if(o.mesh != "delaunay")
    for(double n : o.n)
      ok = bench_cube(int(n), o) && ok;
  if(o.mesh != "cube")
    for(double p : o.points)
      ok = bench_delaunay(std::size_t(p), o) && ok;
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
