// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The span-and-intersect laws of Alauzet (2010), used by MMG, Omega_h,
// refine, BAMG and tucanos, as models of `EdgeGradationLaw` (the manual,
// section MGOtherLaws). On an edge pq, the metric of p is *spanned* to q, every principal
// size h_i of M_p growing to h_i g_i, and q is corrected by intersection,
// M_q <- M_q ∩ M_p(q); and symmetrically. With L = |pq|, ell = the length of pq
// measured in M_p, beta = ln(gamma0) and t the physical weight:
//   g_i = (1 + L beta / h_i)^t (1 + ell beta)^(1 - t)
//   t = 1, physical space: h_i + L beta        (MMG; anisotropy decays)
//   t = 0, metric space:   h_i (1 + ell beta)  (BAMG, Omega_h, refine; keeps the aspect ratio)
//   0 < t < 1, mixed, t = 1/8 by default       (refine, tucanos)
// They bound every direction, but lose anisotropy where neighbouring frames
// turn: the seed law exists to avoid that. The two spans are computed from the
// values before the edge is processed, so the result does not depend on which
// end is called p.

#ifndef CGAL_MESH_GRADATION_METRIC_INTERSECTION_GRADATION_LAW_H
#define CGAL_MESH_GRADATION_METRIC_INTERSECTION_GRADATION_LAW_H

#include <CGAL/Mesh_gradation/Edge_law_interface.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace CGAL {
namespace Mesh_gradation {

/// \ingroup PkgMeshGradationLaws
/// The span-and-intersect laws of Alauzet (2010), used by MMG, Omega_h, refine, BAMG
/// and tucanos, with a physical weight \f$ t \in [0, 1] \f$. On an edge \f$ pq \f$
/// the metric of \f$ p \f$ is <i>spanned</i> to \f$ q \f$, each principal size
/// \f$ h_i \f$ growing to \f$ h_i g_i \f$ in the same directions, with
/// \f$ g_i = (1 + L\beta/h_i)^t (1 + \ell\beta)^{1-t} \f$ (\f$ \ell \f$ the length of
/// \f$ pq \f$ in \f$ M_p \f$, \f$ \beta = \ln\gamma_0 \f$), and \f$ q \f$ is corrected by
/// intersection, \f$ M_q \leftarrow M_q \cap M_p(q) \f$; and symmetrically, both spans
/// computed from the values before the edge is processed. These laws bound the variation
/// along every direction but lose anisotropy where neighbouring frames turn (user manual,
/// section \ref MGOtherLaws). `Physical_space_gradation_law` (\f$ t = 1 \f$),
/// `Metric_space_gradation_law` (\f$ t = 0 \f$) and `Mixed_space_gradation_law` fix \f$ t \f$.
///
/// \tparam MetricKernel a model of `MetricKernel`.
///
/// \cgalModels `EdgeGradationLaw`
template <class MetricKernel>
class Metric_intersection_gradation_law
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
  /// The spectral form (unclassified: these laws have no shape cases).
  typedef typename MetricKernel::Spectral_form Vertex_cache;
  /// `MetricKernel::dimension`.
  static constexpr int dimension = MetricKernel::dimension;

  /// The law of physical weight `t` on the kernel `kernel`.
  /// \throws std::invalid_argument if `t` is not in [0, 1].
  explicit Metric_intersection_gradation_law(FT t, const MetricKernel& kernel = MetricKernel())
    : t_(t), k_(kernel)
  {
    if(!(t >= 0 && t <= 1))
      throw std::invalid_argument("Metric_intersection_gradation_law: the physical weight t is " +
                                  std::to_string(double(t)) + "; it must lie in [0, 1]");
  }

  /// The physical weight \f$ t \f$.
  FT physical_weight() const { return t_; }
  /// The kernel.
  const MetricKernel& metric_kernel() const { return k_; }

  /// Whether, on two diagonal metrics, the law reduces each diagonal size as the
  /// isotropic law does: only in physical space (\f$ t = 1 \f$), where every
  /// principal size grows by \f$ L\beta \f$; then `grade_metric_field()` may grade
  /// a diagonal field axis by axis (section \ref MGDiagonal).
  bool grades_diagonal_metrics_per_axis() const { return t_ == 1; }

  /// The spectral form of `M` (`MetricKernel::decompose()`).
  Vertex_cache make_cache(const Metric& M, const Gradation_settings&) const { return k_.decompose(M); }

  /// The metric of `s` spanned along the edge vector `e` (of length L) with beta = ln(gamma0).
  Vertex_cache span(const Vertex_cache& s, const Vector& e, FT L, FT beta) const
  {
    Vertex_cache spanned = s;
    if(t_ == 1) {
      for(int i = 0; i < dimension; ++i)
        spanned.sizes[i] = s.sizes[i] + L * beta;
      return spanned;
    }
    FT ell_squared = 0; // e^T M e from the spectral form
    for(int i = 0; i < dimension; ++i) {
      const FT c = e.dot(s.frame.col(i)) / s.sizes[i];
      ell_squared += c * c;
    }
    const FT metric_growth = 1 + std::sqrt(ell_squared) * beta;
    for(int i = 0; i < dimension; ++i)
      spanned.sizes[i] = t_ == 0 ? s.sizes[i] * metric_growth
                                 : s.sizes[i] * std::pow(1 + L * beta / s.sizes[i], t_) *
                                     std::pow(metric_growth, 1 - t_);
    return spanned;
  }

  /// Processes the edge `pq` as `EdgeGradationLaw::operator()()` describes: writes
  /// the new metric of each end it changes to `new_p` / `new_q` and returns the bits
  /// of `Edge_change` of those ends.
  template <class EdgeView, class VertexView>
  unsigned operator()(const EdgeView& edge, const VertexView& p, const VertexView& q, Metric& new_p,
                      Metric& new_q, const Gradation_settings& settings) const
  {
    const FT L = edge.length, ctol = FT(settings.change_tolerance);
    // In physical space every size grows by L beta: clamped, as the seed
    // law's growth, to twice the edge's largest size, beyond which a spanned
    // tensor is coarser than both ends and changes nothing. (The other laws
    // grow sizes by factors and are not clamped.)
    const FT beta = t_ == 1 && L > 0 ? (std::min)(edge.log_ratio, 2 * (std::max)(p.cache.sizes[0], q.cache.sizes[0]) / L)
                                     : edge.log_ratio;
    unsigned changed = no_change;
    if(!q.frozen) {
      const Vertex_cache p_at_q = span(p.cache, edge.vector, L, beta);
      if(k_.is_finer_somewhere(p_at_q, q.cache, ctol)) {
        new_q = k_.intersect(q.metric, k_.compose(p_at_q));
        changed |= second_end_changed;
      }
    }
    if(!p.frozen) {
      const Vertex_cache q_at_p = span(q.cache, edge.vector, L, beta); // ell does not depend on the sign
      if(k_.is_finer_somewhere(q_at_p, p.cache, ctol)) {
        new_p = k_.intersect(p.metric, k_.compose(q_at_p));
        changed |= first_end_changed;
      }
    }
    return changed;
  }

private:
  FT t_;
  MetricKernel k_;
};

/// \ingroup PkgMeshGradationLaws
/// The physical-space law (\f$ t = 1 \f$, MMG's): every principal size grows by
/// \f$ L\ln\gamma_0 \f$ along an edge. On axis-aligned fields it equals one scalar
/// gradation per axis.
/// \tparam MetricKernel a model of `MetricKernel`.
/// \cgalModels `EdgeGradationLaw`
template <class MetricKernel>
class Physical_space_gradation_law : public Metric_intersection_gradation_law<MetricKernel>
{
public:
  /// The law on the kernel `kernel`.
  explicit Physical_space_gradation_law(const MetricKernel& kernel = MetricKernel())
    : Metric_intersection_gradation_law<MetricKernel>(1, kernel)
  {}

  /// `true`: every principal size grows by \f$ L\beta \f$, so on diagonal metrics the law
  /// acts axis by axis (section \ref MGDiagonal). Declared again here because a base class's
  /// declaration does not count for a derived law.
  bool grades_diagonal_metrics_per_axis() const { return true; }
};

/// \ingroup PkgMeshGradationLaws
/// The metric-space law (\f$ t = 0 \f$; BAMG, Omega_h, refine): a uniform scaling by
/// \f$ 1 + \ell\ln\gamma_0 \f$, with \f$ \ell \f$ the edge length in the metric; keeps the aspect ratio.
/// \tparam MetricKernel a model of `MetricKernel`.
/// \cgalModels `EdgeGradationLaw`
template <class MetricKernel>
class Metric_space_gradation_law : public Metric_intersection_gradation_law<MetricKernel>
{
public:
  /// The law on the kernel `kernel`.
  explicit Metric_space_gradation_law(const MetricKernel& kernel = MetricKernel())
    : Metric_intersection_gradation_law<MetricKernel>(0, kernel)
  {}
};

/// \ingroup PkgMeshGradationLaws
/// The mixed law (refine, tucanos): physical weight \f$ t \f$, 1/8 by default.
/// \tparam MetricKernel a model of `MetricKernel`.
/// \cgalModels `EdgeGradationLaw`
template <class MetricKernel>
class Mixed_space_gradation_law : public Metric_intersection_gradation_law<MetricKernel>
{
public:
  /// The law of physical weight `t` on the kernel `kernel`.
  /// \throws std::invalid_argument if `t` is not in [0, 1].
  explicit Mixed_space_gradation_law(typename MetricKernel::FT t = typename MetricKernel::FT(0.125),
                                     const MetricKernel& kernel = MetricKernel())
    : Metric_intersection_gradation_law<MetricKernel>(t, kernel)
  {}
};

} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_METRIC_INTERSECTION_GRADATION_LAW_H
