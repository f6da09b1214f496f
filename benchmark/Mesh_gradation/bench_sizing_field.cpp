// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Graded_sizing_field_3 against the raw function it grades: the cost of one
// query (points in random order and in spatial order, as a mesher asks), the
// cost of building the field, and the whole Mesh_3 run with each field on the
// elephant (a polyhedral domain). Medians of 5 (queries) and 3 (Mesh_3).
// Two raw functions: a closed form (a point feature, a few ns) and sizes that
// grow with the distance to the surface (an AABB-tree query, as a user's
// function often is).
//
// Usage: bench_sizing_field [file.off = data/elephant.off] [queries = 1000000]

#include "measurement.h"
#include "point_feature_size.h"

#include <CGAL/Mesh_gradation/Graded_sizing_field_3.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Polyhedral_mesh_domain_3.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/make_mesh_3.h>
#include <CGAL/spatial_sort.h>

#include <cstdio>
#include <fstream>
#include <random>
#include <string>
#include <vector>

namespace MG = CGAL::Mesh_gradation;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point_3;
typedef CGAL::Polyhedron_3<K> Polyhedron;
typedef CGAL::Polyhedral_mesh_domain_3<Polyhedron, K> Domain;
typedef CGAL::Mesh_triangulation_3<Domain>::type Tr;
typedef CGAL::Mesh_complex_3_in_triangulation_3<Tr> C3t3;
typedef CGAL::Mesh_criteria_3<Tr> Criteria;
using measurement::Clock;
using measurement::seconds_since;
using measurement::Timing;
typedef CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_face_graph_triangle_primitive<Polyhedron> > > Surface_tree;

namespace {

// Seconds per query over all points, median of 5; `sink` keeps the calls.
template <class Field>
Timing time_queries(const Field& field, const std::vector<Point_3>& points, double& sink)
{
  std::vector<double> t;
  for(int run = 0; run < 5; ++run) {
    const auto start = Clock::now();
    for(const Point_3& p : points)
      sink += field(p, 3, 1);
    t.push_back(seconds_since(start) / double(points.size()));
  }
  return Timing(t);
}

template <class Field>
void time_mesh_3(const char* name, const Domain& domain, const Field& field, double distance)
{
  namespace P = CGAL::parameters;
  const Criteria criteria(P::facet_angle = 25, P::facet_size = field, P::facet_distance = distance,
                          P::cell_radius_edge_ratio = 3, P::cell_size = field);
  std::vector<double> t;
  std::size_t cells = 0;
  for(int run = 0; run < 3; ++run) {
    CGAL::get_default_random() = CGAL::Random(0);
    const auto start = Clock::now();
    const C3t3 c3t3 = CGAL::make_mesh_3<C3t3>(domain, criteria);
    t.push_back(seconds_since(start));
    cells = c3t3.number_of_cells_in_complex();
  }
  std::printf("Mesh_3 with the %-14s %9zu cells   %s s\n", name, cells, Timing(t).str(1).c_str());
}

// Small at the surface, growing with the distance to it.
struct Surface_distance_size
{
  typedef double FT;
  const Surface_tree* tree;
  double h_min, h_max, slope;
  double operator()(const Point_3& p) const
  {
    return (std::min)(h_max, h_min + slope * std::sqrt(tree->squared_distance(p)));
  }
  template <class Index>
  double operator()(const Point_3& p, int, const Index&) const
  {
    return (*this)(p);
  }
};

} // namespace

int main(int argc, char** argv)
{
  const std::string file = argc > 1 ? argv[1] : "data/elephant.off";
  const std::size_t n = argc > 2 ? std::stoul(argv[2]) : 1000000;
  Polyhedron polyhedron;
  std::ifstream in(file);
  if(!(in >> polyhedron) || !polyhedron.is_closed()) {
    std::fprintf(stderr, "cannot read a closed polyhedron from %s\n", file.c_str());
    return 1;
  }
  const Domain domain(polyhedron);
  const CGAL::Bbox_3 box = CGAL::bbox_3(polyhedron.points_begin(), polyhedron.points_end());
  const double diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                    CGAL::square(box.zmax() - box.zmin()));
  Point_3 tip = *polyhedron.points_begin();
  for(auto p = polyhedron.points_begin(); p != polyhedron.points_end(); ++p)
    if(p->x() > tip.x())
      tip = *p;
  const Point_feature_size raw{tip, CGAL::NULL_VECTOR, 0.004 * diagonal, 0.06 * diagonal, 2.};
  const double margin = 0.02 * diagonal;
  const CGAL::Bbox_3 sampled(box.xmin() - margin, box.ymin() - margin, box.zmin() - margin, box.xmax() + margin,
                             box.ymax() + margin, box.zmax() + margin);
  std::vector<double> build;
  std::size_t background = 0;
  for(int run = 0; run < 3; ++run) {
    const auto start = Clock::now();
    const auto field = MG::make_graded_sizing_field_3<K>(sampled, raw, MG::parameters::gradation_ratio(1.5));
    build.push_back(seconds_since(start));
    background = field.background().number_of_vertices();
  }
  const auto graded = MG::make_graded_sizing_field_3<K>(sampled, raw, MG::parameters::gradation_ratio(1.5));

  std::mt19937 rng(1);
  std::uniform_real_distribution<double> ux(box.xmin(), box.xmax()), uy(box.ymin(), box.ymax()),
    uz(box.zmin(), box.zmax());
  std::vector<Point_3> points;
  for(std::size_t i = 0; i < n; ++i)
    points.emplace_back(ux(rng), uy(rng), uz(rng));
  std::vector<Point_3> sorted = points;
  CGAL::spatial_sort(sorted.begin(), sorted.end());

  std::printf("%s: graded field built in %s s (%zu background vertices, adaptive sample of the box)\n\n",
              file.c_str(), Timing(build).str(1).c_str(), background);
  std::printf("%-28s %18s %18s %8s\n", "queries (ns each)", "raw function", "graded field", "ratio");
  double sink = 0;
  for(const auto* order : {&points, &sorted}) {
    const Timing r = time_queries(raw, *order, sink), g = time_queries(graded, *order, sink);
    std::printf("%-28s %18s %18s %8.1f\n", order == &points ? "random order" : "spatial (Hilbert) order",
                r.str(1e9).c_str(), g.str(1e9).c_str(), g.median / r.median);
  }
  // The same comparison for sizes that grow with the distance to the surface.
  Surface_tree tree(faces(polyhedron).first, faces(polyhedron).second, polyhedron);
  tree.accelerate_distance_queries();
  const Surface_distance_size near_surface{&tree, 0.004 * diagonal, 0.06 * diagonal, 1.};
  const auto start = Clock::now();
  const auto graded_surface =
    MG::make_graded_sizing_field_3<K>(sampled, near_surface, MG::parameters::gradation_ratio(1.5));
  const double surface_build = seconds_since(start);
  std::printf("\nsizes from the distance to the surface (AABB tree): graded field built in %.1f s, "
              "%zu background vertices\n",
              surface_build, graded_surface.background().number_of_vertices());
  for(const auto* order : {&points, &sorted}) {
    const Timing r = time_queries(near_surface, *order, sink), g = time_queries(graded_surface, *order, sink);
    std::printf("%-28s %18s %18s %8.2f\n", order == &points ? "random order" : "spatial (Hilbert) order",
                r.str(1e9).c_str(), g.str(1e9).c_str(), g.median / r.median);
  }
  std::printf("\n");
  time_mesh_3("raw function", domain, raw, 0.002 * diagonal);
  time_mesh_3("graded field", domain, graded, 0.002 * diagonal);
  time_mesh_3("surface raw", domain, near_surface, 0.002 * diagonal);
  time_mesh_3("surface graded", domain, graded_surface, 0.002 * diagonal);
  std::printf("(checksum %g)\n", sink);
  return 0;
}
