// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A VTK XML UnstructuredGrid (.vtu, ASCII) writer for a `Medit_mesh` with a
// size or metric field on its vertices, to look at a gradation in ParaView.
//
// Why not CGAL's writers: CGAL 5.5's <CGAL/IO/output_to_vtu.h> writes a
// Mesh_complex_3_in_triangulation_3 and <CGAL/IO/write_VTU.h> a constrained
// Delaunay triangulation 2, both with cell attributes only (one scalar per
// cell); neither takes an arbitrary cell list nor writes point data, let alone
// a 9-component tensor. So this file writes the format itself.
//
// Two kinds of file, so that each array's colour range in ParaView is its own:
//  - write_vtu(): the mesh's cells of its highest dimension only (tetrahedra,
//    else triangles, else edges: a Medit file's boundary triangles and ridge
//    edges are not repeated inside a volume), cell data "reference" (the Medit
//    label), and point data "size": the size, or for a tensor its smallest
//    directional size 1/sqrt(lambda_max); for tensors "metric" (9 components,
//    row-major; a 2D tensor is padded to 3x3 with 1 on the z diagonal, so that
//    ParaView's tensor glyphs stay flat discs of the right shape) and
//    "aspect_ratio" sqrt(lambda_max / lambda_min); "modified" (UInt8) if given;
//    the cell array "process" if given (one piece of a distributed run);
//  - write_pvtu(): the .pvtu file that makes such pieces one dataset;
//  - write_edge_vtu(): the given edges as line cells (VTK_LINE) on the mesh's
//    points, with one Float64 cell array per named per-edge quantity (for
//    instance gamma before and after a gradation).
// Points always have 3 coordinates (z = 0 in 2D). Like the Medit writers, both
// write a temporary file and rename it.

#ifndef CGAL_MESH_GRADATION_IO_WRITE_VTU_H
#define CGAL_MESH_GRADATION_IO_WRITE_VTU_H

#include <CGAL/Mesh_gradation/IO/Medit.h>
#include <CGAL/Mesh_gradation/IO/Medit_mesh.h>

#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Mesh_gradation {
namespace IO {

/// \ingroup PkgMeshGradationIO
/// Optional arrays of `write_vtu()`; null pointers are not written.
struct Vtu_fields
{
  const std::vector<unsigned char>* modified = nullptr; ///< per vertex, 0 or 1
  int process = -1; ///< if >= 0, a cell array `process` holding it (one piece of a `.pvtu`)
};

/// \ingroup PkgMeshGradationIO
/// A named per-edge array of `write_edge_vtu()`: one value per edge, in the edges' order.
struct Vtu_edge_array
{
  std::string name;           ///< the array's name in ParaView
  std::vector<double> values; ///< one value per edge
};

namespace internal {

struct Vtu_point_arrays
{
  std::vector<double> size, aspect_ratio, metric9; // the last two are empty for a scalar field
  bool metric_field = false; // whether to write metric9 and aspect_ratio (also when they hold no point)
};

inline void append_data_array(std::string& out, const char* type, const char* name, int components,
                              const std::vector<double>& values)
{
  out += "        <DataArray type=\"";
  out += type;
  out += "\" Name=\"";
  out += name;
  out += "\" NumberOfComponents=\"";
  append_integer(out, components);
  out += "\" format=\"ascii\">\n";
  for(std::size_t i = 0; i < values.size(); ++i) {
    if(std::string(type) == "Float64")
      append_number(out, values[i]);
    else
      append_integer(out, (long long)(values[i]));
    out += (i + 1) % std::size_t(components) == 0 ? '\n' : ' ';
  }
  out += "        </DataArray>\n";
}

inline void append_header(std::string& out, std::size_t points, std::size_t cells)
{
  out += "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
         "  <UnstructuredGrid>\n    <Piece NumberOfPoints=\"";
  append_integer(out, (long long)(points));
  out += "\" NumberOfCells=\"";
  append_integer(out, (long long)(cells));
  out += "\">\n";
}

inline void append_points(std::string& out, const Medit_mesh& mesh)
{
  std::vector<double> xyz;
  xyz.reserve(3 * mesh.points.size());
  for(const auto& p : mesh.points)
    xyz.insert(xyz.end(), {p[0], p[1], mesh.dimension == 2 ? 0. : p[2]});
  out += "      <Points>\n";
  append_data_array(out, "Float64", "Points", 3, xyz);
  out += "      </Points>\n";
}

// Cells of `n` vertices each, of VTK type `vtk_type`.
struct Vtu_cells
{
  std::vector<double> connectivity, offsets, types; // written as integers
  std::vector<double> reference;

  void add(const std::size_t* v, std::size_t n, int vtk_type, long ref, std::size_t number_of_points)
  {
    for(std::size_t k = 0; k < n; ++k) {
      if(v[k] >= number_of_points)
        throw std::invalid_argument("write_vtu: a cell vertex is out of range");
      connectivity.push_back(double(v[k]));
    }
    offsets.push_back(double(connectivity.size()));
    types.push_back(vtk_type);
    reference.push_back(double(ref));
  }

  void append(std::string& out) const
  {
    out += "      <Cells>\n";
    append_data_array(out, "Int64", "connectivity", 1, connectivity);
    append_data_array(out, "Int64", "offsets", 1, offsets);
    append_data_array(out, "UInt8", "types", 1, types);
    out += "      </Cells>\n";
  }
};

inline const char* const vtu_footer = "    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";

inline void write_vtu(const std::string& file_name, const Medit_mesh& mesh, const Vtu_point_arrays& point_arrays,
                      const Vtu_fields& fields)
{
  const std::size_t nv = mesh.points.size();
  if(point_arrays.size.size() != nv)
    throw std::invalid_argument("write_vtu: the field must have one value per vertex");
  if(fields.modified && fields.modified->size() != nv)
    throw std::invalid_argument("write_vtu: modified must have one flag per vertex");

  // The cells of the highest dimension only.
  Vtu_cells cells;
  if(!mesh.tetrahedra.empty())
    for(const auto& t : mesh.tetrahedra)
      cells.add(t.vertices.data(), 4, 10, t.reference, nv); // VTK_TETRA
  else if(!mesh.triangles.empty())
    for(const auto& t : mesh.triangles)
      cells.add(t.vertices.data(), 3, 5, t.reference, nv); // VTK_TRIANGLE
  else
    for(const auto& e : mesh.edges)
      cells.add(e.vertices.data(), 2, 3, e.reference, nv); // VTK_LINE

  std::string out;
  out.reserve(100 * nv + 40 * cells.types.size() + 1024);
  append_header(out, nv, cells.types.size());
  append_points(out, mesh);
  cells.append(out);
  out += "      <PointData Scalars=\"size\">\n";
  append_data_array(out, "Float64", "size", 1, point_arrays.size);
  if(point_arrays.metric_field) {
    append_data_array(out, "Float64", "metric", 9, point_arrays.metric9);
    append_data_array(out, "Float64", "aspect_ratio", 1, point_arrays.aspect_ratio);
  }
  if(fields.modified)
    append_data_array(out, "UInt8", "modified", 1, std::vector<double>(fields.modified->begin(), fields.modified->end()));
  out += "      </PointData>\n      <CellData Scalars=\"reference\">\n";
  append_data_array(out, "Int64", "reference", 1, cells.reference);
  if(fields.process >= 0)
    append_data_array(out, "Int32", "process", 1, std::vector<double>(cells.types.size(), double(fields.process)));
  out += "      </CellData>\n";
  out += vtu_footer;
  write_file_atomically(file_name, out);
}

} // namespace internal

/// \ingroup PkgMeshGradationIO
/// Writes `mesh` with a size field (one size per vertex) as an ASCII VTK XML
/// unstructured grid (`.vtu`) for ParaView: the points (z = 0 in 2D); the mesh's cells of
/// its highest dimension (its tetrahedra, else its triangles, else its edges) with cell
/// data `reference` (the Medit label); point data `size` and, if given, `modified`.
/// Per-edge values go to a separate file, `write_edge_vtu()`.
/// Written under a temporary name and renamed.
/// \throws std::invalid_argument for arrays of the wrong length, std::runtime_error
///         if the file cannot be written (an existing file is then unchanged).
inline void write_vtu(const std::string& file_name, const Medit_mesh& mesh, const std::vector<double>& sizes,
                      const Vtu_fields& fields = Vtu_fields())
{
  internal::Vtu_point_arrays a;
  a.size = sizes;
  internal::write_vtu(file_name, mesh, a, fields);
}

/// \ingroup PkgMeshGradationIO
/// Writes `mesh` with a metric field (`Eigen::Matrix2d` or `Matrix3d` per vertex), as the
/// overload for sizes does, with point data `size` the smallest size
/// \f$ 1/\sqrt{\lambda_{max}} \f$, `metric` (9 components, row-major, for ParaView's
/// Tensor Glyph filter; a 2D tensor is padded with 1 on the z diagonal) and
/// `aspect_ratio` \f$ \sqrt{\lambda_{max}/\lambda_{min}} \f$.
/// \tparam D 2 or 3.
/// \throws as the overload for sizes.
template <int D>
void write_vtu(const std::string& file_name, const Medit_mesh& mesh,
               const std::vector<Eigen::Matrix<double, D, D> >& metrics, const Vtu_fields& fields = Vtu_fields())
{
  static_assert(D == 2 || D == 3, "write_vtu: D is 2 or 3");
  internal::Vtu_point_arrays a;
  a.metric_field = true;
  a.size.reserve(metrics.size());
  a.aspect_ratio.reserve(metrics.size());
  a.metric9.reserve(9 * metrics.size());
  for(const auto& M : metrics) {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, D, D> > s(M, Eigen::EigenvaluesOnly);
    const double lambda_min = s.eigenvalues()[0], lambda_max = s.eigenvalues()[D - 1];
    a.size.push_back(1 / std::sqrt(lambda_max));
    a.aspect_ratio.push_back(std::sqrt(lambda_max / lambda_min));
    Eigen::Matrix3d M3 = Eigen::Matrix3d::Identity();
    M3.template topLeftCorner<D, D>() = M;
    for(int i = 0; i < 3; ++i)
      for(int j = 0; j < 3; ++j)
        a.metric9.push_back(M3(i, j));
  }
  internal::write_vtu(file_name, mesh, a, fields);
}

/// \ingroup PkgMeshGradationIO
/// Writes a parallel VTK file (`.pvtu`) that ParaView opens as one dataset made of
/// `pieces`, `.vtu` files written by `write_vtu()` with `Vtu_fields::process` set (one
/// per process of a distributed run); their names are written as given, so relative
/// to the `.pvtu` file's folder. `metric_field` says whether the pieces hold a metric
/// field (arrays `metric` and `aspect_ratio`) or sizes.
/// \throws std::runtime_error if the file cannot be written.
inline void write_pvtu(const std::string& file_name, const std::vector<std::string>& pieces, bool metric_field)
{
  std::string out = "<?xml version=\"1.0\"?>\n<VTKFile type=\"PUnstructuredGrid\" version=\"0.1\" "
                    "byte_order=\"LittleEndian\">\n  <PUnstructuredGrid GhostLevel=\"0\">\n"
                    "    <PPoints>\n      <PDataArray type=\"Float64\" NumberOfComponents=\"3\"/>\n    </PPoints>\n"
                    "    <PPointData Scalars=\"size\">\n      <PDataArray type=\"Float64\" Name=\"size\"/>\n";
  if(metric_field)
    out += "      <PDataArray type=\"Float64\" Name=\"metric\" NumberOfComponents=\"9\"/>\n"
           "      <PDataArray type=\"Float64\" Name=\"aspect_ratio\"/>\n";
  out += "    </PPointData>\n    <PCellData Scalars=\"reference\">\n"
         "      <PDataArray type=\"Int64\" Name=\"reference\"/>\n      <PDataArray type=\"Int32\" Name=\"process\"/>\n"
         "    </PCellData>\n";
  for(const std::string& piece : pieces)
    out += "    <Piece Source=\"" + piece + "\"/>\n";
  out += "  </PUnstructuredGrid>\n</VTKFile>\n";
  internal::write_file_atomically(file_name, out);
}

/// \ingroup PkgMeshGradationIO
/// Writes `edges` (pairs of vertex numbers of `mesh`, from 0) as the line cells of an
/// ASCII `.vtu` file on the points of `mesh`, with one Float64 cell array per entry of
/// `arrays` (one value per edge each), e.g. each edge's gamma before and after a
/// gradation, which `mesh_gradation --edge-vtu` writes. Written under a temporary
/// name and renamed.
/// \throws std::invalid_argument for an array of the wrong length or a vertex out of
///         range, std::runtime_error if the file cannot be written.
inline void write_edge_vtu(const std::string& file_name, const Medit_mesh& mesh,
                           const std::vector<std::array<std::size_t, 2> >& edges,
                           const std::vector<Vtu_edge_array>& arrays)
{
  for(const Vtu_edge_array& a : arrays)
    if(a.values.size() != edges.size())
      throw std::invalid_argument("write_edge_vtu: the array " + a.name + " must have one value per edge");
  internal::Vtu_cells cells;
  for(const auto& e : edges)
    cells.add(e.data(), 2, 3, 0, mesh.points.size());
  std::string out;
  out.reserve(60 * mesh.points.size() + (40 + 25 * arrays.size()) * edges.size() + 1024);
  internal::append_header(out, mesh.points.size(), edges.size());
  internal::append_points(out, mesh);
  cells.append(out);
  out += "      <CellData>\n";
  for(const Vtu_edge_array& a : arrays)
    internal::append_data_array(out, "Float64", a.name.c_str(), 1, a.values);
  out += "      </CellData>\n";
  out += internal::vtu_footer;
  internal::write_file_atomically(file_name, out);
}

} // namespace IO
} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_IO_WRITE_VTU_H
