// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Diagonal metric fields, graded exactly (the manual, section MGDiagonal).
// When every tensor is diagonal in the coordinate axes and the law acts on
// diagonal tensors axis by axis as the isotropic law does (the seed law, the
// physical-space law), the law's fixed point is unique: on each axis k it is
// the scalar fixed point of the sizes h_k = 1 / sqrt(M_kk),
//
//     h_k(v) = min over u of ( h_k(u) + ln(gamma0) * dist_G(u, v) ),
//
// which the Dijkstra of exact_size_gradation.h finds exactly, each vertex
// settled once. The queue order then does not matter, and d Dijkstra runs do
// what the first-in-first-out worklist does in many passes (many visits per
// edge where a slab of small sizes crosses the fastest-varying vertex number,
// as in the seed's example 1 on a cube). The result is the §6 oracle itself,
// exact to rounding: no snapping of nearly equal sizes, and only the law's
// change tolerance (a drop of at most 1e-12, relative, is not written). The
// worklist reaches the same field within its tolerances. The field is held as
// its d sizes per vertex (Axis_sizes), not as d x d tensors.

#ifndef CGAL_MESH_GRADATION_INTERNAL_PER_AXIS_GRADATION_H
#define CGAL_MESH_GRADATION_INTERNAL_PER_AXIS_GRADATION_H

#include <CGAL/Mesh_gradation/internal/Edge_graph.h>
#include <CGAL/Mesh_gradation/internal/exact_size_gradation.h>
#include <CGAL/Mesh_gradation/internal/Large_vector.h>
#include <CGAL/Mesh_gradation/internal/parallel_for.h>
#include <CGAL/Mesh_gradation/internal/parallel_gradation.h>

#include <array>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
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

/// True if the law says it acts on diagonal metrics axis by axis and the
/// kernel reads diagonals in double: a field whose tensors are all diagonal,
/// with finite positive entries, can then be graded axis by axis.
template <class Kernel, class Law>
bool law_grades_per_axis(const Kernel&, const Law& law)
{
  if constexpr(Law_declares_per_axis<Law>::value && Kernel_reads_diagonals<Kernel>::value &&
               std::is_same<typename Kernel::FT, double>::value)
    return law.grades_diagonal_metrics_per_axis();
  else {
    (void)law;
    return false;
  }
}

/// A diagonal field as the sizes along each axis, size[k][i] = 1 / sqrt(M_kk)
/// of vertex i: d doubles per vertex, where the tensors take d^2.
template <int D>
struct Axis_sizes
{
  std::array<Large_vector<double>, D> size;

  /// Room for the sizes of n vertices, to be written by set(), which several
  /// threads may call at once for different vertices: every vertex must be
  /// set() before the sizes are read.
  void resize(std::size_t n)
  {
    for(int k = 0; k < D; ++k)
      size[k].resize(n);
  }

  /// Writes the sizes of `M` as those of vertex i if `M` is diagonal with
  /// finite positive entries; false (and nothing written) otherwise.
  template <class Kernel, class Metric>
  bool set(std::size_t i, const Kernel& kernel, const Metric& M)
  {
    std::array<double, D> h;
    if(!sizes_of(kernel, M, h))
      return false;
    for(int k = 0; k < D; ++k)
      size[k][i] = h[k];
    return true;
  }

  /// Whether the graded metric of vertex i is finite.
  bool finite_metric(std::size_t i) const
  {
    for(int k = 0; k < D; ++k)
      if(!std::isfinite(1. / (size[k][i] * size[k][i])))
        return false;
    return true;
  }

  /// The graded metric of vertex i, whose input metric is `input`: an entry is
  /// rewritten, as 1 / h^2, only where the size dropped by more than
  /// `change_tolerance` (relative), as the law's own test does. Without it,
  /// the rounding of 1 / sqrt(1 / h^2) would let a second grading move sizes
  /// by an ulp, and grading would not be idempotent.
  template <class Kernel, class Metric>
  Metric graded_metric(const Kernel& kernel, const Metric& input, std::size_t i, double change_tolerance) const
  {
    if constexpr(Kernel_reads_diagonals<Kernel>::value) {
      typename Kernel::Vector lambda;
      kernel.diagonal_of(input, lambda);
      for(int k = 0; k < D; ++k) {
        const double before = 1. / std::sqrt(lambda[k]), h = size[k][i];
        if(before - h > change_tolerance * before)
          lambda[k] = 1. / (h * h);
      }
      return kernel.diagonal_metric(lambda);
    } else {
      (void)kernel, (void)i, (void)change_tolerance;
      return input; // never called: set() accepted no vertex
    }
  }

  static constexpr std::size_t none = std::size_t(-1);

  /// The sizes of `M` if it is diagonal with finite positive entries; false otherwise.
  template <class Kernel, class Metric>
  static bool sizes_of(const Kernel& kernel, const Metric& M, std::array<double, D>& h)
  {
    if constexpr(Kernel_reads_diagonals<Kernel>::value) {
      typename Kernel::Vector lambda;
      if(!kernel.diagonal_of(M, lambda))
        return false;
      for(int k = 0; k < D; ++k)
        if(!(lambda[k] > 0) || !std::isfinite(lambda[k]))
          return false;
      for(int k = 0; k < D; ++k)
        h[std::size_t(k)] = 1. / std::sqrt(lambda[k]);
      return true;
    } else {
      (void)kernel, (void)M, (void)h;
      return false;
    }
  }
};

/// Whether the Dijkstra from `seeds` (empty: every vertex) would lower a size
/// of `h`: whether some arc (u, v) from a seed to a vertex not frozen breaks
/// the law, by the Dijkstra's own test (offered_size() < h(v)). If
/// none does, the seeds, settled first, lower no size, and the Dijkstra
/// stops there: the sizes are graded already. One pass over the arcs (on
/// several threads with `Parallel`) that stops at the first arc found.
/// `checked` receives the arcs examined if none is found (all the seeds'
/// arcs, whatever the threads), else 0, so that visits stay deterministic:
/// the Dijkstra then counts its own, and the arcs checked before the first
/// one found are not counted.
template <bool Parallel, int D, class GrowthRate, class Sizes>
bool some_arc_breaks_the_law(const Edge_graph<D>& graph, const GrowthRate& rate,
                             const std::vector<unsigned char>& frozen, const Sizes& h,
                             const std::vector<unsigned char>& seeds, std::size_t& checked)
{
  const std::size_t n = graph.number_of_vertices();
  std::atomic<bool> found(false);
  std::atomic<std::size_t> arcs(0);
  for_each_range<Parallel>(n, [&](std::size_t begin, std::size_t end) {
    std::size_t mine = 0;
    for(std::size_t u = begin; u < end && !found.load(std::memory_order_relaxed); ++u) {
      if(!seeds.empty() && !seeds[u])
        continue;
      const double hu = h[u];
      const std::size_t first = graph.row_begin[u], last = graph.row_begin[u + 1];
      mine += last - first;
      for(std::size_t a = first; a < last; ++a) {
        const std::uint32_t v = graph.arc_target[a];
        if(hu < h[v] && (frozen.empty() || !frozen[v]) &&
           offered_size(hu, graph.length(u, v), rate(std::uint32_t(u), v)) < h[v]) {
          found.store(true, std::memory_order_relaxed);
          break;
        }
      }
    }
    arcs += mine;
  });
  checked = found ? 0 : arcs.load();
  return found;
}

/// Grades a diagonal field in place: on each axis, the sizes by the exact
/// Dijkstra, from `seeds` (empty: every vertex). An axis on which no arc
/// breaks the law is left as it is: the check is one pass over the arcs,
/// cheaper than a Dijkstra on an axis that needs none (example 1's y-axis,
/// the same size everywhere), and it stops early on the others. With `Parallel`, the other axes are
/// graded on the `blocks` of the parallel snapshot (a sequential grading does
/// not use them):
///  - where the graph's own numbering follows the blocks, an axis is graded
///    by the parallel Dijkstra (the blocks' smaller working sets stay in
///    cache), unless its smallest sizes lie in few blocks: such axes are
///    graded by the sequential Dijkstra, one after the other, beside the
///    others (a front from few blocks crosses the rest one round at a time,
///    so that more threads would not make it faster; on a cube, the
///    example-1 field's z-axis);
///  - elsewhere (the snapshot renumbered the vertices block after block), the
///    axes are graded at the same time. When they share out evenly over the
///    threads (example 1's x and z on two), each takes the sequential Dijkstra
///    on one thread (this assumes the axes left cost about the same: an axis
///    that breaks the law at a few vertices only would leave its thread idle
///    beside a heavy one); otherwise each takes the parallel Dijkstra on two
///    halves (the blocks merged), so that one heavy axis can use two threads.
///    The first way is preferred where it applies because the halves examine
///    more arcs than one sequential Dijkstra, and the 16 blocks more still:
///    the edges of such meshes reach further across the slabs (about half of
///    a random Delaunay mesh's vertices lie on the seams of 16 slabs).
/// Every way gives the sequential sizes bit for bit.
/// Returns the edge visits: one per two arcs examined, so a full sequential
/// grading visits each edge d times (once per axis, by the check or the Dijkstra).
template <bool Parallel, int D, class GrowthRate>
std::size_t grade_per_axis(const Edge_graph<D>& graph, const Vertex_blocks& blocks, const GrowthRate& rate,
                           const std::vector<unsigned char>& frozen, const std::vector<unsigned char>& seeds,
                           Axis_sizes<D>& field)
{
  std::array<std::size_t, D> arcs{};
  std::vector<std::size_t> to_grade;
  for(std::size_t k = 0; k < D; ++k)
    if(some_arc_breaks_the_law<Parallel>(graph, rate, frozen, field.size[k], seeds, arcs[k]))
      to_grade.push_back(k);
  const auto grade_axis = [&](std::size_t k) {
    arcs[k] = grade_sizes_exactly(graph, rate, frozen, field.size[k], seeds);
  };
  if constexpr(Parallel) {
    if(to_grade.empty()) {
      // graded already: nothing to set up
    } else if(blocks.numbering_follows_blocks() && !blocks.renumbered()) {
      const Parallel_size_grading<D> grade_in_parallel(graph, blocks);
      std::vector<std::size_t> spread, crossing;
      for(const std::size_t k : to_grade)
        (blocks.smallest_sizes_in_few_blocks(field.size[k]) ? crossing : spread).push_back(k);
      invoke_in_parallel(
        [&] {
          for(const std::size_t k : spread)
            arcs[k] = grade_in_parallel(rate, frozen, field.size[k], seeds);
        },
        [&] {
          for(const std::size_t k : crossing)
            grade_axis(k);
        });
    } else if(to_grade.size() % number_of_threads() == 0) {
      for_each_index_in_parallel(to_grade.size(), [&](std::size_t i) { grade_axis(to_grade[i]); });
    } else {
      const Vertex_blocks halves = blocks.merged(2);
      const Parallel_size_grading<D> grade_in_halves(graph, halves);
      for_each_index_in_parallel(to_grade.size(), [&](std::size_t i) {
        arcs[to_grade[i]] = grade_in_halves(rate, frozen, field.size[to_grade[i]], seeds);
      });
    }
  } else {
    (void)blocks;
    for(const std::size_t k : to_grade)
      grade_axis(k);
  }
  std::size_t total = 0;
  for(const std::size_t a : arcs)
    total += a;
  return total / 2;
}

} // namespace internal
} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_INTERNAL_PER_AXIS_GRADATION_H
