// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The tensor counterpart of Graded_sizing_field_3: metrics on the vertices of
// a background Delaunay triangulation, graded once with grade_metric_field(),
// and interpolated at any point (log-Euclidean by default), for anisotropic
// meshers and for export. It is also an (isotropic) Mesh_3 sizing field: the
// smallest size of the interpolated metric.

#ifndef CGAL_MESH_GRADATION_GRADED_METRIC_FIELD_3_H
#define CGAL_MESH_GRADATION_GRADED_METRIC_FIELD_3_H

#include <CGAL/Mesh_gradation/Eigen_metric_kernel.h>
#include <CGAL/Mesh_gradation/Gradation_report.h>
#include <CGAL/Mesh_gradation/Invalid_input_error.h>
#include <CGAL/Mesh_gradation/Triangulation_3_graph_traits.h>
#include <CGAL/Mesh_gradation/grade_metric_field.h>
#include <CGAL/Mesh_gradation/internal/background_location.h>
#include <CGAL/Mesh_gradation/internal/common_parameters.h>
#include <CGAL/Mesh_gradation/parameters.h>

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <boost/property_map/function_property_map.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_gradation {

/// \ingroup PkgMeshGradationFields
/// How a graded metric field interpolates inside a cell of its background.
enum class Metric_interpolation
{
  log_euclidean, ///< exp(sum_i w_i log M_i): geometric on sizes, keeps determinants' logs linear
  linear         ///< sum_i w_i M_i: cheaper, biased toward the finer metric
};

/*!
\ingroup PkgMeshGradationFields

A metric field graded on a background Delaunay triangulation. Built from
(point, metric) samples (metrics: the kernel's `Metric`, e.g. `Eigen::Matrix3d`),
graded by `grade_metric_field()` with the named parameters given (law,
ratio, ...), and answered at any point:
- inside the background's convex hull: the interpolation of the metrics of the
  cell containing the point, with its barycentric weights (`Metric_interpolation`);
  at a background vertex, its graded metric; on an edge or a facet, the
  interpolation on that face alone, its vertices in the order of their points
  (the same bits whichever incident cell the point location ended in);
- outside it: the intersection of the three metrics of a hull facet that sees
  it (finer than each: the safe side; the same facet on every thread);
- on a background of dimension < 3: the metric of the nearest vertex.

`size_at(p)` and the Mesh_3 call operator give the smallest size of
`metric_at(p)`, `1 / sqrt(lambda_max)`: Mesh_3 meshes isotropically. Queries are
safe from several threads (per-thread location hint, no shared mutable state),
and every answer is a function of the point alone, whatever the thread and its
earlier queries. A query point with a non-finite coordinate is an
`Invalid_input_error` (parameter `"p"`).

\tparam GeomTraits a model of `DelaunayTriangulationTraits_3`, e.g. `CGAL::Epick`.
\tparam MetricKernel a model of `MetricKernel` of dimension 3 (default
        `Eigen_metric_kernel<double, 3>`); it also grades the samples.
*/
template <class GeomTraits, class MetricKernel = Eigen_metric_kernel<double, 3> >
class Graded_metric_field_3
{
public:
  /// The geometric traits.
  typedef GeomTraits Geom_traits;
  /// The number type of the answers.
  typedef typename GeomTraits::FT FT;
  /// The point type of the queries.
  typedef typename GeomTraits::Point_3 Point_3;
  /// The metric type, `MetricKernel::Metric`.
  typedef typename MetricKernel::Metric Metric;

  /// The vertex base of the background: its `info()` is a `std::size_t`.
  typedef CGAL::Triangulation_vertex_base_with_info_3<std::size_t, GeomTraits> Vertex_base;
  /// The triangulation data structure of the background.
  typedef CGAL::Triangulation_data_structure_3<Vertex_base, CGAL::Delaunay_triangulation_cell_base_3<GeomTraits> >
    Tds;
  /// The background: vertex `info()` is the index of its metric in `metrics()`.
  typedef CGAL::Delaunay_triangulation_3<GeomTraits, Tds> Background;

  /// Builds the background from (point, metric) pairs and grades its metrics with
  /// `grade_metric_field()`, the named parameters `np` and the kernel `kernel`.
  /// A point given twice keeps the intersection of its metrics.
  /// \tparam PointMetricRange a range of pairs whose `first` is a `Point_3` (or converts
  ///         to one) and whose `second` is a `Metric`.
  /// \tparam NamedParameters a sequence of named parameters of `grade_metric_field()`
  ///         (its `metric_kernel` is `kernel`).
  /// \param samples the points and their metrics.
  /// \param np the named parameters of the gradation (law, ratio, ...).
  /// \param interpolation how queries interpolate inside a cell.
  /// \param kernel the tensor algebra.
  /// \throws Invalid_input_error if `samples` is empty, holds a non-finite
  ///         point or a metric that is not valid (`MetricKernel::check()`: finite, symmetric,
  ///         positive definite, eigenvalues in range), naming the sample (parameter
  ///         `"samples"`, `vertex_index()` its position in `samples`), or as `grade_metric_field()`.
  template <class PointMetricRange, class NamedParameters = parameters::Default_named_parameters>
  explicit Graded_metric_field_3(const PointMetricRange& samples,
                                 const NamedParameters& np = parameters::default_values(),
                                 Metric_interpolation interpolation = Metric_interpolation::log_euclidean,
                                 const MetricKernel& kernel = MetricKernel())
    : kernel_(kernel), interpolation_(interpolation), id_(internal::new_field_id())
  {
    constexpr const char* function_name = "CGAL::Mesh_gradation::Graded_metric_field_3";
    std::vector<std::pair<Point_3, std::size_t> > points;
    std::vector<Metric> metrics;
    // The metrics are checked here, by sample, not by the gradation: it
    // would name a vertex of the background's own numbering.
    const bool validate = internal::validation_enabled(np);
    for(const auto& sample : samples) {
      const Point_3& q = internal::checked_sample_point(sample.first, points.size(), function_name);
      if(validate) {
        const std::string problem = kernel_.check(sample.second);
        if(!problem.empty())
          throw Invalid_input_error(std::string(function_name) + ": the metric of sample " +
                                      std::to_string(points.size()) + " " + problem,
                                    "samples", points.size());
      }
      points.emplace_back(q, metrics.size());
      metrics.push_back(sample.second);
    }
    if(points.empty())
      throw Invalid_input_error(std::string(function_name) + ": no samples", "samples");
    const auto dt = std::make_shared<Background>(points.begin(), points.end());
    // A repeated point is one vertex: it keeps the index of one of its
    // samples; give that one the intersection of all of them (checked first).
    if(dt->number_of_vertices() != points.size()) {
      std::sort(points.begin(), points.end());
      for(std::size_t first = 0, last; first < points.size(); first = last) {
        for(last = first + 1; last < points.size() && points[last].first == points[first].first; ++last) {
        }
        if(last - first == 1)
          continue;
        Metric all = metrics[points[first].second];
        for(std::size_t i = first; i < last; ++i)
          all = kernel_.intersect(all, metrics[points[i].second]);
        for(std::size_t i = first; i < last; ++i)
          metrics[points[i].second] = all;
      }
    }
    auto metric_map = boost::make_function_property_map<typename Background::Vertex_handle, Metric&>(
      [&metrics](typename Background::Vertex_handle v) -> Metric& { return metrics[v->info()]; });
    report_ = grade_metric_field(*dt, metric_map, parameters::metric_kernel(np, kernel_));
    // Logarithms once, for the log-Euclidean interpolation.
    metrics_ = std::move(metrics);
    if(interpolation_ == Metric_interpolation::log_euclidean) {
      logarithms_.reserve(metrics_.size());
      for(const Metric& M : metrics_)
        logarithms_.push_back(kernel_.log(M));
    }
    background_ = dt;
    grid_ = internal::Start_grid<Background>(*dt);
  }

  /// The interpolated metric at `p` (see the class description for the three cases).
  /// \throws Invalid_input_error if `p` has a non-finite coordinate.
  Metric metric_at(const Point_3& p) const
  {
    typedef internal::Background_location<Background> Location;
    const Location where = internal::locate_in_background(*background_, p, id_, grid_,
                                                          "CGAL::Mesh_gradation::Graded_metric_field_3");
    const auto metric_of = [&](int i) -> const Metric& { return metrics_[where.vertices[std::size_t(i)]->info()]; };
    if(where.kind == Location::outside) {
      Metric M = metric_of(0);
      for(int i = 1; i < where.count; ++i)
        M = kernel_.intersect(M, metric_of(i));
      return M;
    }
    if(where.kind == Location::nearest || where.count == 1)
      return metric_of(0);
    Metric S = Metric::Zero();
    if(interpolation_ == Metric_interpolation::linear) {
      for(int i = 0; i < where.count; ++i)
        S += where.weights[std::size_t(i)] * metric_of(i);
      return S;
    }
    for(int i = 0; i < where.count; ++i)
      S += where.weights[std::size_t(i)] * logarithms_[where.vertices[std::size_t(i)]->info()];
    return kernel_.exp(S);
  }

  /// The smallest size of the metric at `p`, 1 / sqrt(lambda_max).
  /// \throws Invalid_input_error if `p` has a non-finite coordinate.
  FT size_at(const Point_3& p) const
  {
    return FT(kernel_.decompose(metric_at(p)).sizes[MetricKernel::dimension - 1]);
  }

  /// The size at `p`, as Mesh_3 asks for it (`dim` and `index` are not used).
  /// \tparam Index the index type of Mesh_3's domain.
  template <class Index>
  FT operator()(const Point_3& p, int, const Index&) const
  {
    return size_at(p);
  }

  /// The background triangulation.
  const Background& background() const { return *background_; }
  /// The graded metric of each background vertex, by `info()`.
  const std::vector<Metric>& metrics() const { return metrics_; }
  /// What the gradation of the background did.
  const Gradation_report& report() const { return report_; }

private:
  MetricKernel kernel_;
  Metric_interpolation interpolation_;
  std::uint64_t id_;
  std::shared_ptr<const Background> background_;
  internal::Start_grid<Background> grid_; // handles into *background_
  std::vector<Metric> metrics_, logarithms_;
  Gradation_report report_;
};

} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_GRADED_METRIC_FIELD_3_H
