// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Cuts a Medit mesh into parts by its elements (its tetrahedra, else its
// triangles), as a distributed run needs them: slabs of equal element counts
// along x, or chunks of a Hilbert order of the elements' centroids; with or
// without a ghost layer (the elements that share a vertex with the part).
// Each part is a Medit mesh of its own, with the global id of each of its
// vertices: its number in the whole mesh. A user with a partitioner of their
// own (ParMETIS, Zoltan, ...) has parts and ids already and needs none of this.

#ifndef MESH_GRADATION_EXAMPLES_MEDIT_PARTITION_H
#define MESH_GRADATION_EXAMPLES_MEDIT_PARTITION_H

#include <CGAL/Mesh_gradation/IO/Medit_mesh.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Spatial_sort_traits_adapter_3.h>
#include <CGAL/hilbert_sort.h>

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <vector>

namespace medit_partition {

namespace MIO = CGAL::Mesh_gradation::IO;

enum class Partition_kind
{
  slabs,  // equal numbers of elements, cut along x
  hilbert // equal numbers of elements, cut along a Hilbert curve
};

struct Medit_part
{
  MIO::Medit_mesh mesh;                // the part's elements and their vertices
  std::vector<std::uint64_t> global_id; // by vertex of `mesh`: its number in the whole mesh
  std::size_t owned_elements = 0;      // the first ones of the part; the others are ghosts
};

/// The vertices of element e: a tetrahedron's 4 or a triangle's 3.
inline std::vector<std::size_t> element_vertices(const MIO::Medit_mesh& m, std::size_t e)
{
  if(!m.tetrahedra.empty())
    return {m.tetrahedra[e].vertices.begin(), m.tetrahedra[e].vertices.end()};
  return {m.triangles[e].vertices.begin(), m.triangles[e].vertices.end()};
}

inline std::size_t number_of_elements(const MIO::Medit_mesh& m)
{
  return m.tetrahedra.empty() ? m.triangles.size() : m.tetrahedra.size();
}

/// The part of each element, for `parts` parts.
inline std::vector<int> element_parts(const MIO::Medit_mesh& m, int parts, Partition_kind kind)
{
  typedef CGAL::Simple_cartesian<double> K;
  const std::size_t count = number_of_elements(m);
  std::vector<K::Point_3> centroid;
  centroid.reserve(count);
  for(std::size_t e = 0; e < count; ++e) {
    std::array<double, 3> c{0, 0, 0};
    const std::vector<std::size_t> v = element_vertices(m, e);
    for(const std::size_t x : v)
      for(int d = 0; d < 3; ++d)
        c[std::size_t(d)] += m.points[x][std::size_t(d)] / double(v.size());
    centroid.emplace_back(c[0], c[1], c[2]);
  }
  std::vector<std::size_t> order(count);
  std::iota(order.begin(), order.end(), std::size_t(0));
  if(kind == Partition_kind::slabs) {
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return centroid[a].x() < centroid[b].x(); });
  } else {
    typedef boost::iterator_property_map<const K::Point_3*, boost::typed_identity_property_map<std::size_t> > Map;
    CGAL::hilbert_sort(order.begin(), order.end(), CGAL::Spatial_sort_traits_adapter_3<K, Map>(Map(centroid.data())));
  }
  std::vector<int> part(count);
  for(std::size_t k = 0; k < count; ++k)
    part[order[k]] = int(k * std::size_t(parts) / std::max<std::size_t>(count, 1));
  return part;
}

/// Part `p` of the mesh, with the ghost layer if `ghosts`.
inline Medit_part extract_part(const MIO::Medit_mesh& m, const std::vector<int>& part_of, int p, bool ghosts)
{
  const std::size_t count = number_of_elements(m);
  std::vector<unsigned char> touched(m.points.size(), 0);
  std::vector<std::size_t> elements;
  for(std::size_t e = 0; e < count; ++e)
    if(part_of[e] == p) {
      elements.push_back(e);
      for(const std::size_t x : element_vertices(m, e))
        touched[x] = 1;
    }
  Medit_part part;
  part.owned_elements = elements.size();
  if(ghosts)
    for(std::size_t e = 0; e < count; ++e)
      if(part_of[e] != p) {
        const std::vector<std::size_t> v = element_vertices(m, e);
        if(std::any_of(v.begin(), v.end(), [&](std::size_t x) { return touched[x] != 0; }))
          elements.push_back(e);
      }
  // The part's vertices, in increasing global number.
  std::vector<std::size_t> local(m.points.size(), std::size_t(-1));
  for(const std::size_t e : elements)
    for(const std::size_t x : element_vertices(m, e))
      local[x] = 0;
  part.mesh.dimension = m.dimension;
  part.mesh.version = m.version;
  for(std::size_t x = 0; x < m.points.size(); ++x)
    if(local[x] == 0) {
      local[x] = part.mesh.points.size();
      part.mesh.points.push_back(m.points[x]);
      part.mesh.point_references.push_back(m.point_references.empty() ? 0 : m.point_references[x]);
      part.global_id.push_back(x);
    }
  for(const std::size_t e : elements) {
    if(!m.tetrahedra.empty()) {
      MIO::Medit_element<4> t = m.tetrahedra[e];
      for(auto& x : t.vertices)
        x = local[x];
      part.mesh.tetrahedra.push_back(t);
    } else {
      MIO::Medit_element<3> t = m.triangles[e];
      for(auto& x : t.vertices)
        x = local[x];
      part.mesh.triangles.push_back(t);
    }
  }
  return part;
}

} // namespace medit_partition

#endif // MESH_GRADATION_EXAMPLES_MEDIT_PARTITION_H
