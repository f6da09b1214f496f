// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// grade_metric_field with the seed law: the 2D situations of figures 6 and 7,
// the oracles of the specification (section 6) on Delaunay triangulations in
// 2D and 3D and on a Surface_mesh, the seed's example 1 against its closed
// forms, determinism, the literal mode's visit cap, frozen vertices, visitors,
// and bad input.

#include "structured_cube_mesh.h"
#include "test_harness.h"
#include "tensor_helpers.h"
#include "graph_helpers.h"
#include "worklist_seed_law.h"

#include <CGAL/Mesh_gradation.h>

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/graph_traits_Delaunay_triangulation_2.h>

#include <boost/graph/adjacency_list.hpp>
#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace MG = CGAL::Mesh_gradation;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_2 Point_2;
typedef K::Point_3 Point_3;
typedef boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS> Graph;
typedef MG::Eigen_metric_kernel<double, 2> K2;
typedef MG::Eigen_metric_kernel<double, 3> K3;

namespace {

using tensor_helpers::pi;
using tensor_helpers::random_ellipsoid_field;
using tensor_helpers::random_rotation;
using tensor_helpers::rotation_2;
using tensor_helpers::metric_from;
using tensor_helpers::random_sizes;
using graph_helpers::grade_in_orders_of;
using graph_helpers::Indexed_graph;
using graph_helpers::point_map;
using graph_helpers::random_delaunay_3;
using graph_helpers::vector_map;
using graph_helpers::worst_coarsening;

} // namespace

// ---------------------------------------------------------------- figures 6 and 7

TEST_CASE("figure 6, one visit: P keeps its frame, Q turns by 2.93 degrees (worked values)")
{
  // P at (0, 0): sizes 1.0 along x, 0.1 along y (aspect ratio 10).
  // Q at (1, 0): sizes 0.88, 0.8 (aspect ratio 1.1), turned by 30 degrees. L ln(gamma0) = 0.1.
  // P leads; alpha = 0.1 * 10 / (9 * 1.1) = 0.10101; Q's directions turn to
  // atan(alpha sin 30 / (1 - alpha + alpha cos 30)) = 2.931 degrees. Along them
  // Q's sizes are h(t) = (cos^2 t / 0.88^2 + sin^2 t / 0.8^2)^-1/2 with t the
  // angle to Q's own first direction: t = 27.069 deg gives 0.86147, t = 62.931 deg gives 0.81478.
  // Along x: P's 1.0 > 0.86147 + 0.1, so P's x size becomes 0.96147.
  // Along y: Q's 0.81478 > 0.1 + 0.1, so Q's size there becomes 0.2.
  const K2 k;
  const MG::Seed_gradation_law<K2> law(k);
  const Eigen::Matrix2d P = metric_from<2>(Eigen::Matrix2d::Identity(), Eigen::Vector2d(1.0, 0.1));
  const Eigen::Matrix2d Q = metric_from<2>(rotation_2(30), Eigen::Vector2d(0.88, 0.8));
  MG::Gradation_settings literal;
  literal.never_coarser = false;
  const auto cp = law.make_cache(P, literal), cq = law.make_cache(Q, literal);
  MG::Edge_view<double, Eigen::Vector2d> edge{1.0, 0.1, Eigen::Vector2d(1, 0)};
  MG::Vertex_view<Eigen::Matrix2d, K2::Spectral_form> vp{P, cp, 0, false}, vq{Q, cq, 1, false};
  Eigen::Matrix2d new_p, new_q;
  const unsigned changed = law(edge, vp, vq, new_p, new_q, literal);
  CHECK(changed == (MG::first_end_changed | MG::second_end_changed));

  const double alpha = 0.1 * 10 / (9 * 1.1);
  const double turn = std::atan(alpha * 0.5 / (1 - alpha + alpha * std::sqrt(3.) / 2));
  auto size_of_q = [](double t) {
    return 1 / std::sqrt(std::cos(t) * std::cos(t) / (0.88 * 0.88) + std::sin(t) * std::sin(t) / 0.64);
  };
  const double hx = size_of_q(pi / 6 - turn);
  CHECK(std::abs(hx - 0.86147) < 1e-5);
  CHECK(std::abs(size_of_q(pi / 6 - turn + pi / 2) - 0.81478) < 1e-5);
  const Eigen::Matrix2d expected_p = metric_from<2>(Eigen::Matrix2d::Identity(), Eigen::Vector2d(hx + 0.1, 0.1));
  const Eigen::Matrix2d expected_q = metric_from<2>(rotation_2(turn * 180 / pi), Eigen::Vector2d(hx, 0.2));
  CHECK((new_p - expected_p).norm() < 1e-12 * expected_p.norm());
  CHECK((new_q - expected_q).norm() < 1e-12 * expected_q.norm());

  // Default mode: Q's rebuilt tensor is intersected with its old one.
  MG::Gradation_settings fine;
  law(edge, vp, vq, new_p, new_q, fine);
  CHECK((new_q - k.intersect(expected_q, Q)).norm() < 1e-12 * expected_q.norm());
  CHECK(worst_coarsening(Q, new_q) > -1e-12);
}

TEST_CASE("figure 6, graded: the default mode settles at 2.72 degrees, the literal mode aligns")
{
  Graph g(2);
  boost::add_edge(0, 1, g);
  const std::vector<Point_2> pts{Point_2(0, 0), Point_2(1, 0)};
  const K2 k;
  for(bool never_coarser : {true, false}) {
    std::vector<Eigen::Matrix2d> M{metric_from<2>(Eigen::Matrix2d::Identity(), Eigen::Vector2d(1.0, 0.1)),
                                   metric_from<2>(rotation_2(30), Eigen::Vector2d(0.88, 0.8))};
    const auto input = M;
    const auto r = MG::grade_metric_field(g, vector_map(M, g), MG::parameters::vertex_point_map(point_map(pts, g))
                                                                 .gradation_ratio(std::exp(0.1))
                                                                 .never_coarser(never_coarser));
    CHECK(r.converged);
    const auto q = k.decompose(M[1]);
    const double degrees = std::atan(std::abs(q.frame(1, 0) / q.frame(0, 0))) * 180 / pi;
    if(never_coarser) {
      CHECK(std::abs(degrees - 2.72) < 0.005);
      CHECK(worst_coarsening(input[1], M[1]) > -1e-12);
      CHECK(r.edge_visits == 4);
    } else {
      CHECK(degrees < 1e-3);
      CHECK_CLOSE(q.sizes[1], 0.2, 1e-12); // the y size: P's 0.1 + L ln(gamma0)
    }
    // P never turns and keeps its small size.
    const auto p = k.decompose(M[0]);
    CHECK(std::abs(p.frame(1, 0)) < 1e-14);
    CHECK_CLOSE(p.sizes[1], 0.1, 1e-14);
  }
}

TEST_CASE("figure 7: equal aspect ratios, perpendicular: directions kept, larger sizes reduced")
{
  // P: 1.0 along x, 0.1 along y; Q: 0.1 along x, 1.0 along y; L ln(gamma0) = 0.1.
  // alpha = 1, nothing turns; P's x size becomes 0.1 + 0.1, Q's y size too.
  Graph g(2);
  boost::add_edge(0, 1, g);
  const std::vector<Point_2> pts{Point_2(0, 0), Point_2(1, 0)};
  std::vector<Eigen::Matrix2d> M{metric_from<2>(Eigen::Matrix2d::Identity(), Eigen::Vector2d(1.0, 0.1)),
                                 metric_from<2>(Eigen::Matrix2d::Identity(), Eigen::Vector2d(0.1, 1.0))};
  const auto r = MG::grade_metric_field(g, vector_map(M, g),
    MG::parameters::vertex_point_map(point_map(pts, g)).gradation_ratio(std::exp(0.1)));
  CHECK(r.converged && r.modified_vertices == 2);
  CHECK((M[0] - metric_from<2>(Eigen::Matrix2d::Identity(), Eigen::Vector2d(0.2, 0.1))).norm() < 1e-12 * M[0].norm());
  CHECK((M[1] - metric_from<2>(Eigen::Matrix2d::Identity(), Eigen::Vector2d(0.1, 0.2))).norm() < 1e-12 * M[1].norm());
}

// ---------------------------------------------------------------- oracles of section 6

TEST_CASE("axis-aligned fields equal three scalar gradations: Delaunay 3D, Surface_mesh")
{
  std::mt19937 rng(8);
  const auto dt = random_delaunay_3(600, 1);
  Indexed_graph ig(dt.points.size(), dt.edges);
  std::vector<Eigen::Vector3d> h0;
  for(std::size_t i = 0; i < dt.points.size(); ++i)
    h0.push_back(random_sizes(rng));
  for(double gamma0 : {1.3, 2.0}) {
    std::vector<Eigen::Matrix3d> M;
    for(const auto& h : h0)
      M.push_back(diagonal_metric(h));
    const auto r = MG::grade_metric_field(ig.g, vector_map(M, ig.g),
      MG::parameters::vertex_point_map(point_map(dt.points, ig.g)).gradation_ratio(gamma0));
    CHECK(r.converged && r.modified_vertices > 100);
    for(int axis = 0; axis < 3; ++axis) {
      std::vector<double> h(h0.size());
      for(std::size_t i = 0; i < h.size(); ++i)
        h[i] = h0[i][axis];
      MG::grade_size_field(ig.g, vector_map(h, ig.g),
                           MG::parameters::vertex_point_map(point_map(dt.points, ig.g)).gradation_ratio(gamma0));
      std::size_t bad = 0;
      for(std::size_t i = 0; i < h.size(); ++i) {
        const double graded = 1 / std::sqrt(M[i](axis, axis));
        bad += std::abs(graded - h[i]) > 2e-6 * h[i] || std::abs(M[i](axis, (axis + 1) % 3)) > 1e-9 * M[i].norm();
      }
      CHECK(bad == 0);
    }
  }
  // The same on a surface in R^3 (3x3 tensors on a Surface_mesh).
  CGAL::Surface_mesh<Point_3> sm;
  CHECK(CGAL::IO::read_polygon_mesh(std::string(MESH_GRADATION_DATA_DIR) + "/sphere966.off", sm));
  typedef CGAL::Surface_mesh<Point_3>::Vertex_index V;
  auto metric = sm.add_property_map<V, Eigen::Matrix3d>("v:metric", Eigen::Matrix3d::Identity()).first;
  auto hx = sm.add_property_map<V, double>("v:hx", 1.).first;
  for(V v : vertices(sm)) {
    const Eigen::Vector3d h = random_sizes(rng);
    metric[v] = diagonal_metric(h);
    hx[v] = h[0];
  }
  MG::grade_metric_field(sm, metric, MG::parameters::gradation_ratio(1.5));
  MG::grade_size_field(sm, hx, MG::parameters::gradation_ratio(1.5));
  std::size_t bad = 0;
  for(V v : vertices(sm))
    bad += std::abs(1 / std::sqrt(metric[v](0, 0)) - hx[v]) > 2e-6 * hx[v];
  CHECK(bad == 0);
}

TEST_CASE("axis-aligned on a 2D Delaunay triangulation, with frozen vertices and per-vertex ratios")
{
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Point_2> pts;
  for(int i = 0; i < 800; ++i)
    pts.emplace_back(u(rng), u(rng));
  typedef CGAL::Delaunay_triangulation_2<K> Dt;
  const Dt dt(pts.begin(), pts.end());
  std::map<Dt::Vertex_handle, Eigen::Matrix2d> M;
  std::map<Dt::Vertex_handle, double> hx, hy, ratio;
  std::map<Dt::Vertex_handle, bool> frozen;
  for(auto v : dt.finite_vertex_handles()) {
    const Eigen::Vector3d h = random_sizes(rng);
    M[v] = metric_from<2>(Eigen::Matrix2d::Identity(), Eigen::Vector2d(h[0], h[1]));
    hx[v] = h[0];
    hy[v] = h[1];
    ratio[v] = 1.2 + u(rng);
    frozen[v] = u(rng) < 0.05;
  }
  const auto before = M;
  auto np = MG::parameters::vertex_gradation_ratio_map(boost::make_assoc_property_map(ratio))
              .vertex_is_frozen_map(boost::make_assoc_property_map(frozen));
  MG::grade_metric_field(dt, boost::make_assoc_property_map(M), np);
  MG::grade_size_field(dt, boost::make_assoc_property_map(hx), np);
  MG::grade_size_field(dt, boost::make_assoc_property_map(hy), np);
  std::size_t bad = 0, frozen_changed = 0;
  for(auto v : dt.finite_vertex_handles()) {
    bad += std::abs(1 / std::sqrt(M[v](0, 0)) - hx[v]) > 2e-6 * hx[v];
    bad += std::abs(1 / std::sqrt(M[v](1, 1)) - hy[v]) > 2e-6 * hy[v];
    frozen_changed += frozen[v] && M[v] != before.at(v);
  }
  CHECK(bad == 0);
  CHECK(frozen_changed == 0);
}

TEST_CASE("edge table: each arc's reverse arc, edges named by their upper arcs")
{
  // Rows built by hand from a set of pairs (the oracle), with isolated vertices
  // (empty rows) first, after the 150th point and last.
  const auto dt = random_delaunay_3(300, 8);
  std::set<std::pair<std::uint32_t, std::uint32_t> > pairs;
  const std::uint32_t n = std::uint32_t(dt.points.size()) + 103;
  const auto id = [](std::size_t i) { return std::uint32_t(i + 1 + (i >= 150 ? 100 : 0)); };
  for(const auto& e : dt.edges)
    pairs.emplace((std::min)(id(e.first), id(e.second)), (std::max)(id(e.first), id(e.second)));
  std::vector<std::vector<std::uint32_t> > neighbours(n);
  for(const auto& e : pairs) {
    neighbours[e.first].push_back(e.second);
    neighbours[e.second].push_back(e.first);
  }
  MG::internal::Edge_graph<3> g;
  for(std::uint32_t u = 0; u < n; ++u) {
    std::sort(neighbours[u].begin(), neighbours[u].end());
    g.arc_target.insert(g.arc_target.end(), neighbours[u].begin(), neighbours[u].end());
    g.row_begin.push_back(g.arc_target.size());
    g.position.push_back({0., 0., 0.});
  }
  const MG::internal::Edge_table table(g);
  CHECK(table.size() == pairs.size());
  CHECK(table.name_bound() == 2 * pairs.size());
  // Each arc's reverse is the arc back, in the other end's row; an edge's name
  // is its upper arc, whose target is the larger end.
  std::set<std::uint32_t> names;
  std::size_t arcs = 0;
  for(std::uint32_t x = 0; x < n; ++x)
    for(std::size_t a = g.row_begin[x]; a < g.row_begin[x + 1]; ++a, ++arcs) {
      const std::uint32_t y = g.arc_target[a];
      const std::uint32_t r = table.reverse_arc(x, a);
      CHECK(r >= g.row_begin[y] && r < g.row_begin[y + 1] && g.arc_target[r] == x);
      CHECK(table.reverse_arc(y, r) == a);
      if(x < y) {
        names.insert(std::uint32_t(a));
        CHECK(a < table.name_bound() && table.second(std::uint32_t(a)) == y);
      }
    }
  CHECK(names.size() == pairs.size() && arcs == 2 * pairs.size());
}

template <bool Concurrent>
void check_edge_flags()
{
  MG::internal::Edge_flags<Concurrent> flags(130); // three words, the last one partly used
  for(std::uint32_t e = 0; e < 130; ++e)
    CHECK(!flags.queued(e));
  CHECK(flags.number_of_stalled() == 0);
  for(const std::uint32_t e : {0u, 63u, 64u, 129u})
    flags.queue(e);
  for(std::uint32_t e = 0; e < 130; ++e)
    CHECK(flags.queued(e) == (e == 0 || e == 63 || e == 64 || e == 129));
  flags.unqueue(63);
  flags.stall(63);
  flags.stall(65);
  CHECK(!flags.queued(63) && flags.queued(64));
  CHECK(flags.number_of_stalled() == 2);
  flags.queue(63); // queued again: no longer stalled
  CHECK(flags.queued(63) && flags.number_of_stalled() == 1);
  flags.unqueue(0);
  flags.unqueue(129);
  CHECK(!flags.queued(0) && !flags.queued(129) && flags.queued(64));
}

TEST_CASE("edge flags: queued and stalled bits, across word boundaries, plain and atomic")
{
  check_edge_flags<false>();
  check_edge_flags<true>();
}

TEST_CASE("large vectors: growth, resize and shrink keep every element")
{
  // With CGAL_MESH_GRADATION_USE_HUGE_PAGES, arrays from 2 MiB are mapped
  // (rounded up to whole 2 MiB pages) and small ones come from the heap:
  // growth from one to the other must keep every element.
  MG::internal::Large_vector<std::uint64_t> grown;
  for(std::uint64_t i = 0; i < (std::uint64_t(3) << 20); ++i)
    grown.push_back(i * i);
  std::size_t wrong = 0;
  for(std::uint64_t i = 0; i < grown.size(); ++i)
    wrong += grown[i] != i * i;
  CHECK(grown.size() == (std::size_t(3) << 20) && wrong == 0);
  decltype(grown)().swap(grown);
  CHECK(grown.capacity() == 0);
  // A length that is not a whole number of 2 MiB pages: resize(), fill, read back, shrink, free.
  MG::internal::Large_vector<std::uint32_t> filled;
  filled.resize((std::size_t(3) << 20) / 4 + 5);
  for(std::size_t i = 0; i < filled.size(); ++i)
    filled[i] = std::uint32_t(3 * i);
  wrong = 0;
  for(std::size_t i = 0; i < filled.size(); ++i)
    wrong += filled[i] != 3 * i;
  filled.resize(10);
  filled.shrink_to_fit();
  CHECK(wrong == 0 && filled.size() == 10 && filled[9] == 27);

  // Axis_sizes::set() takes only diagonal tensors with finite positive entries.
  const MG::Eigen_metric_kernel<double, 3> kernel;
  MG::internal::Axis_sizes<3> axes;
  axes.resize(2);
  Eigen::Matrix3d rotated = Eigen::Matrix3d::Identity();
  rotated(0, 1) = rotated(1, 0) = 0.5;
  CHECK(!axes.set(0, kernel, rotated) && !axes.set(0, kernel, Eigen::Vector3d(1, 0, 1).asDiagonal().toDenseMatrix()));
  CHECK(axes.set(1, kernel, Eigen::Vector3d(4, 16, 64).asDiagonal().toDenseMatrix()));
  CHECK(axes.size[0][1] == 0.5 && axes.size[1][1] == 0.25 && axes.size[2][1] == 0.125);
}

TEST_CASE("an axis graded already is found by the Dijkstra's own test (hand-computed on a path)")
{
  // A path along x, unit edges, gamma0 = 2: sizes growing by exactly ln 2 per
  // edge meet the law with equality, which does not break it.
  const std::size_t n = 10000; // more than one range of the parallel pass
  MG::internal::Edge_graph<3> g;
  for(std::size_t u = 0; u < n; ++u) {
    if(u > 0)
      g.arc_target.push_back(std::uint32_t(u - 1));
    if(u + 1 < n)
      g.arc_target.push_back(std::uint32_t(u + 1));
    g.row_begin.push_back(g.arc_target.size());
    g.position.push_back({double(u), 0., 0.});
  }
  const MG::internal::Uniform_growth_rate rate{std::log(2.)};
  std::vector<double> h(n, 1.);
  for(std::size_t u = 1; u < n; ++u)
    h[u] = h[u - 1] + 1. * rate.log_ratio; // the test's own expression
  const std::vector<unsigned char> none;
  const auto breaks = [&](bool parallel, const std::vector<unsigned char>& frozen,
                          const std::vector<unsigned char>& seeds, std::size_t& checked) {
    return parallel ? MG::internal::some_arc_breaks_the_law<true>(g, rate, frozen, h, seeds, checked)
                    : MG::internal::some_arc_breaks_the_law<false>(g, rate, frozen, h, seeds, checked);
  };
  for(const bool parallel : {false, true}) {
    std::size_t checked = 1;
    // Graded: every arc examined (2 per edge), none breaks the law.
    CHECK(!breaks(parallel, none, none, checked) && checked == 2 * (n - 1));
    // The last size one ulp above the bound: broken, and no arcs reported.
    const double bound = h[n - 1];
    h[n - 1] = std::nextafter(bound, 2 * bound);
    CHECK(breaks(parallel, none, none, checked) && checked == 0);
    // Not through a frozen vertex, nor from vertices that are not seeds.
    std::vector<unsigned char> frozen(n, 0), seeds(n, 0);
    frozen[n - 1] = 1;
    CHECK(!breaks(parallel, frozen, none, checked) && checked == 2 * (n - 1));
    seeds[0] = seeds[n - 1] = 1; // the last one's arc goes down: h[n - 2] < h[n - 1]
    CHECK(!breaks(parallel, none, seeds, checked) && checked == 2);
    seeds[n - 2] = 1;
    CHECK(breaks(parallel, none, seeds, checked) && checked == 0);
    h[n - 1] = bound;
  }
}

TEST_CASE("diagonal fields are graded axis by axis: the scalar Dijkstra bit for bit, 3 visits per edge")
{
  std::mt19937 rng(21);
  const auto dt = random_delaunay_3(700, 5);
  Indexed_graph ig(dt.points.size(), dt.edges);
  const std::size_t n = dt.points.size();
  std::vector<Eigen::Matrix3d> input;
  for(std::size_t i = 0; i < n; ++i)
    input.push_back(diagonal_metric(random_sizes(rng)));
  const auto np = MG::parameters::vertex_point_map(point_map(dt.points, ig.g)).gradation_ratio(1.4);

  std::vector<Eigen::Matrix3d> M = input;
  const auto r = MG::grade_metric_field(ig.g, vector_map(M, ig.g), np);
  CHECK(r.converged && r.stalled_edges == 0 && r.edge_visits == 3 * r.number_of_edges);
  // Each axis: the Dijkstra's sizes, written as 1 / h^2 where they dropped, the
  // input's entry elsewhere; the off-diagonal entries stay exactly zero.
  std::size_t differ = 0, modified = 0;
  for(int axis = 0; axis < 3; ++axis) {
    std::vector<double> h(n);
    for(std::size_t i = 0; i < n; ++i)
      h[i] = 1 / std::sqrt(input[i](axis, axis));
    MG::grade_size_field(ig.g, vector_map(h, ig.g), np);
    for(std::size_t i = 0; i < n; ++i) {
      const double before = 1 / std::sqrt(input[i](axis, axis));
      const double expected = before - h[i] > 1e-12 * before ? 1 / (h[i] * h[i]) : input[i](axis, axis);
      differ += M[i](axis, axis) != expected || M[i](axis, (axis + 1) % 3) != 0 || M[i]((axis + 1) % 3, axis) != 0;
    }
  }
  for(std::size_t i = 0; i < n; ++i)
    modified += M[i] != input[i];
  CHECK(differ == 0);
  CHECK(modified == r.modified_vertices && modified > 300);

  // Idempotent: the graded field is an exact fixed point.
  const auto again = MG::grade_metric_field(ig.g, vector_map(M, ig.g), np);
  CHECK(again.modified_vertices == 0 && again.edge_visits == 3 * again.number_of_edges);

  // Only the law's own class declares the per-axis rule: a derived law (which
  // might change operator()) is not bypassed; the physical-space law declares it.
  static_assert(MG::internal::Law_declares_per_axis<MG::Seed_gradation_law<K3> >::value &&
                  !MG::internal::Law_declares_per_axis<Worklist_seed_law>::value &&
                  MG::internal::Law_declares_per_axis<MG::Physical_space_gradation_law<K3> >::value &&
                  !MG::internal::Law_declares_per_axis<MG::Metric_space_gradation_law<K3> >::value,
                "which laws declare the per-axis rule");

  // The worklist reaches the same field within its tolerances (snapping at
  // tau = 1e-6, change tolerance 1e-12), in more visits.
  std::vector<Eigen::Matrix3d> W = input;
  const auto w = MG::grade_metric_field(ig.g, vector_map(W, ig.g), np.gradation_law(Worklist_seed_law()));
  CHECK(w.converged && w.edge_visits > r.edge_visits / 3);
  double worst = 0;
  for(std::size_t i = 0; i < n; ++i)
    worst = (std::max)(worst, (W[i] - M[i]).norm() / M[i].norm());
  CHECK(worst < 4e-6);

  // The physical-space law acts per axis too: the same field; the metric-space
  // law does not (it scales every size by the edge's length in the metric).
  std::vector<Eigen::Matrix3d> P = input, S = input;
  const auto p = MG::grade_metric_field(ig.g, vector_map(P, ig.g), np.gradation_law(MG::Physical_space_gradation_law<K3>()));
  const auto s = MG::grade_metric_field(ig.g, vector_map(S, ig.g), np.gradation_law(MG::Metric_space_gradation_law<K3>()));
  CHECK(p.edge_visits == r.edge_visits && P == M);
  CHECK(s.converged && S != M);

  // A cap below the 3 visits per edge that the exact solution needs: the
  // worklist runs, and stops at the cap.
  std::vector<Eigen::Matrix3d> C = input;
  const auto c = MG::grade_metric_field(ig.g, vector_map(C, ig.g), np.maximum_edge_visits(3 * r.number_of_edges - 1));
  CHECK(c.edge_visits <= 3 * r.number_of_edges - 1);

  // Diagonal up to the last vertex: the reading switches to full tensors there
  // (reading the others again) and the worklist runs, bit for bit as when it
  // is forced from the start.
  std::vector<Eigen::Matrix3d> late = input;
  late.back()(0, 1) = late.back()(1, 0) = 0.1 * std::sqrt(late.back()(0, 0) * late.back()(1, 1));
  std::vector<Eigen::Matrix3d> forced = late;
  const auto l = MG::grade_metric_field(ig.g, vector_map(late, ig.g), np);
  const auto f = MG::grade_metric_field(ig.g, vector_map(forced, ig.g), np.gradation_law(Worklist_seed_law()));
  CHECK(l.converged && l.edge_visits == f.edge_visits && l.edge_visits != 3 * l.number_of_edges);
  CHECK(late == forced && l.modified_vertices == f.modified_vertices && l.modified_vertices > 300);
}

TEST_CASE("rotation equivariance, idempotence, never coarser on random ellipsoids (3D)")
{
  std::mt19937 rng(10);
  const auto dt = random_delaunay_3(500, 2);
  Indexed_graph ig(dt.points.size(), dt.edges);
  const std::vector<Eigen::Matrix3d> M0 = random_ellipsoid_field(dt.points.size(), rng, 0.02, 0.2);
  const auto np = MG::parameters::vertex_point_map(point_map(dt.points, ig.g)).gradation_ratio(1.4);
  std::vector<Eigen::Matrix3d> M = M0;
  const auto r = MG::grade_metric_field(ig.g, vector_map(M, ig.g), np);
  CHECK(r.converged);
  CHECK(r.modified_vertices > 200);
  CHECK(double(r.edge_visits) / double(r.number_of_edges) < 10);
  // Never coarser.
  double worst = 0;
  for(std::size_t i = 0; i < M.size(); ++i)
    worst = std::min(worst, worst_coarsening(M0[i], M[i]));
  CHECK(worst > -1e-9);
  // Idempotence: bit for bit.
  std::vector<Eigen::Matrix3d> again = M;
  const auto r2 = MG::grade_metric_field(ig.g, vector_map(again, ig.g), np);
  CHECK(r2.modified_vertices == 0);
  CHECK(again == M);
  CHECK(r2.edge_visits == r2.number_of_edges);
  // Rotation: grade(Q x, Q M Q^T) = Q grade(x, M) Q^T on the same graph, in
  // the same order (the traversal's order follows the points: grade_in_orders_of()).
  const Eigen::Matrix3d Q = random_rotation(rng);
  std::vector<Point_3> rotated_points;
  std::vector<Eigen::Matrix3d> rotated;
  for(std::size_t i = 0; i < M0.size(); ++i) {
    const Eigen::Vector3d x = Q * Eigen::Vector3d(dt.points[i].x(), dt.points[i].y(), dt.points[i].z());
    rotated_points.emplace_back(x[0], x[1], x[2]);
    rotated.push_back(Q * M0[i] * Q.transpose());
  }
  const Worklist_seed_law law;
  CHECK(grade_in_orders_of(dt.points, dt.points, dt.edges, M0, law, 1.4) == M); // the call's traversal
  const auto graded_rotated = grade_in_orders_of(dt.points, rotated_points, dt.edges, rotated, law, 1.4);
  std::size_t differ = 0;
  for(std::size_t i = 0; i < M.size(); ++i)
    differ += (graded_rotated[i] - Q * M[i] * Q.transpose()).norm() > 1e-8 * M[i].norm();
  CHECK(differ == 0);
  // Through the public call, the rotated points are graded in another order:
  // another fixed point, with the same invariants.
  MG::grade_metric_field(ig.g, vector_map(rotated, ig.g),
                         MG::parameters::vertex_point_map(point_map(rotated_points, ig.g)).gradation_ratio(1.4));
  double worst_rotated = 0;
  for(std::size_t i = 0; i < M.size(); ++i)
    worst_rotated = std::min(worst_rotated, worst_coarsening(Eigen::Matrix3d(Q * M0[i] * Q.transpose()), rotated[i]));
  CHECK(worst_rotated > -1e-9);
}

TEST_CASE("a rotated axis-aligned field equals the rotated scalar gradations (direction logic)")
{
  std::mt19937 rng(12);
  const auto dt = random_delaunay_3(500, 3);
  Indexed_graph ig(dt.points.size(), dt.edges);
  const Eigen::Matrix3d Q = random_rotation(rng);
  std::vector<Eigen::Vector3d> h0;
  std::vector<Eigen::Matrix3d> M;
  std::vector<Point_3> rotated_points;
  for(std::size_t i = 0; i < dt.points.size(); ++i) {
    h0.push_back(random_sizes(rng));
    M.push_back(metric_from<3>(Q, h0.back()));
    const Eigen::Vector3d x = Q * Eigen::Vector3d(dt.points[i].x(), dt.points[i].y(), dt.points[i].z());
    rotated_points.emplace_back(x[0], x[1], x[2]);
  }
  MG::grade_metric_field(ig.g, vector_map(M, ig.g),
                         MG::parameters::vertex_point_map(point_map(rotated_points, ig.g)).gradation_ratio(1.5));
  for(int axis = 0; axis < 3; ++axis) {
    std::vector<double> h(h0.size());
    for(std::size_t i = 0; i < h.size(); ++i)
      h[i] = h0[i][axis];
    MG::grade_size_field(ig.g, vector_map(h, ig.g),
                         MG::parameters::vertex_point_map(point_map(dt.points, ig.g)).gradation_ratio(1.5));
    const K3 k;
    std::size_t bad = 0;
    for(std::size_t i = 0; i < h.size(); ++i)
      bad += std::abs(k.directional_size(M[i], Q.col(axis)) - h[i]) > 1e-5 * h[i];
    CHECK(bad == 0);
  }
}

TEST_CASE("the isotropic law through the same traversal reaches the Dijkstra fixed point")
{
  std::mt19937 rng(14);
  std::uniform_real_distribution<double> u(0, 1);
  const auto dt = random_delaunay_3(800, 4);
  Indexed_graph ig(dt.points.size(), dt.edges);
  std::vector<double> h(dt.points.size());
  std::vector<Eigen::Matrix3d> M;
  for(double& x : h) {
    x = u(rng) < 0.05 ? 0.002 : 0.05 + u(rng);
    M.push_back(Eigen::Matrix3d::Identity() / (x * x));
  }
  const auto np = MG::parameters::vertex_point_map(point_map(dt.points, ig.g)).gradation_ratio(1.3);
  const auto r = MG::grade_metric_field(ig.g, vector_map(M, ig.g), np.gradation_law(MG::Isotropic_gradation_law<K3>()));
  MG::grade_size_field(ig.g, vector_map(h, ig.g), np);
  CHECK(r.converged && r.modified_vertices > 200);
  std::size_t bad = 0;
  for(std::size_t i = 0; i < h.size(); ++i)
    bad += std::abs(1 / std::sqrt(M[i](0, 0)) - h[i]) > 1e-12 * h[i] || std::abs(M[i](0, 1)) > 0;
  CHECK(bad == 0);
  // The seed law on isotropic tensors is the same law.
  std::vector<Eigen::Matrix3d> S;
  for(double x : h)
    S.push_back(Eigen::Matrix3d::Identity() / (x * x));
  const auto again = MG::grade_metric_field(ig.g, vector_map(S, ig.g), np);
  CHECK(again.modified_vertices == 0);
}

// ---------------------------------------------------------------- determinism, termination

TEST_CASE("same input, same output: insertion order, edge order and memory layout do not matter")
{
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Point_3> pts;
  for(int i = 0; i < 700; ++i)
    pts.emplace_back(u(rng), u(rng), u(rng));
  typedef CGAL::Delaunay_triangulation_3<K> Dt;
  Dt a, b;
  for(const auto& p : pts)
    a.insert(p);
  // b: the same points inserted in the reverse order, and its cells rebuilt
  // by inserting and removing extra points, so that finite_vertex_handles()
  // and finite_edges() list vertices and edges in other orders.
  for(auto p = pts.rbegin(); p != pts.rend(); ++p)
    b.insert(*p);
  std::vector<Dt::Vertex_handle> extra;
  for(int i = 0; i < 300; ++i)
    extra.push_back(b.insert(Point_3(u(rng), u(rng), u(rng))));
  for(auto v : extra)
    b.remove(v);
  std::vector<std::pair<Point_3, Point_3> > ea, eb;
  for(const auto& e : a.finite_edges())
    ea.emplace_back(e.first->vertex(e.second)->point(), e.first->vertex(e.third)->point());
  for(const auto& e : b.finite_edges())
    eb.emplace_back(e.first->vertex(e.second)->point(), e.first->vertex(e.third)->point());
  CHECK(ea.size() == eb.size());
  std::size_t same_position = 0;
  for(std::size_t i = 0; i < std::min(ea.size(), eb.size()); ++i)
    same_position += ea[i] == eb[i];
  CHECK(same_position < ea.size() / 2); // the enumerations really differ
  std::size_t same_vertex_position = 0;
  auto vb = b.finite_vertex_handles().begin();
  for(auto va : a.finite_vertex_handles())
    same_vertex_position += va->point() == (*vb++)->point();
  CHECK(same_vertex_position < pts.size() / 2); // and so do the vertex enumerations

  std::map<Point_3, Eigen::Matrix3d> field;
  for(const auto& p : pts) {
    const double h = 0.02 + 0.2 * u(rng);
    field[p] = metric_from<3>(random_rotation(rng), Eigen::Vector3d(h, h * (1 + 3 * u(rng)), h * (1 + 10 * u(rng))));
  }
  std::map<Dt::Vertex_handle, Eigen::Matrix3d> ma, mb;
  for(auto v : a.finite_vertex_handles())
    ma[v] = field[v->point()];
  for(auto v : b.finite_vertex_handles())
    mb[v] = field[v->point()];
  MG::grade_metric_field(a, boost::make_assoc_property_map(ma), MG::parameters::gradation_ratio(1.3));
  MG::grade_metric_field(b, boost::make_assoc_property_map(mb), MG::parameters::gradation_ratio(1.3));
  std::map<Point_3, Eigen::Matrix3d> result_a;
  for(auto v : a.finite_vertex_handles())
    result_a[v->point()] = ma[v];
  std::size_t differ = 0, changed = 0;
  for(auto v : b.finite_vertex_handles()) {
    differ += result_a.at(v->point()) != mb[v];
    changed += mb[v] != field[v->point()];
  }
  CHECK(differ == 0);
  CHECK(changed > 100);
}

TEST_CASE("the literal mode may ratchet for thousands of visits: the cap stops it, converged == false")
{
  // Found by a random search: three vertices in a row, two edges; the literal
  // law needs 9925 visits (in the order of the sweeps), the default mode 8.
  Graph g(3);
  boost::add_edge(0, 1, g);
  boost::add_edge(1, 2, g);
  const std::vector<Point_3> pts{Point_3(0, 0, 0), Point_3(1, 0, 0), Point_3(2, 0, 0)};
  std::vector<Eigen::Matrix3d> M(3);
  M[0] << 0.87498139735932079, 0.73630399046019224, -0.27307232967888873, 0.73630399046019224,
    1.2772970693979684, -0.34476806873646981, -0.27307232967888873, -0.34476806873646976, 0.49517969368394266;
  M[1] << 0.27294850070184684, 0.1927015962068655, 0.28636267884978689, 0.1927015962068655, 0.5556572880108076,
    0.37636359933747254, 0.28636267884978689, 0.37636359933747254, 0.71944729661095741;
  M[2] << 0.2025635137905511, 0.07256490757708238, 0.16324734871314861, 0.07256490757708238, 0.29760136216262711,
    0.29738626745970909, 0.16324734871314858, 0.29738626745970909, 0.82724098627426146;
  const double gamma0 = std::exp(0.53411836726220085);
  const auto np = MG::parameters::vertex_point_map(point_map(pts, g)).gradation_ratio(gamma0);
  {
    auto m = M;
    const auto r = MG::grade_metric_field(g, vector_map(m, g), np);
    CHECK(r.converged && r.edge_visits == 8);
  }
  {
    auto m = M;
    const auto r = MG::grade_metric_field(g, vector_map(m, g), np.never_coarser(false).maximum_edge_visits(1000));
    CHECK(!r.converged && r.visit_cap_reached);
    CHECK(r.edge_visits == 1000);
    CHECK(r.modified_vertices > 0); // the partial result is written
  }
  {
    auto m = M;
    const auto r = MG::grade_metric_field(g, vector_map(m, g), np.never_coarser(false));
    CHECK(r.converged && !r.visit_cap_reached && r.edge_visits == 9925);
  }
}

TEST_CASE("the literal mode's default cap: 10 visits per edge (at least 10^6), reported as reached")
{
  // Random ellipsoids on 15000 points: the literal law does not settle (the
  // default mode needs about 4 visits per edge).
  std::mt19937 rng(41);
  const auto dt = random_delaunay_3(15000, 42);
  Indexed_graph ig(dt.points.size(), dt.edges);
  std::vector<Eigen::Matrix3d> M = random_ellipsoid_field(dt.points.size(), rng, 0.01, 0.1);
  const auto r = MG::grade_metric_field(ig.g, vector_map(M, ig.g),
                                        MG::parameters::vertex_point_map(point_map(dt.points, ig.g)).never_coarser(false));
  CHECK(r.number_of_edges > 100000); // so that 10 |E| > 10^6
  CHECK(!r.converged && r.visit_cap_reached && r.stalled_edges == 0);
  CHECK(r.edge_visits == 10 * r.number_of_edges);
}

// ---------------------------------------------------------------- visitor, bad input

namespace {
struct Counting_visitor : MG::Gradation_visitor_base
{
  std::size_t* started;
  std::size_t* modified;
  std::size_t* progress;
  void on_started(std::size_t n, std::size_t) { *started = n; }
  void on_progress(std::size_t, std::size_t) { ++*progress; }
  void on_vertex_modified(std::size_t, const Eigen::Matrix3d& before, const Eigen::Matrix3d& after)
  {
    if(before != after)
      ++*modified;
  }
};
} // namespace

TEST_CASE("the visitor sees every modified vertex and the progress")
{
  const Cube_mesh cube(6);
  std::vector<Eigen::Matrix3d> M;
  for(const auto& p : cube.points)
    M.push_back(diagonal_metric(example_1_sizes(p)));
  std::size_t started = 0, modified = 0, progress = 0;
  const Counting_visitor visitor{{}, &started, &modified, &progress};
  const auto r = MG::grade_metric_field(cube, boost::make_iterator_property_map(M.begin(), boost::identity_property_map()),
                                        MG::parameters::gradation_ratio(1.5).visitor(visitor));
  CHECK(started == cube.points.size());
  CHECK(modified == r.modified_vertices && modified > 0);
  CHECK(progress >= 1);

  // With std::ref the caller's own visitor is called (its state is kept).
  struct Stateful : MG::Gradation_visitor_base
  {
    std::size_t calls = 0;
    void on_progress(std::size_t, std::size_t) { ++calls; }
  } stateful;
  std::vector<double> h(cube.points.size(), 1.0);
  h[0] = 0.01;
  MG::grade_size_field(cube, boost::make_iterator_property_map(h.begin(), boost::identity_property_map()),
                       MG::parameters::visitor(std::ref(stateful)));
  CHECK(stateful.calls == 1);
  MG::grade_metric_field(cube, boost::make_iterator_property_map(M.begin(), boost::identity_property_map()),
                         MG::parameters::visitor(std::ref(stateful)));
  CHECK(stateful.calls >= 2);
}

TEST_CASE("bad tensors and parameters: named, and the caller's map unchanged")
{
  const Cube_mesh cube(2);
  std::vector<Eigen::Matrix3d> good;
  for(const auto& p : cube.points)
    good.push_back(diagonal_metric(example_1_sizes(p) * (p.x() + 1)));
  Eigen::Matrix3d non_symmetric = Eigen::Matrix3d::Identity();
  non_symmetric(0, 2) = 0.5;
  Eigen::Matrix3d negative = Eigen::Vector3d(1, -2, 3).asDiagonal();
  Eigen::Matrix3d singular = Eigen::Vector3d(1, 0, 3).asDiagonal();
  Eigen::Matrix3d with_nan = Eigen::Matrix3d::Identity();
  with_nan(1, 1) = std::numeric_limits<double>::quiet_NaN();
  Eigen::Matrix3d with_inf = Eigen::Matrix3d::Identity();
  with_inf(2, 2) = std::numeric_limits<double>::infinity();
  for(const Eigen::Matrix3d& bad : {non_symmetric, negative, singular, with_nan, with_inf}) {
    std::vector<Eigen::Matrix3d> M = good;
    M[13] = bad;
    const auto before = M;
    bool thrown = false;
    try {
      MG::grade_metric_field(cube, boost::make_iterator_property_map(M.begin(), boost::identity_property_map()),
                             MG::parameters::gradation_ratio(1.5));
    } catch(const MG::Invalid_input_error& e) {
      thrown = true;
      CHECK(e.parameter() == "metrics");
      CHECK(e.vertex_index() == 13);
      CHECK(e.position().size() == 3 && e.position()[0] == 0.5);
      CHECK(std::string(e.what()).find("vertex 13") != std::string::npos);
    }
    CHECK(thrown);
    for(std::size_t i = 0; i < M.size(); ++i)
      CHECK(M[i].cwiseEqual(before[i]).count() + M[i].array().isNaN().count() == 9);
  }
  // Parameters: the isotropy tolerance's range, the ratio.
  std::vector<Eigen::Matrix3d> M = good;
  auto map = boost::make_iterator_property_map(M.begin(), boost::identity_property_map());
  CHECK_THROWS(MG::grade_metric_field(cube, map, MG::parameters::isotropy_tolerance(1e-3)), MG::Invalid_input_error);
  CHECK_THROWS(MG::grade_metric_field(cube, map, MG::parameters::isotropy_tolerance(0.)), MG::Invalid_input_error);
  CHECK_THROWS(MG::grade_metric_field(cube, map, MG::parameters::gradation_ratio(1.)), MG::Invalid_input_error);
  CHECK(M == good);
}

TEST_MAIN()
