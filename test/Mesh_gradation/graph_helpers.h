// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Graphs and checks shared by the tensor-field tests: a vecS adjacency_list
// copied from an edge list (our own numbering), vector property maps, a random
// 3D Delaunay triangulation as points and edges, and the never-coarser measure.

#ifndef MESH_GRADATION_TEST_GRAPH_HELPERS_H
#define MESH_GRADATION_TEST_GRAPH_HELPERS_H

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <CGAL/Mesh_gradation/Edge_law_interface.h>
#include <CGAL/Mesh_gradation/internal/Graph_snapshot.h>
#include <CGAL/Mesh_gradation/internal/exact_size_gradation.h>
#include <CGAL/Mesh_gradation/internal/sweep_traversal.h>
#include <CGAL/Mesh_gradation/parameters.h>

#include <boost/graph/adjacency_list.hpp>
#include <boost/property_map/property_map.hpp>

#include <Eigen/Dense>

#include <map>
#include <random>
#include <utility>
#include <vector>

namespace graph_helpers {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point_3;
typedef boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS> Graph;

// A graph of our own numbering (vecS adjacency_list) copied from any edge list.
struct Indexed_graph
{
  Graph g;
  template <class Pairs>
  Indexed_graph(std::size_t n, const Pairs& edges) : g(n)
  {
    for(const auto& e : edges)
      boost::add_edge(e.first, e.second, g);
  }
};

template <class Metric>
auto vector_map(std::vector<Metric>& v, const Graph& g)
{
  return boost::make_iterator_property_map(v.begin(), get(boost::vertex_index, g));
}

template <class Point>
auto point_map(const std::vector<Point>& v, const Graph& g)
{
  return boost::make_iterator_property_map(v.begin(), get(boost::vertex_index, g));
}

// Never coarser: along every direction v, v^T M_out v >= v^T M_in v, relative.
template <class Metric>
double worst_coarsening(const Metric& in, const Metric& out)
{
  Eigen::SelfAdjointEigenSolver<Metric> s(in);
  const Metric root_inv = s.eigenvectors() * s.eigenvalues().cwiseSqrt().cwiseInverse().asDiagonal() *
                          s.eigenvectors().transpose();
  const Metric S = root_inv * (out - in) * root_inv;
  return Eigen::SelfAdjointEigenSolver<Metric>((S + S.transpose()) / 2, Eigen::EigenvaluesOnly).eigenvalues()[0];
}

struct Delaunay_3_case
{
  std::vector<Point_3> points;
  std::vector<std::pair<std::size_t, std::size_t> > edges;
};

inline Delaunay_3_case random_delaunay_3(int n, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  Delaunay_3_case c;
  std::vector<Point_3> pts;
  for(int i = 0; i < n; ++i)
    pts.emplace_back(u(rng), u(rng), u(rng));
  CGAL::Delaunay_triangulation_3<K> dt(pts.begin(), pts.end());
  std::map<CGAL::Delaunay_triangulation_3<K>::Vertex_handle, std::size_t> number;
  for(auto v : dt.finite_vertex_handles()) {
    number[v] = c.points.size();
    c.points.push_back(v->point());
  }
  for(const auto& e : dt.finite_edges())
    c.edges.emplace_back(number[e.first->vertex(e.second)], number[e.first->vertex(e.third)]);
  return c;
}

// Grades M0 (by index of `points`) with `law` through the package's own
// traversal, as grade_metric_field() does, but with the numbering and the
// sweep orders of `order_points`. The public call takes its order from the
// points it grades, so that rotated points are graded in another order (and,
// the result depending on the order, to another field); graded in the orders
// of the original points, they must give the rotated result.
template <class Law, class Pairs>
std::vector<Eigen::Matrix3d> grade_in_orders_of(const std::vector<Point_3>& order_points,
                                                const std::vector<Point_3>& points, const Pairs& edges,
                                                const std::vector<Eigen::Matrix3d>& M0, const Law& law,
                                                double gamma0)
{
  namespace MG = CGAL::Mesh_gradation;
  const Indexed_graph ig(points.size(), edges);
  const auto np = MG::parameters::vertex_point_map(point_map(order_points, ig.g));
  MG::internal::Graph_snapshot<Graph, std::decay_t<decltype(np)> > snapshot(ig.g, np, "test");
  snapshot.renumber_along_hilbert_curve();
  const MG::internal::Sweep_orders<3> orders(snapshot.graph);
  MG::internal::Edge_graph<3> graph = snapshot.graph;
  std::vector<Eigen::Matrix3d> values(points.size());
  for(std::size_t i = 0; i < points.size(); ++i) {
    const Point_3& p = points[snapshot.vertices[i]];
    graph.position[i] = {p.x(), p.y(), p.z()};
    values[i] = M0[snapshot.vertices[i]];
  }
  const MG::internal::Edge_table table(graph);
  const MG::Gradation_settings settings;
  const std::vector<unsigned char> none;
  const MG::internal::Uniform_growth_rate rate{std::log(gamma0)};
  const MG::internal::Traversal_input<Law, 3, MG::internal::Uniform_growth_rate> input{graph, table, law, settings,
                                                                                      rate, none, values};
  MG::internal::run_sweep_traversal(input, orders, none, 1000 * table.size(), [](std::size_t, std::size_t) {});
  std::vector<Eigen::Matrix3d> graded(points.size());
  for(std::size_t i = 0; i < points.size(); ++i)
    graded[snapshot.vertices[i]] = values[i];
  return graded;
}

} // namespace graph_helpers

#endif // MESH_GRADATION_TEST_GRAPH_HELPERS_H
