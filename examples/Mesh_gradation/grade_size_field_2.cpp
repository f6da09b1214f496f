// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The seed paper's figure 2 situation: a small size along an arc, a large one
// elsewhere. A mesh that follows that field has to connect short edges on the
// arc to long ones next to it; grading the field first limits the growth of
// the size from one vertex to the next, along every edge, to gamma0.
//
// Usage: grade_size_field_2 [gamma0 = 1.5] [number of points = 200000]

#include <CGAL/Mesh_gradation.h>

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/graph_traits_Delaunay_triangulation_2.h>
#include <CGAL/point_generators_2.h>

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <map>
#include <vector>

namespace MG = CGAL::Mesh_gradation;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_2 Point;
typedef CGAL::Delaunay_triangulation_2<K> Triangulation;
typedef Triangulation::Vertex_handle Vertex_handle;

// Small (0.002) within 0.01 of the arc of radius 0.6 around (0, 0), 0.2 elsewhere.
double arc_size(const Point& p)
{
  const double distance_to_arc = std::abs(std::sqrt(CGAL::squared_distance(p, Point(0, 0))) - 0.6);
  return distance_to_arc <= 0.01 ? 0.002 : 0.2;
}

// The largest gradation measure gamma = exp(|h_p - h_q| / L) over all edges,
// as ln(gamma): before grading, gamma itself overflows a double.
template <class SizeMap>
double largest_log_gamma(const Triangulation& tr, const SizeMap& size)
{
  double largest = 0;
  for(const auto& e : tr.finite_edges()) {
    const Vertex_handle p = e.first->vertex(tr.cw(e.second)), q = e.first->vertex(tr.ccw(e.second));
    const double L = std::sqrt(CGAL::squared_distance(p->point(), q->point()));
    largest = (std::max)(largest, std::abs(get(size, p) - get(size, q)) / L);
  }
  return largest;
}

int main(int argc, char** argv)
{
  const double gamma0 = argc > 1 ? std::atof(argv[1]) : 1.5;
  const int n = argc > 2 ? std::atoi(argv[2]) : 200000;

  // Background mesh: random points in the unit square, denser near the arc.
  CGAL::Random random(42);
  std::vector<Point> points;
  CGAL::Random_points_in_square_2<Point> in_square(0.5, random);
  for(int i = 0; i < n; ++i) {
    const Point p = *in_square++;
    points.emplace_back(p.x() + 0.5, p.y() + 0.5);
  }
  for(int i = 0; i < n / 4; ++i) {
    const double t = random.get_double(0, CGAL_PI / 2), r = 0.6 + random.get_double(-0.02, 0.02);
    points.emplace_back(r * std::cos(t), r * std::sin(t));
  }
  const Triangulation tr(points.begin(), points.end());

  std::map<Vertex_handle, double> size;
  for(Vertex_handle v : tr.finite_vertex_handles())
    size[v] = arc_size(v->point());
  auto size_map = boost::make_assoc_property_map(size);

  const double log_gamma_before = largest_log_gamma(tr, size_map);
  const auto start = std::chrono::steady_clock::now();
  const MG::Gradation_report report =
    MG::grade_size_field(tr, size_map, MG::parameters::gradation_ratio(gamma0));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double log_gamma_after = largest_log_gamma(tr, size_map);
  const double gamma_after = std::exp(log_gamma_after);

  std::cout << "Graded the figure-2 arc size field on a Delaunay triangulation\n"
            << "  vertices              " << report.number_of_vertices << "\n"
            << "  edges                 " << report.number_of_edges << "\n"
            << "  gamma0                " << gamma0 << "\n"
            << "  largest gamma before  exp(" << log_gamma_before << ")\n"
            << "  largest gamma after   " << gamma_after << " = exp(" << log_gamma_after << ")\n"
            << "  modified vertices     " << report.modified_vertices << "\n"
            << "  edge visits per edge  " << double(report.edge_visits) / double(report.number_of_edges) << "\n"
            << "  time (snapshot + grading + write-back) " << seconds << " s\n";
  // The result must honour the bound (up to rounding).
  return gamma_after <= gamma0 * (1 + 1e-9) ? EXIT_SUCCESS : EXIT_FAILURE;
}
