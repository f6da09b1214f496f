// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The seed paper's examples with the seed law. Example 1 (eq. 13-16) on a
// structured cube against its closed forms; example 2 (eq. 17), the quarter of
// two intersecting pipes meshed by CGAL Mesh_3: boundary-layer sizes
// propagate inward deeper as gamma0 -> 1, tangential sizes are kept.

#include "pipes_domain.h"
#include "structured_cube_mesh.h"
#include "test_harness.h"

#include <CGAL/Mesh_gradation.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <map>
#include <vector>

namespace MG = CGAL::Mesh_gradation;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point_3;


TEST_CASE("seed example 1 on the cube: hy stays 0.25, hx and hz follow their closed forms, complexity decreases")
{
  const Cube_mesh cube(40);
  double previous = std::numeric_limits<double>::infinity(), first = 0, last = 0;
  for(double gamma0 : {1.5, 1.75, 2.0, 3.0, 4.0, 8.0}) {
    std::vector<Eigen::Matrix3d> M;
    for(const auto& p : cube.points)
      M.push_back(diagonal_metric(example_1_sizes(p)));
    const auto r = MG::grade_metric_field(cube, boost::make_iterator_property_map(M.begin(), boost::identity_property_map()),
                                          MG::parameters::gradation_ratio(gamma0));
    CHECK(r.converged);
    const double beta = std::log(gamma0);
    std::size_t bad = 0;
    double complexity = 0;
    for(std::size_t v = 0; v < M.size(); ++v) {
      const auto& p = cube.points[v];
      // On this grid dist_G(v, S_x) = |x - 0.5| (the slab is the plane x = 0.5).
      const double hx = std::min(0.25, 0.005 + beta * std::abs(p.x() - 0.5));
      const double hz = std::min(0.25, 0.005 + beta * std::abs(p.z() - 0.5));
      bad += std::abs(1 / std::sqrt(M[v](0, 0)) - hx) > 1e-9 * hx;
      bad += std::abs(1 / std::sqrt(M[v](1, 1)) - 0.25) > 1e-12;
      bad += std::abs(1 / std::sqrt(M[v](2, 2)) - hz) > 1e-9 * hz;
      bad += std::abs(M[v](0, 1)) + std::abs(M[v](0, 2)) + std::abs(M[v](1, 2)) > 1e-9 * M[v].norm();
      complexity += cube.vertex_volume(v) * std::sqrt(M[v].determinant());
    }
    CHECK(bad == 0);
    CHECK(complexity < previous);
    previous = complexity;
    if(gamma0 == 1.5)
      first = complexity;
    last = complexity;
  }
  // The paper's tetrahedra: 79427 / 13952 = 5.69; the specification measured 3.9 to 5.5.
  std::cout << "  C(1.5) / C(8) = " << first / last << "\n";
  CHECK(first / last > 3.0 && first / last < 7.0);
}

// ---------------------------------------------------------------- seed example 2

using pipes_domain::pipe_metric;
using pipes_domain::radius;

TEST_CASE("seed example 2, the pipes: the boundary layer deepens as gamma0 -> 1, tangential sizes kept")
{
  typedef pipes_domain::Tr Tr;
  const pipes_domain::C3t3 c3t3 = pipes_domain::mesh_pipes();
  const Tr& tr = c3t3.triangulation();
  CHECK(tr.number_of_vertices() > 2000);
  std::cout << "  background mesh: " << tr.number_of_vertices() << " vertices (Mesh_3)\n";

  double previous_depth = std::numeric_limits<double>::infinity();
  const MG::Eigen_metric_kernel<double, 3> k;
  for(double gamma0 : {1.25, 1.6, 2.0, 3.0}) {
    std::map<Tr::Vertex_handle, Eigen::Matrix3d> metric;
    std::size_t on_wall = 0;
    for(auto v : tr.finite_vertex_handles()) {
      metric[v] = pipe_metric(v->point().point());
      on_wall += metric[v](0, 0) + metric[v](1, 1) + metric[v](2, 2) > 0.5;
    }
    CHECK(on_wall > 300);
    const auto r = MG::grade_metric_field(c3t3, boost::make_assoc_property_map(metric),
                                          MG::parameters::gradation_ratio(gamma0));
    CHECK(r.converged);
    // In pipe A, away from the junction and the end: depth = distance to the
    // wall, normal size = size along the radial direction.
    double depth = 0, smallest_tangential = std::numeric_limits<double>::infinity();
    for(auto v : tr.finite_vertex_handles()) {
      const Point_3 p = v->point().point();
      if(p.x() < 120 || p.x() > 270)
        continue;
      const double ra = std::hypot(p.y(), p.z());
      if(ra < 1)
        continue;
      const Eigen::Vector3d normal = Eigen::Vector3d(0, p.y(), p.z()) / ra;
      if(k.directional_size(metric[v], normal) < 25 * (1 - 1e-6))
        depth = std::max(depth, radius - ra);
      if(std::abs(ra - radius) < 0.5) {
        const Eigen::Vector3d tangent(0, -normal[2], normal[1]);
        const double t = std::min(k.directional_size(metric[v], tangent),
                                  k.directional_size(metric[v], Eigen::Vector3d::UnitX()));
        smallest_tangential = std::min(smallest_tangential, t);
      }
    }
    std::cout << "  gamma0 " << gamma0 << ": normal size reaches 25 mm at depth " << depth
              << " mm (straight-line bound 24 / ln gamma0 = " << 24 / std::log(gamma0)
              << "), smallest tangential size on the wall " << smallest_tangential << "\n";
    CHECK(depth <= previous_depth);
    CHECK(depth <= 24 / std::log(gamma0) + 10); // 10 mm: the background's spacing
    CHECK(depth >= std::min(radius - 10, 0.5 * 24 / std::log(gamma0)));
    // Tangential and axial sizes on the wall are kept for gamma0 >= 2 (exactly).
    // Below, the normal sizes of the wall a quarter turn away, whose normal is
    // this wall's tangent, reach it, across the pipe and through the turns of
    // the followers' frames: measured 15.8 mm at 1.6 and 5.57 mm at 1.25 in the
    // sweeps' order (24.15 and 11.3 in first-in-first-out order).
    if(gamma0 >= 2)
      CHECK(smallest_tangential > 25 * (1 - 1e-9));
    else if(gamma0 >= 1.6)
      CHECK(smallest_tangential > 15);
    else
      CHECK(smallest_tangential > 5);
    previous_depth = depth;
  }
}

TEST_MAIN()
