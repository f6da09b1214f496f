// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Medit .mesh / .sol reading and writing, the .vtu writers, the measures the
// tool reports, and the mesh_gradation tool run on the small files of test/data.
// Beside each .vtu file it writes, the test writes <file>.expected.json, the
// package's values that test/check_vtu_files.py compares with what VTK's own
// reader finds in the file (CTest test vtu_read_by_vtk).

#include "test_harness.h"

#include "medit_measures.h"
#include "structured_cube_mesh.h"

#include <CGAL/Mesh_gradation.h>
#include <CGAL/Mesh_gradation/IO/Medit.h>
#include <CGAL/Mesh_gradation/IO/Medit_mesh.h>
#include <CGAL/Mesh_gradation/IO/write_vtu.h>

#include <boost/property_map/property_map.hpp>

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace MG = CGAL::Mesh_gradation;
namespace MIO = CGAL::Mesh_gradation::IO;

namespace {

const std::string data_dir = MESH_GRADATION_TEST_DATA_DIR;

// The output folder, emptied on first use: test/check_vtu_files.py checks every
// .vtu file in it, so none may be left from an earlier run.
std::string output_path(const std::string& name)
{
  static const bool emptied = [] {
    std::filesystem::remove_all(MESH_GRADATION_TEST_OUTPUT_DIR);
    return std::filesystem::create_directories(MESH_GRADATION_TEST_OUTPUT_DIR);
  }();
  (void)emptied;
  return std::string(MESH_GRADATION_TEST_OUTPUT_DIR) + "/" + name;
}

std::string file_text(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::string write_text(const std::string& name, const std::string& text)
{
  const std::string path = output_path(name);
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// Doubles that need all 17 digits.
double awkward(std::mt19937& rng)
{
  std::uniform_real_distribution<double> u(-1, 1);
  return u(rng) * std::pow(10., int(u(rng) * 30));
}

// A random SPD tensor in file order.
template <int D>
Eigen::Matrix<double, D, D> random_metric(std::mt19937& rng)
{
  Eigen::Matrix<double, D, D> A;
  std::uniform_real_distribution<double> u(-1, 1);
  for(int i = 0; i < D; ++i)
    for(int j = 0; j < D; ++j)
      A(i, j) = u(rng) / 3;
  Eigen::Matrix<double, D, D> M = A * A.transpose() + Eigen::Matrix<double, D, D>::Identity() * 0.1;
  return (M + M.transpose()) / 2;
}

// What a .vtu file must hold, for test/check_vtu_files.py: the point and cell
// counts, the VTK cell types, and each array (name, components, values).
struct Expected_vtu
{
  std::size_t points = 0;
  std::vector<int> cell_types;
  std::vector<std::pair<std::string, std::pair<int, std::vector<double> > > > point_data, cell_data;
};

std::string json_numbers(const std::vector<double>& v)
{
  std::string out = "[";
  for(std::size_t i = 0; i < v.size(); ++i) {
    char buffer[32];
    std::snprintf(buffer, sizeof(buffer), "%.17g", v[i]);
    out += (i ? "," : "") + std::string(buffer);
  }
  return out + "]";
}

void write_expected(const std::string& vtu, const Expected_vtu& e)
{
  std::ostringstream o;
  o << "{\"points\": " << e.points << ", \"cell_types\": "
    << json_numbers(std::vector<double>(e.cell_types.begin(), e.cell_types.end()));
  for(const auto& [key, arrays] : {std::make_pair("point_data", &e.point_data), std::make_pair("cell_data", &e.cell_data)}) {
    o << ", \"" << key << "\": {";
    for(std::size_t i = 0; i < arrays->size(); ++i)
      o << (i ? ", " : "") << "\"" << (*arrays)[i].first << "\": {\"components\": " << (*arrays)[i].second.first
        << ", \"values\": " << json_numbers((*arrays)[i].second.second) << "}";
    o << "}";
  }
  o << "}\n";
  std::ofstream(vtu + ".expected.json") << o.str();
}

template <class Container>
std::vector<double> as_doubles(const Container& c)
{
  return std::vector<double>(c.begin(), c.end());
}

// The point data write_vtu() writes for a metric field, computed here from the tensors.
template <int D>
void add_metric_point_data(Expected_vtu& e, const std::vector<Eigen::Matrix<double, D, D> >& M)
{
  std::vector<double> size, metric, aspect;
  for(const auto& m : M) {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, D, D> > s(m);
    size.push_back(1 / std::sqrt(s.eigenvalues()[D - 1]));
    aspect.push_back(std::sqrt(s.eigenvalues()[D - 1] / s.eigenvalues()[0]));
    for(int i = 0; i < 3; ++i)
      for(int j = 0; j < 3; ++j)
        metric.push_back(i < D && j < D ? m(i, j) : double(i == j));
  }
  e.point_data.push_back({"size", {1, size}});
  e.point_data.push_back({"metric", {9, metric}});
  e.point_data.push_back({"aspect_ratio", {1, aspect}});
}

#ifdef MESH_GRADATION_TOOL
// Runs the tool; returns its exit status, its standard error in `err` and its output in `out`.
int run_tool(const std::string& arguments, std::string& err, std::string* out = nullptr)
{
  const std::string err_file = output_path("tool_stderr.txt"), out_file = output_path("tool_stdout.txt");
  const std::string command = std::string("\"") + MESH_GRADATION_TOOL + "\" " + arguments + " > \"" + out_file +
                              "\" 2> \"" + err_file + "\"";
  const int status = std::system(command.c_str());
  err = file_text(err_file);
  if(out)
    *out = file_text(out_file);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The "before -> after" pair of numbers after `label` ("largest 2.7 -> 1.5") in the report.
std::pair<double, double> reported_largest(const std::string& report, const std::string& label)
{
  const std::size_t at = report.find(label);
  if(at == std::string::npos)
    return {-1, -1};
  const std::size_t l = report.find("largest ", at);
  double before = -1, after = -1;
  std::sscanf(report.c_str() + l, "largest %lf -> %lf", &before, &after);
  return {before, after};
}
#endif

} // namespace

TEST_CASE("2D mesh and sol: read, write, read back bit for bit")
{
  MIO::Medit_mesh mesh;
  MIO::read_medit_mesh(data_dir + "/square.mesh", mesh);
  CHECK(mesh.dimension == 2);
  CHECK(mesh.points.size() == 9);
  CHECK(mesh.edges.size() == 8 && mesh.triangles.size() == 8 && mesh.tetrahedra.empty());
  CHECK(mesh.points[8][0] == 2 && mesh.points[8][1] == 2 && mesh.point_references[8] == 1);
  CHECK(mesh.triangles[4].vertices[2] == 7 && mesh.triangles[4].reference == 20); // "4 5 8 20", from 0
  CHECK(mesh.other_sections.size() == 1 && mesh.other_sections[0].keyword == "Corners");
  CHECK(MIO::unique_edges(mesh).size() == 16);

  // Coordinates that need 17 digits, a tensor field likewise.
  std::mt19937 rng(5);
  for(auto& p : mesh.points)
    p = {awkward(rng), awkward(rng), 0.};
  std::vector<Eigen::Matrix2d> M;
  for(std::size_t i = 0; i < mesh.points.size(); ++i)
    M.push_back(random_metric<2>(rng));
  const std::string mesh_file = output_path("round_trip_2.mesh"), sol_file = output_path("round_trip_2.sol");
  MIO::write_medit_mesh(mesh_file, mesh);
  MIO::write_medit_sol(sol_file, MIO::sol_from_metrics<2>(M));
  MIO::Medit_mesh again;
  MIO::read_medit_mesh(mesh_file, again);
  CHECK(again == mesh); // all sections, references and the Corners kept
  MIO::Medit_sol sol;
  MIO::read_medit_sol(sol_file, again, sol);
  CHECK(sol.type == MIO::Medit_sol_type::tensor && sol.dimension == 2);
  const std::vector<Eigen::Matrix2d> M_again = MIO::metrics_from_sol<2>(sol);
  CHECK(M_again == M);

  std::vector<double> h(mesh.points.size());
  for(double& x : h)
    x = std::abs(awkward(rng));
  MIO::write_medit_sol(sol_file, MIO::sol_from_sizes(h, 2));
  MIO::read_medit_sol(sol_file, again, sol);
  CHECK(sol.type == MIO::Medit_sol_type::scalar && sol.values == h);
}

TEST_CASE("3D mesh and sol: read, write, read back bit for bit")
{
  MIO::Medit_mesh mesh;
  MIO::read_medit_mesh(data_dir + "/cube.mesh", mesh);
  CHECK(mesh.dimension == 3 && mesh.points.size() == 8 && mesh.tetrahedra.size() == 6);
  CHECK(MIO::unique_edges(mesh).size() == 19);
  CHECK(mesh.other_sections.size() == 1 && mesh.other_sections[0].tokens == std::vector<std::string>({"1", "8"}));
  std::mt19937 rng(7);
  for(auto& p : mesh.points)
    p = {awkward(rng), awkward(rng), awkward(rng)};
  std::vector<Eigen::Matrix3d> M;
  for(std::size_t i = 0; i < mesh.points.size(); ++i)
    M.push_back(random_metric<3>(rng));
  const std::string mesh_file = output_path("round_trip_3.mesh"), sol_file = output_path("round_trip_3.sol");
  MIO::write_medit_mesh(mesh_file, mesh);
  MIO::write_medit_sol(sol_file, MIO::sol_from_metrics<3>(M));
  MIO::Medit_mesh again;
  MIO::read_medit_mesh(mesh_file, again);
  CHECK(again == mesh);
  MIO::Medit_sol sol;
  MIO::read_medit_sol(sol_file, again, sol);
  CHECK(MIO::metrics_from_sol<3>(sol) == M);
  CHECK(!std::filesystem::exists(sol_file + ".partial"));
}

TEST_CASE("tensor component order: m11 m12 m22 (2D), m11 m12 m22 m13 m23 m33 (3D)")
{
  const std::string f2 = write_text("order_2.sol", "MeshVersionFormatted 2\nDimension 2\nSolAtVertices\n1\n1 3\n"
                                                   "10 1 20\nEnd\n");
  MIO::Medit_sol s;
  MIO::read_medit_sol(f2, s);
  const Eigen::Matrix2d A = MIO::metrics_from_sol<2>(s)[0];
  CHECK(A(0, 0) == 10 && A(0, 1) == 1 && A(1, 0) == 1 && A(1, 1) == 20);

  const std::string f3 = write_text("order_3.sol", "MeshVersionFormatted 1\nDimension 3\nSolAtVertices\n1\n1 3\n"
                                                   "10 1 20 2 3 30\nEnd\n");
  MIO::read_medit_sol(f3, s);
  CHECK(s.version == 1);
  const Eigen::Matrix3d B = MIO::metrics_from_sol<3>(s)[0];
  CHECK(B(0, 0) == 10 && B(0, 1) == 1 && B(1, 1) == 20 && B(0, 2) == 2 && B(1, 2) == 3 && B(2, 2) == 30);
  CHECK(B == B.transpose());

  // And the writer puts them back in that order.
  const std::string out = output_path("order_3_written.sol");
  MIO::write_medit_sol(out, MIO::sol_from_metrics<3>(std::vector<Eigen::Matrix3d>{B}));
  CHECK(file_text(out).find("\n10 1 20 2 3 30\n") != std::string::npos);
}

TEST_CASE("malformed files: the right error, the right line, nothing filled")
{
  const std::string good_mesh_head = "MeshVersionFormatted 2\nDimension 2\n"; // lines 1-2
  struct Bad
  {
    const char* name;
    bool is_sol;
    std::string text;
    std::size_t line;
    const char* message_part;
  };
  const std::string square_vertices = "Vertices\n4\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n"; // lines 3-8
  const std::vector<Bad> cases = {
    {"truncated.mesh", false, good_mesh_head + "Vertices\n4\n0 0 0\n1 0 0\n1 1", 7, "truncated"},
    {"no_end.mesh", false, good_mesh_head + square_vertices, 8, "without the keyword End"},
    {"count_too_small.mesh", false, good_mesh_head + "Vertices\n3\n0 0 0\n1 0 0\n1 1 0\n0 1 0\nEnd\n", 8,
     "count of Vertices smaller"},
    {"count_too_large.mesh", false, good_mesh_head + "Vertices\n5\n0 0 0\n1 0 0\n1 1 0\n0 1 0\nEnd\n", 9,
     "count larger"},
    {"unknown_keyword.mesh", false, good_mesh_head + square_vertices + "Pentagons\n0\nEnd\n", 9,
     "unknown keyword 'Pentagons'"},
    {"nan.mesh", false, good_mesh_head + "Vertices\n2\n0 0 0\nnan 1 0\nEnd\n", 6, "not finite"},
    {"inf.mesh", false, good_mesh_head + "Vertices\n2\n0 0 0\n1 -inf 0\nEnd\n", 6, "not finite"},
    {"dimension.mesh", false, "MeshVersionFormatted 2\n# a comment\nDimension 4\n", 3, "is not 2 or 3"},
    {"index.mesh", false, good_mesh_head + square_vertices + "Triangles\n1\n1 2 5 0\nEnd\n", 11,
     "vertex index 5"},
    {"index_zero.mesh", false, good_mesh_head + square_vertices + "Edges\n1\n0 2 0\nEnd\n", 11, "vertex index 0"},
    {"sol_dimension.sol", true, "MeshVersionFormatted 2\nDimension 3\nSolAtVertices\n4\n1 1\n1\n1\n1\n1\nEnd\n", 2,
     "dimension 3 differs"},
    {"sol_count.sol", true, good_mesh_head + "SolAtVertices\n5\n1 1\n1\n1\n1\n1\n1\nEnd\n", 4,
     "5 vertices, its mesh 4"},
    {"sol_not_spd.sol", true, good_mesh_head + "SolAtVertices\n4\n1 3\n1 0 1\n1 0 1\n1 0 -1\n1 0 1\nEnd\n", 8,
     "not positive definite"},
    {"sol_size.sol", true, good_mesh_head + "SolAtVertices\n4\n1 1\n1\n0\n1\n1\nEnd\n", 7, "not > 0"},
    {"sol_nan.sol", true, good_mesh_head + "SolAtVertices\n4\n1 3\n1 0 1\n1 nan 1\n1 0 1\n1 0 1\nEnd\n", 7,
     "not finite"},
    {"sol_type.sol", true, good_mesh_head + "SolAtVertices\n4\n1 2\n", 5, "field type 2"},
    // A line with too few or too many values is reported at that line.
    {"sol_tensor_2_values.sol", true, good_mesh_head + "SolAtVertices\n4\n1 3\n1 0 1\n1 0\n1 0 1\n1 0 1\nEnd\n", 7,
     "this line holds 2 values, a tensor of 3 components is expected (vertex 2 of 4)"},
    {"sol_scalar_2_values.sol", true, good_mesh_head + "SolAtVertices\n4\n1 1\n1\n1 2\n1\n1\nEnd\n", 7,
     "more values on this line than a size (vertex 2 of 4)"},
    {"sol_last_line_2_values.sol", true, good_mesh_head + "SolAtVertices\n4\n1 1\n1\n1\n1\n1 2\nEnd\n", 9,
     "found the number '2' where a keyword was expected"},
    // Empty files, binary content whatever the name, swapped files, degenerate elements.
    {"empty.mesh", false, "", 0, "the file is empty"},
    {"empty.sol", true, "", 0, "the file is empty"},
    {"blank.mesh", false, " \n\n\t\n", 0, "the file holds only white space"},
    {"binary.mesh", false, std::string("\x01\x00\x00\x00\x02\x00\x00\x00\x03\xff", 10), 0,
     "binary content (byte 0 is 1)"},
    {"binary_late.sol", true, good_mesh_head + "SolAtVertices\n4\n1 1\n1\n1\x07\n", 0, "binary content (byte 58 is 7)"},
    {"a_sol_as_mesh.mesh", false, good_mesh_head + "SolAtVertices\n4\n1 1\n1\n1\n1\n1\nEnd\n", 3,
     "this is a solution (.sol) file; is it given in place of the mesh"},
    {"a_mesh_as_sol.sol", true, good_mesh_head + square_vertices + "End\n", 3,
     "this is a mesh (.mesh) file; is it given in place of the solution"},
    {"repeated_vertex.mesh", false,
     "MeshVersionFormatted 2\nDimension 3\nVertices\n4\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n"
     "Tetrahedra\n2\n1 2 3 4 0\n1 2 3 2 0\nEnd\n", 12, "vertex 2 appears twice in Tetrahedra entry 2 of 2"},
    {"repeated_vertex_triangle.mesh", false, good_mesh_head + square_vertices + "Triangles\n1\n1 3 3 0\nEnd\n",
     11, "vertex 3 appears twice in Triangles entry 1 of 1"},
  };
  const std::string mesh_file = write_text("good_square.mesh", good_mesh_head + square_vertices + "End\n");
  MIO::Medit_mesh square;
  MIO::read_medit_mesh(mesh_file, square);
  CHECK(square.points.size() == 4);

  for(const Bad& b : cases) {
    const std::string path = write_text(b.name, b.text);
    MIO::Medit_mesh mesh_sentinel;
    mesh_sentinel.points = {{7., 7., 7.}};
    MIO::Medit_sol sol_sentinel;
    sol_sentinel.values = {42.};
    const MIO::Medit_mesh mesh_before = mesh_sentinel;
    const MIO::Medit_sol sol_before = sol_sentinel;
    bool thrown = false;
    try {
      if(b.is_sol)
        MIO::read_medit_sol(path, square, sol_sentinel);
      else
        MIO::read_medit_mesh(path, mesh_sentinel);
    } catch(const MIO::Medit_parse_error& e) {
      thrown = true;
      const bool right = e.line() == b.line && e.message().find(b.message_part) != std::string::npos &&
                         e.file_name() == path &&
                         std::string(e.what()).find(path + (b.line ? ":" + std::to_string(b.line) : "") + ": ") == 0;
      if(!right)
        std::cerr << b.name << ": got \"" << e.what() << "\", expected line " << b.line << " and \""
                  << b.message_part << "\"\n";
      CHECK(right);
      // The message quotes no raw byte of a binary file: printable ASCII only.
      const std::string what = e.what();
      CHECK(std::all_of(what.begin(), what.end(), [](char c) { return c >= 0x20 && c < 0x7f; }));
    }
    if(!thrown)
      std::cerr << b.name << ": nothing thrown\n";
    CHECK(thrown);
    CHECK(mesh_sentinel == mesh_before);
    CHECK(sol_sentinel == sol_before);
  }

  // A 3D tensor line with 5 values, read without a mesh: reported at that line.
  const std::string five = write_text("sol_tensor_5_values.sol",
                                      "MeshVersionFormatted 2\nDimension 3\nSolAtVertices\n3\n1 3\n1 0 1 0 0 1\n"
                                      "1 0 1 0 0\n1 0 1 0 0 1\nEnd\n");
  MIO::Medit_sol five_sol;
  try {
    MIO::read_medit_sol(five, five_sol);
    CHECK(false);
  } catch(const MIO::Medit_parse_error& e) {
    CHECK(std::string(e.what()) == five + ":7: this line holds 5 values, a tensor of 6 components is expected "
                                          "(vertex 2 of 3): one vertex per line");
  }

  // The file level errors, line 0; Medit_parse_error is an Invalid_input_error.
  MIO::Medit_mesh m;
  try {
    MIO::read_medit_mesh(output_path("does_not_exist.mesh"), m);
    CHECK(false);
  } catch(const MG::Invalid_input_error& e) {
    CHECK(std::string(e.what()).find("cannot open") != std::string::npos);
    CHECK(dynamic_cast<const MIO::Medit_parse_error&>(e).line() == 0);
  }
  try {
    MIO::read_medit_mesh(data_dir + "/square.meshb", m);
    CHECK(false);
  } catch(const MIO::Medit_parse_error& e) {
    CHECK(e.message().find("binary Medit files are not supported") != std::string::npos);
  }
  CHECK_THROWS(MIO::write_medit_sol(output_path("x.solb"), MIO::Medit_sol()), MIO::Medit_parse_error);
}

TEST_CASE("a failed write leaves the existing file untouched")
{
  const std::string path = output_path("keep_me.mesh");
  MIO::Medit_mesh square;
  MIO::read_medit_mesh(data_dir + "/square.mesh", square);
  MIO::write_medit_mesh(path, square);
  const std::string before = file_text(path);
  MIO::Medit_mesh broken = square;
  broken.triangles[3].vertices[1] = 99; // out of range: found while writing
  CHECK_THROWS(MIO::write_medit_mesh(path, broken), std::invalid_argument);
  CHECK(file_text(path) == before);
  CHECK(!std::filesystem::exists(path + ".partial"));
  CHECK_THROWS(MIO::write_medit_mesh(output_path("no/such/directory/x.mesh"), square), std::runtime_error);
  // The VTU writer likewise.
  const std::string vtu = output_path("keep_me.vtu");
  MIO::write_vtu(vtu, square, std::vector<double>(9, 1.));
  Expected_vtu expected;
  expected.points = 9;
  expected.cell_types.assign(8, 5); // the triangles only; not the square's edges
  expected.point_data = {{"size", {1, std::vector<double>(9, 1.)}}};
  expected.cell_data = {{"reference", {1, {10, 10, 10, 10, 20, 20, 20, 20}}}};
  write_expected(vtu, expected);
  const std::string vtu_before = file_text(vtu);
  CHECK_THROWS(MIO::write_vtu(vtu, square, std::vector<double>(8, 1.)), std::invalid_argument);
  CHECK(file_text(vtu) == vtu_before);
}

TEST_CASE("grading a read mesh equals grading the same data in memory")
{
  const Cube_mesh cube(4);
  const std::string path = output_path("cube4.mesh");
  MIO::write_medit_mesh(path, cube_as_medit(cube));
  MIO::Medit_mesh read;
  MIO::read_medit_mesh(path, read);

  std::vector<Eigen::Matrix3d> in_memory, from_file;
  for(const auto& p : cube.points)
    in_memory.push_back(diagonal_metric(example_1_sizes(p)));
  MIO::write_medit_sol(output_path("cube4.sol"), MIO::sol_from_metrics<3>(in_memory));
  MIO::Medit_sol sol;
  MIO::read_medit_sol(output_path("cube4.sol"), read, sol);
  from_file = MIO::metrics_from_sol<3>(sol);
  CHECK(from_file == in_memory);

  const auto r1 = MG::grade_metric_field(
    cube, boost::make_iterator_property_map(in_memory.begin(), boost::identity_property_map()),
    MG::parameters::gradation_ratio(1.5));
  const auto r2 = MG::grade_metric_field(
    read, boost::make_iterator_property_map(from_file.begin(), boost::identity_property_map()),
    MG::parameters::gradation_ratio(1.5));
  CHECK(r1.number_of_edges == r2.number_of_edges && r1.edge_visits == r2.edge_visits);
  CHECK(r1.modified_vertices == r2.modified_vertices && r1.modified_vertices > 0);
  CHECK(from_file == in_memory); // bit for bit

  // Sizes, and a 2D mesh graded with 2D points.
  std::vector<double> h1(cube.points.size()), h2;
  for(std::size_t v = 0; v < h1.size(); ++v)
    h1[v] = example_1_sizes(cube.points[v])[0];
  h2 = h1;
  MG::grade_size_field(cube, boost::make_iterator_property_map(h1.begin(), boost::identity_property_map()));
  MG::grade_size_field(read, boost::make_iterator_property_map(h2.begin(), boost::identity_property_map()));
  CHECK(h1 == h2);

  MIO::Medit_mesh square;
  MIO::read_medit_mesh(data_dir + "/square.mesh", square);
  MIO::read_medit_sol(data_dir + "/square_metric.sol", square, sol);
  std::vector<Eigen::Matrix2d> M2 = MIO::metrics_from_sol<2>(sol);
  const auto r = MG::grade_metric_field(square, boost::make_iterator_property_map(M2.begin(), boost::identity_property_map()),
                                        MG::parameters::vertex_point_map(MIO::medit_point_map<2>(square)));
  CHECK(r.number_of_vertices == 9 && r.number_of_edges == 16 && r.modified_vertices > 0);
}

TEST_CASE("vtu: the mesh's cells with point data; the edges with their values in a file of their own")
{
  MIO::Medit_mesh cube;
  MIO::read_medit_mesh(data_dir + "/cube.mesh", cube);
  MIO::Medit_sol sol;
  MIO::read_medit_sol(data_dir + "/cube_metric.sol", cube, sol);
  const std::vector<Eigen::Matrix3d> M = MIO::metrics_from_sol<3>(sol);
  const auto edges = MIO::unique_edges(cube);
  const std::vector<double> g = medit_measures::edge_gammas(cube, edges, M);
  const std::vector<unsigned char> modified = {1, 0, 1, 1, 0, 0, 1, 0};
  MIO::Vtu_fields f;
  f.modified = &modified;
  const std::string path = output_path("cube.vtu");
  MIO::write_vtu(path, cube, M, f);
  const std::string t = file_text(path);
  CHECK(t.find("NumberOfPoints=\"8\" NumberOfCells=\"6\"") != std::string::npos); // the 6 tetrahedra only
  CHECK(t.find("Name=\"gamma") == std::string::npos);
  Expected_vtu e;
  e.points = 8;
  e.cell_types.assign(6, 10);
  add_metric_point_data<3>(e, M);
  e.point_data.push_back({"modified", {1, as_doubles(modified)}});
  std::vector<double> references;
  for(const auto& tet : cube.tetrahedra)
    references.push_back(double(tet.reference));
  e.cell_data = {{"reference", {1, references}}};
  write_expected(path, e);

  // The edges, with two arrays of their own.
  std::vector<double> g2(g.size());
  for(std::size_t i = 0; i < g.size(); ++i)
    g2[i] = 1 + double(i) / 8;
  const std::string edge_path = output_path("cube_edges.vtu");
  MIO::write_edge_vtu(edge_path, cube, edges, {{"gamma_before", g}, {"gamma_after", g2}});
  CHECK(file_text(edge_path).find("NumberOfPoints=\"8\" NumberOfCells=\"19\"") != std::string::npos);
  Expected_vtu ee;
  ee.points = 8;
  ee.cell_types.assign(19, 3);
  ee.cell_data = {{"gamma_before", {1, g}}, {"gamma_after", {1, g2}}};
  write_expected(edge_path, ee);
  CHECK_THROWS(MIO::write_edge_vtu(output_path("short.vtu"), cube, edges, {{"x", {1., 2.}}}), std::invalid_argument);

  // 2D: the triangles, the tensors padded to 3x3, z = 0.
  MIO::Medit_mesh square;
  MIO::read_medit_mesh(data_dir + "/square.mesh", square);
  MIO::read_medit_sol(data_dir + "/square_metric.sol", square, sol);
  const std::vector<Eigen::Matrix2d> M2 = MIO::metrics_from_sol<2>(sol);
  const std::string path2 = output_path("square_metric.vtu");
  MIO::write_vtu(path2, square, M2);
  Expected_vtu e2;
  e2.points = 9;
  e2.cell_types.assign(8, 5);
  add_metric_point_data<2>(e2, M2);
  e2.cell_data = {{"reference", {1, {10, 10, 10, 10, 20, 20, 20, 20}}}};
  write_expected(path2, e2);

  // A mesh of edges only: its edges are its cells.
  MIO::Medit_mesh wire;
  wire.dimension = 2;
  wire.points = {{0., 0., 0.}, {1., 0., 0.}, {1., 1., 0.}};
  wire.edges.resize(2);
  wire.edges[0].vertices = {0, 1};
  wire.edges[1].vertices = {1, 2};
  wire.edges[1].reference = 4;
  const std::string path3 = output_path("wire.vtu");
  MIO::write_vtu(path3, wire, std::vector<double>{0.5, 0.25, 0.125});
  Expected_vtu e3;
  e3.points = 3;
  e3.cell_types = {3, 3};
  e3.point_data = {{"size", {1, {0.5, 0.25, 0.125}}}};
  e3.cell_data = {{"reference", {1, {0, 4}}}};
  write_expected(path3, e3);
}

TEST_CASE("measures the tool reports: what each law bounds, before and after grading")
{
  MIO::Medit_mesh cube;
  MIO::read_medit_mesh(data_dir + "/cube.mesh", cube);
  MIO::Medit_sol sol;
  MIO::read_medit_sol(data_dir + "/cube_metric.sol", cube, sol);
  const std::vector<Eigen::Matrix3d> input = MIO::metrics_from_sol<3>(sol);
  const auto edges = MIO::unique_edges(cube);
  typedef MG::Eigen_metric_kernel<double, 3> K;
  const double gamma0 = 1.5, tau = 1e-6;
  auto check_law = [&](const auto& law, const char* name) {
    std::vector<Eigen::Matrix3d> M = input;
    const auto r = MG::grade_metric_field(cube, boost::make_iterator_property_map(M.begin(), boost::identity_property_map()),
                                          MG::parameters::gradation_ratio(gamma0).gradation_law(law));
    const std::vector<double> before = medit_measures::law_gammas<3>(cube, edges, input, law, tau, gamma0);
    const std::vector<double> after = medit_measures::law_gammas<3>(cube, edges, M, law, tau, gamma0);
    const bool ok = r.converged && medit_measures::count_above(before, gamma0 * (1 + 1e-9)) > 0 &&
                    medit_measures::count_above(after, gamma0 * (1 + 1e-9)) == 0;
    if(!ok)
      std::cerr << name << ": largest before " << medit_measures::largest(before) << ", after "
                << medit_measures::largest(after) << "\n";
    CHECK(ok);
  };
  check_law(MG::Seed_gradation_law<K>(), "seed");
  check_law(MG::Isotropic_gradation_law<K>(), "isotropic");
  check_law(MG::Physical_space_gradation_law<K>(), "physical");
  check_law(MG::Metric_space_gradation_law<K>(), "metric");
  check_law(MG::Mixed_space_gradation_law<K>(0.125), "mixed");

  // A random field with every shape the seed law distinguishes (ellipsoids, spheroids
  // with the axis largest or smallest, isotropic tensors, in random frames): after the
  // seed law's grading, the measure rebuilt here is at most gamma0 on every edge, which
  // fails if its pairing of directions differs from the law's.
  {
    const Cube_mesh grid(4);
    MIO::Medit_mesh m = cube_as_medit(grid);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<Eigen::Matrix3d> field;
    for(std::size_t v = 0; v < m.points.size(); ++v) {
      const Eigen::Matrix3d R =
        Eigen::Quaterniond(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5).normalized().toRotationMatrix();
      Eigen::Vector3d h(0.02 + 0.5 * u(rng), 0.02 + 0.5 * u(rng), 0.02 + 0.5 * u(rng));
      switch(v % 4) {
        case 1: h[1] = h[0]; break;              // a spheroid
        case 2: h[1] = h[2] = h[0]; break;       // isotropic
        default: break;                          // an ellipsoid
      }
      field.push_back(R * h.cwiseInverse().cwiseAbs2().asDiagonal() * R.transpose());
      field.back() = (field.back() + field.back().transpose()) / 2;
    }
    std::vector<Eigen::Matrix3d> graded = field;
    const auto r = MG::grade_metric_field(m, boost::make_iterator_property_map(graded.begin(), boost::identity_property_map()),
                                          MG::parameters::gradation_ratio(gamma0));
    const auto grid_edges = MIO::unique_edges(m);
    const std::vector<double> before = medit_measures::law_gammas<3>(m, grid_edges, field, MG::Seed_gradation_law<K>(), tau, gamma0);
    const std::vector<double> after = medit_measures::law_gammas<3>(m, grid_edges, graded, MG::Seed_gradation_law<K>(), tau, gamma0);
    const bool ok = r.converged && r.modified_vertices > 0 && medit_measures::count_above(before, gamma0 * (1 + 1e-9)) > 0 &&
                    medit_measures::count_above(after, gamma0 * (1 + 1e-9)) == 0;
    if(!ok)
      std::cerr << "random field: largest before " << medit_measures::largest(before) << ", after "
                << medit_measures::largest(after) << ", " << medit_measures::count_above(after, gamma0 * (1 + 1e-9))
                << " edges above\n";
    CHECK(ok);
  }

  // The seed measure on two edges worked by hand: two isotropic ends (the scalar gamma),
  // and two diagonal ends of the same axes (the largest of the per-axis gammas).
  const Eigen::Matrix3d A = Eigen::Matrix3d::Identity() / (0.5 * 0.5), B = Eigen::Matrix3d::Identity() / (0.2 * 0.2);
  CHECK(std::abs(medit_measures::seed_log_gamma<3>(A, B, true, 2., tau) - 0.3 / 2) < 1e-15);
  const Eigen::Matrix3d P = Eigen::Vector3d(1 / 0.01, 1 / 0.25, 1 / 0.04).asDiagonal(); // sizes 0.1, 0.5, 0.2
  const Eigen::Matrix3d Q = Eigen::Vector3d(1 / 0.09, 1 / 0.16, 1 / 0.01).asDiagonal(); // sizes 0.3, 0.4, 0.1
  CHECK(std::abs(medit_measures::seed_log_gamma<3>(P, Q, true, 0.5, tau) - 0.2 / 0.5) < 1e-14);
}

#ifdef MESH_GRADATION_TOOL
TEST_CASE("tool: size field, outputs equal the library's result")
{
  const std::string out = output_path("tool_square.sol"), vtu = output_path("tool_square.vtu");
  std::filesystem::remove(out);
  std::string err;
  const int status = run_tool("\"" + data_dir + "/square.mesh\" \"" + data_dir + "/square_size.sol\" -g 1.5 -o \"" +
                                out + "\" --vtu \"" + vtu + "\"", err);
  CHECK(status == 0);
  MIO::Medit_mesh square;
  MIO::read_medit_mesh(data_dir + "/square.mesh", square);
  MIO::Medit_sol input, output;
  MIO::read_medit_sol(data_dir + "/square_size.sol", square, input);
  MIO::read_medit_sol(out, square, output);
  std::vector<double> h = MIO::sizes_from_sol(input);
  MG::grade_size_field(square, boost::make_iterator_property_map(h.begin(), boost::identity_property_map()),
                       MG::parameters::gradation_ratio(1.5).vertex_point_map(MIO::medit_point_map<2>(square)));
  CHECK(MIO::sizes_from_sol(output) == h);
  const auto gammas = medit_measures::edge_gammas(square, MIO::unique_edges(square), h);
  CHECK(medit_measures::largest(gammas) <= 1.5 * (1 + 1e-12));
  Expected_vtu e;
  e.points = 9;
  e.cell_types.assign(8, 5);
  std::vector<double> before = MIO::sizes_from_sol(input);
  std::vector<double> flags;
  for(std::size_t v = 0; v < h.size(); ++v)
    flags.push_back(double(h[v] != before[v]));
  e.point_data = {{"size", {1, h}}, {"modified", {1, flags}}};
  e.cell_data = {{"reference", {1, {10, 10, 10, 10, 20, 20, 20, 20}}}};
  write_expected(vtu, e);
  CHECK(!std::filesystem::exists(out + ".incomplete") && !std::filesystem::exists(vtu + ".incomplete"));
}

TEST_CASE("tool: tensor field with a chosen law equals the library's result")
{
  const std::string out = output_path("tool_cube.sol");
  std::string err;
  const std::string edge_vtu = output_path("tool_cube_edges.vtu");
  CHECK(run_tool("\"" + data_dir + "/cube.mesh\" \"" + data_dir + "/cube_metric.sol\" --law metric -g 2 " +
                   "--never-coarser off -o \"" + out + "\" --edge-vtu \"" + edge_vtu + "\"", err) == 0);
  MIO::Medit_mesh cube;
  MIO::read_medit_mesh(data_dir + "/cube.mesh", cube);
  MIO::Medit_sol input, output;
  MIO::read_medit_sol(data_dir + "/cube_metric.sol", cube, input);
  MIO::read_medit_sol(out, cube, output);
  std::vector<Eigen::Matrix3d> M = MIO::metrics_from_sol<3>(input);
  typedef MG::Eigen_metric_kernel<double, 3> K;
  MG::grade_metric_field(cube, boost::make_iterator_property_map(M.begin(), boost::identity_property_map()),
                         MG::parameters::gradation_ratio(2.).gradation_law(MG::Metric_space_gradation_law<K>())
                           .never_coarser(false));
  CHECK(MIO::metrics_from_sol<3>(output) == M);
  // The edge file: the law's measure and the edge-direction measure, before and after.
  const auto edges = MIO::unique_edges(cube);
  const std::vector<Eigen::Matrix3d> M0 = MIO::metrics_from_sol<3>(input);
  const MG::Metric_space_gradation_law<K> law;
  Expected_vtu e;
  e.points = 8;
  e.cell_types.assign(edges.size(), 3);
  e.cell_data = {{"law_gamma_before", {1, medit_measures::law_gammas<3>(cube, edges, M0, law, 1e-6, 2.)}},
                 {"law_gamma_after", {1, medit_measures::law_gammas<3>(cube, edges, M, law, 1e-6, 2.)}},
                 {"edge_direction_gamma_before", {1, medit_measures::edge_gammas(cube, edges, M0)}},
                 {"edge_direction_gamma_after", {1, medit_measures::edge_gammas(cube, edges, M)}}};
  write_expected(edge_vtu, e);
}

TEST_CASE("tool: the report gives, per law, the measure it bounds and the edge-direction measure")
{
  const std::string files = "\"" + data_dir + "/cube.mesh\" \"" + data_dir + "/cube_metric.sol\" --report-only -g 1.5 ";
  std::string err, out;
  for(const char* law : {"seed", "isotropic", "physical", "metric", "mixed"}) {
    CHECK(run_tool(files + "--law " + law, err, &out) == 0);
    const auto bounded = reported_largest(out, "gamma the law bounds");
    const auto along = reported_largest(out, "gamma along the edge");
    const bool ok = bounded.first > 1.5 && bounded.second == 1.5 && along.first > 1.5 && along.second >= 1;
    if(!ok)
      std::cerr << law << ":\n" << out;
    CHECK(ok);
    CHECK(out.find("edges above 1.5: ") != std::string::npos);
  }
  // The seed law leaves the edge-direction measure above gamma0 on this field: both lines are needed.
  CHECK(run_tool(files + "--law seed", err, &out) == 0);
  CHECK(reported_largest(out, "gamma along the edge").second > 1.6);
  CHECK(out.find("this law does not bound it") != std::string::npos);
  // Sizes: one measure, bounded.
  CHECK(run_tool("\"" + data_dir + "/square.mesh\" \"" + data_dir + "/square_size.sol\" --report-only", err, &out) == 0);
  CHECK(reported_largest(out, "gamma (bounded)").second == 1.5);
}

TEST_CASE("tool: bad input, refused overwrite, usage errors")
{
  std::string err;
  // Bad file: exit 1, one line naming the file and the line.
  CHECK(run_tool("\"" + data_dir + "/square.mesh\" \"" + data_dir + "/square_not_positive.sol\" --report-only", err) == 1);
  CHECK(err.find("square_not_positive.sol:9: ") != std::string::npos);
  CHECK(std::count(err.begin(), err.end(), '\n') == 1);
  // Output = input: refused, the input untouched.
  const std::string copy = output_path("input_copy.sol");
  std::filesystem::copy_file(data_dir + "/square_size.sol", copy, std::filesystem::copy_options::overwrite_existing);
  const std::string before = file_text(copy);
  CHECK(run_tool("\"" + data_dir + "/square.mesh\" \"" + copy + "\" -o \"" + copy + "\"", err) == 2);
  CHECK(err.find("--overwrite") != std::string::npos);
  CHECK(file_text(copy) == before);
  // ... unless --overwrite.
  CHECK(run_tool("\"" + data_dir + "/square.mesh\" \"" + copy + "\" -o \"" + copy + "\" --overwrite -q", err) == 0);
  CHECK(file_text(copy) != before);
  // Usage errors: exit 2.
  CHECK(run_tool("--law nonsense a.mesh b.sol -o x.sol", err) == 2);
  CHECK(run_tool("only_one_file.mesh", err) == 2);
  CHECK(run_tool("\"" + data_dir + "/square.mesh\" \"" + data_dir + "/square_size.sol\" --law physical -o x.sol", err) == 2);
  CHECK(err.find("apply to tensor fields") != std::string::npos);
  // Option values: checked before any file is read (the files here do not exist), exit 2,
  // one line naming the option.
  const std::string missing = "\"" + output_path("missing.mesh") + "\" \"" + output_path("missing.sol") + "\" -o x.sol ";
  const std::pair<const char*, const char*> bad_values[] = {
    {"-g 0.5", "mesh_gradation: -g must be a number > 1, got 0.5\n"},
    {"--gradation-ratio 1", "mesh_gradation: --gradation-ratio must be a number > 1, got 1\n"},
    {"-g abc", "mesh_gradation: -g must be a number > 1, got 'abc'\n"},
    {"-g nan", "mesh_gradation: -g must be a number > 1, got 'nan'\n"},
    {"--isotropy-tolerance 1", "mesh_gradation: --isotropy-tolerance must be a number in [1e-12, 1e-5], got 1\n"},
    {"--mixed-weight 7", "mesh_gradation: --mixed-weight must be a number in [0, 1], got 7\n"},
    {"--maximum-edge-visits 2.5", "mesh_gradation: --maximum-edge-visits must be an integer >= 1, got 2.5\n"},
    {"--never-coarser yes", "mesh_gradation: --never-coarser must be on or off, got 'yes'\n"},
    {"--law nonsense", "mesh_gradation: --law must be seed, isotropic, physical, metric or mixed, got 'nonsense'\n"},
    {"--bogus", "mesh_gradation: unknown option '--bogus' (see --help)\n"},
  };
  for(const auto& [arguments, message] : bad_values) {
    const int status = run_tool(missing + arguments, err);
    if(status != 2 || err != message)
      std::cerr << arguments << ": exit " << status << ", \"" << err << "\"\n";
    CHECK(status == 2 && err == message);
  }
  // No output: an error, not a silent run.
  const std::string square = "\"" + data_dir + "/square.mesh\" \"" + data_dir + "/square_size.sol\" ";
  CHECK(run_tool(square, err) == 2);
  CHECK(err.find("nothing to write") != std::string::npos && err.find("--report-only") != std::string::npos);
  CHECK(run_tool(square + "--report-only", err) == 0);
}

TEST_CASE("tool: all outputs or none; the visit cap; binary, empty and swapped files")
{
  std::string err;
  const std::string square = "\"" + data_dir + "/square.mesh\" \"" + data_dir + "/square_size.sol\" ";
  // An output that cannot be written: refused before reading, and the other output not written.
  const std::string out = output_path("all_or_none.sol");
  std::filesystem::remove(out);
  CHECK(run_tool(square + "-o \"" + out + "\" --vtu \"" + output_path("no/such/dir/x.vtu") + "\"", err) == 2);
  CHECK(err.find("cannot write the output " + output_path("no/such/dir/x.vtu")) != std::string::npos);
  CHECK(!std::filesystem::exists(out) && !std::filesystem::exists(out + ".incomplete"));
  CHECK(run_tool(square + "-o \"" + out + "\" --vtu \"" + out + "\"", err) == 2);
  CHECK(err.find("two outputs name the same file") != std::string::npos);
  CHECK(run_tool(square + "-o \"" + output_path("") + "\"", err) == 2);
  CHECK(err.find("it is a directory") != std::string::npos);
  CHECK(!std::filesystem::exists(out));

  // The visit cap: a warning on standard error, exit 3, the outputs written.
  const std::string capped = output_path("capped.sol");
  std::filesystem::remove(capped);
  CHECK(run_tool("\"" + data_dir + "/cube.mesh\" \"" + data_dir + "/cube_metric.sol\" --maximum-edge-visits 3 -o \"" +
                   capped + "\"", err) == 3);
  CHECK(err.find("warning: the visit cap (3 edge visits") != std::string::npos);
  CHECK(std::filesystem::exists(capped));

  // Files: binary content whatever the name, empty, swapped (exit 1, one line).
  const std::string binary = write_text("binary_named.mesh", std::string("\x01\x00\x00\x00\x02\x00\x00\x00", 8));
  CHECK(run_tool("\"" + binary + "\" \"" + data_dir + "/square_size.sol\" --report-only", err) == 1);
  CHECK(err == "mesh_gradation: " + binary + ": binary content (byte 0 is 1): only ASCII Medit files are read "
               "(a binary .meshb / .solb?)\n");
  const std::string empty = write_text("empty_tool.sol", "");
  CHECK(run_tool("\"" + data_dir + "/square.mesh\" \"" + empty + "\" --report-only", err) == 1);
  CHECK(err == "mesh_gradation: " + empty + ": the file is empty\n");
  CHECK(run_tool("\"" + data_dir + "/square_size.sol\" \"" + data_dir + "/square.mesh\" --report-only", err) == 1);
  CHECK(err.find("square_size.sol:3: SolAtVertices in a .mesh file: this is a solution (.sol) file") != std::string::npos);
  CHECK(std::count(err.begin(), err.end(), '\n') == 1);
}
#endif

TEST_MAIN()
