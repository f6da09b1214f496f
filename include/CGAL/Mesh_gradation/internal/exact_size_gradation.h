// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Exact isotropic gradation (ALGORITHM.md section 4). The per-edge law
// h_p = min(h_p, h_q + L ln(gamma0)) has a unique fixed point,
//
//     h(v) = min over u of ( h0(u) + ln(gamma0) * dist_G(u, v) ),
//
// the shortest-path distance from a set of sources that all start with their
// own size: one multi-source Dijkstra settles each vertex once, where the
// paper's repeated edge list needs many passes. Frozen vertices keep their
// size and still act as sources, and nothing propagates *through* them, which
// is exactly the fixed point of the per-edge law with their sizes held.

#ifndef CGAL_MESH_GRADATION_INTERNAL_EXACT_SIZE_GRADATION_H
#define CGAL_MESH_GRADATION_INTERNAL_EXACT_SIZE_GRADATION_H

#include <CGAL/Mesh_gradation/internal/Edge_graph.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_gradation {
namespace internal {

/// The same ln(gamma0) on every edge.
struct Uniform_growth_rate
{
  double log_ratio;
  double operator()(std::uint32_t, std::uint32_t) const { return log_ratio; }
};

/// Per-vertex ratios: an edge grows at the slower rate of its two ends, so the
/// bound of each end holds on every edge it touches.
struct Vertex_growth_rate
{
  const std::vector<double>* log_ratio;
  double operator()(std::uint32_t u, std::uint32_t v) const
  {
    return (std::min)((*log_ratio)[u], (*log_ratio)[v]);
  }
};

/// Grades `h` in place; `frozen` is empty or holds one flag per vertex.
/// Returns the number of arcs examined (each edge once from each end).
template <int Dimension, class GrowthRate>
std::size_t grade_sizes_exactly(const Edge_graph<Dimension>& graph, const GrowthRate& rate,
                                const std::vector<unsigned char>& frozen, std::vector<double>& h)
{
  typedef std::uint32_t Id;
  typedef std::pair<double, Id> Entry;
  const std::size_t n = graph.number_of_vertices();

  std::vector<Entry> heap;
  heap.reserve(n + n / 2);
  for(std::size_t i = 0; i < n; ++i)
    heap.emplace_back(h[i], Id(i));
  const auto later = std::greater<Entry>();
  std::make_heap(heap.begin(), heap.end(), later);

  std::size_t visits = 0;
  const std::size_t* row = graph.row_begin.data();
  const Id* target = graph.arc_target.data();
  const double* length = graph.arc_length.data();
  const bool has_frozen = !frozen.empty();
  while(!heap.empty()) {
    std::pop_heap(heap.begin(), heap.end(), later);
    const Entry top = heap.back();
    heap.pop_back();
    const Id u = top.second;
    const double hu = top.first;
    if(hu != h[u])
      continue; // superseded by a smaller size pushed later
    visits += row[u + 1] - row[u];
    for(std::size_t a = row[u]; a < row[u + 1]; ++a) {
      const Id v = target[a];
      const double candidate = hu + length[a] * rate(u, v);
      if(candidate < h[v] && !(has_frozen && frozen[v])) {
        h[v] = candidate;
        heap.emplace_back(candidate, v);
        std::push_heap(heap.begin(), heap.end(), later);
      }
    }
  }
  return visits;
}

} // namespace internal
} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_INTERNAL_EXACT_SIZE_GRADATION_H
