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
// What is written:
//  - the points (always 3 coordinates; z = 0 in 2D);
//  - the cells: tetrahedra (VTK_TETRA), triangles (VTK_TRIANGLE), the mesh's
//    edges (VTK_LINE), then, if `Vtu_fields::edges` is given, those edges as
//    VTK_LINE cells too (typically the gradation graph's edges);
//  - cell data "reference" (the Medit label; 0 for the added edges) and, with
//    added edges, "graph_edge" (UInt8, 1 on them) and "gamma_before" /
//    "gamma_after" (given per added edge; 0 on the other cells, since gamma >= 1
//    on an edge: not NaN, which VTK's ASCII reader may refuse);
//  - point data "size": the size, or for a tensor its smallest directional
//    size 1/sqrt(lambda_max); for tensors "metric" (9 components, row-major;
//    a 2D tensor is padded to 3x3 with 1 on the z diagonal, so that ParaView's
//    tensor glyphs stay flat discs of the right shape) and "aspect_ratio"
//    sqrt(lambda_max / lambda_min); "modified" (UInt8) if given.
// Like the Medit writers, it writes a temporary file and renames it.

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
  const std::vector<unsigned char>* modified = nullptr;          ///< per vertex, 0 or 1
  const std::vector<std::array<std::size_t, 2> >* edges = nullptr; ///< extra VTK_LINE cells
  const std::vector<double>* gamma_before = nullptr;             ///< per entry of `edges`
  const std::vector<double>* gamma_after = nullptr;              ///< per entry of `edges`
};

namespace internal {

struct Vtu_point_arrays
{
  std::vector<double> size, aspect_ratio, metric9; // the last two are empty for a scalar field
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

inline void write_vtu(const std::string& file_name, const Medit_mesh& mesh, const Vtu_point_arrays& point_arrays,
                      const Vtu_fields& fields)
{
  const std::size_t nv = mesh.points.size();
  auto check = [](bool ok, const char* what) {
    if(!ok)
      throw std::invalid_argument(std::string("write_vtu: ") + what);
  };
  check(point_arrays.size.size() == nv, "the field must have one value per vertex");
  check(!fields.modified || fields.modified->size() == nv, "modified must have one flag per vertex");
  const std::size_t n_extra = fields.edges ? fields.edges->size() : 0;
  check(!fields.gamma_before || (fields.edges && fields.gamma_before->size() == n_extra),
        "gamma_before needs edges and one value per edge");
  check(!fields.gamma_after || (fields.edges && fields.gamma_after->size() == n_extra),
        "gamma_after needs edges and one value per edge");

  // Cells in a fixed order: tetrahedra, triangles, mesh edges, extra edges.
  std::vector<long long> connectivity, offsets, types;
  std::vector<double> reference;
  auto add_cell = [&](const std::size_t* v, std::size_t n, int vtk_type, long ref) {
    for(std::size_t k = 0; k < n; ++k) {
      check(v[k] < nv, "a cell vertex is out of range");
      connectivity.push_back((long long)(v[k]));
    }
    offsets.push_back((long long)(connectivity.size()));
    types.push_back(vtk_type);
    reference.push_back(double(ref));
  };
  for(const auto& t : mesh.tetrahedra)
    add_cell(t.vertices.data(), 4, 10, t.reference);
  for(const auto& t : mesh.triangles)
    add_cell(t.vertices.data(), 3, 5, t.reference);
  for(const auto& e : mesh.edges)
    add_cell(e.vertices.data(), 2, 3, e.reference);
  const std::size_t n_mesh_cells = types.size();
  if(fields.edges)
    for(const auto& e : *fields.edges)
      add_cell(e.data(), 2, 3, 0);

  std::string out;
  out.reserve(100 * nv + 40 * types.size() + 1024);
  out += "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
         "  <UnstructuredGrid>\n    <Piece NumberOfPoints=\"";
  append_integer(out, (long long)(nv));
  out += "\" NumberOfCells=\"";
  append_integer(out, (long long)(types.size()));
  out += "\">\n      <Points>\n";
  std::vector<double> xyz;
  xyz.reserve(3 * nv);
  for(const auto& p : mesh.points)
    xyz.insert(xyz.end(), {p[0], p[1], mesh.dimension == 2 ? 0. : p[2]});
  append_data_array(out, "Float64", "Points", 3, xyz);
  out += "      </Points>\n      <Cells>\n";
  auto as_doubles = [](const std::vector<long long>& v) { return std::vector<double>(v.begin(), v.end()); };
  append_data_array(out, "Int64", "connectivity", 1, as_doubles(connectivity));
  append_data_array(out, "Int64", "offsets", 1, as_doubles(offsets));
  append_data_array(out, "UInt8", "types", 1, as_doubles(types));
  out += "      </Cells>\n      <PointData Scalars=\"size\">\n";
  append_data_array(out, "Float64", "size", 1, point_arrays.size);
  if(!point_arrays.metric9.empty()) {
    append_data_array(out, "Float64", "metric", 9, point_arrays.metric9);
    append_data_array(out, "Float64", "aspect_ratio", 1, point_arrays.aspect_ratio);
  }
  if(fields.modified)
    append_data_array(out, "UInt8", "modified", 1, std::vector<double>(fields.modified->begin(), fields.modified->end()));
  out += "      </PointData>\n      <CellData Scalars=\"reference\">\n";
  append_data_array(out, "Int64", "reference", 1, reference);
  if(fields.edges) {
    std::vector<double> flag(types.size(), 0.);
    for(std::size_t i = n_mesh_cells; i < types.size(); ++i)
      flag[i] = 1;
    append_data_array(out, "UInt8", "graph_edge", 1, flag);
    for(const auto& [name, gamma] : {std::make_pair("gamma_before", fields.gamma_before),
                                     std::make_pair("gamma_after", fields.gamma_after)}) {
      if(!gamma)
        continue;
      std::vector<double> per_cell(n_mesh_cells, 0.);
      per_cell.insert(per_cell.end(), gamma->begin(), gamma->end());
      append_data_array(out, "Float64", name, 1, per_cell);
    }
  }
  out += "      </CellData>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  write_file_atomically(file_name, out);
}

} // namespace internal

/// \ingroup PkgMeshGradationIO
/// Writes `mesh` with a size field (one size per vertex) as an ASCII VTK XML
/// unstructured grid (`.vtu`) for ParaView: the points (z = 0 in 2D); the
/// tetrahedra, triangles and edges of the mesh, then the edges of `fields.edges` as
/// line cells; cell data `reference` (the Medit label, 0 on the added edges) and, with
/// added edges, `graph_edge`, `gamma_before` and `gamma_after` (0 on the other cells);
/// point data `size` and, if given, `modified`. Written under a temporary name and renamed.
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

} // namespace IO
} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_IO_WRITE_VTU_H
