// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Mesh_3 on a polyhedral domain (CGAL's elephant) with a steep sizing
// function, small near a feature and large elsewhere:
// once with the raw function, once with the graded field built from it
// (Graded_sizing_field_3 on an adaptive sample of the bounding box). Prints the
// number of cells, the dihedral angles and the time of each.
// The feature is, by default, a layer: the horizontal plane through the
// centroid of the vertices, which cuts the body, the legs and the trunk, so
// that a large part of the volume and of the surface is in transition; there
// the raw function asks for sizes that jump faster than good tetrahedra can
// follow, and the graded field shows what grading buys. A point feature at the
// centroid (`point`) lies inside the body, away from the surface, and shows
// little difference.
//
// Usage: mesh_3_graded_sizing [file.off = data/elephant.off] [gamma0 = 1.5]
//                             [h_min h_max facet_distance, relative to the bounding box diagonal,
//                              = 0.006 0.08 0.003] [plane | point = plane]

#include "point_feature_size.h"

#include <CGAL/Mesh_gradation/Graded_sizing_field_3.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Polyhedral_mesh_domain_3.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/make_mesh_3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

namespace MG = CGAL::Mesh_gradation;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point_3;
typedef CGAL::Polyhedron_3<K> Polyhedron;
typedef CGAL::Polyhedral_mesh_domain_3<Polyhedron, K> Domain;
typedef CGAL::Mesh_triangulation_3<Domain>::type Tr;
typedef CGAL::Mesh_complex_3_in_triangulation_3<Tr> C3t3;
typedef CGAL::Mesh_criteria_3<Tr> Criteria;

namespace {

struct Quality
{
  std::size_t cells = 0, below_10 = 0;
  double min_angle = 180, mean_angle = 0;
};

// Dihedral angles of the cells of the complex, in degrees.
Quality measure(const C3t3& c3t3)
{
  Quality q;
  const Tr& tr = c3t3.triangulation();
  double sum = 0;
  for(auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c) {
    Point_3 p[4];
    for(int i = 0; i < 4; ++i)
      p[i] = tr.point(c, i).point();
    double smallest = 180;
    for(int i = 0; i < 4; ++i)
      for(int j = i + 1; j < 4; ++j) {
        int k = 0;
        while(k == i || k == j)
          ++k;
        const int l = 6 - i - j - k;
        const double a = std::abs(CGAL::to_double(CGAL::approximate_dihedral_angle(p[i], p[j], p[k], p[l])));
        smallest = (std::min)(smallest, a);
        sum += a;
      }
    q.min_angle = (std::min)(q.min_angle, smallest);
    q.below_10 += smallest < 10;
    ++q.cells;
  }
  q.mean_angle = sum / double(6 * q.cells);
  return q;
}

template <class SizingField>
void mesh_and_report(const char* name, const Domain& domain, const SizingField& size, double distance)
{
  namespace P = CGAL::parameters;
  const Criteria criteria(P::facet_angle = 25, P::facet_size = size, P::facet_distance = distance,
                          P::cell_radius_edge_ratio = 3, P::cell_size = size);
  CGAL::get_default_random() = CGAL::Random(0);
  const auto start = std::chrono::steady_clock::now();
  const C3t3 c3t3 = CGAL::make_mesh_3<C3t3>(domain, criteria);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const Quality q = measure(c3t3);
  std::printf("%-14s %9zu %10.2f %10.2f %9.2f %%   %8.2f\n", name, q.cells, q.min_angle, q.mean_angle,
              100. * double(q.below_10) / double(q.cells), seconds);
}

} // namespace

int main(int argc, char** argv)
{
  const std::string file = argc > 1 ? argv[1] : "data/elephant.off";
  const double gamma0 = argc > 2 ? std::stod(argv[2]) : 1.5;
  Polyhedron polyhedron;
  std::ifstream in(file);
  if(!(in >> polyhedron) || polyhedron.empty() || !polyhedron.is_closed()) {
    std::cerr << "cannot read a closed polyhedron from " << file << "\n";
    return 1;
  }
  const Domain domain(polyhedron);
  const CGAL::Bbox_3 box = CGAL::bbox_3(polyhedron.points_begin(), polyhedron.points_end());
  const double diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                    CGAL::square(box.zmax() - box.zmin()));
  // The feature: the centroid of the vertices (inside the elephant's body).
  double cx = 0, cy = 0, cz = 0;
  for(auto p = polyhedron.points_begin(); p != polyhedron.points_end(); ++p)
    cx += p->x(), cy += p->y(), cz += p->z();
  const double count = double(polyhedron.size_of_vertices());
  const Point_3 center(cx / count, cy / count, cz / count);
  const bool plane = !(argc > 6 && std::string(argv[6]) == "point");
  const double h_min = argc > 3 ? std::stod(argv[3]) : 0.006, h_max = argc > 4 ? std::stod(argv[4]) : 0.08;
  const double distance = (argc > 5 ? std::stod(argv[5]) : 0.003) * diagonal;
  const Point_feature_size raw{center, plane ? K::Vector_3(0, 0, 1) : CGAL::NULL_VECTOR, h_min * diagonal, h_max * diagonal, 2.};

  // The graded field: the raw function sampled adaptively in the (slightly
  // enlarged) bounding box, graded with gamma0. It keeps the raw function and
  // never answers more than it, also at the plane, which falls between samples.
  const double margin = 0.02 * diagonal;
  const CGAL::Bbox_3 sampled(box.xmin() - margin, box.ymin() - margin, box.zmin() - margin, box.xmax() + margin,
                             box.ymax() + margin, box.zmax() + margin);
  const auto start = std::chrono::steady_clock::now();
  const MG::Graded_sizing_field_3<K> graded =
    MG::make_graded_sizing_field_3<K>(sampled, raw, MG::parameters::gradation_ratio(gamma0));
  const double build = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  std::cout << file << ": " << polyhedron.size_of_vertices() << " vertices; sizes from " << raw.h_min << " at the "
            << (plane ? "plane z = " + std::to_string(center.z()) : std::string("centroid")) << " to " << raw.h_max
            << ", slope " << raw.slope << "\n"
            << "graded field: " << graded.background().number_of_vertices() << " background vertices, "
            << graded.report().modified_vertices << " sizes reduced (gamma0 = " << gamma0 << "), built in " << build
            << " s\n\n"
            << "field          tetrahedra  min angle mean angle  below 10°   Mesh_3 s\n";
  mesh_and_report("raw function", domain, raw, distance);
  mesh_and_report("graded field", domain, graded, distance);
  return 0;
}
