// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The isotropic law (Borouchaki, Hecht and Frey's H-shock; the seed's
// section 3.4 "both isotropic" case) as a model of `EdgeGradationLaw`: each
// metric counts by its smallest size h, and h_p = min(h_p, h_q + L ln(gamma0)).
// grade_size_field() solves this law exactly by Dijkstra; through
// grade_metric_field() it runs on the worklist instead, reaches the same fixed
// point (the test suite checks it), and shows that the traversal knows nothing
// of the law it runs.

#ifndef CGAL_MESH_GRADATION_ISOTROPIC_GRADATION_LAW_H
#define CGAL_MESH_GRADATION_ISOTROPIC_GRADATION_LAW_H

#include <CGAL/Mesh_gradation/Edge_law_interface.h>

#include <algorithm>
#include <cmath>

namespace CGAL {
namespace Mesh_gradation {

/// \ingroup PkgMeshGradationRef
/// Isotropic gradation of metrics: the result is isotropic where a size was reduced.
template <class MetricKernel>
class Isotropic_gradation_law
{
public:
  typedef MetricKernel Metric_kernel;
  typedef typename MetricKernel::FT FT;
  typedef typename MetricKernel::Vector Vector;
  typedef typename MetricKernel::Metric Metric;
  /// The smallest size of the metric.
  typedef FT Vertex_cache;
  static constexpr int dimension = MetricKernel::dimension;

  explicit Isotropic_gradation_law(const MetricKernel& kernel = MetricKernel()) : k_(kernel) {}

  Vertex_cache make_cache(const Metric& M, const Gradation_settings&) const
  {
    return k_.decompose(M).sizes[dimension - 1];
  }

  template <class EdgeView, class VertexView>
  unsigned operator()(const EdgeView& edge, const VertexView& p, const VertexView& q, Metric& new_p,
                      Metric& new_q, const Gradation_settings& settings) const
  {
    const FT growth = edge.length * edge.log_ratio, ctol = FT(settings.change_tolerance);
    const FT hp = p.cache, hq = q.cache;
    if(hp - (hq + growth) > ctol * hp && !p.frozen) {
      new_p = k_.isotropic(hq + growth);
      return first_end_changed;
    }
    if(hq - (hp + growth) > ctol * hq && !q.frozen) {
      new_q = k_.isotropic(hp + growth);
      return second_end_changed;
    }
    return no_change;
  }

private:
  MetricKernel k_;
};

} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_ISOTROPIC_GRADATION_LAW_H
