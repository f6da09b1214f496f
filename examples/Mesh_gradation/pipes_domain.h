// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The seed's example 2: pipe A along x (0 <= x <= 300), pipe B along y
// (0 <= y <= 400), radius 50, both cut by z >= 0 (the quarter of two
// intersecting pipes, in millimetres); its boundary-layer metric (eq. 17) and
// the Mesh_3 background that the test and the law comparison grade it on.

#ifndef MESH_GRADATION_EXAMPLES_PIPES_DOMAIN_H
#define MESH_GRADATION_EXAMPLES_PIPES_DOMAIN_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Labeled_mesh_domain_3.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/make_mesh_3.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace pipes_domain {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point_3;
typedef CGAL::Labeled_mesh_domain_3<K> Mesh_domain;
typedef CGAL::Mesh_triangulation_3<Mesh_domain>::type Tr;
typedef CGAL::Mesh_complex_3_in_triangulation_3<Tr> C3t3;

const double radius = 50;

/// Negative inside the pipes.
inline double pipes(const Point_3& p)
{
  const double a = (std::max)({p.y() * p.y() + p.z() * p.z() - radius * radius, -p.x(), p.x() - 300});
  const double b = (std::max)({p.x() * p.x() + p.z() * p.z() - radius * radius, -p.y(), p.y() - 400});
  return (std::max)((std::min)(a, b), -p.z());
}

/// Eq. 17: on a cylindrical wall (within 0.5 mm of it), 1 mm along the normal,
/// 25 mm tangentially and axially; 25 mm isotropic elsewhere.
inline Eigen::Matrix3d pipe_metric(const Point_3& p)
{
  const double ra = std::hypot(p.y(), p.z()), rb = std::hypot(p.x(), p.z());
  const bool on_a = p.x() >= 0 && p.x() <= 300 && std::abs(ra - radius) < 0.5;
  const bool on_b = p.y() >= 0 && p.y() <= 400 && std::abs(rb - radius) < 0.5;
  if(!on_a && !on_b)
    return Eigen::Matrix3d::Identity() / (25. * 25.);
  const bool use_a = on_a && (!on_b || std::abs(ra - radius) <= std::abs(rb - radius));
  const Eigen::Vector3d normal = use_a ? Eigen::Vector3d(0, p.y(), p.z()).normalized()
                                       : Eigen::Vector3d(p.x(), 0, p.z()).normalized();
  return normal * normal.transpose() + (Eigen::Matrix3d::Identity() - normal * normal.transpose()) / (25. * 25.);
}

/// The background: Mesh_3 with sizes of 10 mm, deterministic (fixed seed, no
/// perturbation or exudation); about 3600 vertices.
inline C3t3 mesh_pipes()
{
  namespace P = CGAL::parameters;
  const Mesh_domain domain = Mesh_domain::create_implicit_mesh_domain(
    pipes, K::Sphere_3(Point_3(150, 200, 25), 330. * 330.), P::relative_error_bound = 1e-7);
  const CGAL::Mesh_criteria_3<Tr> criteria(P::facet_angle = 25, P::facet_size = 10, P::facet_distance = 1,
                                           P::cell_radius_edge_ratio = 3, P::cell_size = 10);
  CGAL::get_default_random() = CGAL::Random(0);
  return CGAL::make_mesh_3<C3t3>(domain, criteria, P::no_perturb(), P::no_exude());
}

} // namespace pipes_domain

#endif // MESH_GRADATION_EXAMPLES_PIPES_DOMAIN_H
