// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The Mesh_3 mesh of the benchmarks: a polyhedral domain read from an .off
// file, meshed with cells and facets of one size relative to the diagonal of
// the domain's box (facet angle 25, facet distance a tenth of the size,
// radius-edge ratio 3, no perturbation, no exudation).

#ifndef MESH_GRADATION_BENCHMARK_MESH_3_OF_POLYHEDRON_H
#define MESH_GRADATION_BENCHMARK_MESH_3_OF_POLYHEDRON_H

#include <CGAL/Bbox_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Polyhedral_mesh_domain_3.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/make_mesh_3.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

/// Meshes the polyhedron of `file` with Mesh_3 (`Concurrency_tag`: CGAL::Sequential_tag or
/// CGAL::Parallel_tag) and calls `f(c3t3, box)` with the complex and the domain's box.
/// False, with a message, if the file holds no polyhedron.
template <class Concurrency_tag, class F>
bool mesh_3_of_polyhedron(const std::string& file, double relative_size, F&& f)
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
  typedef CGAL::Polyhedron_3<K> Polyhedron;
  typedef CGAL::Polyhedral_mesh_domain_3<Polyhedron, K> Domain;
  typedef typename CGAL::Mesh_triangulation_3<Domain, CGAL::Default, Concurrency_tag>::type Tr;
  typedef CGAL::Mesh_complex_3_in_triangulation_3<Tr> C3t3;
  typedef CGAL::Mesh_criteria_3<Tr> Criteria;
  Polyhedron polyhedron;
  std::ifstream in(file);
  if(!(in >> polyhedron) || polyhedron.empty()) {
    std::fprintf(stderr, "cannot read the polyhedron %s\n", file.c_str());
    return false;
  }
  const Domain domain(polyhedron);
  const CGAL::Bbox_3 box = domain.bbox();
  const double diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                    CGAL::square(box.zmax() - box.zmin()));
  const double size = relative_size * diagonal;
  namespace P = CGAL::parameters;
  const Criteria criteria(P::facet_angle = 25, P::facet_size = size, P::facet_distance = size / 10,
                          P::cell_radius_edge_ratio = 3, P::cell_size = size);
  const C3t3 c3t3 = CGAL::make_mesh_3<C3t3>(domain, criteria, P::no_perturb(), P::no_exude());
  f(c3t3, box);
  return true;
}

#endif // MESH_GRADATION_BENCHMARK_MESH_3_OF_POLYHEDRON_H
