// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Medit .mesh / .sol reading and writing, the .vtu writer, and the
// mesh_gradation tool run on the small files of test/data.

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

#ifdef MESH_GRADATION_TOOL
// Runs the tool; returns its exit status, its standard error in `err`.
int run_tool(const std::string& arguments, std::string& err)
{
  const std::string err_file = output_path("tool_stderr.txt");
  const std::string command =
    std::string("\"") + MESH_GRADATION_TOOL + "\" " + arguments + " > /dev/null 2> \"" + err_file + "\"";
  const int status = std::system(command.c_str());
  err = file_text(err_file);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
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
                         e.file_name() == path && std::string(e.what()).find(path + ":" + std::to_string(b.line) + ": ") == 0;
      if(!right)
        std::cerr << b.name << ": got \"" << e.what() << "\", expected line " << b.line << " and \""
                  << b.message_part << "\"\n";
      CHECK(right);
    }
    if(!thrown)
      std::cerr << b.name << ": nothing thrown\n";
    CHECK(thrown);
    CHECK(mesh_sentinel == mesh_before);
    CHECK(sol_sentinel == sol_before);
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

TEST_CASE("vtu: cells, point data and edge data")
{
  MIO::Medit_mesh cube;
  MIO::read_medit_mesh(data_dir + "/cube.mesh", cube);
  MIO::Medit_sol sol;
  MIO::read_medit_sol(data_dir + "/cube_metric.sol", cube, sol);
  const std::vector<Eigen::Matrix3d> M = MIO::metrics_from_sol<3>(sol);
  const auto edges = MIO::unique_edges(cube);
  const std::vector<double> g = medit_measures::edge_gammas(cube, edges, M);
  const std::vector<unsigned char> modified(8, 1);
  MIO::Vtu_fields f;
  f.modified = &modified;
  f.edges = &edges;
  f.gamma_before = &g;
  const std::string path = output_path("cube.vtu");
  MIO::write_vtu(path, cube, M, f);
  const std::string t = file_text(path);
  CHECK(t.find("NumberOfPoints=\"8\" NumberOfCells=\"25\"") != std::string::npos); // 6 tets + 19 edges
  CHECK(t.find("Name=\"metric\" NumberOfComponents=\"9\"") != std::string::npos);
  CHECK(t.find("Name=\"aspect_ratio\"") != std::string::npos);
  CHECK(t.find("Name=\"modified\"") != std::string::npos);
  CHECK(t.find("Name=\"gamma_before\"") != std::string::npos);
  CHECK(t.find("Name=\"gamma_after\"") == std::string::npos);
  // Vertex 1: M = diag(1e4, 1, 1): size 0.01, aspect ratio 100, written first.
  CHECK(t.find("Name=\"size\" NumberOfComponents=\"1\" format=\"ascii\">\n0.01") != std::string::npos ||
        t.find("Name=\"size\" NumberOfComponents=\"1\" format=\"ascii\">\n0.0099999") != std::string::npos);
  CHECK(t.find("format=\"ascii\">\n10000 0 0 0 1 0 0 0 1\n") != std::string::npos);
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
  CHECK(file_text(vtu).find("Name=\"gamma_after\"") != std::string::npos);
}

TEST_CASE("tool: tensor field with a chosen law equals the library's result")
{
  const std::string out = output_path("tool_cube.sol");
  std::string err;
  CHECK(run_tool("\"" + data_dir + "/cube.mesh\" \"" + data_dir + "/cube_metric.sol\" --law metric -g 2 " +
                   "--never-coarser off -o \"" + out + "\"", err) == 0);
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
}

TEST_CASE("tool: bad input, refused overwrite, usage errors")
{
  std::string err;
  // Bad file: exit 1, one line naming the file and the line.
  CHECK(run_tool("\"" + data_dir + "/square.mesh\" \"" + data_dir + "/square_not_positive.sol\"", err) == 1);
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
  CHECK(run_tool("--law nonsense a.mesh b.sol", err) == 2);
  CHECK(run_tool("only_one_file.mesh", err) == 2);
  CHECK(run_tool("\"" + data_dir + "/square.mesh\" \"" + data_dir + "/square_size.sol\" --law physical", err) == 2);
  // A bad gradation ratio: the library's Invalid_input_error, exit 1.
  CHECK(run_tool("\"" + data_dir + "/square.mesh\" \"" + data_dir + "/square_size.sol\" -g 0.5", err) == 1);
  CHECK(err.find("gradation_ratio") != std::string::npos);
}
#endif

TEST_MAIN()
