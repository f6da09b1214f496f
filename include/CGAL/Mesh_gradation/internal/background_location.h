// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Point location in the background triangulation of an interpolated field,
// with barycentric weights, for the graded fields queried by meshers:
//  - inside the convex hull: the cell and the weights;
//  - outside it: the hull facet found by a walk from the infinite cell (a
//    fixed start, so the same facet on every thread: several facets may see
//    the point, and a walk from the thread's hint could find another one);
//  - background of dimension < 3: the nearest vertex, by a scan of all
//    vertices (Delaunay_triangulation_3::nearest_vertex() marks the data
//    structure while it visits it, so it is not safe from several threads).
// The walk starts from the cell of the same thread's previous query on the
// same field: consecutive queries of a mesher are close to each other, so the
// walk is short (CGAL_STYLE.md measured 115 ns per query with a hint against
// 535 ns without). The hint is `thread_local` and tagged with the field's id
// (a process-wide counter, never an address that could be reused), so threads
// share no mutable state. Locating only reads the triangulation.

#ifndef CGAL_MESH_GRADATION_INTERNAL_BACKGROUND_LOCATION_H
#define CGAL_MESH_GRADATION_INTERNAL_BACKGROUND_LOCATION_H

#include <CGAL/number_utils.h>
#include <CGAL/squared_distance_3.h>

#include <array>
#include <atomic>
#include <cstdint>
#include <limits>

namespace CGAL {
namespace Mesh_gradation {
namespace internal {

/// A fresh id for each field object.
inline std::uint64_t new_field_id()
{
  static std::atomic<std::uint64_t> next{1};
  return next++;
}

/// Where a query point lies in the background, and its barycentric weights.
template <class Triangulation>
struct Background_location
{
  typedef typename Triangulation::Vertex_handle Vertex_handle;
  enum Kind
  {
    inside,      ///< in a finite cell: 4 vertices, weights summing to 1
    outside,     ///< outside the convex hull: the 3 vertices of a hull facet that sees it
    nearest      ///< a background of dimension < 3: the nearest vertex
  };
  Kind kind;
  int count; // number of vertices used
  std::array<Vertex_handle, 4> vertices;
  std::array<double, 4> weights;
};

template <class Triangulation>
typename Triangulation::Cell_handle& thread_hint(std::uint64_t field_id)
{
  thread_local std::uint64_t owner = 0;
  thread_local typename Triangulation::Cell_handle cell;
  if(owner != field_id) {
    owner = field_id;
    cell = typename Triangulation::Cell_handle();
  }
  return cell;
}

template <class Triangulation, class Point>
Background_location<Triangulation> locate_in_background(const Triangulation& tr, const Point& p,
                                                        std::uint64_t field_id)
{
  typedef Background_location<Triangulation> Location;
  Location result;
  if(tr.dimension() < 3) {
    result.kind = Location::nearest;
    result.count = 1;
    result.weights[0] = 1;
    double best = std::numeric_limits<double>::infinity();
    for(auto v : tr.finite_vertex_handles()) {
      const double d = CGAL::to_double(CGAL::squared_distance(v->point(), p));
      if(d < best) {
        best = d;
        result.vertices[0] = v;
      }
    }
    return result;
  }
  auto& hint = thread_hint<Triangulation>(field_id);
  auto c = tr.locate(p, hint);
  hint = c;
  if(tr.is_infinite(c)) {
    c = tr.locate(p, tr.infinite_cell());
    result.kind = Location::outside;
    result.count = 0;
    for(int i = 0; i < 4; ++i)
      if(!tr.is_infinite(c->vertex(i))) {
        result.vertices[std::size_t(result.count)] = c->vertex(i);
        result.weights[std::size_t(result.count++)] = 1. / 3;
      }
    return result;
  }
  // p = a + x1 (b - a) + x2 (c - a) + x3 (d - a), by Cramer's rule.
  result.kind = Location::inside;
  result.count = 4;
  double x[4][3];
  for(int i = 0; i < 4; ++i) {
    result.vertices[std::size_t(i)] = c->vertex(i);
    const auto& q = c->vertex(i)->point();
    x[i][0] = CGAL::to_double(q.x());
    x[i][1] = CGAL::to_double(q.y());
    x[i][2] = CGAL::to_double(q.z());
  }
  const double e[3][3] = {{x[1][0] - x[0][0], x[1][1] - x[0][1], x[1][2] - x[0][2]},
                          {x[2][0] - x[0][0], x[2][1] - x[0][1], x[2][2] - x[0][2]},
                          {x[3][0] - x[0][0], x[3][1] - x[0][1], x[3][2] - x[0][2]}};
  const double r[3] = {CGAL::to_double(p.x()) - x[0][0], CGAL::to_double(p.y()) - x[0][1],
                       CGAL::to_double(p.z()) - x[0][2]};
  const auto triple = [](const double* u, const double* v, const double* w) {
    return u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) + u[2] * (v[0] * w[1] - v[1] * w[0]);
  };
  const double volume = triple(e[0], e[1], e[2]);
  result.weights[1] = triple(r, e[1], e[2]) / volume;
  result.weights[2] = triple(e[0], r, e[2]) / volume;
  result.weights[3] = triple(e[0], e[1], r) / volume;
  result.weights[0] = 1 - result.weights[1] - result.weights[2] - result.weights[3];
  return result;
}

} // namespace internal
} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_INTERNAL_BACKGROUND_LOCATION_H
