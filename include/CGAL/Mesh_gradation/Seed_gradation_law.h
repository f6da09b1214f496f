// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The per-edge law of Li, Remacle, Chevaugeon and Shephard (2004), section 3,
// as made precise by the package's specification (the manual, section MGSeedLaw):
// a model of `EdgeGradationLaw`, and the default law of grade_metric_field().

#ifndef CGAL_MESH_GRADATION_SEED_GRADATION_LAW_H
#define CGAL_MESH_GRADATION_SEED_GRADATION_LAW_H

#include <CGAL/Mesh_gradation/Edge_law_interface.h>
#include <CGAL/Mesh_gradation/Eigen_metric_kernel.h>

#include <algorithm>
#include <cmath>

namespace CGAL {
namespace Mesh_gradation {

/// \ingroup PkgMeshGradationLaws
/// The law of Li, Remacle, Chevaugeon and Shephard (2004), the default law of
/// `grade_metric_field()`: anisotropic gradation that keeps the smaller sizes and
/// the anisotropy. Along each pair of matched principal directions of the two ends
/// of an edge, the larger size is reduced to the smaller one plus \f$ L\ln\gamma_0 \f$
/// (eq. 11); the more anisotropic end (the leader) keeps its directions, the other
/// (the follower) turns its directions toward the leader's by the anisotropy
/// respect ratio \f$ \alpha \f$ (eq. 9, 10). The user manual describes it step by
/// step (section \ref MGSeedLaw) and lists where it departs from the paper
/// (section \ref MGDeviations).
///
/// \tparam MetricKernel a model of `MetricKernel`, e.g. `Eigen_metric_kernel<double, 3>`.
///
/// \cgalModels `EdgeGradationLaw`
template <class MetricKernel>
class Seed_gradation_law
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
  /// `MetricKernel::Frame`.
  typedef typename MetricKernel::Frame Frame;
  /// `MetricKernel::Spectral_form`, classified and snapped.
  typedef typename MetricKernel::Spectral_form Vertex_cache;
  /// `MetricKernel::dimension`.
  static constexpr int dimension = MetricKernel::dimension;

  /// The law on the kernel `kernel`.
  explicit Seed_gradation_law(const MetricKernel& kernel = MetricKernel()) : k_(kernel) {}

  /// The kernel.
  const MetricKernel& metric_kernel() const { return k_; }

  /// `true`: on two diagonal metrics the law reduces each diagonal size as the
  /// isotropic law does, in both modes (the frames are the axes, so no
  /// direction turns), and `grade_metric_field()` may grade a diagonal field
  /// axis by axis (section \ref MGDiagonal). A law derived from this one does not inherit
  /// the declaration: the per-axis grading does not call `operator()`, so a derived law must
  /// declare the member itself to be graded that way.
  bool grades_diagonal_metrics_per_axis() const { return true; }

  /// The classified, snapped spectral form the law works with.
  Vertex_cache make_cache(const Metric& M, const Gradation_settings& settings) const
  {
    return k_.classify(k_.decompose(M), FT(settings.isotropy_tolerance));
  }

  /// Processes the edge `pq` as `EdgeGradationLaw::operator()()` describes: writes
  /// the new metric of each end it changes to `new_p` / `new_q` and returns the bits
  /// of `Edge_change` of those ends.
  template <class EdgeView, class VertexView>
  unsigned operator()(const EdgeView& edge, const VertexView& p, const VertexView& q,
                      Metric& new_p, Metric& new_q, const Gradation_settings& settings) const
  {
    const FT ctol = FT(settings.change_tolerance);
    const Vertex_cache& sp = p.cache;
    const Vertex_cache& sq = q.cache;
    // L ln(gamma0), clamped to twice the edge's largest size: a size is only
    // ever reduced to another size of the edge plus the growth, so a growth
    // beyond every size of the edge reduces nothing, clamped or not (huge
    // ratios, up to the largest finite double, give the same result as this).
    const FT growth = (std::min)(edge.length * edge.log_ratio, 2 * (std::max)(sp.sizes[0], sq.sizes[0]));

    // 1. Both isotropic: the scalar law.
    if(sp.shape == Shape_class::isotropic && sq.shape == Shape_class::isotropic) {
      FT hp = sp.sizes[0], hq = sq.sizes[0];
      unsigned changed = reduce(hp, hq, growth, ctol, p.frozen, q.frozen);
      // By default certified above the old tensor, as every change (step 7).
      const auto rebuilt = [&](FT h, const Metric& old) {
        return settings.never_coarser ? k_.intersect(k_.isotropic(h), old) : k_.isotropic(h);
      };
      if(changed & first_end_changed)
        new_p = rebuilt(hp, p.metric);
      if(changed & second_end_changed)
        new_q = rebuilt(hq, q.metric);
      return changed;
    }

    // 2. Leader: the larger aspect ratio (exact tie: the smaller number).
    const FT rp = sp.aspect_ratio(), rq = sq.aspect_ratio();
    const bool p_leads = rp > rq || (rp == rq && p.number < q.number);
    const VertexView& leader = p_leads ? p : q;
    const VertexView& follower = p_leads ? q : p;
    const Vertex_cache& sl = leader.cache;
    const Vertex_cache& sf = follower.cache;
    const FT alpha = sf.shape == Shape_class::isotropic
                       ? FT(0)
                       : k_.anisotropy_respect_ratio(sl.aspect_ratio(), sf.aspect_ratio());

    // 3-4. Paired frames and the sizes along each pair of directions.
    Frame L, F;       // column k of L is paired with column k of F
    Vector hl, hf;    // leader's and follower's size along column k
    bool spheroid_pair = false; // components: axis (column 0) and plane (columns 1, 2)
    if(sf.shape == Shape_class::isotropic) {
      // The follower takes the leader's frame (eq. 10 with alpha = 0).
      L = sl.frame;
      F = sl.frame;
      hl = sl.sizes;
      hf.setConstant(sf.sizes[0]);
    } else {
      Frame follower_paired;
      if constexpr(dimension == 3) {
        const bool l_spheroid = sl.shape == Shape_class::spheroid;
        const bool f_spheroid = sf.shape == Shape_class::spheroid;
        if(l_spheroid && f_spheroid) {
          const Vector a = sl.frame.col(sl.axis), b = sf.frame.col(sf.axis);
          if(std::abs(a.dot(b)) > std::sqrt(FT(0.5))) {
            // Axes closer than 45 degrees: only the axes are paired, the follower stays a spheroid.
            spheroid_pair = true;
            const Vector b_signed = a.dot(b) < 0 ? Vector(-b) : b;
            const Vector axis = ((1 - alpha) * a + alpha * b_signed).normalized();
            L = k_.frame_with_axis(a, 0);
            F = k_.frame_with_axis(axis, 0);
            hl = Vector(sl.sizes[sl.axis], sl.plane_size(), sl.plane_size());
            const FT plane = sf.plane_size();
            hf = Vector(k_.directional_size(sf, axis), plane, plane);
          } else {
            // 45 degrees or more: each plane is completed by the other's axis.
            const auto frames = k_.complete_spheroid_pair(a, b);
            L = frames.first;
            follower_paired = frames.second;
            hl = Vector(sl.sizes[sl.axis], sl.plane_size(), sl.plane_size());
          }
        } else if(l_spheroid) {
          // Figure 9, the spheroid leads: its plane directions come from the follower.
          int axis_column;
          L = k_.complete_spheroid_frame(sl.frame.col(sl.axis), sf.frame, &axis_column);
          follower_paired = sf.frame;
          for(int k = 0; k < dimension; ++k) {
            hl[k] = k == axis_column ? sl.sizes[sl.axis] : sl.plane_size();
            if(L.col(k).dot(follower_paired.col(k)) < 0)
              follower_paired.col(k) = -follower_paired.col(k);
          }
        } else if(f_spheroid) {
          // Figure 9, the spheroid follows.
          L = sl.frame;
          hl = sl.sizes;
          follower_paired = k_.complete_spheroid_frame(sf.frame.col(sf.axis), sl.frame);
        } else {
          L = sl.frame;
          hl = sl.sizes;
          follower_paired = k_.pair_directions(L, sf.frame);
        }
      } else {
        L = sl.frame;
        hl = sl.sizes;
        follower_paired = k_.pair_directions(L, sf.frame);
      }
      if(!spheroid_pair) {
        F = k_.blend_frames(L, follower_paired, alpha);
        for(int k = 0; k < dimension; ++k)
          hf[k] = k_.directional_size(sf, F.col(k));
      }
    }

    // 5. Reduce the larger size of each pair of directions.
    bool leader_changed = false, follower_changed = false;
    for(int k = 0; k < dimension; ++k) {
      if(spheroid_pair && k == 2) { // the plane's second direction follows the first
        hl[2] = hl[1];
        hf[2] = hf[1];
        continue;
      }
      const unsigned c = reduce(hl[k], hf[k], growth, ctol, leader.frozen, follower.frozen);
      leader_changed |= (c & first_end_changed) != 0;
      follower_changed |= (c & second_end_changed) != 0;
    }
    if(!leader_changed && !follower_changed)
      return no_change;

    // 6-7. Rebuild what was reduced; the follower in its adjusted frame, and by
    // default intersected with its previous value so that it is never coarser.
    Metric& new_leader = p_leads ? new_p : new_q;
    Metric& new_follower = p_leads ? new_q : new_p;
    if(leader_changed) {
      // The leader keeps its frame and its sizes only shrink, but the
      // rebuilt tensor is the old one only up to rounding along the sizes
      // that did not change: by default it is intersected with the old one,
      // which certifies it above it (a few units of rounding added).
      new_leader = settings.never_coarser ? k_.intersect(k_.compose(L, hl), leader.metric) : k_.compose(L, hl);
    }
    if(follower_changed) {
      new_follower = settings.never_coarser ? k_.intersect(F, hf, follower.metric) : k_.compose(F, hf);
    }
    const unsigned leader_bit = p_leads ? first_end_changed : second_end_changed;
    const unsigned follower_bit = p_leads ? second_end_changed : first_end_changed;
    return (leader_changed ? leader_bit : 0u) | (follower_changed ? follower_bit : 0u);
  }

private:
  // Step 5 on one pair of sizes: the larger is reduced to the smaller plus the
  // growth if it exceeds it by more than the change tolerance (and is not frozen).
  static unsigned reduce(FT& a, FT& b, FT growth, FT ctol, bool a_frozen, bool b_frozen)
  {
    if(a - (b + growth) > ctol * a) {
      if(a_frozen)
        return no_change;
      a = b + growth;
      return first_end_changed;
    }
    if(b - (a + growth) > ctol * b) {
      if(b_frozen)
        return no_change;
      b = a + growth;
      return second_end_changed;
    }
    return no_change;
  }

  MetricKernel k_;
};

} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_SEED_GRADATION_LAW_H
