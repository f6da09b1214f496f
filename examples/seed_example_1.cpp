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
// Usage: seed_example_1 [cells per side = 50] [--write-files]
//   --write-files: also write the mesh and the original metric as
//   cube_original.mesh / cube_original.sol (Medit) and each graded field as
//   cube_graded_<gamma0>.vtu (ParaView), in the current directory.

#include "structured_cube_mesh.h"

#include <CGAL/Mesh_gradation.h>
#include <CGAL/Mesh_gradation/IO/Medit.h>
#include <CGAL/Mesh_gradation/IO/write_vtu.h>

#include <boost/property_map/property_map.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

int main(int argc, char** argv)
{
  namespace MG = CGAL::Mesh_gradation;
  const int n = argc > 1 ? std::atoi(argv[1]) : 50;
  const bool write_files = argc > 2 && std::strcmp(argv[2], "--write-files") == 0;
  const Cube_mesh cube(n);
  CGAL::Mesh_gradation::IO::Medit_mesh medit;
  if(write_files) {
    medit = cube_as_medit(cube);
    std::vector<Eigen::Matrix3d> original;
    for(const auto& p : cube.points)
      original.push_back(diagonal_metric(example_1_sizes(p)));
    CGAL::Mesh_gradation::IO::write_medit_mesh("cube_original.mesh", medit);
    CGAL::Mesh_gradation::IO::write_medit_sol("cube_original.sol", CGAL::Mesh_gradation::IO::sol_from_metrics<3>(original));
  }
  const double gamma0s[] = {1.5, 1.75, 2, 3, 4, 8};
  const double paper_tetrahedra[] = {79427, 39764, 29480, 17594, 15651, 13952};

  std::printf("Seed example 1 on a %d^3 structured cube (%zu vertices), seed law, default mode\n\n", n,
              cube.points.size());
  std::printf("%7s %10s %10s %8s %12s %9s %12s %9s\n", "gamma0", "modified", "visits/e", "time s",
              "C", "C/C(8)", "paper tets", "tets/(8)");
  double complexity[6];
  for(int g = 5; g >= 0; --g) { // gamma0 = 8 first: the ratios need it
    std::vector<Eigen::Matrix3d> M;
    M.reserve(cube.points.size());
    for(const auto& p : cube.points)
      M.push_back(diagonal_metric(example_1_sizes(p)));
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
    if(write_files) {
      char name[64];
      std::snprintf(name, sizeof(name), "cube_graded_%g.vtu", gamma0s[g]);
      CGAL::Mesh_gradation::IO::write_vtu(name, medit, M);
    }
    std::printf("%7.2f %10zu %10.2f %8.2f %12.0f %9.2f %12.0f %9.2f\n", gamma0s[g], r.modified_vertices,
                double(r.edge_visits) / double(r.number_of_edges), seconds, complexity[g],
                complexity[g] / complexity[5], paper_tetrahedra[g], paper_tetrahedra[g] / paper_tetrahedra[5]);
  }
  // The complexity must fall as gamma0 grows, like the paper's counts.
  for(int g = 1; g < 6; ++g)
    if(!(complexity[g] < complexity[g - 1]))
      return EXIT_FAILURE;
  return EXIT_SUCCESS;
}
