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

/// \ingroup PkgMeshGradationLaws
/// Isotropic gradation of metrics (the H-shock of Borouchaki, Hecht and Frey, 1998):
/// each metric counts by its smallest size \f$ h \f$, and
/// \f$ h_p \leftarrow \min(h_p, h_q + L\ln\gamma_0) \f$ (and symmetrically); a vertex
/// whose size is reduced gets the isotropic metric of its new size.
/// Through `grade_metric_field()` it reaches the fixed point that `grade_size_field()`
/// computes exactly (user manual, section \ref MGDeviations).
///
/// \tparam MetricKernel a model of `MetricKernel`.
///
/// \cgalModels `EdgeGradationLaw`
template <class MetricKernel>
class Isotropic_gradation_law
{
public:
  /// The metric kernel.
  typedef MetricKernel Metric_kernel;
  /// `MetricKernel::FT`.
  typedef typename MetricKernel::FT FT;
  /// `MetricKernel::Vector`.
  typedef typename MetricKernel::Vector Vector;
  /// `MetricKernel::Metric`.
  typedef typename MetricKernel::Metric Metric;
  /// The smallest size of the metric.
  typedef FT Vertex_cache;
  /// `MetricKernel::dimension`.
  static constexpr int dimension = MetricKernel::dimension;

  /// The law on the kernel `kernel`.
  explicit Isotropic_gradation_law(const MetricKernel& kernel = MetricKernel()) : k_(kernel) {}

  /// The smallest size of `M`.
  Vertex_cache make_cache(const Metric& M, const Gradation_settings&) const
  {
    return k_.decompose(M).sizes[dimension - 1];
  }

  /// Processes the edge `pq` as `EdgeGradationLaw::operator()()` describes: writes
  /// the new metric of each end it changes to `new_p` / `new_q` and returns the bits
  /// of `Edge_change` of those ends.
  template <class EdgeView, class VertexView>
  unsigned operator()(const EdgeView& edge, const VertexView& p, const VertexView& q, Metric& new_p,
                      Metric& new_q, const Gradation_settings& settings) const
  {
    const FT ctol = FT(settings.change_tolerance);
    const FT hp = p.cache, hq = q.cache;
    // Clamped as the seed law's growth: beyond the edge's sizes it reduces nothing.
    const FT growth = (std::min)(edge.length * edge.log_ratio, 2 * (std::max)(hp, hq));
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
