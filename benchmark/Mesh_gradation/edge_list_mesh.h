// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A mesh as points and vertex pairs, plugged in by Gradation_graph_traits, for
// benchmarks that time the gradation rather than CGAL's traversal of a
// triangulation: a triangulation is copied into it once, in its vertex order.
// It can be saved to and read back from a binary file, so that a mesh that is
// slow to generate (a million-vertex Mesh_3 mesh) is generated once.

#ifndef MESH_GRADATION_BENCHMARK_EDGE_LIST_MESH_H
#define MESH_GRADATION_BENCHMARK_EDGE_LIST_MESH_H

#include <CGAL/Mesh_gradation/Gradation_graph_traits.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <boost/property_map/property_map.hpp>
#include <boost/range/irange.hpp>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

struct Edge_list_mesh
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel::Point_3 Point;
  std::vector<Point> points;
  std::vector<std::pair<std::uint32_t, std::uint32_t> > edges;
};

struct Edge_list_point_map
{
  typedef std::size_t key_type;
  typedef Edge_list_mesh::Point value_type;
  typedef const Edge_list_mesh::Point& reference;
  typedef boost::readable_property_map_tag category;
  const Edge_list_mesh* mesh;
  friend reference get(const Edge_list_point_map& m, std::size_t v) { return m.mesh->points[v]; }
};

namespace CGAL {
namespace Mesh_gradation {
template <>
struct Gradation_graph_traits<Edge_list_mesh>
{
  typedef std::size_t vertex_descriptor;
  static boost::integer_range<std::size_t> vertices(const Edge_list_mesh& m)
  {
    return boost::irange(std::size_t(0), m.points.size());
  }
  template <class F>
  static void for_each_edge(const Edge_list_mesh& m, F&& f)
  {
    for(const auto& e : m.edges)
      f(std::size_t(e.first), std::size_t(e.second));
  }
  // The optional member: part `part` of `parts` of the list, for a parallel snapshot.
  template <class F>
  static void for_each_edge_in_part(const Edge_list_mesh& m, std::size_t part, std::size_t parts, F&& f)
  {
    const std::size_t count = m.edges.size();
    for(std::size_t e = part * count / parts; e < (part + 1) * count / parts; ++e)
      f(std::size_t(m.edges[e].first), std::size_t(m.edges[e].second));
  }
  static Edge_list_point_map vertex_point_map(const Edge_list_mesh& m) { return Edge_list_point_map{&m}; }
};
} // namespace Mesh_gradation
} // namespace CGAL

/// The vertices and edges of a mesh whose vertices are the numbers 0 to n-1 (the
/// structured cube of structured_cube_mesh.h), through its Gradation_graph_traits.
template <class Mesh>
Edge_list_mesh edge_list_of_numbered(const Mesh& mesh)
{
  typedef CGAL::Mesh_gradation::Gradation_graph_traits<Mesh> Traits;
  Edge_list_mesh m;
  const auto points = Traits::vertex_point_map(mesh);
  for(std::size_t v : Traits::vertices(mesh)) {
    const auto& p = get(points, v);
    m.points.emplace_back(p.x(), p.y(), p.z());
  }
  Traits::for_each_edge(mesh, [&](std::size_t a, std::size_t b) { m.edges.emplace_back(std::uint32_t(a), std::uint32_t(b)); });
  return m;
}

/// The finite vertices and edges of a 3D triangulation, in its vertex order.
template <class Triangulation>
Edge_list_mesh edge_list_of(const Triangulation& tr)
{
  Edge_list_mesh m;
  std::unordered_map<typename Triangulation::Vertex_handle, std::uint32_t> number;
  for(auto v : tr.finite_vertex_handles()) {
    number[v] = std::uint32_t(m.points.size());
    const auto& p = v->point();
    m.points.emplace_back(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  }
  for(const auto& e : tr.finite_edges())
    m.edges.emplace_back(number[e.first->vertex(e.second)], number[e.first->vertex(e.third)]);
  return m;
}

// The binary file: a tag, the counts of points and edges (64 bits each), the
// points (3 doubles each), the edges (2 unsigned 32-bit numbers each), in the
// machine's byte order.
inline const char* edge_list_file_tag() { return "MGEDGES1"; }

inline bool save_edge_list(const Edge_list_mesh& m, const std::string& file)
{
  std::ofstream out(file, std::ios::binary);
  const std::uint64_t counts[2] = {m.points.size(), m.edges.size()};
  out.write(edge_list_file_tag(), 8);
  out.write(reinterpret_cast<const char*>(counts), sizeof counts);
  for(const auto& p : m.points) {
    const double x[3] = {p.x(), p.y(), p.z()};
    out.write(reinterpret_cast<const char*>(x), sizeof x);
  }
  for(const auto& e : m.edges) {
    const std::uint32_t v[2] = {e.first, e.second};
    out.write(reinterpret_cast<const char*>(v), sizeof v);
  }
  return bool(out);
}

/// False if the file is missing or not such a file (`m` is then empty).
inline bool load_edge_list(Edge_list_mesh& m, const std::string& file)
{
  m = Edge_list_mesh();
  std::ifstream in(file, std::ios::binary);
  char tag[8];
  std::uint64_t counts[2];
  if(!in.read(tag, 8) || std::memcmp(tag, edge_list_file_tag(), 8) != 0 ||
     !in.read(reinterpret_cast<char*>(counts), sizeof counts))
    return false;
  std::vector<double> x(3 * counts[0]);
  std::vector<std::uint32_t> v(2 * counts[1]);
  if(!in.read(reinterpret_cast<char*>(x.data()), std::streamsize(x.size() * sizeof(double))) ||
     !in.read(reinterpret_cast<char*>(v.data()), std::streamsize(v.size() * sizeof(std::uint32_t))))
    return false;
  m.points.reserve(counts[0]);
  for(std::size_t i = 0; i < counts[0]; ++i)
    m.points.emplace_back(x[3 * i], x[3 * i + 1], x[3 * i + 2]);
  m.edges.reserve(counts[1]);
  for(std::size_t e = 0; e < counts[1]; ++e) {
    if(v[2 * e] >= counts[0] || v[2 * e + 1] >= counts[0]) {
      m = Edge_list_mesh();
      return false;
    }
    m.edges.emplace_back(v[2 * e], v[2 * e + 1]);
  }
  return true;
}

#endif // MESH_GRADATION_BENCHMARK_EDGE_LIST_MESH_H
