// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Takes the snapshot (Edge_graph) of any graph that has a model of
// GradationGraphTraits: one pass over the vertices, one over the edges, then
// compressed rows sorted by neighbour number, without duplicate edges or loops.

#ifndef CGAL_MESH_GRADATION_INTERNAL_BUILD_EDGE_GRAPH_H
#define CGAL_MESH_GRADATION_INTERNAL_BUILD_EDGE_GRAPH_H

#include <CGAL/Mesh_gradation/Invalid_input_error.h>
#include <CGAL/Mesh_gradation/internal/Edge_graph.h>
#include <CGAL/Mesh_gradation/internal/Vertex_numbering.h>
#include <CGAL/Mesh_gradation/internal/error_messages.h>
#include <CGAL/Mesh_gradation/internal/point_access.h>

#include <CGAL/assertions.h>

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_gradation {
namespace internal {

/// Fills `graph` and `vertex_list` (the descriptors, by number).
template <int Dimension, class Traits, class Graph, class VertexPointMap, class GeomTraits,
          class Numbering>
void build_edge_graph(const Graph& g, const VertexPointMap& vpm, const GeomTraits& gt,
                      Numbering& numbering, const char* function_name,
                      std::vector<typename Traits::vertex_descriptor>& vertex_list,
                      Edge_graph<Dimension>& graph)
{
  typedef Metric_geometry<Dimension> Geometry;
  typedef std::uint32_t Id;

  // Vertices: number, bare point, coordinates.
  typedef std::decay_t<decltype(Geometry::bare_point(gt, get(vpm, *Traits::vertices(g).begin())))>
    Bare_point;
  std::vector<Bare_point> points;
  vertex_list.clear();
  graph.position.clear();
  {
    // Growing these four arrays one vertex at a time copied them over and over:
    // counting first halves the vertex pass (90 -> 45 ms on a million vertices).
    const auto range = Traits::vertices(g);
    const std::size_t count = std::size_t(std::distance(range.begin(), range.end()));
    points.reserve(count);
    vertex_list.reserve(count);
    graph.position.reserve(count);
    numbering.reserve(count);
  }
  for(const auto& v : Traits::vertices(g)) {
    const std::size_t number = vertex_list.size();
    if(number >= no_number)
      throw Invalid_input_error(std::string(function_name) +
                                  ": more than 2^32 - 1 vertices are not supported",
                                "graph");
    Bare_point p = Geometry::bare_point(gt, get(vpm, v));
    const auto xyz = Geometry::coordinates(p);
    for(double c : xyz)
      if(!std::isfinite(c))
        throw Invalid_input_error(std::string(function_name) + ": " +
                                    describe_vertex(number, xyz) +
                                    " has a non-finite coordinate (vertex_point_map)",
                                  "vertex_point_map", number, {xyz.begin(), xyz.end()});
    numbering.insert(v, Id(number));
    vertex_list.push_back(v);
    points.push_back(p);
    graph.position.push_back(xyz);
  }
  const std::uint32_t duplicate = numbering.finish();
  if(duplicate != no_number) {
    const auto& xyz = graph.position[duplicate];
    if(Numbering::uses_index_map())
      throw Invalid_input_error(std::string(function_name) + ": " + describe_vertex(duplicate, xyz) +
                                  " has the same vertex_index_map value as another vertex",
                                "vertex_index_map", duplicate, {xyz.begin(), xyz.end()});
    throw Invalid_input_error(std::string(function_name) + ": the graph lists " +
                                describe_vertex(duplicate, xyz) + " twice among its vertices",
                              "graph", duplicate, {xyz.begin(), xyz.end()});
  }
  const std::size_t n = vertex_list.size();

  // Edges, as pairs of numbers; loops dropped. (Volume meshes have about 7
  // edges per vertex; reserving address space only costs what is touched.)
  std::vector<std::pair<Id, Id> > pairs;
  pairs.reserve(8 * n);
  Traits::for_each_edge(g, [&](const auto& a, const auto& b) {
    const Id u = numbering.find(a), v = numbering.find(b);
    if(u == no_number || v == no_number)
      throw Invalid_input_error(std::string(function_name) +
                                  ": an edge has an end that is not among the graph's vertices"
                                  " (or the vertex_index_map is inconsistent)",
                                "graph");
    if(u != v)
      pairs.emplace_back(u, v);
  });

  // Compressed rows: count, place, sort each row, drop repeated neighbours.
  std::vector<std::size_t> row(n + 1, 0);
  for(const auto& e : pairs) {
    ++row[e.first + 1];
    ++row[e.second + 1];
  }
  for(std::size_t i = 0; i < n; ++i)
    row[i + 1] += row[i];
  std::vector<Id> target(row[n]);
  {
    std::vector<std::size_t> fill(row.begin(), row.end() - 1);
    for(const auto& e : pairs) {
      target[fill[e.first]++] = e.second;
      target[fill[e.second]++] = e.first;
    }
  }
  std::vector<std::pair<Id, Id> >().swap(pairs);

  graph.row_begin.assign(n + 1, 0);
  std::size_t out = 0;
  for(std::size_t u = 0; u < n; ++u) {
    auto first = target.begin() + std::ptrdiff_t(row[u]);
    auto last = target.begin() + std::ptrdiff_t(row[u + 1]);
    std::sort(first, last);
    last = std::unique(first, last);
    for(auto it = first; it != last; ++it)
      target[out++] = *it;
    graph.row_begin[u + 1] = out;
  }
  target.resize(out);
  target.shrink_to_fit();
  graph.arc_target = std::move(target);

  // One length per edge, stored on both arcs: rows are sorted, so for v > u
  // the arc v -> u is the next unfilled lower arc of row v as u increases.
  graph.arc_length.resize(out);
  std::vector<std::size_t> lower_cursor(graph.row_begin.begin(), graph.row_begin.end() - 1);
  for(std::size_t u = 0; u < n; ++u)
    for(std::size_t a = graph.row_begin[u]; a < graph.row_begin[u + 1]; ++a) {
      const Id v = graph.arc_target[a];
      if(v > u) {
        const double L = Geometry::length(gt, points[u], points[v]);
        graph.arc_length[a] = L;
        CGAL_assertion(graph.arc_target[lower_cursor[v]] == u);
        graph.arc_length[lower_cursor[v]++] = L;
      }
    }
}

} // namespace internal
} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_INTERNAL_BUILD_EDGE_GRAPH_H
