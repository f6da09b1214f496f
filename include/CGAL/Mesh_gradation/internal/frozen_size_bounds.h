// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Required sizes that propagate both ways (MMG's -hgradreq), for scalar
// fields: with beta_f = ln(gamma_f), every vertex v that is not frozen is
// brought into
//     [ max_f (h_f - beta_f d(f, v)),  min_f (h_f + beta_f d(f, v)) ]
// over the frozen vertices f, d the graph distance along paths that do not
// pass through another frozen vertex. Where the two bounds cross (frozen sizes
// that are themselves steeper than gamma_f), the upper one wins: finer is the
// safe side. Both bounds are multi-source shortest paths, so the Dijkstra of
// the gradation computes them: the lower one on keys H - h_f >= 0, H the
// largest frozen size.

#ifndef CGAL_MESH_GRADATION_INTERNAL_FROZEN_SIZE_BOUNDS_H
#define CGAL_MESH_GRADATION_INTERNAL_FROZEN_SIZE_BOUNDS_H

#include <CGAL/Mesh_gradation/internal/Edge_graph.h>
#include <CGAL/Mesh_gradation/internal/exact_size_gradation.h>

#include <algorithm>
#include <limits>
#include <vector>

namespace CGAL {
namespace Mesh_gradation {
namespace internal {

template <int Dimension>
void bound_by_frozen_sizes(const Edge_graph<Dimension>& g, const std::vector<unsigned char>& frozen,
                           double log_ratio, std::vector<double>& h)
{
  const std::size_t n = h.size();
  if(frozen.empty() || std::find(frozen.begin(), frozen.end(), 1) == frozen.end())
    return;
  // "No bound yet": the largest finite double, a valid key of the queue.
  const double none = (std::numeric_limits<double>::max)();
  double largest = 0;
  for(std::size_t i = 0; i < n; ++i)
    if(frozen[i])
      largest = (std::max)(largest, h[i]);
  std::vector<double> upper(n, none), lower_key(n, none);
  for(std::size_t i = 0; i < n; ++i)
    if(frozen[i]) {
      upper[i] = h[i];
      lower_key[i] = largest - h[i];
    }
  const Uniform_growth_rate rate{log_ratio};
  grade_sizes_exactly(g, rate, frozen, upper, frozen);
  grade_sizes_exactly(g, rate, frozen, lower_key, frozen);
  for(std::size_t i = 0; i < n; ++i) {
    if(frozen[i])
      continue;
    if(lower_key[i] != none) {
      const double lower = largest - lower_key[i];
      h[i] = (std::max)(h[i], lower);
    }
    h[i] = (std::min)(h[i], upper[i]);
  }
}

} // namespace internal
} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_INTERNAL_FROZEN_SIZE_BOUNDS_H
