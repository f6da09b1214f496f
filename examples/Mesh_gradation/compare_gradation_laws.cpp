// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Compares the per-edge gradation laws on the same fields and backgrounds:
// the seed law of Li, Remacle, Chevaugeon and Shephard (the default), and the
// span-and-intersect laws of Alauzet (2010) in physical, metric and mixed space.
// Fields: the seed's example 1 on a structured cube, the seed's pipes boundary
// layer on a Mesh_3 background, and the UGAWG polar-1 field on the cube; then
// two fields that are already graded, on which every change is spurious.
// The edge measure c(e) is read along the edge: the metric-space law bounds it
// by construction, while the seed and physical-space laws bound the sizes along
// principal directions, so c(e) can stay large after them where strongly
// anisotropic neighbours have different frames.
//
// Usage: compare_gradation_laws [--full]   (--full: 50^3 cube instead of 20^3)

#include "pipes_domain.h"
#include "structured_cube_mesh.h"

#include <CGAL/Mesh_gradation.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <map>
#include <utility>
#include <vector>

namespace MG = CGAL::Mesh_gradation;
typedef MG::Eigen_metric_kernel<double, 3> K3;
typedef Eigen::Matrix3d Metric;
typedef Eigen::Vector3d Vector;

namespace {

const K3 kernel;

// What the measurements need of a background mesh. Metrics are stored by vertex number.
struct Background
{
  std::vector<Vector> points;
  std::vector<std::pair<std::size_t, std::size_t> > edges;
  std::vector<double> volumes; // control volume of each vertex
};

// The four laws, each with the name it is printed under.
template <class Function>
void for_each_law(Function&& f)
{
  f("seed", MG::Seed_gradation_law<K3>());
  f("physical", MG::Physical_space_gradation_law<K3>());
  f("metric", MG::Metric_space_gradation_law<K3>());
  f("mixed 1/8", MG::Mixed_space_gradation_law<K3>(0.125));
}

// ---------------------------------------------------------------- measures

// Metric complexity, sum of sqrt(det M) times the control volume: a predictor of the element count.
double complexity(const Background& bg, const std::vector<Metric>& M)
{
  double c = 0;
  for(std::size_t v = 0; v < M.size(); ++v)
    c += std::sqrt(M[v].determinant()) * bg.volumes[v];
  return c;
}

// The largest c(e) = exp(|h_p(u) - h_q(u)| / L) over the edges, with u the
// edge's unit direction: the paper's measure, read along the edge itself.
double largest_edge_measure(const Background& bg, const std::vector<Metric>& M)
{
  double largest = 0;
  for(const auto& [p, q] : bg.edges) {
    const Vector e = bg.points[q] - bg.points[p];
    const double L = e.norm();
    const Vector u = e / L;
    largest = std::max(largest, std::abs(kernel.directional_size(M[p], u) - kernel.directional_size(M[q], u)) / L);
  }
  return std::exp(largest);
}

struct Changes
{
  double retention_mean = 0, retention_min = 0; // R_out / R_in
  double drift_mean = 0, drift_max = 0;         // degrees
  double largest_relative_change = 0;           // of a directional size
};

// How the output differs from the input, over the modified vertices.
Changes compare(const std::vector<Metric>& in, const std::vector<Metric>& out)
{
  Changes c;
  c.retention_min = std::numeric_limits<double>::infinity();
  std::size_t retained = 0, drifted = 0;
  for(std::size_t v = 0; v < in.size(); ++v) {
    if(in[v] == out[v])
      continue;
    const auto a = kernel.decompose(in[v]), b = kernel.decompose(out[v]); // sizes decreasing
    // Retention only where there was anisotropy to retain.
    if(a.aspect_ratio() > 1.1) {
      const double r = b.aspect_ratio() / a.aspect_ratio();
      c.retention_mean += r;
      c.retention_min = std::min(c.retention_min, r);
      ++retained;
    }
    // The direction of the smallest size is only defined where that size is
    // distinct: this also excludes aspect ratios of 1.1 or less.
    if(a.sizes[1] / a.sizes[2] > 1.1 && b.sizes[1] / b.sizes[2] > 1.1) {
      const double cosine = std::min(1., std::abs(a.frame.col(2).dot(b.frame.col(2))));
      const double degrees = std::acos(cosine) * 180 / CGAL_PI;
      c.drift_mean += degrees;
      c.drift_max = std::max(c.drift_max, degrees);
      ++drifted;
    }
    // h_out(w) / h_in(w) over all directions w spans the eigenvalues mu of
    // M_in^-1/2 M_out M_in^-1/2 as mu^-1/2.
    const Metric root_inverse = a.frame * a.sizes.asDiagonal() * a.frame.transpose();
    Eigen::SelfAdjointEigenSolver<Metric> s(root_inverse * out[v] * root_inverse, Eigen::EigenvaluesOnly);
    for(int i = 0; i < 3; ++i)
      c.largest_relative_change = std::max(c.largest_relative_change, std::abs(1 / std::sqrt(s.eigenvalues()[i]) - 1));
  }
  c.retention_mean = retained ? c.retention_mean / double(retained) : std::nan("");
  if(!retained)
    c.retention_min = std::nan("");
  c.drift_mean = drifted ? c.drift_mean / double(drifted) : std::nan("");
  if(!drifted)
    c.drift_max = std::nan("");
  return c;
}

// ---------------------------------------------------------------- runs

struct Run
{
  std::vector<Metric> metrics;
  MG::Gradation_report report;
  double seconds = 0;
};

template <class Graph, class IndexMap, class Law>
Run grade(const Graph& g, IndexMap index, const std::vector<Metric>& input, double gamma0, const Law& law)
{
  Run run;
  run.metrics = input;
  const auto start = std::chrono::steady_clock::now();
  run.report = MG::grade_metric_field(g, boost::make_iterator_property_map(run.metrics.begin(), index),
                                      MG::parameters::gradation_ratio(gamma0).gradation_law(law));
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

void print_field_header(const char* name, const Background& bg, const std::vector<Metric>& input)
{
  std::printf("\n%s: %zu vertices, %zu edges; input C = %.4g, max c(e) = %.3g\n", name, bg.points.size(),
              bg.edges.size(), complexity(bg, input), largest_edge_measure(bg, input));
}

// One row per (gamma0, law). Returns whether every run converged.
template <class Graph, class IndexMap>
bool compare_laws(const char* name, const Graph& g, IndexMap index, const Background& bg,
                  const std::vector<Metric>& input)
{
  print_field_header(name, bg, input);
  const double input_complexity = complexity(bg, input);
  std::printf("%6s %-9s %9s %8s %4s %7s %7s %7s %7s %7s %10s %7s %9s\n", "gamma0", "law", "modified", "visits/e",
              "conv", "time s", "R mean", "R min", "drift", "drift", "C out", "C ratio", "max c(e)");
  std::printf("%6s %-9s %9s %8s %4s %7s %7s %7s %7s %7s %10s %7s %9s\n", "", "", "", "", "", "", "", "", "mean",
              "max", "", "", "out");
  bool converged = true;
  for(double gamma0 : {1.5, 2.0})
    for_each_law([&](const char* law_name, const auto& law) {
      const Run run = grade(g, index, input, gamma0, law);
      const Changes c = compare(input, run.metrics);
      const double C = complexity(bg, run.metrics);
      converged = converged && run.report.converged;
      std::printf("%6.2f %-9s %9zu %8.2f %4s %7.3f %7.3f %7.3f %7.2f %7.2f %10.4g %7.3f %9.4g\n", gamma0, law_name,
                  run.report.modified_vertices, double(run.report.edge_visits) / double(run.report.number_of_edges),
                  run.report.converged ? "yes" : "NO", run.seconds, c.retention_mean, c.retention_min, c.drift_mean,
                  c.drift_max, C, C / input_complexity, largest_edge_measure(bg, run.metrics));
    });
  return converged;
}

// On a field that is already graded every change is spurious. Returns whether
// the input is graded indeed and every run converged.
template <class Graph, class IndexMap>
bool spurious_changes(const char* name, const Graph& g, IndexMap index, const Background& bg,
                      const std::vector<Metric>& input, double gamma0)
{
  print_field_header(name, bg, input);
  if(!(largest_edge_measure(bg, input) <= gamma0))
    return false;
  std::printf("%6s %-9s %9s %16s %9s\n", "gamma0", "law", "modified", "largest change", "max c(e)");
  bool converged = true;
  for_each_law([&](const char* law_name, const auto& law) {
    const Run run = grade(g, index, input, gamma0, law);
    converged = converged && run.report.converged;
    std::printf("%6.2f %-9s %9zu %16.3g %9.4g\n", gamma0, law_name, run.report.modified_vertices,
                compare(input, run.metrics).largest_relative_change, largest_edge_measure(bg, run.metrics));
  });
  return converged;
}

// ---------------------------------------------------------------- fields

Background cube_background(const Cube_mesh& cube)
{
  Background bg;
  for(std::size_t v = 0; v < cube.points.size(); ++v) {
    bg.points.emplace_back(cube.points[v].x(), cube.points[v].y(), cube.points[v].z());
    bg.volumes.push_back(cube.vertex_volume(v));
  }
  MG::Gradation_graph_traits<Cube_mesh>::for_each_edge(cube, [&](std::size_t p, std::size_t q) {
    bg.edges.emplace_back(p, q);
  });
  return bg;
}

// UGAWG polar-1: h_r = 0.001 + 0.198 |r - 0.5|, h_theta = h_z = 0.1 about the z axis.
Metric polar_1_metric(const Vector& x)
{
  const double r = std::hypot(x[0], x[1]);
  if(r < 1e-12) // on the axis e_r is undefined; h_r is 0.1 there anyway
    return kernel.isotropic(0.1);
  Eigen::Matrix3d frame;
  frame << x[0] / r, -x[1] / r, 0, x[1] / r, x[0] / r, 0, 0, 0, 1; // columns e_r, e_theta, e_z
  return kernel.compose(frame, Vector(0.001 + 0.198 * std::abs(r - 0.5), 0.1, 0.1));
}

// Sizes (0.1, 0.03, 0.03) in a frame turned about z by 0.5 x radians: graded, c(e) close to 1.
Metric rotating_metric(const Vector& x)
{
  const Eigen::Matrix3d frame = Eigen::AngleAxisd(0.5 * x[0], Vector::UnitZ()).toRotationMatrix();
  return kernel.compose(frame, Vector(0.1, 0.03, 0.03));
}

// Sizes (0.1, 0.1, 0.03 + 0.2 x) along (x, y, z): the smallest size grows at
// half the rate ln(1.5) allows, across its own direction.
Metric growing_metric(const Vector& x) { return diagonal_metric(Vector(0.1, 0.1, 0.03 + 0.2 * x[0])); }

typedef pipes_domain::Point_3 Point_3;
using pipes_domain::pipe_metric;

bool pipes_on_mesh_3()
{
  typedef pipes_domain::Tr Tr;
  const pipes_domain::C3t3 c3t3 = pipes_domain::mesh_pipes();
  const Tr& tr = c3t3.triangulation();

  // The package grades every finite vertex and edge of the triangulation; the
  // control volume of a vertex is a quarter of its incident cells in the complex.
  std::map<Tr::Vertex_handle, std::size_t> number;
  Background bg;
  std::vector<Metric> input;
  for(Tr::Vertex_handle v : tr.finite_vertex_handles()) {
    const Point_3 p = v->point().point();
    number.emplace(v, bg.points.size());
    bg.points.emplace_back(p.x(), p.y(), p.z());
    input.push_back(pipe_metric(p));
  }
  bg.volumes.assign(bg.points.size(), 0.);
  for(const auto& e : tr.finite_edges())
    bg.edges.emplace_back(number[e.first->vertex(e.second)], number[e.first->vertex(e.third)]);
  for(auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c) {
    const double volume = CGAL::volume(c->vertex(0)->point().point(), c->vertex(1)->point().point(),
                                       c->vertex(2)->point().point(), c->vertex(3)->point().point());
    for(int i = 0; i < 4; ++i)
      bg.volumes[number[c->vertex(i)]] += volume / 4;
  }
  return compare_laws("Pipes (seed example 2, mm) on Mesh_3", c3t3, boost::make_assoc_property_map(number), bg, input);
}

} // namespace

int main(int argc, char** argv)
{
  const bool full = argc > 1 && std::strcmp(argv[1], "--full") == 0;
  const int n = full ? 50 : 20;
  const Cube_mesh cube(n);
  const Background bg = cube_background(cube);
  const auto cube_field = [&](auto metric) {
    std::vector<Metric> M;
    for(const Vector& x : bg.points)
      M.push_back(metric(x));
    return M;
  };
  const boost::identity_property_map identity;

  std::printf("Gradation laws compared on the same backgrounds (cube: %d^3 structured tetrahedra)\n"
              "  law       seed (default); physical, metric, mixed 1/8: span and intersect, physical weight 1, 0, 1/8\n"
              "  modified  vertices whose tensor changed\n"
              "  visits/e  edge visits per edge\n"
              "  conv      whether the run reached the law's fixed point\n"
              "  time s    the grading call, wall clock\n"
              "  R         R_out / R_in, R = largest / smallest size, over the modified vertices with R_in > 1.1\n"
              "  drift     degrees between the input's and the output's smallest-size directions, over the modified\n"
              "            vertices where that size is distinct (next / smallest > 1.1) before and after\n"
              "  C out     sum of sqrt(det M) x control volume after grading; C ratio = C out / C in\n"
              "  max c(e)  largest exp(|h_p(u) - h_q(u)| / L) over the edges, u the edge's direction\n"
              "  nan       no vertex to measure\n",
              n);

  const auto example_1 = cube_field([](const Vector& x) {
    return diagonal_metric(example_1_sizes(Cube_mesh::Point(x[0], x[1], x[2])));
  });
  bool ok = compare_laws("Seed example 1 on the cube", cube, identity, bg, example_1);
  ok = pipes_on_mesh_3() && ok;
  ok = compare_laws("UGAWG polar-1 on the cube", cube, identity, bg, cube_field(polar_1_metric)) && ok;

  std::printf("\nSpurious changes on fields already graded (max c(e) <= gamma0)\n"
              "  largest change  max over vertices and directions of |h_out / h_in - 1|\n");
  ok = spurious_changes("Rotating frame on the cube", cube, identity, bg, cube_field(rotating_metric), 1.5) && ok;
  ok = spurious_changes("Growing smallest size on the cube", cube, identity, bg, cube_field(growing_metric), 1.5) && ok;
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
