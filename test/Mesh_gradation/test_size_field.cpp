// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// grade_size_field: the paper's figure 12 chain, the closed form against a
// brute-force Bellman-Ford on random graphs, frozen vertices, per-vertex
// ratios, named-parameter chains, and every bad-input case (each leaving the
// caller's map unchanged).

#include "test_harness.h"

#include <CGAL/Mesh_gradation.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include <boost/graph/adjacency_list.hpp>
#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <utility>
#include <vector>

namespace MG = CGAL::Mesh_gradation;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_2 Point_2;
typedef K::Point_3 Point_3;
typedef boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS> Graph;

namespace {

template <class Point>
struct Test_graph
{
  Graph g;
  std::vector<Point> points;
  std::vector<std::pair<int, int> > edges;

  explicit Test_graph(std::vector<Point> pts) : g(pts.size()), points(std::move(pts)) {}
  void add_edge(int u, int v)
  {
    boost::add_edge(u, v, g);
    edges.emplace_back(u, v);
  }
  auto point_map() const
  {
    return boost::make_iterator_property_map(points.begin(), get(boost::vertex_index, g));
  }
  auto size_map(std::vector<double>& h) const
  {
    return boost::make_iterator_property_map(h.begin(), get(boost::vertex_index, g));
  }
};

Test_graph<Point_2> figure_12_chain()
{
  Test_graph<Point_2> t({Point_2(0, 0), Point_2(0.3, 0), Point_2(0.6, 0), Point_2(0.9, 0), Point_2(1.2, 0)});
  for(int i = 0; i < 4; ++i)
    t.add_edge(i, i + 1);
  return t;
}

// Brute force: relax every edge in both directions until nothing changes.
template <class Point>
std::vector<double> bellman_ford(const Test_graph<Point>& t, std::vector<double> h,
                                 const std::vector<double>& log_ratio,
                                 const std::vector<unsigned char>& frozen)
{
  for(bool changed = true; changed;) {
    changed = false;
    for(const auto& e : t.edges)
      for(int side = 0; side < 2; ++side) {
        const int p = side ? e.second : e.first, q = side ? e.first : e.second;
        const double L = std::sqrt(CGAL::squared_distance(t.points[p], t.points[q]));
        const double candidate = h[q] + L * std::min(log_ratio[p], log_ratio[q]);
        if(!frozen[p] && candidate < h[p]) {
          h[p] = candidate;
          changed = true;
        }
      }
  }
  return h;
}

Test_graph<Point_3> random_graph(std::mt19937& rng, int n, int m)
{
  std::uniform_real_distribution<double> coordinate(0, 1);
  std::vector<Point_3> pts;
  for(int i = 0; i < n; ++i)
    pts.emplace_back(coordinate(rng), coordinate(rng), coordinate(rng));
  pts[1] = pts[0]; // a zero-length edge below
  Test_graph<Point_3> t(pts);
  std::uniform_int_distribution<int> vertex(0, n - 1);
  t.add_edge(0, 1);
  for(int i = 0; i < m; ++i)
    t.add_edge(vertex(rng), vertex(rng)); // loops and repeated edges included
  return t;
}

} // namespace

TEST_CASE("figure 12 chain: 0.2, 0.5296, 0.8592, 1, 1 for gamma0 = 3")
{
  auto t = figure_12_chain();
  std::vector<double> h{0.2, 1, 1, 1, 1};
  const MG::Gradation_report r = MG::grade_size_field(
    t.g, t.size_map(h), MG::parameters::gradation_ratio(3.).vertex_point_map(t.point_map()));
  CHECK_CLOSE(h[0], 0.2, 1e-15);
  CHECK_CLOSE(h[1], 0.2 + 0.3 * std::log(3.), 1e-15);
  CHECK_CLOSE(h[2], 0.2 + 0.6 * std::log(3.), 1e-15);
  CHECK(h[3] == 1.);
  CHECK(h[4] == 1.);
  CHECK(std::abs(h[1] - 0.5296) < 5e-5 && std::abs(h[2] - 0.8592) < 5e-5);
  CHECK(r.converged);
  CHECK(r.modified_vertices == 2);
  CHECK(r.edge_visits == 8);
  CHECK(r.number_of_vertices == 5 && r.number_of_edges == 4);
}

TEST_CASE("named parameters chain in any order, from either namespace")
{
  auto t = figure_12_chain();
  const std::vector<double> h0{0.2, 1, 1, 1, 1};
  std::vector<double> a = h0, b = h0, c = h0, d = h0;
  MG::grade_size_field(t.g, t.size_map(a), MG::parameters::gradation_ratio(3.).vertex_point_map(t.point_map()));
  MG::grade_size_field(t.g, t.size_map(b), MG::parameters::vertex_point_map(t.point_map()).gradation_ratio(3.));
  MG::grade_size_field(t.g, t.size_map(c),
                       MG::parameters::gradation_ratio(CGAL::parameters::vertex_point_map(t.point_map()), 3.));
  MG::grade_size_field(t.g, t.size_map(d), MG::parameters::vertex_point_map(t.point_map())
                                             .geom_traits(K())
                                             .gradation_ratio(3.)
                                             .vertex_index_map(get(boost::vertex_index, t.g)));
  CHECK(a == b);
  CHECK(a == c);
  CHECK(a == d);
  CHECK(a[1] < 1.);
  // The default ratio is 1.5, and a plain CGAL chain is accepted.
  std::vector<double> e = h0, f = h0;
  MG::grade_size_field(t.g, t.size_map(e), CGAL::parameters::vertex_point_map(t.point_map()));
  MG::grade_size_field(t.g, t.size_map(f), MG::parameters::vertex_point_map(t.point_map()).gradation_ratio(1.5));
  CHECK(e == f);
  CHECK_CLOSE(e[1], 0.2 + 0.3 * std::log(1.5), 1e-15);
}

TEST_CASE("random graphs: Dijkstra equals Bellman-Ford, bound holds, idempotent")
{
  std::mt19937 rng(20261213);
  std::uniform_real_distribution<double> size(0.01, 1.0), ratio(1.05, 4.0), unit(0, 1);
  for(int trial = 0; trial < 20; ++trial) {
    auto t = random_graph(rng, 200, 600);
    std::vector<double> h0(200);
    for(double& x : h0)
      x = size(rng);
    const bool per_vertex = trial % 2 == 1;
    const bool with_frozen = trial % 4 >= 2;
    const double gamma0 = 1.2 + 0.3 * trial;
    std::vector<double> ratios(200, gamma0), log_ratio(200);
    if(per_vertex)
      for(double& x : ratios)
        x = ratio(rng);
    for(int i = 0; i < 200; ++i)
      log_ratio[i] = std::log(ratios[i]);
    std::vector<unsigned char> frozen(200, 0);
    std::vector<bool> frozen_bool(200, false);
    if(with_frozen)
      for(int i = 0; i < 200; ++i)
        frozen_bool[i] = (frozen[i] = unit(rng) < 0.1);

    std::vector<double> h = h0;
    const auto vim = get(boost::vertex_index, t.g);
    auto ratio_map = boost::make_iterator_property_map(ratios.begin(), vim);
    auto frozen_map = boost::make_iterator_property_map(frozen_bool.begin(), vim);
    auto np = MG::parameters::vertex_point_map(t.point_map()).gradation_ratio(gamma0);
    MG::Gradation_report r;
    if(per_vertex && with_frozen)
      r = MG::grade_size_field(t.g, t.size_map(h), np.vertex_gradation_ratio_map(ratio_map).vertex_is_frozen_map(frozen_map));
    else if(per_vertex)
      r = MG::grade_size_field(t.g, t.size_map(h), np.vertex_gradation_ratio_map(ratio_map));
    else if(with_frozen)
      r = MG::grade_size_field(t.g, t.size_map(h), np.vertex_is_frozen_map(frozen_map));
    else
      r = MG::grade_size_field(t.g, t.size_map(h), np);

    const std::vector<double> expected = bellman_ford(t, h0, log_ratio, frozen);
    std::size_t modified = 0;
    for(int i = 0; i < 200; ++i) {
      CHECK_CLOSE(h[i], expected[i], 1e-12);
      CHECK(h[i] <= h0[i]);
      if(frozen[i])
        CHECK(h[i] == h0[i]);
      modified += h[i] < h0[i];
    }
    CHECK(r.modified_vertices == modified);
    CHECK(r.edge_visits == 2 * r.number_of_edges);
    // The bound on every edge whose larger end is free.
    for(const auto& e : t.edges) {
      const double L = std::sqrt(CGAL::squared_distance(t.points[e.first], t.points[e.second]));
      const double bound = L * std::min(log_ratio[e.first], log_ratio[e.second]);
      const int larger = h[e.first] > h[e.second] ? e.first : e.second;
      if(!frozen[larger])
        CHECK(std::abs(h[e.first] - h[e.second]) <= bound * (1 + 1e-12) + 1e-15);
    }
    CHECK(h[0] == h[1] || frozen[0] || frozen[1]); // the zero-length edge
    // Idempotence.
    std::vector<double> again = h;
    const auto r2 = MG::grade_size_field(t.g, t.size_map(again), np);
    if(!per_vertex && !with_frozen) {
      CHECK(again == h);
      CHECK(r2.modified_vertices == 0);
    }
  }
}

TEST_CASE("frozen vertices keep their size, act as sources, do not relay")
{
  auto t = figure_12_chain();
  const auto vim = get(boost::vertex_index, t.g);
  // A frozen large size between the small one and the rest blocks propagation.
  std::vector<double> h{0.2, 1, 1, 1, 1};
  std::vector<bool> frozen{false, true, false, false, false};
  MG::grade_size_field(t.g, t.size_map(h), MG::parameters::gradation_ratio(3.)
                                             .vertex_point_map(t.point_map())
                                             .vertex_is_frozen_map(boost::make_iterator_property_map(frozen.begin(), vim)));
  CHECK(h == std::vector<double>({0.2, 1, 1, 1, 1}));
  // A frozen small size is a source.
  std::vector<double> g{1, 1, 0.1, 1, 1};
  std::vector<bool> frozen2{false, false, true, false, false};
  MG::grade_size_field(t.g, t.size_map(g), MG::parameters::gradation_ratio(3.)
                                             .vertex_point_map(t.point_map())
                                             .vertex_is_frozen_map(boost::make_iterator_property_map(frozen2.begin(), vim)));
  CHECK_CLOSE(g[1], 0.1 + 0.3 * std::log(3.), 1e-15);
  CHECK_CLOSE(g[3], 0.1 + 0.3 * std::log(3.), 1e-15);
  CHECK_CLOSE(g[0], 0.1 + 0.6 * std::log(3.), 1e-15);
  CHECK(g[2] == 0.1);
}

TEST_CASE("per-vertex ratios: an edge uses the smaller ratio of its ends")
{
  auto t = figure_12_chain();
  const auto vim = get(boost::vertex_index, t.g);
  std::vector<double> h{0.2, 1, 1, 1, 1};
  std::vector<double> ratio{3., 2., 4., 4., 4.};
  MG::grade_size_field(t.g, t.size_map(h), MG::parameters::vertex_point_map(t.point_map())
                                             .vertex_gradation_ratio_map(boost::make_iterator_property_map(ratio.begin(), vim)));
  CHECK_CLOSE(h[1], 0.2 + 0.3 * std::log(2.), 1e-15);
  CHECK_CLOSE(h[2], h[1] + 0.3 * std::log(2.), 1e-15);
  CHECK(h[3] == 1.); // h[2] + 0.3 ln 4 = 1.03 > 1
  CHECK(h[4] == 1.);
}

TEST_CASE("exact kernel points and float sizes")
{
  typedef CGAL::Exact_predicates_exact_constructions_kernel EK;
  std::vector<EK::Point_2> pts{EK::Point_2(0, 0), EK::Point_2(0.3, 0), EK::Point_2(0.6, 0)};
  Graph g(3);
  boost::add_edge(0, 1, g);
  boost::add_edge(1, 2, g);
  std::vector<float> h{0.2f, 1.f, 1.f};
  MG::grade_size_field(g, boost::make_iterator_property_map(h.begin(), get(boost::vertex_index, g)),
                       MG::parameters::gradation_ratio(3.).vertex_point_map(
                         boost::make_iterator_property_map(pts.begin(), get(boost::vertex_index, g))));
  CHECK_CLOSE(h[1], 0.2 + 0.3 * std::log(3.), 1e-7);
  CHECK_CLOSE(h[2], 0.2 + 0.6 * std::log(3.), 1e-7);
}

// ---- bad input: a clear error naming the culprit, the caller's map unchanged ----

using test_harness::expect_error;

TEST_CASE("bad gradation ratio: 1, 0.5, NaN, infinity")
{
  auto t = figure_12_chain();
  for(double gamma0 : {1., 0.5, -2., std::numeric_limits<double>::quiet_NaN(),
                       std::numeric_limits<double>::infinity()}) {
    std::vector<double> h{0.2, 1, 1, 1, 1};
    const std::vector<double> before = h;
    bool thrown;
    const auto e = expect_error([&] {
      MG::grade_size_field(t.g, t.size_map(h), MG::parameters::gradation_ratio(gamma0).vertex_point_map(t.point_map()));
    }, thrown);
    CHECK(thrown);
    CHECK(e.parameter() == "gradation_ratio");
    CHECK(!e.has_vertex());
    CHECK(std::string(e.what()).find("gradation_ratio") != std::string::npos);
    CHECK(h == before);
  }
}

TEST_CASE("bad sizes: zero, negative, NaN, infinity, each naming the vertex")
{
  auto t = figure_12_chain();
  for(double bad : {0., -1., std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    std::vector<double> h{0.2, 1, 1, bad, 1};
    const std::vector<double> before = h;
    bool thrown;
    const auto e = expect_error([&] {
      MG::grade_size_field(t.g, t.size_map(h), MG::parameters::gradation_ratio(3.).vertex_point_map(t.point_map()));
    }, thrown);
    CHECK(thrown);
    CHECK(e.parameter() == "sizes");
    CHECK(e.vertex_index() == 3);
    CHECK(e.position().size() == 2 && e.position()[0] == 0.9);
    CHECK(std::string(e.what()).find("vertex 3") != std::string::npos);
    // unchanged, bit for bit (NaN compares unequal to itself)
    for(int i = 0; i < 5; ++i)
      CHECK(h[i] == before[i] || (std::isnan(h[i]) && std::isnan(before[i])));
  }
}

TEST_CASE("bad points and bad per-vertex ratios name the vertex")
{
  auto t = figure_12_chain();
  const auto vim = get(boost::vertex_index, t.g);
  {
    t.points[2] = Point_2(std::numeric_limits<double>::quiet_NaN(), 0);
    std::vector<double> h{0.2, 1, 1, 1, 1};
    bool thrown;
    const auto e = expect_error([&] {
      MG::grade_size_field(t.g, t.size_map(h), MG::parameters::gradation_ratio(3.).vertex_point_map(t.point_map()));
    }, thrown);
    CHECK(thrown);
    CHECK(e.parameter() == "vertex_point_map");
    CHECK(e.vertex_index() == 2);
    CHECK(h == std::vector<double>({0.2, 1, 1, 1, 1}));
    t.points[2] = Point_2(0.6, 0);
  }
  for(double bad : {1., 0.9, std::numeric_limits<double>::quiet_NaN()}) {
    std::vector<double> h{0.2, 1, 1, 1, 1};
    std::vector<double> ratio{3., 3., 3., 3., bad};
    bool thrown;
    const auto e = expect_error([&] {
      MG::grade_size_field(t.g, t.size_map(h), MG::parameters::vertex_point_map(t.point_map())
        .vertex_gradation_ratio_map(boost::make_iterator_property_map(ratio.begin(), vim)));
    }, thrown);
    CHECK(thrown);
    CHECK(e.parameter() == "vertex_gradation_ratio_map");
    CHECK(e.vertex_index() == 4);
    CHECK(h == std::vector<double>({0.2, 1, 1, 1, 1}));
  }
}

TEST_CASE("repeated vertex_index_map values are an error, sparse ones are not; empty graph is not")
{
  auto t = figure_12_chain();
  std::vector<int> index{0, 1, 1, 3, 4}; // two vertices share index 1
  std::vector<double> h{0.2, 1, 1, 1, 1};
  bool thrown;
  const auto e = expect_error([&] {
    MG::grade_size_field(t.g, t.size_map(h), MG::parameters::vertex_point_map(t.point_map())
      .vertex_index_map(boost::make_iterator_property_map(index.begin(), get(boost::vertex_index, t.g))));
  }, thrown);
  CHECK(thrown);
  CHECK(e.parameter() == "vertex_index_map");
  CHECK(e.vertex_index() == 2);
  CHECK(h == std::vector<double>({0.2, 1, 1, 1, 1}));

  // Sparse or negative index values are accepted (only distinctness matters).
  std::vector<long> sparse{0, 1000000000L, 5, -3, 7};
  std::vector<double> hs{0.2, 1, 1, 1, 1};
  MG::grade_size_field(t.g, t.size_map(hs), MG::parameters::vertex_point_map(t.point_map()).gradation_ratio(3.)
    .vertex_index_map(boost::make_iterator_property_map(sparse.begin(), get(boost::vertex_index, t.g))));
  CHECK_CLOSE(hs[1], 0.2 + 0.3 * std::log(3.), 1e-15);
  CHECK_CLOSE(hs[2], 0.2 + 0.6 * std::log(3.), 1e-15);

  Graph empty;
  std::vector<Point_2> no_points;
  std::vector<double> no_sizes;
  const auto r = MG::grade_size_field(empty,
    boost::make_iterator_property_map(no_sizes.begin(), get(boost::vertex_index, empty)),
    MG::parameters::vertex_point_map(boost::make_iterator_property_map(no_points.begin(), get(boost::vertex_index, empty))));
  CHECK(r.converged && r.edge_visits == 0 && r.modified_vertices == 0 && r.number_of_vertices == 0);
  // An empty graph still rejects a bad ratio.
  CHECK_THROWS(MG::grade_size_field(empty,
    boost::make_iterator_property_map(no_sizes.begin(), get(boost::vertex_index, empty)),
    MG::parameters::gradation_ratio(0.5).vertex_point_map(
      boost::make_iterator_property_map(no_points.begin(), get(boost::vertex_index, empty)))),
    MG::Invalid_input_error);
}

TEST_MAIN()
