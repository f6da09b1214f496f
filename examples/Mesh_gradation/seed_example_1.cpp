// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The seed paper's example 1 (eq. 13-16): in the unit cube, sizes of 0.005
// across two slabs (|x - 0.5| <= 0.01 along x, |z - 0.5| <= 0.01 along z),
// 0.25 elsewhere and along y. Grades the tensor field for gamma0 = 1.5 ... 8
// on a structured tetrahedral cube and prints the metric complexity
// C = integral of sqrt(det M) (a predictor of the element count) next to the
// paper's table 1 (tetrahedra of the meshes conforming to the graded fields).
//
// Usage: seed_example_1 [CELLS_PER_SIDE] [--write-files]
//   CELLS_PER_SIDE: an integer from 2 to 200 (default 50);
//   --write-files: also write the mesh and the original metric as
//   cube_original.mesh / cube_original.sol (Medit) and each graded field as
//   cube_graded_<gamma0>.vtu (ParaView: point data size, metric, aspect_ratio,
//   modified), in the current directory; each file written is listed with its
//   path and size.
// Anything else prints the usage line and exits with status 2.

#include "structured_cube_mesh.h"

#include <CGAL/Mesh_gradation.h>
#include <CGAL/Mesh_gradation/IO/Medit.h>
#include <CGAL/Mesh_gradation/IO/write_vtu.h>

#include <boost/property_map/property_map.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace {

const char* const usage = "Usage: seed_example_1 [CELLS_PER_SIDE, an integer from 2 to 200, default 50] [--write-files]\n";

// Reads the command line; false (after a message) if it is not valid.
bool parse_arguments(int argc, char** argv, int& n, bool& write_files)
{
  bool n_given = false;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if(a == "--write-files" && !write_files) {
      write_files = true;
      continue;
    }
    if(a == "-h" || a == "--help") {
      std::fputs(usage, stdout);
      std::exit(EXIT_SUCCESS);
    }
    std::size_t used = 0;
    long value = 0;
    try {
      value = std::stol(a, &used);
    } catch(const std::exception&) {
      used = 0;
    }
    if(n_given || used == 0 || used != a.size() || value < 2 || value > 200) {
      std::fprintf(stderr, "seed_example_1: unexpected argument '%s'\n%s", a.c_str(), usage);
      return false;
    }
    n = int(value);
    n_given = true;
  }
  return true;
}

void report_written(const std::string& name)
{
  const std::filesystem::path path = std::filesystem::absolute(name);
  std::printf("  wrote %s (%.1f MB)\n", path.string().c_str(), double(std::filesystem::file_size(path)) / 1e6);
}

} // namespace

int main(int argc, char** argv)
{
  namespace MG = CGAL::Mesh_gradation;
  int n = 50;
  bool write_files = false;
  if(!parse_arguments(argc, argv, n, write_files))
    return 2;
  const Cube_mesh cube(n);
  CGAL::Mesh_gradation::IO::Medit_mesh medit;
  std::vector<Eigen::Matrix3d> original;
  for(const auto& p : cube.points)
    original.push_back(diagonal_metric(example_1_sizes(p)));
  std::printf("Seed example 1 on a %d^3 structured cube (%zu vertices), seed law, default mode\n", n,
              cube.points.size());
  if(write_files) {
    medit = cube_as_medit(cube);
    CGAL::Mesh_gradation::IO::write_medit_mesh("cube_original.mesh", medit);
    report_written("cube_original.mesh");
    CGAL::Mesh_gradation::IO::write_medit_sol("cube_original.sol", CGAL::Mesh_gradation::IO::sol_from_metrics<3>(original));
    report_written("cube_original.sol");
  }
  const double gamma0s[] = {1.5, 1.75, 2, 3, 4, 8};
  const double paper_tetrahedra[] = {79427, 39764, 29480, 17594, 15651, 13952};

  std::printf("\n%7s %9s %12s %8s %12s %9s %11s %14s\n", "", "modified", "edge visits", "time", "metric",
              "C /", "paper's", "paper's tets /");
  std::printf("%7s %9s %12s %8s %12s %9s %11s %14s\n", "gamma0", "vertices", "per edge", "(s)",
              "complexity C", "C(8)", "tetrahedra", "tets at 8");
  double complexity[6];
  for(int g = 5; g >= 0; --g) { // gamma0 = 8 first: the ratios need it
    std::vector<Eigen::Matrix3d> M = original;
    const auto start = std::chrono::steady_clock::now();
    const MG::Gradation_report r =
      MG::grade_metric_field(cube, boost::make_iterator_property_map(M.begin(), boost::identity_property_map()),
                             MG::parameters::gradation_ratio(gamma0s[g]));
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    complexity[g] = 0;
    for(std::size_t v = 0; v < M.size(); ++v)
      complexity[g] += cube.vertex_volume(v) * std::sqrt(M[v].determinant());
    if(!r.converged)
      return EXIT_FAILURE;
    std::printf("%7.2f %9zu %12.2f %8.2f %12.0f %9.2f %11.0f %14.2f\n", gamma0s[g], r.modified_vertices,
                double(r.edge_visits) / double(r.number_of_edges), seconds, complexity[g],
                complexity[g] / complexity[5], paper_tetrahedra[g], paper_tetrahedra[g] / paper_tetrahedra[5]);
    if(write_files) {
      char name[64];
      std::snprintf(name, sizeof(name), "cube_graded_%g.vtu", gamma0s[g]);
      std::vector<unsigned char> modified(M.size());
      for(std::size_t v = 0; v < M.size(); ++v)
        modified[v] = M[v] != original[v];
      CGAL::Mesh_gradation::IO::Vtu_fields fields;
      fields.modified = &modified;
      CGAL::Mesh_gradation::IO::write_vtu(name, medit, M, fields);
      report_written(name);
    }
  }
  std::printf("\nC = sum over vertices of sqrt(det M) times the vertex's volume, which predicts the element count\n"
              "of a mesh conforming to the field; the paper's tetrahedra are those of its table 1.\n");
  // The complexity must fall as gamma0 grows, like the paper's counts.
  for(int g = 1; g < 6; ++g)
    if(!(complexity[g] < complexity[g - 1]))
      return EXIT_FAILURE;
  return EXIT_SUCCESS;
}
