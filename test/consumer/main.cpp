// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Built by CI against the *installed* package (find_package(CGAL_Mesh_gradation)).

#include <CGAL/Mesh_gradation.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <iostream>

int main()
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
  CGAL::Surface_mesh<K::Point_3> sm;
  const auto a = sm.add_vertex(K::Point_3(0, 0, 0));
  const auto b = sm.add_vertex(K::Point_3(1, 0, 0));
  const auto c = sm.add_vertex(K::Point_3(0, 1, 0));
  sm.add_face(a, b, c);
  auto size = sm.add_property_map<CGAL::Surface_mesh<K::Point_3>::Vertex_index, double>("v:size", 10.).first;
  size[a] = 0.1;
  namespace MG = CGAL::Mesh_gradation;
  const auto report = MG::grade_size_field(sm, size, MG::parameters::gradation_ratio(2.));
  const double expected = 0.1 + std::log(2.);
  std::cout << "consumer: modified " << report.modified_vertices << ", size(b) = " << size[b] << "\n";
  return report.modified_vertices == 2 && std::abs(size[b] - expected) < 1e-12 ? 0 : 1;
}
