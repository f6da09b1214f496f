// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A writer of gmsh's MSH 4.1 ASCII format for a `Medit_mesh` with a size field
// on its vertices, so that gmsh takes a graded field as its background mesh
// (`gmsh model.geo -2 -bgm sizes.msh`).
//
// What is written: $MeshFormat 4.1; $Nodes, one block on the entity of the
// mesh's dimension, tags 1 ... n in vertex order; $Elements, one block of
// tetrahedra (type 4) if the mesh has any, else of triangles (type 2), tags
// 1 ... m in mesh order; with a field, one $NodeData view (time step 0, one
// component, one value per node). No $Entities section: the format makes it
// optional, and gmsh then creates one discrete entity per block. A background
// view needs cells to interpolate in, which is why a mesh without triangles
// and tetrahedra is refused. Like the Medit writers, it writes a temporary
// file and renames it.

#ifndef CGAL_MESH_GRADATION_IO_WRITE_GMSH_MSH_H
#define CGAL_MESH_GRADATION_IO_WRITE_GMSH_MSH_H

#include <CGAL/Mesh_gradation/IO/Medit.h>
#include <CGAL/Mesh_gradation/IO/Medit_mesh.h>

#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Mesh_gradation {
namespace IO {

namespace internal {

template <std::size_t N>
void append_gmsh_elements(std::string& out, const std::vector<Medit_element<N> >& elements, int dimension,
                          int gmsh_type, std::size_t number_of_vertices)
{
  out += "$Elements\n1 ";
  append_integer(out, (long long)(elements.size()));
  out += " 1 ";
  append_integer(out, (long long)(elements.size()));
  out += '\n';
  append_integer(out, dimension);
  out += " 1 ";
  append_integer(out, gmsh_type);
  out += ' ';
  append_integer(out, (long long)(elements.size()));
  out += '\n';
  for(std::size_t i = 0; i < elements.size(); ++i) {
    append_integer(out, (long long)(i + 1));
    for(std::size_t v : elements[i].vertices) {
      if(v >= number_of_vertices)
        throw std::invalid_argument("write_gmsh_msh: element " + std::to_string(i) + " has vertex " +
                                    std::to_string(v) + ", out of range (" + std::to_string(number_of_vertices) +
                                    " vertices)");
      out += ' ';
      append_integer(out, (long long)(v + 1));
    }
    out += '\n';
  }
  out += "$EndElements\n";
}

} // namespace internal

/// \ingroup PkgMeshGradationIO
/// Writes `mesh` and, if `sizes` is not empty, the size field `sizes` (one value per vertex) as
/// an ASCII gmsh MSH 4.1 file, the format of gmsh 4.1 and later: the nodes (tags 1 to n in
/// vertex order, z = 0 in 2D); the tetrahedra of the mesh if it has any, else its triangles
/// (edges are not written); and the field as a `$NodeData` view named `view_name`.
/// gmsh takes such a file as its background mesh, so that the field sets its element sizes:
/// `gmsh model.geo -2 -bgm sizes.msh` (gmsh reads the file as a model of its own and
/// interpolates the view linearly in its elements; a view merged into the model being meshed,
/// with `Merge` in the `.geo` file, is refused by gmsh as a background mesh). Written under a
/// temporary name and renamed.
/// \throws std::invalid_argument if `sizes` is neither empty nor of one value per vertex, if a
///         size is not finite and positive (the message names the vertex), if the mesh has
///         neither triangles nor tetrahedra, if an element's vertex is out of range, or if
///         `view_name` contains a double quote or a line break; std::runtime_error if the file
///         cannot be written (an existing file is then unchanged).
inline void write_gmsh_msh(const std::string& file_name, const Medit_mesh& mesh,
                           const std::vector<double>& sizes = std::vector<double>(),
                           const std::string& view_name = "size")
{
  const std::size_t nv = mesh.points.size();
  if(!sizes.empty() && sizes.size() != nv)
    throw std::invalid_argument("write_gmsh_msh: sizes has " + std::to_string(sizes.size()) + " values for " +
                                std::to_string(nv) + " vertices");
  for(std::size_t i = 0; i < sizes.size(); ++i)
    if(!(std::isfinite(sizes[i]) && sizes[i] > 0))
      throw std::invalid_argument("write_gmsh_msh: the size of vertex " + std::to_string(i) +
                                  " is not finite and positive");
  if(mesh.tetrahedra.empty() && mesh.triangles.empty())
    throw std::invalid_argument("write_gmsh_msh: the mesh has neither triangles nor tetrahedra");
  if(view_name.find_first_of("\"\n\r") != std::string::npos)
    throw std::invalid_argument("write_gmsh_msh: view_name contains a double quote or a line break");

  const int dimension = mesh.tetrahedra.empty() ? 2 : 3;
  std::string out;
  out.reserve(80 * nv + 40 * (mesh.tetrahedra.size() + mesh.triangles.size()) + 256);
  out += "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";

  // Nodes: one block on entity (dimension, 1), the tags, then the coordinates.
  out += "$Nodes\n1 ";
  internal::append_integer(out, (long long)(nv));
  out += " 1 ";
  internal::append_integer(out, (long long)(nv));
  out += '\n';
  internal::append_integer(out, dimension);
  out += " 1 0 ";
  internal::append_integer(out, (long long)(nv));
  out += '\n';
  for(std::size_t i = 0; i < nv; ++i) {
    internal::append_integer(out, (long long)(i + 1));
    out += '\n';
  }
  for(const auto& p : mesh.points) {
    internal::append_number(out, p[0]);
    out += ' ';
    internal::append_number(out, p[1]);
    out += ' ';
    internal::append_number(out, mesh.dimension == 2 ? 0. : p[2]);
    out += '\n';
  }
  out += "$EndNodes\n";

  if(dimension == 3)
    internal::append_gmsh_elements(out, mesh.tetrahedra, 3, 4, nv);
  else
    internal::append_gmsh_elements(out, mesh.triangles, 2, 2, nv);

  if(!sizes.empty()) {
    // String tag: the view's name; real tag: the time; integer tags: the time step, the number
    // of components, the number of values.
    out += "$NodeData\n1\n\"" + view_name + "\"\n1\n0\n3\n0\n1\n";
    internal::append_integer(out, (long long)(nv));
    out += '\n';
    for(std::size_t i = 0; i < nv; ++i) {
      internal::append_integer(out, (long long)(i + 1));
      out += ' ';
      internal::append_number(out, sizes[i]);
      out += '\n';
    }
    out += "$EndNodeData\n";
  }
  internal::write_file_atomically(file_name, out);
}

} // namespace IO
} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_IO_WRITE_GMSH_MSH_H
