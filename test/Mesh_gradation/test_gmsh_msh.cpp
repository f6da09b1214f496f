// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The gmsh MSH 4.1 writer: the exact text of small files, and the refusals
// (each leaves an existing file as it was). gmsh itself reads the files in
// the test gmsh_pipeline.

#include "test_harness.h"

#include <CGAL/Mesh_gradation/IO/Medit_mesh.h>
#include <CGAL/Mesh_gradation/IO/write_gmsh_msh.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace MIO = CGAL::Mesh_gradation::IO;

namespace {

std::string output_path(const std::string& name)
{
  std::filesystem::create_directories(MESH_GRADATION_TEST_OUTPUT_DIR);
  return std::string(MESH_GRADATION_TEST_OUTPUT_DIR) + "/" + name;
}

std::string file_text(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Two triangles of the unit square, in 2D.
MIO::Medit_mesh square()
{
  MIO::Medit_mesh m;
  m.dimension = 2;
  m.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  m.point_references = {0, 0, 0, 0};
  m.triangles = {{{0, 1, 2}, 1}, {{0, 2, 3}, 1}};
  m.edges = {{{0, 1}, 2}};
  return m;
}

// What the writer may not accept: `write` must throw an std::invalid_argument whose
// message contains `expected`, and leave the file as it was.
template <class Write>
void check_refused(const std::string& name, Write write, const std::string& expected)
{
  const std::string path = output_path(name);
  std::ofstream(path, std::ios::binary) << "kept";
  bool thrown = false;
  try {
    write(path);
  } catch(const std::invalid_argument& e) {
    thrown = true;
    CHECK(std::string(e.what()).find(expected) != std::string::npos);
  }
  CHECK(thrown);
  CHECK(file_text(path) == "kept");
  CHECK(!std::filesystem::exists(path + ".partial"));
}

} // namespace

TEST_CASE("a 2D mesh with a size view: nodes, triangles (not edges), the view, exactly")
{
  const std::string path = output_path("square.msh");
  MIO::write_gmsh_msh(path, square(), {0.5, 0.25, 0.125, 0.1}, "graded size");
  CHECK(file_text(path) == "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n"
                           "$Nodes\n1 4 1 4\n2 1 0 4\n1\n2\n3\n4\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n$EndNodes\n"
                           "$Elements\n1 2 1 2\n2 1 2 2\n1 1 2 3\n2 1 3 4\n$EndElements\n"
                           "$NodeData\n1\n\"graded size\"\n1\n0\n3\n0\n1\n4\n"
                           "1 0.5\n2 0.25\n3 0.125\n4 0.10000000000000001\n$EndNodeData\n");
}

TEST_CASE("a 3D mesh: tetrahedra only, z written; no sizes, no view")
{
  MIO::Medit_mesh m;
  m.dimension = 3;
  m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 2.5}};
  m.point_references = {0, 0, 0, 0};
  m.tetrahedra = {{{0, 1, 2, 3}, 7}};
  m.triangles = {{{0, 1, 2}, 1}};
  const std::string path = output_path("tetrahedron.msh");
  MIO::write_gmsh_msh(path, m);
  CHECK(file_text(path) == "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n"
                           "$Nodes\n1 4 1 4\n3 1 0 4\n1\n2\n3\n4\n0 0 0\n1 0 0\n0 1 0\n0 0 2.5\n$EndNodes\n"
                           "$Elements\n1 1 1 1\n3 1 4 1\n1 1 2 3 4\n$EndElements\n");
}

TEST_CASE("refused: sizes of the wrong count, not finite or not positive, naming the vertex")
{
  const MIO::Medit_mesh m = square();
  check_refused("count.msh", [&](const std::string& p) { MIO::write_gmsh_msh(p, m, {1, 1, 1}); },
                "sizes has 3 values for 4 vertices");
  check_refused("nan.msh",
                [&](const std::string& p) {
                  MIO::write_gmsh_msh(p, m, {1, 1, std::numeric_limits<double>::quiet_NaN(), 1});
                },
                "the size of vertex 2 is not finite and positive");
  check_refused("zero.msh", [&](const std::string& p) { MIO::write_gmsh_msh(p, m, {1, 0, 1, 1}); },
                "the size of vertex 1 is not finite and positive");
  check_refused("infinite.msh",
                [&](const std::string& p) {
                  MIO::write_gmsh_msh(p, m, {1, 1, 1, std::numeric_limits<double>::infinity()});
                },
                "the size of vertex 3 is not finite and positive");
}

TEST_CASE("refused: no cells, a vertex out of range, a view name gmsh cannot read")
{
  MIO::Medit_mesh edges_only = square();
  edges_only.triangles.clear();
  check_refused("no_cells.msh", [&](const std::string& p) { MIO::write_gmsh_msh(p, edges_only, {1, 1, 1, 1}); },
                "neither triangles nor tetrahedra");
  MIO::Medit_mesh out_of_range = square();
  out_of_range.triangles[1].vertices[2] = 4;
  check_refused("range.msh", [&](const std::string& p) { MIO::write_gmsh_msh(p, out_of_range); },
                "element 1 has vertex 4, out of range (4 vertices)");
  check_refused("name.msh", [&](const std::string& p) { MIO::write_gmsh_msh(p, square(), {1, 1, 1, 1}, "a\"b"); },
                "view_name contains a double quote");
}

TEST_MAIN()
