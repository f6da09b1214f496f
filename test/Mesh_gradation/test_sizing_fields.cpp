// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Graded fields for meshers: Graded_sizing_field_3 (Mesh_3's sizing field) and
// Graded_metric_field_3. Interpolation reproduces linear fields exactly, the
// three answers (inside, outside, degenerate background), the same answers
// from several threads and after any earlier query (also on background
// vertices, edges and facets), the adaptive sample of a box and its limit, the
// bound by the raw function, bad samples and bad query points. Mesh_3 meshing
// with a graded field: test_sizing_fields_mesh_3.cpp.

#include "test_harness.h"

#include <CGAL/Mesh_gradation.h>
#include <CGAL/Mesh_gradation/Graded_metric_field_3.h>
#include <CGAL/Mesh_gradation/Graded_sizing_field_3.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <cmath>
#include <limits>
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

namespace {

// A structured background (a jittered-free lattice, not on integers, so that
// the arithmetic rounds) and the points that lie exactly on its vertices,
// edges and facets: vertices, midpoints of axis-parallel edges, points of
// facets that lie in a coordinate plane (and the centroids and midpoints of
// all the others, which may or may not lie exactly there).
struct Lattice_background
{
  std::vector<Point_3> points;
  std::vector<Point_3> queries;

  explicit Lattice_background(int n = 6)
  {
    for(int k = 0; k <= n; ++k)
      for(int j = 0; j <= n; ++j)
        for(int i = 0; i <= n; ++i)
          points.emplace_back(0.0123 + 0.1 * i, 0.0456 + 0.1 * j, 0.0789 + 0.1 * k);
  }

  template <class Triangulation>
  void add_queries(const Triangulation& dt)
  {
    for(auto v : dt.finite_vertex_handles())
      queries.push_back(v->point());
    for(const auto& e : dt.finite_edges())
      queries.push_back(CGAL::midpoint(e.first->vertex(e.second)->point(), e.first->vertex(e.third)->point()));
    for(const auto& f : dt.finite_facets()) {
      const Point_3 a = f.first->vertex((f.second + 1) & 3)->point(), b = f.first->vertex((f.second + 2) & 3)->point(),
                    c = f.first->vertex((f.second + 3) & 3)->point();
      Point_3 g = CGAL::centroid(a, b, c);
      // In a coordinate plane: that coordinate exactly, the others the centroid's.
      if(a.x() == b.x() && a.x() == c.x())
        g = Point_3(a.x(), g.y(), g.z());
      else if(a.y() == b.y() && a.y() == c.y())
        g = Point_3(g.x(), a.y(), g.z());
      else if(a.z() == b.z() && a.z() == c.z())
        g = Point_3(g.x(), g.y(), a.z());
      queries.push_back(g);
    }
  }
};

// The answers of `answer` at `queries`: in order; in reverse order with a far
// query before each (so each walk starts elsewhere); and on four threads, each
// in its own order. All must be the same bits; returns how many differ.
template <class Answer, class Value>
std::size_t answers_that_depend_on_the_order(const std::vector<Point_3>& queries, const Answer& answer,
                                             std::vector<Value>& in_order)
{
  in_order.clear();
  for(const Point_3& p : queries)
    in_order.push_back(answer(p));
  std::size_t differ = 0;
  const std::vector<Point_3> far = random_points(97, 11, 0, 0.7);
  std::vector<Value> reversed(queries.size());
  for(std::size_t k = queries.size(); k-- > 0;) {
    (void)answer(far[k % far.size()]);
    reversed[k] = answer(queries[k]);
  }
  for(std::size_t k = 0; k < queries.size(); ++k)
    differ += !(reversed[k] == in_order[k]);
  std::vector<std::vector<Value> > results(4, std::vector<Value>(queries.size()));
  std::vector<std::thread> threads;
  for(std::size_t t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      const std::size_t n = queries.size();
      for(std::size_t k = 0; k < n; ++k) {
        const std::size_t i = t % 2 == 0 ? (k * 7919 + t * 131) % n : n - 1 - (k * 104729 + t) % n;
        if(k % (t + 2) == 0)
          (void)answer(far[(k + t) % far.size()]);
        results[t][i] = answer(queries[i]);
      }
    });
  for(auto& th : threads)
    th.join();
  for(const auto& r : results)
    for(std::size_t k = 0; k < queries.size(); ++k)
      differ += !(r[k] == in_order[k]);
  return differ;
}

} // namespace

TEST_CASE("answers on background vertices, edges and facets: the same bits whatever the earlier queries and threads")
{
  Lattice_background lattice;
  const auto size = [](const Point_3& p) { return 0.02 + 0.7 * std::sqrt(CGAL::squared_distance(p, Point_3(0.21, 0.33, 0.4))); };
  std::vector<std::pair<Point_3, double> > samples;
  for(const Point_3& p : lattice.points)
    samples.emplace_back(p, size(p));
  const Sizing_field field(samples, MG::parameters::gradation_ratio(1.3));
  CHECK(field.report().modified_vertices > 10);
  lattice.add_queries(field.background());
  std::vector<double> sizes;
  const std::size_t size_differ =
    answers_that_depend_on_the_order(lattice.queries, [&](const Point_3& p) { return double(field(p)); }, sizes);
  std::cout << "  " << lattice.queries.size() << " queries on vertices, edges and facets: " << size_differ
            << " sizes that depend on the order or the thread\n";
  CHECK(size_differ == 0);
  // At a vertex: its graded size, exactly.
  std::size_t vertex_exact = 0;
  for(auto v : field.background().finite_vertex_handles())
    vertex_exact += field(v->point()) == v->info();
  CHECK(vertex_exact == field.background().number_of_vertices());

  // The metric field, both interpolations: anisotropic, rotating tensors.
  std::vector<std::pair<Point_3, Eigen::Matrix3d> > metric_samples;
  for(const Point_3& p : lattice.points) {
    const double a = 3 * p.x() + p.y(), h = size(p);
    Eigen::Matrix3d R;
    R << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
    metric_samples.emplace_back(p, R * Eigen::Vector3d(1 / (h * h), 4 / (h * h), 0.25 / (h * h)).asDiagonal() * R.transpose());
  }
  for(const MG::Metric_interpolation mode : {MG::Metric_interpolation::log_euclidean, MG::Metric_interpolation::linear}) {
    const Metric_field metric_field(metric_samples, MG::parameters::gradation_ratio(1.3), mode);
    Lattice_background on_metric;
    on_metric.add_queries(metric_field.background());
    std::vector<Eigen::Matrix3d> metrics;
    const std::size_t metric_differ = answers_that_depend_on_the_order(
      on_metric.queries, [&](const Point_3& p) { return Eigen::Matrix3d(metric_field.metric_at(p)); }, metrics);
    std::cout << "  metric field (" << (mode == MG::Metric_interpolation::linear ? "linear" : "log-Euclidean")
              << "): " << metric_differ << " metrics that depend on the order or the thread\n";
    CHECK(metric_differ == 0);
    std::size_t metric_vertex_exact = 0;
    for(auto v : metric_field.background().finite_vertex_handles())
      metric_vertex_exact += metric_field.metric_at(v->point()) == metric_field.metrics()[v->info()];
    CHECK(metric_vertex_exact == metric_field.background().number_of_vertices());
  }
}

TEST_CASE("a query point with a NaN or infinite coordinate: Invalid_input_error naming the coordinate")
{
  std::vector<std::pair<Point_3, double> > samples;
  std::vector<std::pair<Point_3, Eigen::Matrix3d> > metric_samples;
  for(const Point_3& p : random_points(200, 5)) {
    samples.emplace_back(p, steep_size(p));
    metric_samples.emplace_back(p, Eigen::Matrix3d::Identity() / (steep_size(p) * steep_size(p)));
  }
  const Sizing_field field(samples);
  const Metric_field metric_field(metric_samples);
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const struct
  {
    Point_3 p;
    const char* coordinate;
  } bad[] = {{Point_3(nan, 0.5, 0.5), "non-finite x coordinate"},
             {Point_3(0.5, inf, 0.5), "non-finite y coordinate"},
             {Point_3(0.5, 0.5, -inf), "non-finite z coordinate"},
             {Point_3(nan, nan, nan), "non-finite x coordinate"}};
  for(const auto& b : bad)
    for(int which = 0; which < 3; ++which) {
      bool thrown = false;
      try {
        if(which == 0)
          (void)field(b.p);
        else if(which == 1)
          (void)field(b.p, 3, 0);
        else
          (void)metric_field.metric_at(b.p);
      } catch(const MG::Invalid_input_error& e) {
        thrown = true;
        CHECK(e.parameter() == "p");
        CHECK(!e.has_vertex());
        CHECK(std::string(e.what()).find(b.coordinate) != std::string::npos);
        CHECK(std::string(e.what()).find("query point") != std::string::npos);
      }
      CHECK(thrown);
    }
  // A field on a flat background (nearest vertex) too.
  const Sizing_field flat(std::vector<std::pair<Point_3, double> >{{Point_3(0, 0, 0), 1.}, {Point_3(1, 0, 0), 2.}});
  CHECK_THROWS(flat(Point_3(nan, 0, 0)), MG::Invalid_input_error);
  // And finite points still answer.
  CHECK(field(Point_3(0.5, 0.5, 0.5)) > 0 && metric_field.size_at(Point_3(0.5, 0.5, 0.5)) > 0);
}

TEST_CASE("graded metric field: a bad metric is named by its sample; the eigenvalue printed short")
{
  std::vector<std::pair<Point_3, Eigen::Matrix3d> > samples;
  for(const Point_3& p : random_points(30, 6))
    samples.emplace_back(p, Eigen::Matrix3d::Identity() * 4);
  const auto error_of = [](const std::vector<std::pair<Point_3, Eigen::Matrix3d> >& s) {
    try {
      const Metric_field f(s);
    } catch(const MG::Invalid_input_error& e) {
      return e;
    }
    return MG::Invalid_input_error("no error", "");
  };
  for(const std::size_t k : {std::size_t(1), std::size_t(17)}) {
    auto bad = samples;
    bad[k].second(1, 1) = -1e200;
    const MG::Invalid_input_error e = error_of(bad);
    const std::string what = e.what();
    std::cout << "  " << what << "\n";
    CHECK(e.parameter() == "samples");
    CHECK(e.vertex_index() == k);
    CHECK(what.find("sample " + std::to_string(k) + " ") != std::string::npos);
    CHECK(what.find("smallest eigenvalue -1e+200)") != std::string::npos);
    CHECK(what.size() < 200);
  }
  auto tiny = samples;
  tiny[2].second(0, 0) = -1e-9;
  const std::string tiny_what = error_of(tiny).what();
  CHECK(tiny_what.find("smallest eigenvalue -1e-09)") != std::string::npos);
  // A point given twice with a bad second metric: named by that sample.
  auto repeated = samples;
  repeated.push_back(samples[4]);
  repeated.back().second(0, 1) = 1;
  const MG::Invalid_input_error e = error_of(repeated);
  CHECK(e.parameter() == "samples" && e.vertex_index() == samples.size());
}

namespace {

// h(p) = min(h_max, h_min + slope d(p)), d the distance to a plane or to a point.
struct Feature_size
{
  Point_3 center;
  bool plane;
  double h_min = 0.01, h_max = 0.5, slope = 2;
  double operator()(const Point_3& p) const
  {
    const double d = plane ? std::abs(p.x() - center.x()) : std::sqrt(CGAL::squared_distance(p, center));
    return std::min(h_max, h_min + slope * d);
  }
};

} // namespace

TEST_CASE("a graded sizing field is never coarser than the function it grades, also at a feature between samples")
{
  const CGAL::Bbox_3 box(-1, -1, -1, 1, 1, 1);
  MG::Adaptive_sampling sampling;
  sampling.cells_per_side = 8;
  sampling.maximum_depth = 4;
  for(const bool plane : {true, false}) {
    const Feature_size f{Point_3(0.1234, -0.0567, 0.0789), plane};
    const Sizing_field field = MG::make_graded_sizing_field_3<K>(box, f, MG::parameters::gradation_ratio(1.5), sampling);
    // At the feature (the plane, or the point and around it) and everywhere.
    std::vector<Point_3> at_feature;
    if(plane)
      for(const Point_3& q : random_points(500, 7, -0.9, 0.9))
        at_feature.emplace_back(f.center.x(), q.y(), q.z());
    else
      for(const Point_3& q : random_points(500, 7, -0.01, 0.01))
        at_feature.push_back(f.center + (q - CGAL::ORIGIN));
    at_feature.push_back(f.center);
    double worst_at_feature = 0, worst = 0;
    for(const Point_3& p : at_feature)
      worst_at_feature = std::max(worst_at_feature, field(p) / f(p));
    for(const Point_3& p : random_points(20000, 8, -1, 1))
      worst = std::max(worst, field(p) / f(p));
    std::cout << "  " << (plane ? "plane" : "point") << " feature, " << field.background().number_of_vertices()
              << " samples: largest field / function " << worst_at_feature << " at the feature, " << worst
              << " anywhere; at the feature itself " << field(f.center) / f(f.center) << "\n";
    CHECK(worst_at_feature <= 1);
    CHECK(worst <= 1);
    CHECK(field(f.center) == f.h_min);
    // Graded at the samples, as before.
    std::size_t coarser = 0;
    for(auto v : field.background().finite_vertex_handles())
      coarser += v->info() > f(v->point());
    CHECK(coarser == 0 && field.report().modified_vertices > 0);
  }
#ifndef MG_TEST_OLD_API
  // A field built from samples and the function: bounded by it; from samples alone: not.
  const Feature_size f{Point_3(0.1234, -0.0567, 0.0789), true};
  std::vector<std::pair<Point_3, double> > samples;
  for(const Point_3& p : random_points(3000, 9, -1, 1))
    samples.emplace_back(p, f(p));
  const Sizing_field bounded(samples, f, MG::parameters::gradation_ratio(1.5));
  const Sizing_field unbounded(samples, MG::parameters::gradation_ratio(1.5));
  CHECK(bounded.knows_size_function() && !unbounded.knows_size_function());
  CHECK(bounded(f.center) == f.h_min);
  CHECK(unbounded(f.center) > 2 * f.h_min);
  // A function that answers badly at a query is an error, not a size.
  const Sizing_field bad(samples, [&](const Point_3& p) { return p.x() > 0.5 ? -1. : f(p); });
  CHECK(bad(Point_3(0, 0, 0)) > 0);
  CHECK_THROWS(bad(Point_3(0.7, 0, 0)), MG::Invalid_input_error);
#endif
}

#ifndef MG_TEST_OLD_API
TEST_CASE("adaptive sample of a box: more samples than maximum_samples is a clear error")
{
  const CGAL::Bbox_3 box(-1, -1, -1, 1, 1, 1);
  const Feature_size f{Point_3(0.1234, -0.0567, 0.0789), true};
  MG::Adaptive_sampling sampling;
  sampling.cells_per_side = 8;
  sampling.maximum_depth = 4;
  const Sizing_field field = MG::make_graded_sizing_field_3<K>(box, f, MG::parameters::default_values(), sampling);
  const std::size_t n = field.background().number_of_vertices();
  sampling.maximum_samples = n; // just enough
  CHECK(MG::make_graded_sizing_field_3<K>(box, f, MG::parameters::default_values(), sampling).background().number_of_vertices() == n);
  sampling.maximum_samples = n - 1;
  bool thrown = false;
  try {
    (void)MG::make_graded_sizing_field_3<K>(box, f, MG::parameters::default_values(), sampling);
  } catch(const MG::Invalid_input_error& e) {
    thrown = true;
    CHECK(e.parameter() == "sampling");
    CHECK(std::string(e.what()).find("exceeds " + std::to_string(n - 1) + " samples") != std::string::npos);
    CHECK(std::string(e.what()).find("maximum_samples") != std::string::npos);
  }
  CHECK(thrown);
  sampling.maximum_samples = 7;
  CHECK_THROWS(MG::make_graded_sizing_field_3<K>(box, f, MG::parameters::default_values(), sampling), MG::Invalid_input_error);
}
#endif

TEST_MAIN()
