// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Point location in the background triangulation of an interpolated field,
// with barycentric weights, for the graded fields queried by meshers:
//  - inside the convex hull: the cell and the weights; on a vertex, an edge
//    or a facet of the background, that face's vertices in an order of their
//    own (sorted by point), so that the answer is the same bits whichever
//    incident cell the walk ended in;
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

#include <CGAL/Mesh_gradation/Invalid_input_error.h>
#include <CGAL/Mesh_gradation/internal/error_messages.h>

#include <CGAL/Bbox_3.h>
#include <CGAL/number_utils.h>
#include <CGAL/squared_distance_3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>
#include <atomic>
#include <cstdint>
#include <limits>

namespace CGAL {
namespace Mesh_gradation {
namespace internal {

/// The point of sample `index` of a field's samples, checked: finite coordinates.
template <class Point>
const Point& checked_sample_point(const Point& p, std::size_t index, const char* function_name)
{
  if(!std::isfinite(CGAL::to_double(p.x())) || !std::isfinite(CGAL::to_double(p.y())) ||
     !std::isfinite(CGAL::to_double(p.z())))
    throw Invalid_input_error(std::string(function_name) + ": sample " + std::to_string(index) +
                                " has a non-finite point",
                              "samples", index);
  return p;
}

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

/// Starting cells on a grid over the background's bounding box: the cell
/// containing the center of each grid box. A walk from the grid box of the
/// query is short even when consecutive queries are far apart.
template <class Triangulation>
class Start_grid
{
public:
  typedef typename Triangulation::Cell_handle Cell_handle;
  Start_grid() = default;
  explicit Start_grid(const Triangulation& tr)
  {
    if(tr.dimension() < 3)
      return;
    // About 8 background vertices per grid cell, from 16^3 to 128^3 cells, so
    // that walks stay short on large backgrounds (a fixed grid would leave
    // long walks between its points where the background has many vertices).
    resolution_ = int(std::lround(std::cbrt(double(tr.number_of_vertices()) / 8)));
    resolution_ = resolution_ < 16 ? 16 : (resolution_ > 128 ? 128 : resolution_);
    box_ = CGAL::Bbox_3();
    for(auto v : tr.finite_vertex_handles())
      box_ += v->point().bbox();
    cells_.resize(std::size_t(resolution_) * std::size_t(resolution_) * std::size_t(resolution_));
    Cell_handle previous;
    for(int k = 0; k < resolution_; ++k)
      for(int j = 0; j < resolution_; ++j)
        for(int i = 0; i < resolution_; ++i) {
          const typename Triangulation::Point center(coordinate(i + 0.5, 0), coordinate(j + 0.5, 1),
                                                     coordinate(k + 0.5, 2));
          previous = tr.locate(center, previous);
          cells_[std::size_t((k * resolution_ + j) * resolution_ + i)] = previous;
        }
  }

  /// The starting cell for `p`, or a null handle if there is no grid.
  template <class Point>
  Cell_handle start_for(const Point& p) const
  {
    if(cells_.empty())
      return Cell_handle();
    const int i = index(CGAL::to_double(p.x()), 0), j = index(CGAL::to_double(p.y()), 1),
              k = index(CGAL::to_double(p.z()), 2);
    return cells_[std::size_t((k * resolution_ + j) * resolution_ + i)];
  }

private:
  int resolution_ = 16;
  double coordinate(double t, int axis) const
  {
    return box_.min(axis) + (box_.max(axis) - box_.min(axis)) * t / resolution_;
  }
  int index(double x, int axis) const
  {
    const double t = (x - box_.min(axis)) / (box_.max(axis) - box_.min(axis)) * resolution_;
    return t >= resolution_ ? resolution_ - 1 : (t > 0 ? int(t) : 0); // also NaN -> 0
  }

  CGAL::Bbox_3 box_;
  std::vector<Cell_handle> cells_;
};

/// The query point, checked: finite coordinates (a NaN would walk to an
/// arbitrary cell, and CGAL's predicates only assert on it in debug builds).
template <class Point>
void check_query_point(const Point& p, const char* function_name)
{
  const double xyz[3] = {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
  for(int axis = 0; axis < 3; ++axis)
    if(!std::isfinite(xyz[axis]))
      throw Invalid_input_error(std::string(function_name) + ": the query point (" + describe_value(xyz[0]) + ", " +
                                  describe_value(xyz[1]) + ", " + describe_value(xyz[2]) + ") has a non-finite " +
                                  "xyz"[axis] + " coordinate",
                                "p", Invalid_input_error::no_vertex, {xyz[0], xyz[1], xyz[2]});
}

/// Barycentric weights of `p` on the vertices `v[0 .. count)` of a vertex, an
/// edge or a facet that contains it, in place: the vertices are first sorted
/// by their points, so that the weights, and the sum the caller forms in that
/// order, do not depend on which incident cell the walk returned.
template <class Location, class Point>
void interpolate_on_face(Location& result, const Point& p)
{
  auto& v = result.vertices;
  const auto xyz = [](const auto& q) {
    return std::array<double, 3>{CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z())};
  };
  // Lexicographically (the vertices are distinct points).
  std::sort(v.begin(), v.begin() + result.count, [&](const auto& a, const auto& b) -> bool {
    const std::array<double, 3> x = xyz(a->point()), y = xyz(b->point());
    return x[0] < y[0] || (x[0] == y[0] && (x[1] < y[1] || (x[1] == y[1] && x[2] < y[2])));
  });
  const auto minus = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return std::array<double, 3>{a[0] - b[0], a[1] - b[1], a[2] - b[2]};
  };
  const auto dot = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  };
  const auto cross = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return std::array<double, 3>{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  };
  if(result.count == 1) {
    result.weights[0] = 1;
    return;
  }
  const std::array<double, 3> a = xyz(v[0]->point()), w = minus(xyz(p), a);
  const std::array<double, 3> u = minus(xyz(v[1]->point()), a);
  if(result.count == 2) {
    result.weights[1] = dot(w, u) / dot(u, u);
    result.weights[0] = 1 - result.weights[1];
    return;
  }
  const std::array<double, 3> t = minus(xyz(v[2]->point()), a), n = cross(u, t);
  const double nn = dot(n, n);
  result.weights[1] = dot(cross(w, t), n) / nn;
  result.weights[2] = dot(cross(u, w), n) / nn;
  result.weights[0] = 1 - result.weights[1] - result.weights[2];
}

template <class Triangulation, class Point>
Background_location<Triangulation> locate_in_background(const Triangulation& tr, const Point& p,
                                                        std::uint64_t field_id,
                                                        const Start_grid<Triangulation>& grid,
                                                        const char* function_name)
{
  typedef Background_location<Triangulation> Location;
  check_query_point(p, function_name);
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
  // Start from the thread's previous cell or from the grid's, whichever has
  // its first vertex closer to p.
  auto& hint = thread_hint<Triangulation>(field_id);
  auto start = grid.start_for(p);
  if(hint != typename Triangulation::Cell_handle() && start != typename Triangulation::Cell_handle()) {
    const auto first_finite = [&](typename Triangulation::Cell_handle c) {
      return tr.is_infinite(c->vertex(0)) ? c->vertex(1) : c->vertex(0);
    };
    if(CGAL::squared_distance(first_finite(hint)->point(), p) < CGAL::squared_distance(first_finite(start)->point(), p))
      start = hint;
  } else if(start == typename Triangulation::Cell_handle()) {
    start = hint;
  }
  typename Triangulation::Locate_type lt;
  int li = 0, lj = 0;
  auto c = tr.locate(p, lt, li, lj, start);
  hint = c;
  // On a vertex, an edge or a facet (exact predicates), the cell returned
  // depends on the start, so on the thread's previous query: interpolate on
  // that face alone, in an order of its own (a point exactly there is common:
  // a previous mesh's vertices, feature points, structured backgrounds).
  if(lt == Triangulation::VERTEX || lt == Triangulation::EDGE || lt == Triangulation::FACET) {
    result.kind = Location::inside;
    if(lt == Triangulation::VERTEX) {
      result.count = 1;
      result.vertices[0] = c->vertex(li);
    } else if(lt == Triangulation::EDGE) {
      result.count = 2;
      result.vertices[0] = c->vertex(li);
      result.vertices[1] = c->vertex(lj);
    } else {
      result.count = 3;
      for(int k = 1; k < 4; ++k)
        result.vertices[std::size_t(k - 1)] = c->vertex((li + k) & 3);
    }
    bool finite = true; // always, since p lies on the face; checked all the same
    for(int k = 0; k < result.count; ++k)
      finite = finite && !tr.is_infinite(result.vertices[std::size_t(k)]);
    if(finite) {
      interpolate_on_face(result, p);
      return result;
    }
  }
  if(lt == Triangulation::OUTSIDE_CONVEX_HULL || tr.is_infinite(c)) {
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
  // Strictly inside cell c, the only one that contains p.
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
