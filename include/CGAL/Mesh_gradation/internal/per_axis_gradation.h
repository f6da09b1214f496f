// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Diagonal metric fields, graded exactly (ALGORITHM.md sections 4 and 6).
// When every tensor is diagonal in the coordinate axes and the law acts on
// diagonal tensors axis by axis as the isotropic law does (the seed law, the
// physical-space law), the law's fixed point is unique: on each axis k it is
// the scalar fixed point of the sizes h_k = 1 / sqrt(M_kk),
//
//     h_k(v) = min over u of ( h_k(u) + ln(gamma0) * dist_G(u, v) ),
//
// which the Dijkstra of exact_size_gradation.h finds exactly, each vertex
// settled once. The queue order then does not matter, and d Dijkstra runs do
// what the first-in-first-out worklist does in many passes (11 visits per
// edge on the million-vertex cube of the seed's example 1, whose slab crosses
// the fastest-varying vertex number). The result is the §6 oracle itself,
// exact to rounding: no snapping of nearly equal sizes, and only the law's
// change tolerance (a drop of at most 1e-12, relative, is not written). The
// worklist reaches the same field within its tolerances.

#ifndef CGAL_MESH_GRADATION_INTERNAL_PER_AXIS_GRADATION_H
#define CGAL_MESH_GRADATION_INTERNAL_PER_AXIS_GRADATION_H

#include <CGAL/Mesh_gradation/internal/Edge_graph.h>
#include <CGAL/Mesh_gradation/internal/exact_size_gradation.h>
#include <CGAL/Mesh_gradation/internal/parallel_gradation.h>

#include <cmath>
#include <cstddef>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_gradation {
namespace internal {

/// Whether the law's own class declares `bool grades_diagonal_metrics_per_axis() const`
/// (optional in `EdgeGradationLaw`). An inherited declaration does not count: the
/// per-axis grading never calls the law, so a derived law that changes `operator()`
/// must not be bypassed because its base said yes.
template <class Law, class = void>
struct Law_declares_per_axis : std::false_type
{};
template <class Law>
struct Law_declares_per_axis<Law, std::void_t<decltype(&Law::grades_diagonal_metrics_per_axis)> >
  : std::is_same<decltype(&Law::grades_diagonal_metrics_per_axis), bool (Law::*)() const>
{};

/// Whether the kernel has the optional `diagonal_of()` and `diagonal_metric()` of `MetricKernel`.
template <class Kernel, class = void>
struct Kernel_reads_diagonals : std::false_type
{};
template <class Kernel>
struct Kernel_reads_diagonals<
  Kernel, std::void_t<decltype(std::declval<const Kernel&>().diagonal_of(std::declval<const typename Kernel::Metric&>(),
                                                                         std::declval<typename Kernel::Vector&>())),
                      decltype(std::declval<const Kernel&>().diagonal_metric(
                        std::declval<const typename Kernel::Vector&>()))> > : std::true_type
{};

/// True if the field can be graded axis by axis: the law says it acts on
/// diagonal metrics per axis, the kernel reads diagonals in double, and every
/// value is diagonal with finite positive entries.
template <class Kernel, class Law, class Metric>
bool can_grade_per_axis(const Kernel& kernel, const Law& law, const std::vector<Metric>& values)
{
  if constexpr(Law_declares_per_axis<Law>::value && Kernel_reads_diagonals<Kernel>::value &&
               std::is_same<typename Kernel::FT, double>::value) {
    if(!law.grades_diagonal_metrics_per_axis())
      return false;
    typename Kernel::Vector lambda;
    for(const Metric& M : values) {
      if(!kernel.diagonal_of(M, lambda))
        return false;
      for(int k = 0; k < Kernel::dimension; ++k)
        if(!(lambda[k] > 0) || !std::isfinite(lambda[k]))
          return false;
    }
    return true;
  } else {
    (void)kernel;
    (void)law;
    (void)values;
    return false;
  }
}

/// Grades a diagonal field (can_grade_per_axis() true) in place: on each axis,
/// the sizes 1 / sqrt(M_kk) by the exact Dijkstra, from `seeds` (empty: every
/// vertex). Only the entries whose size dropped by more than `change_tolerance`
/// (relative) are rewritten, as 1 / h^2. Sequentially, one axis's sizes are in
/// memory at a time; with `Parallel`, the axes run at the same time and are
/// written afterwards (each one alone is deterministic: the same result).
/// Returns the edge visits: one per two arcs examined, so a full grading
/// visits each edge d times (once per axis).
template <bool Parallel, class Kernel, int D, class GrowthRate, class Metric>
std::size_t grade_per_axis(const Edge_graph<D>& graph, const Kernel& kernel, const GrowthRate& rate,
                           const std::vector<unsigned char>& frozen, const std::vector<unsigned char>& seeds,
                           double change_tolerance, std::vector<Metric>& values)
{
  if constexpr(Kernel_reads_diagonals<Kernel>::value) {
    typedef typename Kernel::Vector Vector;
    const std::size_t n = values.size();
    const auto axis_sizes = [&](int k) {
      std::vector<double> h(n);
      Vector lambda;
      for(std::size_t i = 0; i < n; ++i) {
        kernel.diagonal_of(values[i], lambda);
        h[i] = 1. / std::sqrt(lambda[k]);
      }
      return h;
    };
    // As the law's own test: a drop of at most the change tolerance is not
    // applied. Without it, the rounding of 1 / sqrt(1 / h^2) would let a
    // second grading move sizes by an ulp, and grading would not be idempotent.
    const auto write_axis = [&](int k, const std::vector<double>& h) {
      Vector lambda;
      for(std::size_t i = 0; i < n; ++i) {
        kernel.diagonal_of(values[i], lambda);
        const double before = 1. / std::sqrt(lambda[k]);
        if(before - h[i] > change_tolerance * before) {
          lambda[k] = 1. / (h[i] * h[i]);
          values[i] = kernel.diagonal_metric(lambda);
        }
      }
    };
    std::size_t arcs = 0;
    if constexpr(Parallel) {
      std::vector<std::vector<double> > h(D);
      std::size_t axis_arcs[D] = {};
      for_each_index_in_parallel(D, [&](std::size_t k) {
        h[k] = axis_sizes(int(k));
        axis_arcs[k] = grade_sizes_exactly(graph, rate, frozen, h[k], seeds);
      });
      for(int k = 0; k < D; ++k) {
        write_axis(k, h[k]);
        arcs += axis_arcs[k];
      }
    } else {
      for(int k = 0; k < D; ++k) { // one axis's sizes in memory at a time
        std::vector<double> h = axis_sizes(k);
        arcs += grade_sizes_exactly(graph, rate, frozen, h, seeds);
        write_axis(k, h);
      }
    }
    return arcs / 2;
  } else {
    (void)graph, (void)kernel, (void)rate, (void)frozen, (void)seeds, (void)change_tolerance, (void)values;
    return 0;
  }
}

} // namespace internal
} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_INTERNAL_PER_AXIS_GRADATION_H
