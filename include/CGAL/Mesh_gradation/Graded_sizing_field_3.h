// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A graded sizing field for CGAL Mesh_3: sizes on the vertices of a background
// Delaunay triangulation, graded once with grade_size_field(), and answered at
// any point by point location (with a per-thread hint) and barycentric
// interpolation. A model of Mesh_3's sizing field (cell_size, facet_size,
// edge_size of Mesh_criteria_3), safe under Mesh_3's Parallel_tag.

#ifndef CGAL_MESH_GRADATION_GRADED_SIZING_FIELD_3_H
#define CGAL_MESH_GRADATION_GRADED_SIZING_FIELD_3_H

#include <CGAL/Mesh_gradation/Gradation_report.h>
#include <CGAL/Mesh_gradation/Invalid_input_error.h>
#include <CGAL/Mesh_gradation/Triangulation_3_graph_traits.h>
#include <CGAL/Mesh_gradation/grade_size_field.h>
#include <CGAL/Mesh_gradation/internal/adaptive_box_sample.h>
#include <CGAL/Mesh_gradation/internal/background_location.h>
#include <CGAL/Mesh_gradation/internal/error_messages.h>
#include <CGAL/Mesh_gradation/parameters.h>

#include <CGAL/Bbox_3.h>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <boost/property_map/function_property_map.hpp>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_gradation {

/*!
\ingroup PkgMeshGradationFields

A sizing field for `Mesh_criteria_3` whose sizes are graded: the values of a
(possibly steep) size function at the vertices of a background Delaunay
triangulation, graded by `grade_size_field()`, and interpolated linearly
(barycentric coordinates) in its cells. Build it with
`make_graded_sizing_field_3()` from a `Mesh_complex_3_in_triangulation_3`, from
an adaptive sample of a bounding box, or from any (point, size) samples.

Answers at a point:
- inside the background's convex hull: the barycentric interpolation in the
  cell that contains it (exact for a linear field that is already graded); at a
  point on a background vertex, edge or facet, the interpolation on that face
  alone, its vertices taken in the order of their points, so that the answer
  does not depend on which incident cell the point location ended in;
- outside it: the smallest size of the three vertices of a hull facet that
  sees it (finer is the safe side; always the same facet for the same point);
- on a background of dimension < 3 (all samples coplanar, or fewer than 4):
  the size of the nearest vertex (found by a scan: such backgrounds are tiny).

When the field knows the function it grades (built by
`make_graded_sizing_field_3()`, or by the constructor that takes the function),
the answer is the smaller of that interpolation and the function at the point:
never coarser than the function anywhere, also between samples, where a sharp
minimum of the function (a feature) that falls between them would otherwise be
interpolated over (1.4 times the smallest size at a plane feature and 2.5
times at a point feature, in the tests). Where the function is the smaller, the answer follows it,
so it is graded at the samples and wherever the interpolation is the smaller.
The function is then called at every query, from the mesher's threads under
`CGAL::Parallel_tag`; for an expensive function, a field built from samples
alone answers at the cost of the interpolation only, without that bound.

Every answer is a function of the point alone, the same bits on every thread
and after any earlier query: queries locate the point starting from the cell
of the previous query of the same thread on the same field (a `thread_local`
hint), and the answer does not depend on that start (see above). Threads share
nothing mutable. Copies share the background (immutable).

A query point with a non-finite coordinate is an `Invalid_input_error`
(parameter `"p"`).

\tparam GeomTraits a model of `DelaunayTriangulationTraits_3`, e.g. `CGAL::Epick`.

\sa \ref Mesh_gradation/mesh_3_graded_sizing.cpp
*/
template <class GeomTraits>
class Graded_sizing_field_3
{
public:
  /// The geometric traits.
  typedef GeomTraits Geom_traits;
  /// The number type of the answers.
  typedef typename GeomTraits::FT FT;
  /// The point type of the queries.
  typedef typename GeomTraits::Point_3 Point_3;

  /// The vertex base of the background: its `info()` is a `double`.
  typedef CGAL::Triangulation_vertex_base_with_info_3<double, GeomTraits> Vertex_base;
  /// The triangulation data structure of the background.
  typedef CGAL::Triangulation_data_structure_3<Vertex_base, CGAL::Delaunay_triangulation_cell_base_3<GeomTraits> >
    Tds;
  /// The background: vertex `info()` is the graded size.
  typedef CGAL::Delaunay_triangulation_3<GeomTraits, Tds> Background;

  /// Builds the background from (point, size) pairs and grades it with `np`
  /// (the named parameters of `grade_size_field()`, e.g. `gradation_ratio`).
  /// A point given twice keeps the smaller of its sizes.
  /// \tparam PointSizeRange a range of pairs whose `first` is a `Point_3` (or converts
  ///         to one) and whose `second` is a number, e.g. `std::vector<std::pair<Point_3, double> >`.
  /// \tparam NamedParameters a sequence of named parameters of `grade_size_field()`.
  /// \param samples the points and their sizes.
  /// \param np the named parameters of the gradation.
  /// \throws Invalid_input_error if `samples` is empty, holds a non-finite
  ///         point, or as `grade_size_field()` (a size that is not finite and > 0).
  template <class PointSizeRange, class NamedParameters = parameters::Default_named_parameters,
            class = std::enable_if_t<!std::is_invocable<const NamedParameters&, const Point_3&>::value> >
  explicit Graded_sizing_field_3(const PointSizeRange& samples,
                                 const NamedParameters& np = parameters::default_values())
    : id_(internal::new_field_id())
  {
    build(samples, np);
  }

  /// As above, and the field keeps `size_function`: every answer is at most
  /// `size_function(p)` (see the class description).
  /// \tparam SizeFunction a copyable callable taking a `Point_3` and returning a number
  ///         (finite and > 0), safe to call from several threads at once.
  /// \param samples the points and their sizes, e.g. `size_function` at a sample of points.
  /// \param size_function the function the samples come from.
  /// \param np the named parameters of the gradation.
  /// \throws Invalid_input_error as above; a query throws it if `size_function`
  ///         returns a value that is not finite and > 0 (parameter `"size_function"`).
  template <class PointSizeRange, class SizeFunction, class NamedParameters = parameters::Default_named_parameters,
            class = std::enable_if_t<std::is_invocable<const SizeFunction&, const Point_3&>::value> >
  Graded_sizing_field_3(const PointSizeRange& samples, const SizeFunction& size_function,
                        const NamedParameters& np = parameters::default_values())
    : id_(internal::new_field_id())
  {
    build(samples, np);
    function_ = std::make_shared<const std::function<double(const Point_3&)> >(
      [size_function](const Point_3& p) { return CGAL::to_double(size_function(p)); });
  }

  /// The size at `p`, as Mesh_3 asks for it (`dim` and `index` are not used).
  /// \tparam Index the index type of Mesh_3's domain.
  template <class Index>
  FT operator()(const Point_3& p, int, const Index&) const
  {
    return size_at(p);
  }

  /// The size at `p`.
  FT operator()(const Point_3& p) const { return size_at(p); }

  /// The size at `p` (see the class description for the three cases).
  /// \throws Invalid_input_error if `p` has a non-finite coordinate.
  FT size_at(const Point_3& p) const
  {
    typedef internal::Background_location<Background> Location;
    const Location where = internal::locate_in_background(*background_, p, id_, grid_, function_name);
    double h = 0;
    if(where.kind == Location::outside) {
      h = where.vertices[0]->info();
      for(int i = 1; i < where.count; ++i)
        h = (std::min)(h, where.vertices[std::size_t(i)]->info());
    } else {
      for(int i = 0; i < where.count; ++i)
        h += where.weights[std::size_t(i)] * where.vertices[std::size_t(i)]->info();
    }
    if(function_) {
      const double f = (*function_)(p);
      if(!(f > 0) || !std::isfinite(f))
        throw Invalid_input_error(std::string(function_name) + ": the size function returned " +
                                    internal::describe_value(f) + " at (" + internal::describe_value(CGAL::to_double(p.x())) +
                                    ", " + internal::describe_value(CGAL::to_double(p.y())) + ", " +
                                    internal::describe_value(CGAL::to_double(p.z())) + "); sizes must be finite and > 0",
                                  "size_function");
      h = (std::min)(h, f);
    }
    return FT(h);
  }

  /// The background triangulation, whose vertices carry the graded sizes.
  const Background& background() const { return *background_; }
  /// What the gradation of the background did.
  const Gradation_report& report() const { return report_; }
  /// Whether answers are bounded by the graded function (see the class description).
  bool knows_size_function() const { return bool(function_); }

private:
  static constexpr const char* function_name = "CGAL::Mesh_gradation::Graded_sizing_field_3";

  template <class PointSizeRange, class NamedParameters>
  void build(const PointSizeRange& samples, const NamedParameters& np)
  {
    std::vector<std::pair<Point_3, double> > points;
    for(const auto& sample : samples) {
      const Point_3& q = internal::checked_sample_point(sample.first, points.size(), function_name);
      const double size = CGAL::to_double(sample.second);
      // Checked here, not only by the gradation: the sort below needs numbers.
      if(!(size > 0) || !std::isfinite(size))
        throw Invalid_input_error(std::string(function_name) + ": sample " + std::to_string(points.size()) +
                                    " has size " + internal::describe_value(size) + "; sizes must be finite and > 0",
                                  "samples", points.size());
      points.emplace_back(q, size);
    }
    if(points.empty())
      throw Invalid_input_error(std::string(function_name) + ": no samples", "samples");
    // Repeated points: the smaller size (Delaunay insertion would keep either).
    std::sort(points.begin(), points.end(), [](const auto& u, const auto& v) {
      return u.first < v.first || (u.first == v.first && u.second < v.second);
    });
    points.erase(std::unique(points.begin(), points.end(),
                             [](const auto& u, const auto& v) { return u.first == v.first; }),
                 points.end());
    const auto dt = std::make_shared<Background>(points.begin(), points.end());
    auto sizes = boost::make_function_property_map<typename Background::Vertex_handle, double&>(
      [](typename Background::Vertex_handle v) -> double& { return v->info(); });
    report_ = grade_size_field(*dt, sizes, np);
    background_ = dt;
    grid_ = internal::Start_grid<Background>(*dt);
  }

  std::shared_ptr<const Background> background_;
  internal::Start_grid<Background> grid_; // handles into *background_
  std::uint64_t id_;
  Gradation_report report_;
  std::shared_ptr<const std::function<double(const Point_3&)> > function_; // the graded function, if known
};

/// \ingroup PkgMeshGradationFields
/// Options of the adaptive sample of a bounding box (`make_graded_sizing_field_3()`).
/// Valid values: `cells_per_side >= 1`, `0 <= maximum_depth <= 10`,
/// `relative_variation > 0`, `cell_to_size_ratio >= 0`, `maximum_samples >= 8`.
struct Adaptive_sampling
{
  /// Cells per side of the initial grid. A feature of the size function that
  /// falls between the 3 x 3 x 3 samples of every initial cell can be missed.
  int cells_per_side = 16;
  /// A cell is split in 8 while the size function varies by more than this
  /// fraction (largest / smallest - 1) over its 27 samples...
  double relative_variation = 0.25;
  /// ... its longest side is more than this multiple of the smallest of those
  /// sizes (0: no such limit; a mesher resolves nothing finer than its sizes,
  /// and without the limit a steep layer costs millions of samples) ...
  double cell_to_size_ratio = 1;
  /// ... and it is less than this many splits deep.
  int maximum_depth = 6;
  /// The most samples the octree may make (>= 8): past it, an `Invalid_input_error`
  /// (parameter `"sampling"`) says so, before the background is built. A
  /// background costs about 1 KB per sample (triangulation and gradation), so
  /// the default bounds it near 2 GB; a steep function sampled finely reaches
  /// it (raise `cell_to_size_ratio`, lower `maximum_depth`, or raise this).
  std::size_t maximum_samples = 2000000;
};

/*!
\ingroup PkgMeshGradationFields
A graded sizing field sampled at the vertices of a first (coarse) Mesh_3 run:
`size_function(p)` at every finite vertex of `c3t3.triangulation()`, graded
with `np`. The background resolves the function only as well as that mesh does;
the field keeps `size_function`, so that it never answers more than it.

\tparam C3T3 a `Mesh_complex_3_in_triangulation_3` (any type with a nested
        `Triangulation` and a `triangulation()` member).
\tparam SizeFunction a callable taking a bare point of the triangulation and
        returning a number (finite and > 0).
\tparam NamedParameters a sequence of named parameters of `grade_size_field()`.
\param c3t3 the complex whose vertices are the samples.
\param size_function the (steep) size function to grade.
\param np the named parameters of the gradation.
\throws Invalid_input_error as the constructor of `Graded_sizing_field_3`.
*/
template <class C3T3, class SizeFunction, class NamedParameters = parameters::Default_named_parameters>
auto make_graded_sizing_field_3(const C3T3& c3t3, const SizeFunction& size_function,
                                const NamedParameters& np = parameters::default_values())
  -> Graded_sizing_field_3<typename CGAL::Kernel_traits<typename C3T3::Triangulation::Bare_point>::Kernel>
{
  typedef typename C3T3::Triangulation Tr;
  typedef typename Tr::Bare_point Point;
  const Tr& tr = c3t3.triangulation();
  const auto bare = tr.geom_traits().construct_point_3_object();
  std::vector<std::pair<Point, double> > samples;
  samples.reserve(tr.number_of_vertices());
  for(auto v : tr.finite_vertex_handles()) {
    const Point p = bare(v->point());
    samples.emplace_back(p, CGAL::to_double(size_function(p)));
  }
  return Graded_sizing_field_3<typename CGAL::Kernel_traits<Point>::Kernel>(samples, size_function, np);
}

/*!
\ingroup PkgMeshGradationFields
A graded sizing field sampled adaptively in `box`: a grid of
`sampling.cells_per_side` cells per side, each cell split in 8 (octree) where
`size_function` varies by more than `sampling.relative_variation` over the cell
and the cell is larger than `sampling.cell_to_size_ratio` times the smallest
size sampled in it, down to `sampling.maximum_depth` splits; the corners of all cells are sampled,
Delaunay triangulated and graded with `np`. The samples are moved off the
lattice by at most 1 % of the finest spacing (an exact lattice makes every Delaunay
predicate degenerate) and the function is evaluated where they are. A feature of
the function smaller than the spacing of the initial samples can be missed (user
manual, section \ref MGMesh3); the field keeps `size_function` and never answers
more than it, so such a feature is still honoured where the mesher asks.

\tparam GeomTraits the kernel of the points `size_function` takes, e.g. `CGAL::Epick`
        (not deduced: `make_graded_sizing_field_3<K>(box, f)`).
\tparam SizeFunction a callable taking a `GeomTraits::Point_3` and returning a number
        (finite and > 0).
\tparam NamedParameters a sequence of named parameters of `grade_size_field()`.
\param box the box to sample.
\param size_function the (steep) size function to grade.
\param np the named parameters of the gradation.
\param sampling the options of the sample.
\throws Invalid_input_error if `box` is empty or flat, if `sampling` is out of range
        (`cells_per_side >= 1`, `0 <= maximum_depth <= 10`, `relative_variation > 0`,
        `cell_to_size_ratio >= 0`, `maximum_samples >= 8`), if the sample would exceed
        `sampling.maximum_samples`, or as the constructor of `Graded_sizing_field_3`.
*/
template <class GeomTraits, class SizeFunction, class NamedParameters = parameters::Default_named_parameters>
Graded_sizing_field_3<GeomTraits> make_graded_sizing_field_3(const CGAL::Bbox_3& box, const SizeFunction& size_function,
                                                             const NamedParameters& np = parameters::default_values(),
                                                             const Adaptive_sampling& sampling = Adaptive_sampling())
{
  typedef typename GeomTraits::Point_3 Point;
  const auto sampled = internal::adaptive_box_sample(
    box, [&](double x, double y, double z) { return CGAL::to_double(size_function(Point(x, y, z))); },
    sampling.cells_per_side, sampling.relative_variation, sampling.cell_to_size_ratio, sampling.maximum_depth,
    sampling.maximum_samples);
  std::vector<std::pair<Point, double> > samples;
  samples.reserve(sampled.size());
  for(const auto& s : sampled)
    samples.emplace_back(Point(s.first[0], s.first[1], s.first[2]), s.second);
  return Graded_sizing_field_3<GeomTraits>(samples, size_function, np);
}

} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_GRADED_SIZING_FIELD_3_H
