// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A steep sizing function for Mesh_3, small near a feature and large
// elsewhere: h(p) = min(h_max, h_min + slope d(p)), with d the distance to a
// point, or to a plane through it when `normal` is not zero (a layer: a large
// volume in transition). A slope of 2 is far steeper than what a mesh can
// follow with good elements (ln 1.5 = 0.41 is the slope a gradation ratio of
// 1.5 allows).

#ifndef MESH_GRADATION_EXAMPLES_POINT_FEATURE_SIZE_H
#define MESH_GRADATION_EXAMPLES_POINT_FEATURE_SIZE_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>

struct Point_feature_size
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel::FT FT;
  typedef CGAL::Exact_predicates_inexact_constructions_kernel::Point_3 Point_3;
  typedef CGAL::Exact_predicates_inexact_constructions_kernel::Vector_3 Vector_3;
  Point_3 center;
  Vector_3 normal; // unit, or zero for a point feature
  double h_min, h_max, slope;

  double operator()(const Point_3& p) const
  {
    const double d = normal == CGAL::NULL_VECTOR ? std::sqrt(CGAL::squared_distance(p, center))
                                                 : std::abs((p - center) * normal);
    return (std::min)(h_max, h_min + slope * d);
  }
  /// As Mesh_3 calls a sizing field.
  template <class Index>
  FT operator()(const Point_3& p, int, const Index&) const
  {
    return (*this)(p);
  }
};

#endif // MESH_GRADATION_EXAMPLES_POINT_FEATURE_SIZE_H
