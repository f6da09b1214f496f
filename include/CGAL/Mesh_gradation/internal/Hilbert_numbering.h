// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The vertices of a snapshot along a Hilbert curve of their points, the
// numbering the tensor traversal runs on (user manual, section MGTraversal):
// the order no longer depends on the mesh's history of insertions, and
// neighbours in space are neighbours in memory.
//
// CGAL::hilbert_sort (median policy) sorts vertex numbers through traits
// whose comparisons break a tie of one coordinate by the next ones, then by a
// tie-break number: a strict total order, so that the median splits, and the
// whole order, depend on the (point, number) pairs only, never on the order
// in which the numbers are listed.

#ifndef CGAL_MESH_GRADATION_INTERNAL_HILBERT_NUMBERING_H
#define CGAL_MESH_GRADATION_INTERNAL_HILBERT_NUMBERING_H

#include <CGAL/Hilbert_policy_tags.h>
#include <CGAL/hilbert_sort.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <vector>

namespace CGAL {
namespace Mesh_gradation {
namespace internal {

/// Spatial-sort traits over vertex numbers: a number stands for its point.
/// `Positions` is indexable by number and gives `std::array<double, d>`;
/// `Tie_breaks` is indexable by number and gives distinct integers.
template <int Dimension, class Positions, class Tie_breaks>
class Hilbert_numbering_traits
{
public:
  typedef std::uint32_t Point_2;
  typedef std::uint32_t Point_3;

  Hilbert_numbering_traits(const Positions& position, const Tie_breaks& tie) : position_(&position), tie_(&tie) {}

  /// Lexicographic from `Axis`: this coordinate, the next ones (cyclically), then the tie-break.
  template <int Axis>
  struct Less
  {
    const Hilbert_numbering_traits* traits;
    bool operator()(std::uint32_t u, std::uint32_t v) const
    {
      const auto& p = (*traits->position_)[u];
      const auto& q = (*traits->position_)[v];
      for(int k = 0; k < Dimension; ++k) {
        const std::size_t i = std::size_t((Axis + k) % Dimension);
        if(p[i] != q[i])
          return p[i] < q[i];
      }
      return (*traits->tie_)[u] < (*traits->tie_)[v];
    }
  };
  typedef Less<0> Less_x_2;
  typedef Less<1> Less_y_2;
  typedef Less<0> Less_x_3;
  typedef Less<1> Less_y_3;
  typedef Less<2> Less_z_3;

  Less_x_2 less_x_2_object() const { return Less_x_2{this}; }
  Less_y_2 less_y_2_object() const { return Less_y_2{this}; }
  Less_x_3 less_x_3_object() const { return Less_x_3{this}; }
  Less_y_3 less_y_3_object() const { return Less_y_3{this}; }
  Less_z_3 less_z_3_object() const { return Less_z_3{this}; }

private:
  const Positions* position_;
  const Tie_breaks* tie_;
};

/// The vertex numbers 0..n-1 in the order of a Hilbert curve of `position`
/// (2D or 3D), ties of equal points broken by `tie`.
template <int Dimension, class Positions, class Tie_breaks>
std::vector<std::uint32_t> hilbert_order(const Positions& position, const Tie_breaks& tie)
{
  static_assert(Dimension == 2 || Dimension == 3, "hilbert_order: 2D or 3D points");
  std::vector<std::uint32_t> order(position.size());
  std::iota(order.begin(), order.end(), std::uint32_t(0));
  typedef Hilbert_numbering_traits<Dimension, Positions, Tie_breaks> Traits;
  const Traits traits(position, tie);
  // Called without hilbert_sort()'s shuffle: the order is the same either
  // way (a strict total order), and the shuffle would cost a pass.
  if constexpr(Dimension == 2) {
    const CGAL::Hilbert_sort_2<Traits, CGAL::Hilbert_sort_median_policy, CGAL::Sequential_tag> sort(traits);
    sort(order.begin(), order.end());
  } else {
    const CGAL::Hilbert_sort_3<Traits, CGAL::Hilbert_sort_median_policy, CGAL::Sequential_tag> sort(traits);
    sort(order.begin(), order.end());
  }
  return order;
}

} // namespace internal
} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_INTERNAL_HILBERT_NUMBERING_H
