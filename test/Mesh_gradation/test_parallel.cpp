// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The parallel traversal (CGAL::Parallel_tag, TBB):
//  - sizes: the result equals the serial one bit for bit (the fixed point is
//    unique), with every option, on the cube and on a randomly numbered
//    Delaunay graph;
//  - tensors: the same result on 1, 2 and 4 threads, bit for bit, and every
//    invariant of the manual, section MGInvariants, met (the result may differ from the
//    serial one: the tensor fixed point depends on the order);
//  - below one block (8192 vertices) the parallel run is the serial one;
//  - the visit cap stops a parallel run too, deterministically;
//  - the parts built on several threads: the blocks are the quantile slabs,
//    the snapshot's rows are the serial ones (also from a 3D triangulation
//    that lists its edges in parts), and the tensors read in parallel give
//    the errors and the switch to full tensors of a serial read.

#include "test_harness.h"
#include "tensor_helpers.h"
#include "graph_helpers.h"
#include "fuzz/invariant_checks.h"
#include "structured_cube_mesh.h"
#include "worklist_seed_law.h"

#include <CGAL/Mesh_gradation.h>

#include <boost/range/irange.hpp>

#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>
#include <type_traits>
#include <utility>
#include <vector>

namespace MG = CGAL::Mesh_gradation;
typedef MG::Eigen_metric_kernel<double, 3> K3;
typedef Eigen::Matrix3d Metric;

namespace {

template <class F>
auto on_threads(int threads, F&& f)
{
  // More threads than cores is allowed: the result must not depend on it.
  tbb::global_control allow(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
  tbb::task_arena arena(threads);
  return arena.execute(f);
}

template <class T>
std::size_t count_differences(const std::vector<T>& a, const std::vector<T>& b)
{
  std::size_t d = 0;
  for(std::size_t i = 0; i < a.size(); ++i)
    d += !(a[i] == b[i]);
  return d;
}

std::vector<double> random_sizes(std::size_t n, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(std::log(0.002), std::log(0.2));
  std::vector<double> h(n);
  for(double& x : h)
    x = std::exp(u(rng));
  return h;
}

auto cube_size_map(std::vector<double>& h)
{
  return boost::make_iterator_property_map(h.begin(), boost::typed_identity_property_map<std::size_t>());
}

// A Delaunay graph whose vertices are numbered at random (the blocks are
// slabs of space, whatever the numbering), plus a few long edges.
struct Shuffled_delaunay
{
  std::vector<graph_helpers::Point_3> points;
  std::vector<std::pair<std::size_t, std::size_t> > edges;
  graph_helpers::Graph g;

  Shuffled_delaunay(int n, unsigned seed)
  {
    const graph_helpers::Delaunay_3_case c = graph_helpers::random_delaunay_3(n, seed);
    std::vector<std::size_t> new_number(c.points.size());
    std::iota(new_number.begin(), new_number.end(), std::size_t(0));
    std::mt19937 rng(seed + 1);
    std::shuffle(new_number.begin(), new_number.end(), rng);
    points.resize(c.points.size());
    for(std::size_t i = 0; i < c.points.size(); ++i)
      points[new_number[i]] = c.points[i];
    for(const auto& e : c.edges)
      edges.emplace_back(new_number[e.first], new_number[e.second]);
    // And long edges, across many slabs: the serial "rest" phase has work.
    for(int k = 0; k < 200; ++k)
      edges.emplace_back(rng() % points.size(), rng() % points.size());
    g = graph_helpers::Graph(points.size());
    for(const auto& e : edges)
      boost::add_edge(e.first, e.second, g);
  }
};

// Points and a list of edges, whose traits list the edges in parts.
struct Listed_edges
{
  std::vector<graph_helpers::Point_3> points;
  std::vector<std::pair<std::size_t, std::size_t> > edges;
};

struct Listed_point_map
{
  typedef std::size_t key_type;
  typedef graph_helpers::Point_3 value_type;
  typedef const value_type& reference;
  typedef boost::readable_property_map_tag category;
  const Listed_edges* mesh;
  friend reference get(const Listed_point_map& m, std::size_t v) { return m.mesh->points[v]; }
};

} // namespace

namespace CGAL {
namespace Mesh_gradation {
template <>
struct Gradation_graph_traits<Listed_edges>
{
  typedef std::size_t vertex_descriptor;
  static boost::integer_range<std::size_t> vertices(const Listed_edges& m)
  {
    return boost::irange(std::size_t(0), m.points.size());
  }
  template <class F>
  static void for_each_edge(const Listed_edges& m, F&& f)
  {
    for(const auto& e : m.edges)
      f(e.first, e.second);
  }
  template <class F>
  static void for_each_edge_in_part(const Listed_edges& m, std::size_t part, std::size_t parts, F&& f)
  {
    for(std::size_t e = part * m.edges.size() / parts; e < (part + 1) * m.edges.size() / parts; ++e)
      f(m.edges[e].first, m.edges[e].second);
  }
  static Listed_point_map vertex_point_map(const Listed_edges& m) { return Listed_point_map{&m}; }
};
} // namespace Mesh_gradation
} // namespace CGAL

TEST_CASE("parallel sizes equal the serial ones bit for bit on the cube")
{
  const Cube_mesh cube(40); // 68 921 vertices: 9 blocks
  CHECK(MG::internal::Vertex_blocks::count_for(cube.points.size()) == 9);
  for(const double gamma0 : {1.2, 1.5, 3.0}) {
    const std::vector<double> input = random_sizes(cube.points.size(), 7);
    std::vector<double> serial = input, parallel = input;
    const auto np = MG::parameters::gradation_ratio(gamma0);
    const MG::Gradation_report rs = MG::grade_size_field(cube, cube_size_map(serial), np);
    const MG::Gradation_report rp = on_threads(2, [&] {
      return MG::grade_size_field<CGAL::Parallel_tag>(cube, cube_size_map(parallel), np);
    });
    CHECK(count_differences(serial, parallel) == 0);
    CHECK(rp.modified_vertices == rs.modified_vertices && rp.modified_vertices > 0);
    CHECK(rp.converged && rp.number_of_edges == rs.number_of_edges);
    // Each block starts from all its vertices, then only what the seams change.
    CHECK(rp.edge_visits >= rs.edge_visits);
  }

  // Without a visitor the result is written on several threads (above); with
  // one, on the calling thread, in vertex order, one hook per changed vertex.
  struct Recorder : MG::Gradation_visitor_base
  {
    std::vector<std::size_t> modified;
    std::vector<std::thread::id> threads;
    void on_vertex_modified(std::size_t v, double, double)
    {
      modified.push_back(v);
      threads.push_back(std::this_thread::get_id());
    }
  };
  const std::vector<double> input = random_sizes(cube.points.size(), 7);
  std::vector<double> plain = input, visited = input;
  Recorder recorder;
  const std::thread::id caller = std::this_thread::get_id();
  const MG::Gradation_report rp = on_threads(2, [&] {
    return MG::grade_size_field<CGAL::Parallel_tag>(cube, cube_size_map(plain));
  });
  const MG::Gradation_report rv = on_threads(2, [&] {
    return MG::grade_size_field<CGAL::Parallel_tag>(cube, cube_size_map(visited),
                                                    MG::parameters::visitor(std::ref(recorder)));
  });
  std::size_t changed = 0;
  for(std::size_t v = 0; v < input.size(); ++v)
    changed += plain[v] != input[v];
  CHECK(count_differences(plain, visited) == 0 && rp.modified_vertices == changed &&
        rv.modified_vertices == changed && recorder.modified.size() == changed && changed > 0);
  CHECK(std::is_sorted(recorder.modified.begin(), recorder.modified.end()) &&
        std::adjacent_find(recorder.modified.begin(), recorder.modified.end()) == recorder.modified.end());
  CHECK(std::all_of(recorder.threads.begin(), recorder.threads.end(),
                    [&](const std::thread::id& t) { return t == caller; }));
}

TEST_CASE("parallel sizes equal the serial ones with every option, on a random numbering")
{
  const Shuffled_delaunay d(30000, 11);
  const std::size_t n = d.points.size();
  CHECK(MG::internal::Vertex_blocks::count_for(n) == 4);
  const auto points = graph_helpers::point_map(d.points, d.g);
  const auto index = get(boost::vertex_index, d.g);
  std::mt19937 rng(5);
  std::vector<double> ratio(n);
  std::vector<char> frozen(n);
  for(std::size_t i = 0; i < n; ++i) {
    ratio[i] = 1.1 + 2.0 * std::generate_canonical<double, 53>(rng);
    frozen[i] = rng() % 50 == 0;
  }
  const auto ratio_map = boost::make_iterator_property_map(ratio.begin(), index);
  const auto frozen_map = boost::make_iterator_property_map(frozen.begin(), index);
  const std::vector<double> input = random_sizes(n, 3);

  const auto compare = [&](const auto& np, std::vector<double> start) {
    std::vector<double> serial = start, parallel = start;
    const MG::Gradation_report rs =
      MG::grade_size_field(d.g, boost::make_iterator_property_map(serial.begin(), index), np);
    const MG::Gradation_report rp = on_threads(2, [&] {
      return MG::grade_size_field<CGAL::Parallel_tag>(d.g, boost::make_iterator_property_map(parallel.begin(), index),
                                                      np);
    });
    CHECK(count_differences(serial, parallel) == 0);
    CHECK(rp.modified_vertices == rs.modified_vertices && rp.modified_vertices > 0);
    return serial;
  };
  compare(MG::parameters::vertex_point_map(points).gradation_ratio(1.4), input);
  compare(MG::parameters::vertex_point_map(points).vertex_gradation_ratio_map(ratio_map), input);
  compare(MG::parameters::vertex_point_map(points).vertex_is_frozen_map(frozen_map).gradation_ratio(1.3), input);
  compare(MG::parameters::vertex_point_map(points)
            .vertex_is_frozen_map(frozen_map)
            .frozen_vertex_gradation_ratio(2.0)
            .gradation_ratio(1.3),
          input);
  // Local regrading: a graded field, then smaller sizes at a few vertices.
  std::vector<double> graded = compare(MG::parameters::vertex_point_map(points).gradation_ratio(1.4), input);
  std::vector<std::size_t> changed;
  for(std::size_t i = 0; i < n; i += 997) {
    graded[i] *= 0.01;
    changed.push_back(i);
  }
  compare(MG::parameters::vertex_point_map(points).gradation_ratio(1.4).changed_vertices(changed), graded);
}

namespace {

struct Tensor_run
{
  std::vector<Metric> M;
  MG::Gradation_report report;
};

template <class Graph, class NP>
Tensor_run grade_tensors_in_parallel(const Graph& g, const std::vector<Metric>& input, const NP& np, int threads)
{
  Tensor_run r{input, {}};
  r.report = on_threads(threads, [&] {
    return MG::grade_metric_field<CGAL::Parallel_tag>(
      g, boost::make_iterator_property_map(r.M.begin(), boost::typed_identity_property_map<std::size_t>()), np);
  });
  return r;
}

template <class Point>
void check_invariants(const std::vector<Point>& x, const std::vector<std::pair<std::size_t, std::size_t> >& edges,
                      const std::vector<Metric>& input, const Tensor_run& r, double gamma0)
{
  CHECK(r.report.converged && r.report.stalled_edges == 0);
  std::size_t not_spd = 0, coarser = 0;
  for(std::size_t i = 0; i < input.size(); ++i) {
    not_spd += !invariant_checks::is_finite_spd(r.M[i]);
    coarser += !(invariant_checks::worst_coarsening(input[i], r.M[i]) > -1e-9);
  }
  CHECK(not_spd == 0);
  CHECK(coarser == 0);
  std::vector<Eigen::Vector3d> points;
  for(const Point& p : x)
    points.emplace_back(p.x(), p.y(), p.z());
  CHECK(invariant_checks::law_bound_violations(MG::Seed_gradation_law<K3>(), points, edges, r.M, gamma0) == 0);
}

} // namespace

TEST_CASE("parallel tensors: the same on 1, 2 and 4 threads, and every invariant")
{
  // The seed's example 1 on the cube (diagonal tensors, 9 blocks).
  const Cube_mesh cube(40);
  std::vector<Metric> input;
  for(const auto& p : cube.points)
    input.push_back(diagonal_metric(example_1_sizes(p)));
  std::vector<std::pair<std::size_t, std::size_t> > cube_edges;
  MG::Gradation_graph_traits<Cube_mesh>::for_each_edge(
    cube, [&](std::size_t a, std::size_t b) { cube_edges.emplace_back(a, b); });

  // Which axes the parallel Dijkstra would grade: x (its small slab, x = 1/2,
  // is in every z-slab block) and y (constant: it is checked, not graded), not
  // z, whose small slab lies in one of the 9 blocks and is graded by the
  // sequential Dijkstra beside them.
  {
    const auto np = MG::parameters::gradation_ratio(1.5);
    const MG::internal::Graph_snapshot<Cube_mesh, decltype(np), true> snapshot(cube, np, "test");
    std::array<std::vector<double>, 3> h;
    for(const Metric& M : input)
      for(int k = 0; k < 3; ++k)
        h[std::size_t(k)].push_back(1 / std::sqrt(M(k, k)));
    CHECK(snapshot.blocks.count() == 9 && snapshot.blocks.numbering_follows_blocks());
    CHECK(!snapshot.blocks.smallest_sizes_in_few_blocks(h[0]) && !snapshot.blocks.smallest_sizes_in_few_blocks(h[1]) &&
          snapshot.blocks.smallest_sizes_in_few_blocks(h[2]));
    // The rule's edge: 4 of the 9 blocks (rest: 1) without a size within twice the smallest.
    std::vector<double> edge(input.size(), 1.);
    for(std::size_t v = 0; v < edge.size(); ++v)
      if(snapshot.blocks.block(std::uint32_t(v)) < 4)
        edge[v] = 2.5;
    CHECK(!snapshot.blocks.smallest_sizes_in_few_blocks(edge));
    for(std::size_t v = 0; v < edge.size(); ++v)
      if(snapshot.blocks.block(std::uint32_t(v)) == 4)
        edge[v] = 2.;
    CHECK(!snapshot.blocks.smallest_sizes_in_few_blocks(edge)); // 2 is within twice 1
    for(std::size_t v = 0; v < edge.size(); ++v)
      if(snapshot.blocks.block(std::uint32_t(v)) == 4)
        edge[v] = 2.5;
    CHECK(snapshot.blocks.smallest_sizes_in_few_blocks(edge));
  }

  // Graded axis by axis, x by the parallel Dijkstra, z by the sequential one,
  // y only checked: the serial result, bit for bit, on any number of threads.
  // The rounds may examine an edge more than twice per axis, the same number
  // of times on 1 and 2 threads.
  const auto exact = MG::parameters::gradation_ratio(1.5);
  Tensor_run serial{input, {}};
  serial.report = MG::grade_metric_field(
    cube, boost::make_iterator_property_map(serial.M.begin(), boost::typed_identity_property_map<std::size_t>()), exact);
  const Tensor_run axes = grade_tensors_in_parallel(cube, input, exact, 2);
  const Tensor_run axes_one_thread = grade_tensors_in_parallel(cube, input, exact, 1);
  CHECK(count_differences(serial.M, axes.M) == 0 && count_differences(serial.M, axes_one_thread.M) == 0 &&
        serial.report.modified_vertices > input.size() / 2);
  CHECK(serial.report.edge_visits == 3 * serial.report.number_of_edges &&
        axes.report.edge_visits > serial.report.edge_visits &&
        axes.report.edge_visits == axes_one_thread.report.edge_visits);

  // The worklist's parallel order.
  const auto np = MG::parameters::gradation_ratio(1.5).gradation_law(Worklist_seed_law());
  const Tensor_run one = grade_tensors_in_parallel(cube, input, np, 1);
  const Tensor_run two = grade_tensors_in_parallel(cube, input, np, 2);
  const Tensor_run four = grade_tensors_in_parallel(cube, input, np, 4);
  CHECK(count_differences(one.M, two.M) == 0 && count_differences(one.M, four.M) == 0);
  CHECK(one.report.edge_visits == two.report.edge_visits && one.report.edge_visits == four.report.edge_visits);
  CHECK(one.report.modified_vertices > input.size() / 2);
  check_invariants(cube.points, cube_edges, input, two, 1.5);
}

TEST_CASE("a diagonal field on a random numbering: whole axes or halves, the serial result")
{
  // The blocks' vertices are scattered through the numbers, so the snapshot
  // renumbers them and the axes are graded at the same time. Example 1's
  // y-axis is checked, not graded (the same size everywhere); its x- and
  // z-axes, one per thread on two threads, each take the sequential Dijkstra:
  // the serial visits. With z made uniform too, the one axis left is graded on
  // two halves: more visits. One thread grades whole axes. Every way gives
  // the serial result.
  const Shuffled_delaunay d(20000, 23);
  const Cube_mesh cube(40);
  const auto cube_np = MG::parameters::gradation_ratio(1.5);
  const MG::internal::Graph_snapshot<Cube_mesh, decltype(cube_np)> cube_snapshot(cube, cube_np, "test");
  CHECK(MG::internal::Vertex_blocks(cube_snapshot.graph).numbering_follows_blocks());
  const auto np = MG::parameters::vertex_point_map(graph_helpers::point_map(d.points, d.g)).gradation_ratio(1.5);
  const MG::internal::Graph_snapshot<graph_helpers::Graph, decltype(np)> snapshot(d.g, np, "test");
  CHECK(!MG::internal::Vertex_blocks(snapshot.graph).numbering_follows_blocks());
  for(const bool only_x : {false, true}) {
    std::vector<Metric> input;
    for(const auto& p : d.points) {
      Eigen::Vector3d h = example_1_sizes(Cube_mesh::Point(p.x(), p.y(), p.z()));
      if(only_x)
        h[2] = 0.25;
      input.push_back(diagonal_metric(h));
    }
    Tensor_run serial{input, {}}, one{input, {}}, two{input, {}};
    serial.report = MG::grade_metric_field(d.g, graph_helpers::vector_map(serial.M, d.g), np);
    for(Tensor_run* run : {&one, &two})
      run->report = on_threads(run == &one ? 1 : 2, [&] {
        return MG::grade_metric_field<CGAL::Parallel_tag>(d.g, graph_helpers::vector_map(run->M, d.g), np);
      });
    CHECK(count_differences(serial.M, one.M) == 0 && count_differences(serial.M, two.M) == 0);
    CHECK(serial.report.modified_vertices > input.size() / 10);
    const std::size_t three_visits = 3 * serial.report.number_of_edges;
    CHECK(serial.report.edge_visits == three_visits && one.report.edge_visits == three_visits);
    if(only_x)
      CHECK(two.report.edge_visits > three_visits && two.report.edge_visits < three_visits + serial.report.number_of_edges);
    else
      CHECK(two.report.edge_visits == three_visits);
  }
}

TEST_CASE("parallel tensors on random ellipsoids and a random numbering")
{
  const Shuffled_delaunay d(20000, 21);
  std::mt19937 rng(9);
  std::vector<Metric> input;
  for(std::size_t i = 0; i < d.points.size(); ++i)
    input.push_back(tensor_helpers::metric_from<3>(tensor_helpers::random_rotation(rng),
                                                   tensor_helpers::random_sizes(rng)));
  const auto np = MG::parameters::vertex_point_map(graph_helpers::point_map(d.points, d.g)).gradation_ratio(2.0);
  Tensor_run serial{input, {}};
  serial.report = MG::grade_metric_field(d.g, graph_helpers::vector_map(serial.M, d.g), np);
  Tensor_run one{input, {}}, two{input, {}};
  one.report = on_threads(1, [&] {
    return MG::grade_metric_field<CGAL::Parallel_tag>(d.g, graph_helpers::vector_map(one.M, d.g), np);
  });
  two.report = on_threads(2, [&] {
    return MG::grade_metric_field<CGAL::Parallel_tag>(d.g, graph_helpers::vector_map(two.M, d.g), np);
  });
  CHECK(count_differences(one.M, two.M) == 0);
  check_invariants(d.points, d.edges, input, two, 2.0);
  // Not the serial fixed point: the order differs (this documents it; if it
  // ever became equal, the doc's "may differ" would be worth revisiting).
  CHECK(count_differences(serial.M, two.M) > 0);
  CHECK(serial.report.modified_vertices > 0);
}

TEST_CASE("below one block, Parallel_tag and Parallel_if_available_tag give the serial result")
{
  const Cube_mesh cube(12); // 2197 vertices: one block
  CHECK(MG::internal::Vertex_blocks::count_for(cube.points.size()) == 1);
  std::vector<Metric> input;
  for(const auto& p : cube.points)
    input.push_back(diagonal_metric(example_1_sizes(p)));
  const auto np = MG::parameters::gradation_ratio(1.5).gradation_law(Worklist_seed_law());
  Tensor_run serial{input, {}};
  serial.report = MG::grade_metric_field(
    cube, boost::make_iterator_property_map(serial.M.begin(), boost::typed_identity_property_map<std::size_t>()), np);
  const Tensor_run parallel = grade_tensors_in_parallel(cube, input, np, 2);
  CHECK(count_differences(serial.M, parallel.M) == 0);
  CHECK(serial.report.edge_visits == parallel.report.edge_visits);
  std::vector<Metric> available = input;
  MG::grade_metric_field<CGAL::Parallel_if_available_tag>(
    cube, boost::make_iterator_property_map(available.begin(), boost::typed_identity_property_map<std::size_t>()), np);
  CHECK(count_differences(serial.M, available) == 0);

  // Empty and single-vertex graphs.
  graph_helpers::Graph empty, single(1);
  std::vector<Metric> none, one(1, Metric::Identity());
  std::vector<graph_helpers::Point_3> no_points, one_point(1, graph_helpers::Point_3(0, 0, 0));
  CHECK(MG::grade_metric_field<CGAL::Parallel_tag>(empty, graph_helpers::vector_map(none, empty),
                                                   MG::parameters::vertex_point_map(
                                                     graph_helpers::point_map(no_points, empty)))
          .converged);
  CHECK(MG::grade_metric_field<CGAL::Parallel_tag>(single, graph_helpers::vector_map(one, single),
                                                   MG::parameters::vertex_point_map(
                                                     graph_helpers::point_map(one_point, single)))
          .modified_vertices == 0);
}

TEST_CASE("the visit cap stops a parallel run, the same way on any number of threads")
{
  const Cube_mesh cube(40);
  std::vector<Metric> input;
  for(const auto& p : cube.points)
    input.push_back(diagonal_metric(example_1_sizes(p)));
  const auto np = MG::parameters::gradation_ratio(1.5).maximum_edge_visits(100000);
  const Tensor_run one = grade_tensors_in_parallel(cube, input, np, 1);
  const Tensor_run two = grade_tensors_in_parallel(cube, input, np, 2);
  CHECK(!one.report.converged && !two.report.converged);
  CHECK(one.report.edge_visits >= 100000);
  CHECK(one.report.edge_visits == two.report.edge_visits);
  CHECK(count_differences(one.M, two.M) == 0);
}

TEST_CASE("the blocks are the quantile slabs, and a parallel snapshot is the serial one, renumbered or not")
{
  // The cube has 41 distinct values per coordinate (ties at every bound);
  // the Delaunay points have none. Oracle: the sorted coordinates.
  const Cube_mesh cube(40);
  const Shuffled_delaunay d(30000, 13);
  const auto np = MG::parameters::gradation_ratio(1.5);
  const auto expected_blocks = [](const auto& graph, std::size_t count) {
    int axis = 0;
    double longest = -1;
    for(int i = 0; i < 3; ++i) {
      double lo = 1e300, hi = -1e300;
      for(const auto& p : graph.position) {
        lo = (std::min)(lo, p[std::size_t(i)]);
        hi = (std::max)(hi, p[std::size_t(i)]);
      }
      if(hi - lo >= longest) {
        longest = hi - lo;
        axis = i;
      }
    }
    std::vector<double> sorted;
    for(const auto& p : graph.position)
      sorted.push_back(p[std::size_t(axis)]);
    std::sort(sorted.begin(), sorted.end());
    std::vector<double> bounds;
    for(std::size_t k = 1; k < count; ++k)
      bounds.push_back(sorted[k * sorted.size() / count]);
    std::vector<std::size_t> block;
    for(const auto& p : graph.position)
      block.push_back(std::size_t(std::upper_bound(bounds.begin(), bounds.end(), p[std::size_t(axis)]) -
                                  bounds.begin()));
    return block;
  };
  const auto blocks_of = [](const auto& graph, int threads) {
    return on_threads(threads, [&] {
      const MG::internal::Vertex_blocks blocks(graph);
      std::vector<std::size_t> block;
      for(std::uint32_t v = 0; v < graph.number_of_vertices(); ++v)
        block.push_back(blocks.block(v));
      return block;
    });
  };
  const MG::internal::Graph_snapshot<Cube_mesh, decltype(np)> cube_snapshot(cube, np, "test");
  const std::vector<std::size_t> cube_blocks = expected_blocks(cube_snapshot.graph, 9);
  CHECK(blocks_of(cube_snapshot.graph, 2) == cube_blocks && blocks_of(cube_snapshot.graph, 1) == cube_blocks);
  CHECK(std::count(cube_blocks.begin(), cube_blocks.end(), std::size_t(8)) > 0);

  // The Delaunay graph with every edge twice (once reversed) and a loop per
  // hundredth vertex: rows to deduplicate and move down.
  graph_helpers::Graph g(d.points.size());
  for(const auto& e : d.edges) {
    boost::add_edge(e.first, e.second, g);
    boost::add_edge(e.second, e.first, g);
  }
  for(std::size_t v = 0; v < d.points.size(); v += 100)
    boost::add_edge(v, v, g);
  const auto dnp = MG::parameters::vertex_point_map(graph_helpers::point_map(d.points, g));
  typedef MG::internal::Graph_snapshot<graph_helpers::Graph, decltype(dnp)> Serial_snapshot;
  typedef MG::internal::Graph_snapshot<graph_helpers::Graph, decltype(dnp), true> Parallel_snapshot;
  const Serial_snapshot serial(g, dnp, "test");
  // Its numbering is random, not along the blocks: a parallel snapshot
  // renumbers the vertices block after block, each block's in increasing
  // order, and is otherwise the serial one, on any number of threads.
  const auto is_serial_renumbered = [&](const Parallel_snapshot& p) {
    const auto& old = p.graph_number;
    const std::size_t n = serial.number_of_vertices();
    bool same = old.size() == n && p.number_of_vertices() == n && p.blocks.renumbered() &&
                p.graph.number_of_arcs() == serial.graph.number_of_arcs();
    for(std::uint32_t i = 0; same && i < n; ++i) {
      same = p.vertices[i] == serial.vertices[old[i]] && p.graph.position[i] == serial.graph.position[old[i]] &&
             p.number_in_graph(i) == old[i] &&
             (i == 0 || p.blocks.block(i - 1) < p.blocks.block(i) ||
              (p.blocks.block(i - 1) == p.blocks.block(i) && old[i - 1] < old[i]));
      std::vector<std::uint32_t> row;
      for(std::size_t a = p.graph.row_begin[i]; a < p.graph.row_begin[i + 1]; ++a) {
        same = same && (a == p.graph.row_begin[i] || p.graph.arc_target[a - 1] < p.graph.arc_target[a]);
        row.push_back(old[p.graph.arc_target[a]]);
      }
      std::sort(row.begin(), row.end());
      same = same && std::equal(row.begin(), row.end(), serial.graph.arc_target.begin() + std::ptrdiff_t(serial.graph.row_begin[old[i]]),
                                serial.graph.arc_target.begin() + std::ptrdiff_t(serial.graph.row_begin[old[i] + 1]));
    }
    return same;
  };
  const Parallel_snapshot parallel = on_threads(2, [&] { return Parallel_snapshot(g, dnp, "test"); });
  CHECK(is_serial_renumbered(parallel) && serial.graph_number.empty());
  // Its arcs placed by 3 threads (two place them, each from half the edges)
  // and by 4 (two ranges of rows, two threads to each): still the same rows.
  const Parallel_snapshot three = on_threads(3, [&] { return Parallel_snapshot(g, dnp, "test"); });
  CHECK(is_serial_renumbered(three) && three.graph_number == parallel.graph_number &&
        three.graph.arc_target == parallel.graph.arc_target);
  const Parallel_snapshot four = on_threads(4, [&] { return Parallel_snapshot(g, dnp, "test"); });
  CHECK(is_serial_renumbered(four) && four.graph_number == parallel.graph_number &&
        four.graph.row_begin == parallel.graph.row_begin && four.graph.arc_target == parallel.graph.arc_target);
  // Rows as enumerated (what the calls take): the repeats and loops dropped as
  // well, the same rows on 2, 3 and 4 threads, and once sorted the rows above.
  {
    const auto as_enumerated = MG::internal::Row_order::as_enumerated;
    Serial_snapshot serial_rows(g, dnp, "test", as_enumerated);
    Parallel_snapshot two_rows = on_threads(2, [&] { return Parallel_snapshot(g, dnp, "test", as_enumerated); });
    const Parallel_snapshot three_rows =
      on_threads(3, [&] { return Parallel_snapshot(g, dnp, "test", as_enumerated); });
    const Parallel_snapshot four_rows =
      on_threads(4, [&] { return Parallel_snapshot(g, dnp, "test", as_enumerated); });
    std::size_t unsorted_rows = 0;
    for(std::size_t u = 0; u < two_rows.number_of_vertices(); ++u)
      unsorted_rows += !std::is_sorted(two_rows.graph.arc_target.begin() + std::ptrdiff_t(two_rows.graph.row_begin[u]),
                                       two_rows.graph.arc_target.begin() + std::ptrdiff_t(two_rows.graph.row_begin[u + 1]));
    CHECK(unsorted_rows > two_rows.number_of_vertices() / 4 && two_rows.graph.row_begin == three_rows.graph.row_begin &&
          two_rows.graph.arc_target == three_rows.graph.arc_target &&
          two_rows.graph.row_begin == four_rows.graph.row_begin && two_rows.graph.arc_target == four_rows.graph.arc_target);
    // Each row in the serial row's order: the enumeration's, whatever the threads.
    bool serial_order = two_rows.graph_number.size() == two_rows.number_of_vertices();
    for(std::size_t i = 0; serial_order && i < two_rows.number_of_vertices(); ++i) {
      const std::size_t old = two_rows.graph_number[i], begin = two_rows.graph.row_begin[i];
      const std::size_t degree = two_rows.graph.row_begin[i + 1] - begin;
      serial_order = degree == serial_rows.graph.row_begin[old + 1] - serial_rows.graph.row_begin[old];
      for(std::size_t k = 0; serial_order && k < degree; ++k)
        serial_order = two_rows.graph_number[two_rows.graph.arc_target[begin + k]] ==
                       serial_rows.graph.arc_target[serial_rows.graph.row_begin[old] + k];
    }
    CHECK(serial_order);
    MG::internal::sort_rows<false>(serial_rows.graph);
    MG::internal::sort_rows<true>(two_rows.graph);
    CHECK(serial_rows.graph.row_begin == serial.graph.row_begin &&
          serial_rows.graph.arc_target == serial.graph.arc_target &&
          two_rows.graph.row_begin == parallel.graph.row_begin && two_rows.graph.arc_target == parallel.graph.arc_target);
  }
  // The cube's numbering follows the blocks: the parallel snapshot keeps it, and is the serial one.
  const MG::internal::Graph_snapshot<Cube_mesh, decltype(np), true> cube_parallel =
    on_threads(2, [&] { return MG::internal::Graph_snapshot<Cube_mesh, decltype(np), true>(cube, np, "test"); });
  CHECK(cube_parallel.graph_number.empty() && !cube_parallel.blocks.renumbered() &&
        cube_parallel.graph.row_begin == cube_snapshot.graph.row_begin &&
        cube_parallel.graph.arc_target == cube_snapshot.graph.arc_target);
  // Each row sorted, without repeats or loops, and one arc per edge end.
  std::size_t arcs = 0, unsorted = 0;
  for(std::size_t u = 0; u < serial.number_of_vertices(); ++u)
    for(std::size_t a = serial.graph.row_begin[u]; a < serial.graph.row_begin[u + 1]; ++a, ++arcs)
      unsorted += (a > serial.graph.row_begin[u] && serial.graph.arc_target[a - 1] >= serial.graph.arc_target[a]) ||
                  serial.graph.arc_target[a] == u;
  std::vector<std::pair<std::size_t, std::size_t> > distinct;
  for(const auto& e : d.edges)
    if(e.first != e.second)
      distinct.emplace_back((std::min)(e.first, e.second), (std::max)(e.first, e.second));
  std::sort(distinct.begin(), distinct.end());
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  CHECK(unsorted == 0 && arcs == 2 * distinct.size());
  const std::vector<std::size_t> delaunay_blocks = expected_blocks(serial.graph, 4);
  CHECK(blocks_of(serial.graph, 2) == delaunay_blocks);
  // The parallel snapshot cut the same blocks beside its edge pass; the serial one cut none.
  std::vector<std::size_t> snapshot_blocks(parallel.number_of_vertices());
  for(std::uint32_t v = 0; v < parallel.number_of_vertices(); ++v)
    snapshot_blocks[parallel.number_in_graph(v)] = parallel.blocks.block(v);
  CHECK(snapshot_blocks == delaunay_blocks && parallel.blocks.count() == 4 && serial.blocks.count() == 0);
  for(std::size_t b = 0; b < 4; ++b) // no ties: equal slabs
    CHECK(std::size_t(std::count(delaunay_blocks.begin(), delaunay_blocks.end(), b)) == d.points.size() / 4);
  // Merged into halves: blocks 0-1 and 2-3, their members in order.
  const MG::internal::Vertex_blocks halves = parallel.blocks.merged(2);
  bool merged = halves.count() == 2 && halves.renumbered() && parallel.blocks.merged(4).count() == 4;
  std::vector<std::uint32_t> members;
  for(std::size_t b = 0; b < 2; ++b)
    for(const std::uint32_t v : halves.members(b)) {
      merged = merged && halves.block(v) == b && parallel.blocks.block(v) / 2 == b;
      members.push_back(v);
    }
  CHECK(merged && members.size() == d.points.size() && std::is_sorted(members.begin(), members.end()));
}

TEST_CASE("a few far outliers do not choose the blocks' axis")
{
  // 30000 random points in [0, 1] x [0, 0.5] x [0, 0.5], then 10 more at
  // y = +-50 (as the far points a parallel Mesh_3 run keeps): the box's
  // longest side becomes y, but the slabs must still cut across x.
  // Oracle: the quantile slabs of the sorted x coordinates.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> uniform(0, 1);
  MG::internal::Large_vector<std::array<double, 3> > position;
  for(int i = 0; i < 30000; ++i) {
    const double x = uniform(rng), y = 0.5 * uniform(rng), z = 0.5 * uniform(rng);
    position.push_back({x, y, z});
  }
  for(int i = 0; i < 10; ++i)
    position.push_back({0.1 * i, i % 2 == 0 ? 50. : -50., 0.25});
  const std::size_t count = MG::internal::Vertex_blocks::count_for(position.size());
  CHECK(count == 4);
  std::vector<double> sorted;
  for(const auto& p : position)
    sorted.push_back(p[0]);
  std::sort(sorted.begin(), sorted.end());
  std::vector<double> bounds;
  for(std::size_t k = 1; k < count; ++k)
    bounds.push_back(sorted[k * sorted.size() / count]);
  const auto blocks = on_threads(2, [&] { return MG::internal::Vertex_blocks(position); });
  bool slabs = MG::internal::Vertex_blocks::slab_axis(position) == 0 && blocks.count() == count;
  for(std::uint32_t v = 0; v < position.size(); ++v)
    slabs = slabs && blocks.block(v) == std::size_t(std::upper_bound(bounds.begin(), bounds.end(), position[v][0]) -
                                                    bounds.begin());
  CHECK(slabs);
  // Without a side much narrower, the box decides, the last of equal sides first: z for a cube.
  const Cube_mesh cube(24);
  MG::internal::Large_vector<std::array<double, 3> > grid;
  for(const auto& p : cube.points)
    grid.push_back({p[0], p[1], p[2]});
  CHECK(MG::internal::Vertex_blocks::slab_axis(grid) == 2);
  grid.push_back({1.01, 0.5, 0.5}); // x longer by 1 %: x
  CHECK(MG::internal::Vertex_blocks::slab_axis(grid) == 0);
}

TEST_CASE("a renumbered parallel call names vertices and calls hooks in the graph's numbering")
{
  // A random numbering: the parallel snapshot renumbers the vertices block
  // after block. Two bad vertices, `early` (a small number, in the last
  // block) and `late` (a large one, in the first block): the renumbered
  // snapshot meets `late` first, and every error must still name `early`, as
  // a sequential call does.
  const Shuffled_delaunay d(20000, 29);
  const std::size_t n = d.points.size();
  const auto points = graph_helpers::point_map(d.points, d.g);
  const auto np = MG::parameters::vertex_point_map(points).gradation_ratio(1.5);
  typedef MG::internal::Graph_snapshot<graph_helpers::Graph, decltype(np), true> Parallel_snapshot;
  const Parallel_snapshot snapshot = on_threads(2, [&] { return Parallel_snapshot(d.g, np, "test"); });
  CHECK(!snapshot.graph_number.empty() && snapshot.blocks.count() == 3);
  std::size_t late = 0, early = n;
  for(std::uint32_t i = 0; i < n; ++i) {
    const std::size_t number = snapshot.number_in_graph(i);
    if(snapshot.blocks.block(i) == 0 && number > late)
      late = number;
    if(snapshot.blocks.block(i) == 2 && number < early)
      early = number;
  }
  CHECK(early < late);
  if(early >= late)
    return;
  const auto index = get(boost::vertex_index, d.g);
  const std::string named = "vertex " + std::to_string(early) + " at (";

  // Both calls name `early`, and write nothing.
  const auto errors_name_early = [&](auto&& grade) {
    for(const bool parallel : {false, true}) {
      std::size_t vertex = MG::Invalid_input_error::no_vertex;
      std::string what;
      try {
        on_threads(2, [&] { return grade(parallel); });
      } catch(const MG::Invalid_input_error& e) {
        vertex = e.vertex_index();
        what = e.what();
      }
      CHECK(vertex == early && what.find(named) != std::string::npos);
    }
  };
  const std::vector<double> input = random_sizes(n, 31);
  std::vector<double> bad = input;
  bad[late] = -1.;
  bad[early] = std::nan("");
  errors_name_early([&](bool parallel) {
    std::vector<double> h = bad;
    const auto map = boost::make_iterator_property_map(h.begin(), index);
    const MG::Gradation_report r = parallel ? MG::grade_size_field<CGAL::Parallel_tag>(d.g, map, np)
                                            : MG::grade_size_field(d.g, map, np);
    return r;
  });
  std::vector<double> ratio(n, 1.5);
  ratio[late] = ratio[early] = 0.5;
  errors_name_early([&](bool parallel) {
    std::vector<double> h = input;
    const auto map = boost::make_iterator_property_map(h.begin(), index);
    const auto rnp = np.vertex_gradation_ratio_map(boost::make_iterator_property_map(ratio.begin(), index));
    return parallel ? MG::grade_size_field<CGAL::Parallel_tag>(d.g, map, rnp) : MG::grade_size_field(d.g, map, rnp);
  });
  // (An associative map that lacks a vertex is a precondition violation, not
  // an error the package can find: manual, section MGErrors.)
  std::vector<Metric> metrics;
  for(const auto& p : d.points)
    metrics.push_back(diagonal_metric(example_1_sizes(Cube_mesh::Point(p.x(), p.y(), p.z()))));
  metrics[late] = -Metric::Identity();
  metrics[early](0, 0) = std::nan("");
  errors_name_early([&](bool parallel) {
    std::vector<Metric> M = metrics;
    const auto map = graph_helpers::vector_map(M, d.g);
    return parallel ? MG::grade_metric_field<CGAL::Parallel_tag>(d.g, map, np) : MG::grade_metric_field(d.g, map, np);
  });

  // With a visitor, the hooks see the vertices in the graph's order, as in a
  // sequential call.
  struct Recorder : MG::Gradation_visitor_base
  {
    std::vector<std::size_t> modified;
    void on_vertex_modified(std::size_t v, double, double) { modified.push_back(v); }
  };
  Recorder serial_hooks, parallel_hooks;
  std::vector<double> serial = input, parallel = input;
  MG::grade_size_field(d.g, boost::make_iterator_property_map(serial.begin(), index),
                       np.visitor(std::ref(serial_hooks)));
  on_threads(2, [&] {
    return MG::grade_size_field<CGAL::Parallel_tag>(d.g, boost::make_iterator_property_map(parallel.begin(), index),
                                                    np.visitor(std::ref(parallel_hooks)));
  });
  CHECK(count_differences(serial, parallel) == 0 && serial_hooks.modified.size() > n / 10);
  CHECK(parallel_hooks.modified == serial_hooks.modified);
  CHECK(std::is_sorted(parallel_hooks.modified.begin(), parallel_hooks.modified.end()));
}

TEST_CASE("loop helpers: the first index, counts, and which error run_beside() throws")
{
  const std::size_t k = 100000;
  const auto multiple_of = [](std::size_t m) { return [m](std::size_t i) { return i > 0 && i % m == 0; }; };
  const auto first_index = [&](std::size_t m) {
    return on_threads(2, [&] { return MG::internal::first_index<true>(k, multiple_of(m)); });
  };
  CHECK(first_index(30001) == 30001 && MG::internal::first_index<false>(k, multiple_of(30001)) == 30001);
  CHECK(first_index(k) == k); // none: k
  CHECK(on_threads(2, [&] { return MG::internal::count_indices<true>(k, multiple_of(7)); }) == (k - 1) / 7);
  CHECK(MG::internal::count_indices<false>(k, multiple_of(7)) == (k - 1) / 7);

  const auto thrown = [](bool main_throws, bool beside_throws) {
    return on_threads(2, [&] {
      bool beside_ran = false;
      std::string what = "none";
      try {
        MG::internal::run_beside(
          [&] {
            if(main_throws)
              throw std::runtime_error("main");
          },
          [&] {
            beside_ran = true;
            if(beside_throws)
              throw std::runtime_error("beside");
          });
      } catch(const std::runtime_error& e) {
        what = e.what();
      }
      return beside_ran ? what : std::string("beside did not run");
    });
  };
  CHECK(thrown(false, false) == "none");
  CHECK(thrown(true, false) == "main");
  CHECK(thrown(false, true) == "beside");
  CHECK(thrown(true, true) == "main");
}

TEST_CASE("tensors read on several threads: the first bad vertex, and the switch to full tensors")
{
  const Cube_mesh cube(40); // 68 921 vertices: many ranges of the parallel read
  std::vector<Metric> input;
  for(const auto& p : cube.points)
    input.push_back(diagonal_metric(example_1_sizes(p)));
  const auto np = MG::parameters::gradation_ratio(1.5);
  const auto first_error = [&](const std::vector<Metric>& field) {
    std::vector<Metric> copy = field;
    std::size_t vertex = MG::Invalid_input_error::no_vertex;
    try {
      on_threads(2, [&] {
        return MG::grade_metric_field<CGAL::Parallel_tag>(
          cube, boost::make_iterator_property_map(copy.begin(), boost::typed_identity_property_map<std::size_t>()),
          np);
      });
    } catch(const MG::Invalid_input_error& e) {
      vertex = e.parameter() == "metrics" ? e.vertex_index() : MG::Invalid_input_error::no_vertex - 1;
    }
    // Nothing written (compared bit for bit: the fields hold NaN).
    CHECK(std::memcmp(copy.data(), field.data(), field.size() * sizeof(Metric)) == 0);
    return vertex;
  };
  Metric rotated = Metric::Identity();
  rotated(0, 1) = rotated(1, 0) = 0.5;
  std::vector<Metric> bad = input;
  bad[60000] = -Metric::Identity();
  bad[30000](0, 0) = std::nan("");
  CHECK(first_error(bad) == 30000);
  bad[10000] = rotated; // not diagonal: the checks go on past it
  CHECK(first_error(bad) == 30000);
  bad = input;
  bad[0] = rotated; // not diagonal at the first vertex
  bad[100](1, 2) = 2;
  CHECK(first_error(bad) == 100);

  // One tensor that is not diagonal, late: the seed law then grades full
  // tensors, as a law that never grades axis by axis does, bit for bit.
  std::vector<Metric> late = input;
  late[50000] = rotated * 400.;
  const Tensor_run seed_law = grade_tensors_in_parallel(cube, late, np, 2);
  const Tensor_run worklist_law =
    grade_tensors_in_parallel(cube, late, MG::parameters::gradation_ratio(1.5).gradation_law(Worklist_seed_law()), 2);
  CHECK(count_differences(seed_law.M, worklist_law.M) == 0 && seed_law.report.modified_vertices > 0);
  CHECK(seed_law.report.edge_visits == worklist_law.report.edge_visits);
}

TEST_CASE("points read on several threads: the error names the first non-finite one")
{
  Cube_mesh cube(40); // 68 921 vertices: many ranges of the parallel read
  const double nan = std::nan("");
  cube.points[60000] = Cube_mesh::Point(nan, 0, 0);
  cube.points[30000] = Cube_mesh::Point(0, std::numeric_limits<double>::infinity(), 0);
  cube.points[45000] = Cube_mesh::Point(0, 0, nan);
  const std::vector<double> input(cube.points.size(), 0.1);
  const auto first_error = [&](auto parallel) {
    std::vector<double> sizes = input;
    const auto map = boost::make_iterator_property_map(sizes.begin(), boost::typed_identity_property_map<std::size_t>());
    std::size_t vertex = MG::Invalid_input_error::no_vertex;
    try {
      if constexpr(decltype(parallel)::value)
        on_threads(2, [&] { return MG::grade_size_field<CGAL::Parallel_tag>(cube, map); });
      else
        MG::grade_size_field(cube, map);
    } catch(const MG::Invalid_input_error& e) {
      vertex = e.parameter() == "vertex_point_map" ? e.vertex_index() : MG::Invalid_input_error::no_vertex - 1;
    }
    CHECK(sizes == input);
    return vertex;
  };
  CHECK(first_error(std::false_type()) == 30000);
  CHECK(first_error(std::true_type()) == 30000);
}

TEST_CASE("a 3D triangulation lists its edges in parts, and its parallel snapshot is the serial one")
{
  typedef CGAL::Delaunay_triangulation_3<graph_helpers::K> Dt;
  typedef MG::Gradation_graph_traits<Dt> Traits;
  static_assert(MG::internal::Has_edge_parts<Traits, Dt>::value, "3D triangulations list their edges in parts");
  static_assert(!MG::internal::Has_edge_parts<MG::Gradation_graph_traits<Cube_mesh>, Cube_mesh>::value,
                "the cube's traits have no parts");
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<graph_helpers::Point_3> points;
  for(int i = 0; i < 20000; ++i)
    points.emplace_back(u(rng), u(rng), u(rng));
  const Dt dt(points.begin(), points.end());

  // Oracle: finite_edges(), as pairs of vertex addresses.
  typedef std::pair<const void*, const void*> Edge;
  const auto edge_of = [](Dt::Vertex_handle a, Dt::Vertex_handle b) {
    const void *p = &*a, *q = &*b;
    return std::less<const void*>()(p, q) ? Edge(p, q) : Edge(q, p);
  };
  std::vector<Edge> expected;
  for(const auto& e : dt.finite_edges())
    expected.push_back(edge_of(e.first->vertex(e.second), e.first->vertex(e.third)));
  std::sort(expected.begin(), expected.end());
  std::size_t whole = 0;
  Traits::for_each_edge(dt, [&](Dt::Vertex_handle, Dt::Vertex_handle) { ++whole; });
  CHECK(whole > expected.size()); // repeats: the parts must cut the same scan
  // Any number of parts (2: from both ends; 3 and 8 step to their first cell)
  // lists every edge and only edges, each cell in exactly one part.
  for(const std::size_t parts : {1, 2, 3, 8}) {
    std::vector<Edge> listed;
    for(std::size_t part = 0; part < parts; ++part)
      Traits::for_each_edge_in_part(dt, part, parts,
                                    [&](Dt::Vertex_handle a, Dt::Vertex_handle b) { listed.push_back(edge_of(a, b)); });
    const std::size_t reported = listed.size();
    std::sort(listed.begin(), listed.end());
    listed.erase(std::unique(listed.begin(), listed.end()), listed.end());
    CHECK(reported == whole && listed == expected);
  }
  // In dimension 2 part 0 lists every edge, the others none.
  std::vector<graph_helpers::Point_3> flat;
  for(int i = 0; i < 300; ++i)
    flat.emplace_back(u(rng), u(rng), 0.5);
  const Dt plane(flat.begin(), flat.end());
  std::size_t in_part[2] = {0, 0};
  for(std::size_t part = 0; part < 2; ++part)
    Traits::for_each_edge_in_part(plane, part, 2, [&](Dt::Vertex_handle, Dt::Vertex_handle) { ++in_part[part]; });
  CHECK(plane.dimension() == 2 && in_part[0] == plane.number_of_finite_edges() && in_part[1] == 0);

  // The parallel snapshot (edges in parts, then renumbered: the numbering
  // follows the insertion, not the slabs) has the serial one's neighbours.
  const auto np = MG::parameters::gradation_ratio(1.5);
  typedef MG::internal::Graph_snapshot<Dt, decltype(np)> Serial_snapshot;
  typedef MG::internal::Graph_snapshot<Dt, decltype(np), true> Parallel_snapshot;
  const Serial_snapshot serial(dt, np, "test");
  const auto neighbours = [](const auto& snapshot) {
    std::map<const void*, std::vector<const void*> > by_vertex;
    for(std::size_t i = 0; i < snapshot.number_of_vertices(); ++i) {
      auto& row = by_vertex[&*snapshot.vertices[i]];
      for(std::size_t a = snapshot.graph.row_begin[i]; a < snapshot.graph.row_begin[i + 1]; ++a)
        row.push_back(&*snapshot.vertices[snapshot.graph.arc_target[a]]);
      std::sort(row.begin(), row.end());
    }
    return by_vertex;
  };
  const auto expected_rows = neighbours(serial);
  std::size_t arcs = 0;
  for(const auto& row : expected_rows)
    arcs += row.second.size();
  CHECK(arcs == 2 * expected.size() && serial.number_of_vertices() == dt.number_of_vertices());
  for(const int threads : {2, 3}) {
    const Parallel_snapshot parallel = on_threads(threads, [&] { return Parallel_snapshot(dt, np, "test"); });
    CHECK(!parallel.graph_number.empty() && parallel.graph.number_of_arcs() == serial.graph.number_of_arcs() &&
          neighbours(parallel) == expected_rows);
  }
  // A user's type listing its edges in parts: the same rows as a serial
  // snapshot (the parts' lists placed in order, renumbered), and a bad edge
  // end in one part is the serial call's error, the field untouched.
  const Shuffled_delaunay d(20000, 41);
  Listed_edges listed{d.points, d.edges};
  static_assert(MG::internal::Has_edge_parts<MG::Gradation_graph_traits<Listed_edges>, Listed_edges>::value, "");
  const MG::internal::Graph_snapshot<Listed_edges, decltype(np)> listed_serial(listed, np, "test");
  for(const int threads : {2, 3}) {
    const MG::internal::Graph_snapshot<Listed_edges, decltype(np), true> listed_parallel =
      on_threads(threads, [&] { return MG::internal::Graph_snapshot<Listed_edges, decltype(np), true>(listed, np, "test"); });
    bool same = listed_parallel.graph.number_of_arcs() == listed_serial.graph.number_of_arcs();
    for(std::uint32_t i = 0; same && i < listed_parallel.number_of_vertices(); ++i) {
      const std::size_t old = listed_parallel.number_in_graph(i);
      std::vector<std::size_t> row;
      for(std::size_t a = listed_parallel.graph.row_begin[i]; a < listed_parallel.graph.row_begin[i + 1]; ++a)
        row.push_back(listed_parallel.number_in_graph(listed_parallel.graph.arc_target[a]));
      std::sort(row.begin(), row.end());
      same = std::equal(row.begin(), row.end(),
                        listed_serial.graph.arc_target.begin() + std::ptrdiff_t(listed_serial.graph.row_begin[old]),
                        listed_serial.graph.arc_target.begin() + std::ptrdiff_t(listed_serial.graph.row_begin[old + 1]));
    }
    CHECK(same && !listed_parallel.graph_number.empty());
  }
  listed.edges[listed.edges.size() - 3].second = listed.points.size(); // in the last part
  std::vector<double> listed_sizes = random_sizes(listed.points.size(), 43);
  const std::vector<double> listed_input = listed_sizes;
  std::string messages[2];
  for(const bool parallel : {false, true}) {
    try {
      if(parallel)
        on_threads(2, [&] { return MG::grade_size_field<CGAL::Parallel_tag>(listed, cube_size_map(listed_sizes), np); });
      else
        MG::grade_size_field(listed, cube_size_map(listed_sizes), np);
    } catch(const MG::Invalid_input_error& e) {
      messages[parallel] = e.what();
    }
  }
  CHECK(messages[0].find("an edge has an end that is not among the graph's vertices") != std::string::npos &&
        messages[1] == messages[0] && listed_sizes == listed_input);

  // And the sizes graded through it are the serial ones bit for bit.
  std::map<Dt::Vertex_handle, double> serial_sizes, parallel_sizes;
  const std::vector<double> input = random_sizes(dt.number_of_vertices(), 37);
  std::size_t k = 0;
  for(const auto v : dt.finite_vertex_handles())
    serial_sizes[v] = parallel_sizes[v] = input[k++];
  const MG::Gradation_report rs = MG::grade_size_field(dt, boost::make_assoc_property_map(serial_sizes), np);
  const MG::Gradation_report rp = on_threads(2, [&] {
    return MG::grade_size_field<CGAL::Parallel_tag>(dt, boost::make_assoc_property_map(parallel_sizes), np);
  });
  CHECK(serial_sizes == parallel_sizes && rp.modified_vertices == rs.modified_vertices && rs.modified_vertices > 0);
}

TEST_MAIN()
