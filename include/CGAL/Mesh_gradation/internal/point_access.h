// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Dimension, bare point and coordinates of the points a vertex point map gives
// (Point_2, Point_3, or their weighted forms, whose weight gradation ignores).

#ifndef CGAL_MESH_GRADATION_INTERNAL_POINT_ACCESS_H
#define CGAL_MESH_GRADATION_INTERNAL_POINT_ACCESS_H

#include <CGAL/Kernel_traits.h>
#include <CGAL/number_utils.h>

#include <array>
#include <type_traits>

namespace CGAL {
namespace Mesh_gradation {
namespace internal {

template <class Point, class GeomTraits>
struct Point_dimension
{
  static constexpr bool is_2 = std::is_same<Point, typename GeomTraits::Point_2>::value ||
                               std::is_same<Point, typename GeomTraits::Weighted_point_2>::value;
  static constexpr bool is_3 = std::is_same<Point, typename GeomTraits::Point_3>::value ||
                               std::is_same<Point, typename GeomTraits::Weighted_point_3>::value;
  static_assert(is_2 || is_3,
                "Mesh_gradation: the vertex point map must give the Point_2, Point_3, Weighted_point_2 "
                "or Weighted_point_3 of the geometric traits");
  static constexpr int value = is_2 ? 2 : 3;
};

template <int Dimension>
struct Metric_geometry;

template <>
struct Metric_geometry<2>
{
  template <class GT, class P>
  static auto bare_point(const GT& gt, const P& p) { return gt.construct_point_2_object()(p); }
  template <class Q>
  static std::array<double, 2> coordinates(const Q& p)
  {
    return {CGAL::to_double(p.x()), CGAL::to_double(p.y())};
  }
};

template <>
struct Metric_geometry<3>
{
  template <class GT, class P>
  static auto bare_point(const GT& gt, const P& p) { return gt.construct_point_3_object()(p); }
  template <class Q>
  static std::array<double, 3> coordinates(const Q& p)
  {
    return {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
  }
};

} // namespace internal
} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_INTERNAL_POINT_ACCESS_H
