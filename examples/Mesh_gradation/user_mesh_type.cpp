// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Gradation on a mesh type of one's own: plain arrays of points and edges.
// One specialization of Gradation_graph_traits (a model of the concept
// GradationGraphTraits) is all it takes.

#include <CGAL/Mesh_gradation.h>

#include <CGAL/Simple_cartesian.h>

#include <boost/property_map/property_map.hpp>

#include <array>
#include <cmath>
#include <cstddef>
#include <iostream>
#include <utility>
#include <vector>

typedef CGAL::Simple_cartesian<double> K;

// The user's mesh: nothing CGAL-specific in it.
struct My_mesh
{
  std::vector<K::Point_3> points;
  std::vector<std::array<std::size_t, 2> > edges;
};

// Points of My_mesh as a property map: vertex index -> point.
struct My_point_map
{
  typedef std::size_t key_type;
  typedef K::Point_3 value_type;
  typedef const K::Point_3& reference;
  typedef boost::readable_property_map_tag category;
  const My_mesh* mesh;
  friend reference get(const My_point_map& m, std::size_t v) { return m.mesh->points[v]; }
};

namespace CGAL {
namespace Mesh_gradation {
template <>
struct Gradation_graph_traits<My_mesh>
{
  typedef std::size_t vertex_descriptor;

  // Vertices in the order that numbers them (here: 0, 1, ..., n-1).
  static auto vertices(const My_mesh& m)
  {
    std::vector<std::size_t> all(m.points.size());
    for(std::size_t i = 0; i < all.size(); ++i)
      all[i] = i;
    return all;
  }

  // Each edge once (repeats and loops would be ignored).
  template <class EdgeFunction>
  static void for_each_edge(const My_mesh& m, EdgeFunction&& f)
  {
    for(const auto& e : m.edges)
      f(e[0], e[1]);
  }

  // Optional: part `part` of `parts` of the edges, for the parallel calls
  // (CGAL::Parallel_tag), which then enumerate the parts at the same time.
  template <class EdgeFunction>
  static void for_each_edge_in_part(const My_mesh& m, std::size_t part, std::size_t parts, EdgeFunction&& f)
  {
    for(std::size_t e = part * m.edges.size() / parts; e < (part + 1) * m.edges.size() / parts; ++e)
      f(m.edges[e][0], m.edges[e][1]);
  }

  static My_point_map vertex_point_map(const My_mesh& m) { return My_point_map{&m}; }
};
} // namespace Mesh_gradation
} // namespace CGAL

int main()
{
  // A ladder: two rows of 11 vertices, 0.1 apart.
  My_mesh mesh;
  for(int row = 0; row < 2; ++row)
    for(int i = 0; i <= 10; ++i)
      mesh.points.emplace_back(0.1 * i, 0.1 * row, 0.);
  for(std::size_t i = 0; i < 10; ++i) {
    mesh.edges.push_back({i, i + 1});
    mesh.edges.push_back({i + 11, i + 12});
  }
  for(std::size_t i = 0; i <= 10; ++i)
    mesh.edges.push_back({i, i + 11});

  std::vector<double> size(mesh.points.size(), 1.0);
  size[0] = 0.01; // one small size in a corner

  namespace MG = CGAL::Mesh_gradation;
  const MG::Gradation_report report =
    MG::grade_size_field(mesh, boost::make_iterator_property_map(size.begin(), boost::identity_property_map()),
                         MG::parameters::gradation_ratio(2.0));

  std::cout << "modified " << report.modified_vertices << " of " << report.number_of_vertices
            << " vertices\nrow 0:";
  for(std::size_t i = 0; i <= 10; ++i)
    std::cout << " " << size[i];
  std::cout << "\n";
  // Along row 0 the size grows by 0.1 ln 2 per edge from the corner: closed form.
  for(std::size_t i = 0; i <= 10; ++i)
    if(std::abs(size[i] - std::min(1.0, 0.01 + 0.1 * double(i) * std::log(2.0))) > 1e-12)
      return 1;
  return 0;
}
