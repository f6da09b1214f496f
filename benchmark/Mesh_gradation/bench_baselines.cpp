// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The package against the two baselines of baselines.h (issue 6), measured in
// the same run, on the structured tetrahedral cube of
// examples/Mesh_gradation/structured_cube_mesh.h:
//  - tensors: the seed's example-1 field diag(1/hx^2, 1/hy^2, 1/hz^2), graded
//    with the default Seed_gradation_law (default settings);
//  - scalars: the isotropic min-size field min(hx, hy, hz).
// For each n and gamma0: times (median and min–max), edge visits per edge,
// sweeps, modified vertices, speed-ups, and the checks: scalar results of all
// three bit for bit equal (unique fixed point), largest tensor difference.
// Baselines run on the package's CSR snapshot; building it and their edge list
// is not in their times. The package is timed twice: the whole public call
// (snapshot + checks + traversal + commit) and its traversal alone on the same
// snapshot (internal::run_sweep_traversal / internal::grade_sizes_exactly), the
// like-for-like comparison with the baselines. On the diagonal field the call
// grades axis by axis (the exact solution of a unique fixed point, user manual
// section MGDiagonal), so "whole call" is that algorithm and "traversal" the
// first-in-first-out worklist it replaces there.
//
// Usage: bench_baselines [--n 32,64] [--gammas 1.5,2] [--runs 5]
//                        [--baseline-runs 5] [--max-sweeps 100000]
//                        [--field diagonal|rotated]
// (add 100 with --n 32,64,100: several minutes.) Exit status 1 if a check fails.

#include "structured_cube_mesh.h"

#include "baselines.h"
#include "command_line.h"
#include "measurement.h"

#include <CGAL/Mesh_gradation.h>
#include <CGAL/Mesh_gradation/internal/Graph_snapshot.h>
#include <CGAL/Mesh_gradation/internal/exact_size_gradation.h>
#include <CGAL/Mesh_gradation/internal/per_axis_gradation.h>
#include <CGAL/Mesh_gradation/internal/sweep_traversal.h>

#include <boost/property_map/property_map.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

namespace MG = CGAL::Mesh_gradation;
using namespace measurement;
typedef Eigen::Matrix3d Metric;
typedef MG::Eigen_metric_kernel<double, 3> Kernel;
typedef MG::Seed_gradation_law<Kernel> Law;

struct Options
{
  std::vector<double> n{32, 64};
  std::vector<double> gammas{1.5, 2.};
  int runs = 5;
  int baseline_runs = 5;
  std::size_t max_sweeps = 100000;
  bool rotated = false; // --field rotated: every tensor turned by the same rotation R
};

Options parse(int argc, char** argv)
{
  Options o;
  measurement::Command_line(argc, argv,
                            "[--n 32,64] [--gammas 1.5,2] [--runs 5] [--baseline-runs 5] [--max-sweeps 100000]\n"
                            "          [--field diagonal|rotated]")
    .option("--n", o.n)
    .option("--gammas", o.gammas)
    .option("--runs", o.runs)
    .option("--baseline-runs", o.baseline_runs)
    .option("--max-sweeps", o.max_sweeps)
    .custom("--field",
            [&o](const std::string& v) {
              o.rotated = v == "rotated";
              return v == "diagonal" || v == "rotated";
            })
    .parse()
    .require(o.runs >= 1 && o.baseline_runs >= 1 && o.max_sweeps >= 1, "--runs, --baseline-runs and --max-sweeps must be at least 1")
    .require(std::all_of(o.n.begin(), o.n.end(), [](double n) { return n >= 1; }), "--n must be at least 1")
    .require(std::all_of(o.gammas.begin(), o.gammas.end(), [](double g) { return g > 1; }), "--gammas must be greater than 1");
  return o;
}

bool failures = false;

void check(bool condition, const char* what)
{
  if(!condition) {
    std::printf("CHECK FAILED: %s\n", what);
    failures = true;
  }
}

/// Runs `f` on a fresh copy of `input` (copy not timed) `runs` times; the last result stays in `out`.
template <class Value, class F>
Timing time_runs(int runs, const std::vector<Value>& input, std::vector<Value>& out, F&& f)
{
  std::vector<double> times;
  for(int r = 0; r < runs; ++r) {
    out = input;
    const auto start = Clock::now();
    f(out);
    times.push_back(seconds_since(start));
  }
  return Timing(times);
}

double relative_difference(const Metric& a, const Metric& b) { return (a - b).norm() / b.norm(); }
double relative_difference(double a, double b) { return std::abs(a - b) / b; }

template <class Value>
double max_difference(const std::vector<Value>& a, const std::vector<Value>& b)
{
  double d = 0;
  for(std::size_t i = 0; i < a.size(); ++i)
    d = (std::max)(d, relative_difference(a[i], b[i]));
  return d;
}

template <class Value>
std::size_t modified(const std::vector<Value>& out, const std::vector<Value>& in)
{
  std::size_t c = 0;
  for(std::size_t i = 0; i < out.size(); ++i)
    c += out[i] != in[i] ? 1 : 0;
  return c;
}

std::string ratio(double a, double b)
{
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1f", a / b);
  return buffer;
}

void bench_cube(int n, const Options& o)
{
  const Cube_mesh cube(n);
  const std::size_t nv = cube.points.size();
  std::vector<Metric> input(nv);
  std::vector<double> input_sizes(nv);
  // --field rotated: R diag(1/h^2) R^T with one fixed R (0.7 rad about (1, 2, 3)): the
  // same field in a frame that is not the mesh's axes, so the decompositions do real work.
  const Metric R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  for(std::size_t i = 0; i < nv; ++i) {
    const Eigen::Vector3d h = example_1_sizes(cube.points[i]);
    if(o.rotated) {
      const Metric M = R * diagonal_metric(h) * R.transpose();
      input[i] = 0.5 * (M + M.transpose());
    } else
      input[i] = diagonal_metric(h);
    input_sizes[i] = h.minCoeff();
  }
  typedef MG::parameters::Default_named_parameters NP;
  MG::internal::Graph_snapshot<Cube_mesh, NP> snapshot(cube, MG::parameters::default_values(), "bench");
  snapshot.renumber_along_hilbert_curve(); // as the call does for the traversal
  const auto& g = snapshot.graph;
  const std::size_t m = g.number_of_edges();
  // Values by snapshot number.
  std::vector<Metric> snap_input(nv);
  std::vector<double> snap_sizes(nv);
  for(std::size_t i = 0; i < nv; ++i) {
    snap_input[i] = input[snapshot.vertices[i]];
    snap_sizes[i] = input_sizes[snapshot.vertices[i]];
  }
  const MG::internal::Edge_table table(g);
  const baseline::Edge_list edges(g);
  const Law law;
  const MG::Gradation_settings settings; // the defaults of grade_metric_field
  const std::vector<unsigned char> none;

  std::printf("### Cube n = %d: %zu vertices, %zu edges; %s example-1 tensors\n\n", n, nv, m,
              o.rotated ? "rotated" : "diagonal");
  std::vector<std::string> tensor_rows, scalar_rows;
  for(double gamma0 : o.gammas) {
    const double beta = std::log(gamma0);

    // ---- tensors
    std::vector<Metric> field, package, fifo, jacobi;
    MG::Gradation_report report;
    const Timing t_call = time_runs(o.runs, input, field, [&](std::vector<Metric>& f) {
      report = MG::grade_metric_field(cube, boost::make_iterator_property_map(f.begin(), boost::identity_property_map()),
                                      MG::parameters::gradation_ratio(gamma0));
    });
    MG::internal::Traversal_result worklist;
    const MG::internal::Uniform_growth_rate rate{beta};
    const Timing t_package = time_runs(o.runs, snap_input, package, [&](std::vector<Metric>& v) {
      const MG::internal::Traversal_input<Law, 3, MG::internal::Uniform_growth_rate> traversal{
        g, table, law, settings, rate, none, v};
      worklist = MG::internal::run_sweep_traversal(traversal, MG::internal::Sweep_orders<3>(g), none, 1000 * m,
                                                   [](std::size_t, std::size_t) {});
    });
    baseline::Result r_fifo, r_jacobi;
    const Timing t_fifo = time_runs(o.baseline_runs, snap_input, fifo, [&](std::vector<Metric>& v) {
      r_fifo = baseline::fifo_metric(g, edges, law, settings, beta, v, 1000 * m);
    });
    const Timing t_jacobi = time_runs(o.baseline_runs, snap_input, jacobi, [&](std::vector<Metric>& v) {
      r_jacobi = baseline::jacobi_metric(g, law, settings, beta, v, o.max_sweeps);
    });
    check(report.converged && worklist.converged && r_fifo.converged && r_jacobi.converged, "tensor convergence");
    double call_vs_traversal = 0;
    for(std::size_t i = 0; i < nv; ++i)
      call_vs_traversal = (std::max)(call_vs_traversal,
                                     relative_difference(field[snapshot.vertices[i]], package[i]));
    if(o.rotated) {
      check(report.edge_visits == worklist.edge_visits, "tensor: call and traversal visit counts");
      check(call_vs_traversal == 0, "tensor: the call writes the traversal's values");
    } else {
      // A diagonal field: the call grades it exactly, axis by axis (3 visits
      // per edge); the traversal reaches the same field within its tolerances.
      // Timed also on the prebuilt snapshot, like the baselines.
      check(report.edge_visits == 3 * m, "tensor: the call grades the diagonal field axis by axis");
      check(call_vs_traversal < 1e-5, "tensor: the call's exact field is the traversal's, to 1e-5");
      std::vector<Metric> axes;
      const Timing t_axes = time_runs(o.runs, snap_input, axes, [&](std::vector<Metric>& v) {
        const MG::Eigen_metric_kernel<double, 3> kernel;
        MG::internal::Axis_sizes<3> sizes;
        sizes.resize(v.size());
        for(std::size_t i = 0; i < v.size(); ++i)
          sizes.set(i, kernel, v[i]);
        const MG::internal::Vertex_blocks unused; // a sequential grading has no blocks
        MG::internal::grade_per_axis<false>(g, unused, MG::internal::Uniform_growth_rate{beta}, none, none, sizes);
        for(std::size_t i = 0; i < v.size(); ++i)
          v[i] = sizes.graded_metric(kernel, v[i], i, settings.change_tolerance);
      });
      double axes_vs_call = 0;
      for(std::size_t i = 0; i < nv; ++i)
        axes_vs_call = (std::max)(axes_vs_call, relative_difference(field[snapshot.vertices[i]], axes[i]));
      check(axes_vs_call == 0, "tensor: axis by axis on the snapshot gives the call's values");
      std::printf("diagonal field, n = %d, gamma0 = %g: axis by axis on the snapshot %s ms, (i) / that %s; "
                  "call against traversal, largest relative difference %.1e\n",
                  n, gamma0, t_axes.str().c_str(), ratio(t_fifo.median, t_axes.median).c_str(), call_vs_traversal);
    }
    const double d_fifo = max_difference(fifo, package), d_jacobi = max_difference(jacobi, package);
    char row[1024];
    std::snprintf(row, sizeof row,
                  "| %d | %g | %s | %s | %.2f | %zu | %s | %.2f | %.2f | %zu | %.1e | %s | %zu | %.2f | %.2f | %zu "
                  "| %.1e | %s / %s | %s / %s |",
                  n, gamma0, t_call.str().c_str(), t_package.str().c_str(),
                  double(worklist.edge_visits) / double(m), modified(package, snap_input), t_fifo.str().c_str(),
                  double(r_fifo.edge_visits) / double(m), double(r_fifo.changes) / double(nv),
                  modified(fifo, snap_input), d_fifo, t_jacobi.str().c_str(), r_jacobi.sweeps,
                  double(r_jacobi.edge_visits) / double(m), double(r_jacobi.changes) / double(nv),
                  modified(jacobi, snap_input), d_jacobi, ratio(t_fifo.median, t_package.median).c_str(),
                  ratio(t_fifo.median, t_call.median).c_str(), ratio(t_jacobi.median, t_package.median).c_str(),
                  ratio(t_jacobi.median, t_call.median).c_str());
    tensor_rows.push_back(row);
    std::printf("tensor %s\n", row);
    std::fflush(stdout);

    // ---- scalars
    std::vector<double> sizes, exact, sfifo, sjacobi;
    MG::Gradation_report sreport;
    const Timing s_call = time_runs(o.runs, input_sizes, sizes, [&](std::vector<double>& f) {
      sreport = MG::grade_size_field(cube, boost::make_iterator_property_map(f.begin(), boost::identity_property_map()),
                                     MG::parameters::gradation_ratio(gamma0));
    });
    std::size_t arcs = 0;
    const Timing s_package = time_runs(o.runs, snap_sizes, exact, [&](std::vector<double>& h) {
      arcs = MG::internal::grade_sizes_exactly(g, MG::internal::Uniform_growth_rate{beta}, none, h);
    });
    baseline::Result q_fifo, q_jacobi;
    const Timing s_fifo = time_runs(o.baseline_runs, snap_sizes, sfifo, [&](std::vector<double>& h) {
      q_fifo = baseline::fifo_size(g, edges, beta, h);
    });
    const Timing s_jacobi = time_runs(o.baseline_runs, snap_sizes, sjacobi, [&](std::vector<double>& h) {
      q_jacobi = baseline::jacobi_size(g, beta, h, o.max_sweeps);
    });
    check(q_jacobi.converged, "scalar Jacobi convergence");
    bool call_equal = true;
    for(std::size_t i = 0; i < nv; ++i)
      call_equal = call_equal && sizes[snapshot.vertices[i]] == exact[i];
    check(call_equal, "scalar: the call writes the Dijkstra's values");
    check(sfifo == exact, "scalar: FIFO equals Dijkstra bit for bit");
    check(sjacobi == exact, "scalar: Jacobi equals Dijkstra bit for bit");
    std::snprintf(row, sizeof row,
                  "| %d | %g | %s | %s | %.2f | %zu | %s | %.2f | %s | %zu | %.2f | %.1e / %.1e | %s / %s | %s / %s |",
                  n, gamma0, s_call.str().c_str(), s_package.str().c_str(), double(arcs) / double(m),
                  modified(exact, snap_sizes), s_fifo.str().c_str(), 2. * double(q_fifo.edge_visits) / double(m),
                  s_jacobi.str().c_str(), q_jacobi.sweeps, double(q_jacobi.edge_visits) / double(m),
                  max_difference(sfifo, exact), max_difference(sjacobi, exact),
                  ratio(s_fifo.median, s_package.median).c_str(), ratio(s_fifo.median, s_call.median).c_str(),
                  ratio(s_jacobi.median, s_package.median).c_str(), ratio(s_jacobi.median, s_call.median).c_str());
    scalar_rows.push_back(row);
    std::printf("scalar %s\n", row);
    std::fflush(stdout);
  }

  std::printf("\nTensors (seed law), ms, median (min–max); (i) = FIFO edge list, decompositions at every visit; "
              "(ii) = Jacobi sweeps; changes = new tensors computed (for (i) the same as the package's); "
              "differences: max over vertices of |M - M_package|_F / |M_package|_F\n\n");
  std::printf("| n | gamma0 | package, whole call | package, traversal | visits/edge | modified | (i) FIFO "
              "| (i) visits/edge | (i) changes/vertex | (i) modified | (i) max diff | (ii) Jacobi | (ii) sweeps "
              "| (ii) law calls/edge | (ii) changes/vertex | (ii) modified | (ii) max diff "
              "| speed-up (i) vs traversal / call | speed-up (ii) vs traversal / call |\n"
              "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for(const auto& r : tensor_rows)
    std::printf("%s\n", r.c_str());
  std::printf("\nScalars (min-size field), ms; arc relaxations per edge (Dijkstra: 2; FIFO: 2 per pop; "
              "Jacobi: 2 per sweep); differences relative to the Dijkstra\n\n");
  std::printf("| n | gamma0 | package, whole call | package, Dijkstra | relaxations/edge | modified | (i) FIFO "
              "| (i) relaxations/edge | (ii) Jacobi | (ii) sweeps | (ii) relaxations/edge | max diff (i) / (ii) "
              "| speed-up (i) vs Dijkstra / call | speed-up (ii) vs Dijkstra / call |\n"
              "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for(const auto& r : scalar_rows)
    std::printf("%s\n", r.c_str());
  std::printf("\n");
  std::fflush(stdout);
}

int main(int argc, char** argv)
{
  const Options o = parse(argc, argv);
  std::printf("bench_baselines: structured cube, seed example 1; runs %d (package), %d (baselines); gamma0 =",
              o.runs, o.baseline_runs);
  for(double g : o.gammas)
    std::printf(" %g", g);
  std::printf("\n\n");
  const auto start = Clock::now();
  for(double n : o.n)
    bench_cube(int(n), o);
  std::printf("total %.1f s; %s\n", seconds_since(start), failures ? "SOME CHECKS FAILED" : "all checks passed");
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
