// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Graded fields for meshers: Graded_sizing_field_3 (Mesh_3's sizing field) and
// Graded_metric_field_3. Interpolation reproduces linear fields exactly, the
// three answers (inside, outside, degenerate background), the same answers
// from several threads, the adaptive sample of a box, bad samples, and Mesh_3
// meshing a sphere with a graded field: its edges follow the graded sizes.

#include "test_harness.h"

#include <CGAL/Mesh_gradation.h>
#include <CGAL/Mesh_gradation/Graded_metric_field_3.h>
#include <CGAL/Mesh_gradation/Graded_sizing_field_3.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Labeled_mesh_domain_3.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/make_mesh_3.h>

#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <random>
#include <set>
#include <thread>
#include <type_traits>
#include <utility>
#include <vector>

namespace MG = CGAL::Mesh_gradation;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point_3;
typedef MG::Graded_sizing_field_3<K> Sizing_field;
typedef MG::Graded_metric_field_3<K> Metric_field;

namespace {

std::vector<Point_3> random_points(std::size_t n, unsigned seed, double lo = 0, double hi = 1)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(lo, hi);
  std::vector<Point_3> p;
  for(std::size_t i = 0; i < n; ++i)
    p.emplace_back(u(rng), u(rng), u(rng));
  return p;
}

// Sizes small near the pole (1, 0, 0) and large elsewhere: steeper than ln(1.5) = 0.405.
double steep_size(const Point_3& p)
{
  return 0.03 + 0.8 * std::sqrt(CGAL::squared_distance(p, Point_3(1, 0, 0)));
}

} // namespace

TEST_CASE("interpolation reproduces a linear field exactly; outside and degenerate answers")
{
  // Slope |(0.2, 0.1, 0.05)| = 0.23 < ln(1.5): already graded, so grading changes nothing.
  const auto linear = [](const Point_3& p) { return 0.1 + 0.2 * p.x() + 0.1 * p.y() + 0.05 * p.z(); };
  std::vector<std::pair<Point_3, double> > samples;
  for(const Point_3& p : random_points(2000, 1))
    samples.emplace_back(p, linear(p));
  for(int corner = 0; corner < 8; ++corner) { // the hull is the unit cube
    const Point_3 p(corner & 1, (corner >> 1) & 1, (corner >> 2) & 1);
    samples.emplace_back(p, linear(p));
  }
  const Sizing_field field(samples, MG::parameters::gradation_ratio(1.5));
  CHECK(field.report().modified_vertices == 0);
  double worst = 0;
  for(const Point_3& p : random_points(5000, 2))
    worst = std::max(worst, std::abs(field(p) - linear(p)) / linear(p));
  std::cout << "  largest relative interpolation error of a linear field: " << worst << "\n";
  CHECK(worst < 1e-13);
  // The Mesh_3 signature gives the same answer.
  CHECK(field(Point_3(0.3, 0.4, 0.5), 3, 1) == field(Point_3(0.3, 0.4, 0.5)));
  // Outside the hull: the smallest size of a hull facet that sees the point.
  // Seen from (2, 0.5, 0.5), those lie on x = 1, where the sizes are >= 0.3.
  const double outside = field(Point_3(2, 0.5, 0.5));
  CHECK(outside >= 0.3 - 1e-12 && outside <= linear(Point_3(1, 1, 1)));
  // Coplanar samples: a background of dimension 2 answers with the nearest vertex.
  const std::vector<std::pair<Point_3, double> > flat = {
    {Point_3(0, 0, 0), 0.5}, {Point_3(1, 0, 0), 0.6}, {Point_3(0, 1, 0), 0.7}, {Point_3(1, 1, 0), 0.8}};
  const Sizing_field flat_field(flat);
  CHECK(flat_field.background().dimension() == 2);
  CHECK(flat_field(Point_3(0.9, 0.1, 3)) == 0.6);
  // Bad samples: named, as for grade_size_field.
  CHECK_THROWS(Sizing_field(std::vector<std::pair<Point_3, double> >{}), MG::Invalid_input_error);
  CHECK_THROWS(Sizing_field(std::vector<std::pair<Point_3, double> >{{Point_3(std::nan(""), 0, 0), 1.}}),
               MG::Invalid_input_error);
  CHECK_THROWS(Sizing_field(std::vector<std::pair<Point_3, double> >{{Point_3(0, 0, 0), 1.}, {Point_3(1, 0, 0), -1.}}),
               MG::Invalid_input_error);
  CHECK_THROWS(Sizing_field(std::vector<std::pair<Point_3, double> >{{Point_3(0, 0, 0), 1.}, {Point_3(0, 0, 0), std::nan("")}}),
               MG::Invalid_input_error);
  // A repeated point keeps its smaller size.
  const Sizing_field twice(std::vector<std::pair<Point_3, double> >{{Point_3(0, 0, 0), 2.}, {Point_3(0, 0, 0), 1.}});
  CHECK(twice(Point_3(0, 0, 0)) == 1);
}

TEST_CASE("a steep function is graded on the background; the field answers the same from four threads")
{
  std::vector<std::pair<Point_3, double> > samples;
  for(const Point_3& p : random_points(4000, 3, -1, 1))
    samples.emplace_back(p, steep_size(p));
  const double beta = std::log(1.5);
  const Sizing_field field(samples, MG::parameters::gradation_ratio(1.5));
  CHECK(field.report().modified_vertices > 100);
  const auto& dt = field.background();
  std::size_t violations = 0;
  for(const auto& e : dt.finite_edges()) {
    const auto u = e.first->vertex(e.second), v = e.first->vertex(e.third);
    const double L = std::sqrt(CGAL::squared_distance(u->point(), v->point()));
    violations += std::abs(u->info() - v->info()) > L * beta * (1 + 1e-12);
    violations += u->info() > steep_size(u->point()) || v->info() > steep_size(v->point());
  }
  CHECK(violations == 0);
  // Four threads query the same points in different orders (so their hints differ).
  const std::vector<Point_3> queries = random_points(20000, 4, -1.2, 1.2);
  std::vector<double> sequential;
  for(const Point_3& p : queries)
    sequential.push_back(field(p));
  std::vector<std::vector<double> > results(4, std::vector<double>(queries.size()));
  std::vector<std::thread> threads;
  for(std::size_t t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for(std::size_t k = 0; k < queries.size(); ++k) {
        const std::size_t i = (k * std::size_t(t == 2 ? 9 : 2 * t + 1) + t * 977) % queries.size(); // a permutation
        results[t][i] = field(queries[i]);
      }
    });
  for(auto& th : threads)
    th.join();
  for(const auto& r : results)
    CHECK(r == sequential);
}

TEST_CASE("adaptive sample of a box: refined where the function varies")
{
  const CGAL::Bbox_3 box(-1, -1, -1, 1, 1, 1);
  MG::Adaptive_sampling sampling;
  sampling.cells_per_side = 4;
  sampling.maximum_depth = 4;
  const Sizing_field field = MG::make_graded_sizing_field_3<K>(box, steep_size, MG::parameters::gradation_ratio(1.5), sampling);
  std::size_t near = 0, far = 0;
  for(auto v : field.background().finite_vertex_handles()) {
    const double d = std::sqrt(CGAL::squared_distance(v->point(), Point_3(1, 0, 0)));
    near += d < 0.25;
    far += d > 1.5;
  }
  std::cout << "  " << field.background().number_of_vertices() << " samples, " << near << " within 0.25 of the pole, "
            << far << " farther than 1.5\n";
  // The octree reaches cells of 2 / 64 at the pole: far more samples there
  // than in a region of comparable volume far away.
  CHECK(near > 100);
  CHECK(near > 3 * far / 10);
  // The field is graded and never coarser than the function at the samples.
  std::size_t coarser = 0;
  for(auto v : field.background().finite_vertex_handles())
    coarser += v->info() > steep_size(v->point()) * (1 + 1e-15);
  CHECK(coarser == 0);
  // At the pole (on the box's face, so maybe just outside the hull of the
  // samples, which are moved off the lattice by up to 0.5 % of a spacing): the
  // smallest size, up to the graded variation over one finest cell (2/64).
  const double at_pole = field(Point_3(1, 0, 0));
  std::cout << "  size at the pole " << at_pole << "\n";
  CHECK(at_pole >= 0.03 && at_pole <= 0.03 + std::log(1.5) * 2 / 64);
  // Cells are not split below the sizes in them: without that limit (ratio 0)
  // the octree goes to its full depth wherever the function varies by 25 %
  // over a cell, with many more samples.
  MG::Adaptive_sampling unlimited = sampling;
  unlimited.cell_to_size_ratio = 0;
  const Sizing_field finer = MG::make_graded_sizing_field_3<K>(box, steep_size, MG::parameters::gradation_ratio(1.5), unlimited);
  std::cout << "  " << finer.background().number_of_vertices() << " samples without the cell-to-size limit\n";
  CHECK(finer.background().number_of_vertices() > field.background().number_of_vertices() + 100);
  sampling.cells_per_side = 0;
  CHECK_THROWS(MG::make_graded_sizing_field_3<K>(box, steep_size, MG::parameters::gradation_ratio(1.5), sampling),
               MG::Invalid_input_error);
}

namespace {

// Forwards Mesh_3's queries to a graded field and records which threads asked.
struct Thread_recording_field
{
  typedef double FT;
  const Sizing_field* field;
  std::shared_ptr<std::mutex> mutex = std::make_shared<std::mutex>();
  std::shared_ptr<std::set<std::thread::id>> threads = std::make_shared<std::set<std::thread::id>>();

  template <class Index>
  double operator()(const Point_3& p, int dimension, const Index& index) const
  {
    {
      std::lock_guard<std::mutex> lock(*mutex);
      threads->insert(std::this_thread::get_id());
    }
    return (*field)(p, dimension, index);
  }
};

// Meshes the unit sphere with a graded field and checks that the edges follow
// the graded sizes; with Parallel_tag, Mesh_3 queries the field from TBB's threads.
template <class Concurrency_tag>
void mesh_sphere_with_graded_field()
{
  typedef CGAL::Labeled_mesh_domain_3<K> Domain;
  typedef typename CGAL::Mesh_triangulation_3<Domain, CGAL::Default, Concurrency_tag>::type Tr;
  typedef CGAL::Mesh_complex_3_in_triangulation_3<Tr> C3t3;
  typedef CGAL::Mesh_criteria_3<Tr> Criteria;
  namespace P = CGAL::parameters;
  const auto sphere = [](const Point_3& p) { return p.x() * p.x() + p.y() * p.y() + p.z() * p.z() - 1; };
  const Domain domain = Domain::create_implicit_mesh_domain(sphere, K::Sphere_3(CGAL::ORIGIN, 4.),
                                                            P::relative_error_bound = 1e-6);
  MG::Adaptive_sampling sampling;
  sampling.cells_per_side = 8;
  sampling.maximum_depth = 3;
  const Sizing_field field = MG::make_graded_sizing_field_3<K>(CGAL::Bbox_3(-1.1, -1.1, -1.1, 1.1, 1.1, 1.1),
                                                               steep_size, MG::parameters::gradation_ratio(1.5), sampling);
  const Thread_recording_field recording{&field};
  const Criteria criteria(P::facet_angle = 25, P::facet_size = recording, P::facet_distance = 0.02,
                          P::cell_radius_edge_ratio = 3, P::cell_size = recording);
  CGAL::get_default_random() = CGAL::Random(0);
  const C3t3 c3t3 = CGAL::make_mesh_3<C3t3>(domain, criteria, P::no_perturb(), P::no_exude());
  CHECK(c3t3.number_of_cells_in_complex() > 500);
  // Mesh_3 bounds the circumradius R of every cell by the size at its
  // circumcenter, so an edge is at most 2R; the graded size changes by at most
  // R ln(gamma0) from there to the edge's midpoint, so L / h(midpoint) <= 2 / (1 - ln 1.5) = 3.4.
  double ratio_near = 0, ratio_far = 0, length_near = 0, length_far = 0, largest_ratio = 0;
  std::size_t n_near = 0, n_far = 0;
  const Tr& tr = c3t3.triangulation();
  for(auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c)
    for(int i = 0; i < 4; ++i)
      for(int j = i + 1; j < 4; ++j) {
        const Point_3 a = tr.point(c, i).point();
        const Point_3 b = tr.point(c, j).point();
        const Point_3 m = CGAL::midpoint(a, b);
        const double L = std::sqrt(CGAL::squared_distance(a, b));
        const double h = field(m);
        const double d = std::sqrt(CGAL::squared_distance(m, Point_3(1, 0, 0)));
        largest_ratio = std::max(largest_ratio, L / h);
        if(d < 0.3) {
          ratio_near += L / h;
          length_near += L;
          ++n_near;
        } else if(d > 1.2) {
          ratio_far += L / h;
          length_far += L;
          ++n_far;
        }
      }
  ratio_near /= double(n_near), ratio_far /= double(n_far);
  length_near /= double(n_near), length_far /= double(n_far);
  std::cout << "  " << recording.threads->size() << " thread(s) queried the field; "
            << c3t3.number_of_cells_in_complex() << " cells; edge length / graded size: mean " << ratio_near
            << " near the pole, " << ratio_far << " far from it, largest " << largest_ratio << "; mean lengths "
            << length_near << ", " << length_far << "\n";
  CHECK(largest_ratio < 2 / (1 - std::log(1.5)));
  // The edges follow the size: the same ratio band near and far, while the
  // lengths differ several times.
  CHECK(ratio_near > 0.5 && ratio_near < 1.7);
  CHECK(ratio_far > 0.5 && ratio_far < 1.7);
  CHECK(length_far > 3 * length_near);
  // The second way to build a background: the function at the vertices of this first mesh.
  const Sizing_field from_mesh = MG::make_graded_sizing_field_3(c3t3, steep_size, MG::parameters::gradation_ratio(1.5));
  CHECK(from_mesh.background().number_of_vertices() == tr.number_of_vertices());
  std::size_t coarser = 0;
  for(auto v : from_mesh.background().finite_vertex_handles())
    coarser += v->info() > steep_size(v->point());
  CHECK(coarser == 0 && from_mesh.report().modified_vertices > 0);

  // With Parallel_tag, a parallel snapshot walks Mesh_3's concurrent
  // containers from both ends (the traits' edge parts): every vertex keeps
  // the serial snapshot's neighbours. (The parallel grading of a snapshot is
  // tested in test_parallel; this file is already the slowest build of the
  // sanitizer pass: 15 minutes and 10 GB on a slow day.)
  if constexpr(std::is_same<Concurrency_tag, CGAL::Parallel_tag>::value) {
    const auto np = MG::parameters::gradation_ratio(1.2);
    typedef std::decay_t<decltype(np)> NP;
    const MG::internal::Graph_snapshot<C3t3, NP> serial(c3t3, np, "test");
    const MG::internal::Graph_snapshot<C3t3, NP, true> parallel(c3t3, np, "test");
    const auto neighbours = [](const auto& snapshot) {
      std::map<const void*, std::set<const void*> > rows;
      for(std::size_t i = 0; i < snapshot.number_of_vertices(); ++i)
        for(std::size_t a = snapshot.graph.row_begin[i]; a < snapshot.graph.row_begin[i + 1]; ++a)
          rows[&*snapshot.vertices[i]].insert(&*snapshot.vertices[snapshot.graph.arc_target[a]]);
      return rows;
    };
    CHECK(serial.graph.number_of_arcs() == 2 * tr.number_of_finite_edges() &&
          parallel.graph.number_of_arcs() == serial.graph.number_of_arcs() &&
          neighbours(parallel) == neighbours(serial));
  }
}

} // namespace

TEST_CASE("Mesh_3 meshes a sphere with the graded field: edge lengths follow the graded sizes")
{
  mesh_sphere_with_graded_field<CGAL::Sequential_tag>();
}

#ifdef CGAL_LINKED_WITH_TBB
TEST_CASE("parallel Mesh_3 (Parallel_tag) queries the graded field from several threads: the same bounds hold")
{
  mesh_sphere_with_graded_field<CGAL::Parallel_tag>();
}
#endif

TEST_CASE("graded metric field: log-Euclidean and linear interpolation, outside, vertex values")
{
  // Two diagonal metrics, sizes (0.1, 0.4, 0.4) and (0.4, 0.1, 0.4), far enough apart not to be graded.
  const auto diagonal = [](double a, double b, double c) {
    return Eigen::Matrix3d(Eigen::Vector3d(1 / (a * a), 1 / (b * b), 1 / (c * c)).asDiagonal());
  };
  std::vector<std::pair<Point_3, Eigen::Matrix3d> > samples;
  for(int corner = 0; corner < 8; ++corner) {
    const Point_3 p(10 * (corner & 1), 10 * ((corner >> 1) & 1), 10 * ((corner >> 2) & 1));
    samples.emplace_back(p, corner & 1 ? diagonal(0.4, 0.1, 0.4) : diagonal(0.1, 0.4, 0.4));
  }
  const Metric_field log_field(samples, MG::parameters::gradation_ratio(1.5));
  const Metric_field linear_field(samples, MG::parameters::gradation_ratio(1.5), MG::Metric_interpolation::linear);
  CHECK(log_field.report().modified_vertices == 0);
  // Halfway in x: the log-Euclidean mean has sizes sqrt(0.1 * 0.4) = 0.2 in x and y.
  const Eigen::Matrix3d M = log_field.metric_at(Point_3(5, 3, 7));
  CHECK_CLOSE(1 / std::sqrt(M(0, 0)), 0.2, 1e-12);
  CHECK_CLOSE(1 / std::sqrt(M(1, 1)), 0.2, 1e-12);
  CHECK_CLOSE(1 / std::sqrt(M(2, 2)), 0.4, 1e-12);
  CHECK_CLOSE(log_field.size_at(Point_3(5, 3, 7)), 0.2, 1e-12);
  const Eigen::Matrix3d A = linear_field.metric_at(Point_3(5, 3, 7));
  CHECK_CLOSE(A(0, 0), (100 + 6.25) / 2, 1e-9);
  // At a vertex: its own graded metric; outside: the intersection of a hull facet's
  // metrics, here of both kinds, so sizes 0.1 in x and y.
  CHECK((log_field.metric_at(Point_3(10, 0, 0)) - diagonal(0.4, 0.1, 0.4)).norm() < 1e-9);
  const Eigen::Matrix3d out = log_field.metric_at(Point_3(5, 5, -3));
  CHECK(std::abs(1 / std::sqrt(out(0, 0)) - 0.1) < 1e-6 && std::abs(1 / std::sqrt(out(1, 1)) - 0.1) < 1e-6);
  // Bad metrics are named.
  samples[3].second(0, 1) = 1;
  CHECK_THROWS(Metric_field(samples), MG::Invalid_input_error);
}

TEST_MAIN()
