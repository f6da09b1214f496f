// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Baselines for the gradation benchmarks (issue 6), written plainly, on the
// same CSR snapshot (internal::Edge_graph) the package runs on, and with the
// package's own per-edge law through its public interface (EdgeGradationLaw:
// make_cache + operator()), so that every baseline applies the same rule:
//
//  (i)  the paper's algorithm (figure 11) straightforwardly: a first-in
//       first-out list of all edges, in canonical order (smaller, larger
//       vertex number); an edge is popped and untagged, the law is applied to
//       its two ends with a fresh eigen-decomposition (make_cache) of both
//       tensors at every visit, nothing cached; when an end changes, its
//       incident edges that are not already in the list are appended; until
//       the list is empty.  Scalar version: the same list with
//       h_q = min(h_q, h_p + L ln gamma0) both ways.
//  (ii) Jacobi sweeps to convergence (the scheme of Omega_h and tucanos):
//       each sweep computes every vertex's new value from the OLD values of
//       its neighbours, then swaps old and new; until a sweep changes no
//       vertex, or a sweep cap.  Tensors: the vertex's own value is graded
//       against each neighbour's old value in turn with the same per-edge law,
//       the neighbour being passed as frozen (so only the vertex can change);
//       the decompositions of the old values are made once per sweep, that of
//       the vertex's running value again after each change.  Scalars:
//       h_new(v) = min(h_old(v), min_u h_old(u) + L ln gamma0).
//
// Unlike the package's traversal, (i) has no test for a "stalled" edge (a law
// result equal to the current value bit for bit, which the package counts as no
// change): on a field where that happens (i) revisits the edge until its cap.
//
// Change tests: tensors use the law's own (relative change tolerance 1e-12,
// Gradation_settings::change_tolerance); scalars a strict decrease, as the
// package's Dijkstra, so that all three reach the same floating-point fixed
// point.

#ifndef MESH_GRADATION_BENCHMARK_BASELINES_H
#define MESH_GRADATION_BENCHMARK_BASELINES_H

#include <CGAL/Mesh_gradation/Edge_law_interface.h>
#include <CGAL/Mesh_gradation/internal/Edge_graph.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace baseline {

using CGAL::Mesh_gradation::Edge_view;
using CGAL::Mesh_gradation::first_end_changed;
using CGAL::Mesh_gradation::Gradation_settings;
using CGAL::Mesh_gradation::second_end_changed;
using CGAL::Mesh_gradation::Vertex_view;
using CGAL::Mesh_gradation::internal::Edge_graph;

/// The edges of a snapshot, in canonical order, and the edge of every arc.
/// Built once per mesh (not part of the baselines' timed runs).
struct Edge_list
{
  std::vector<std::uint32_t> first, second; // first < second
  std::vector<double> length;
  std::vector<std::uint32_t> arc_edge; // the edge of each arc (the CSR holds both directions)

  template <int D>
  explicit Edge_list(const Edge_graph<D>& g)
  {
    const std::size_t n = g.number_of_vertices();
    arc_edge.assign(g.number_of_arcs(), 0);
    for(std::size_t u = 0; u < n; ++u)
      for(std::size_t a = g.row_begin[u]; a < g.row_begin[u + 1]; ++a)
        if(u < g.arc_target[a]) {
          arc_edge[a] = std::uint32_t(first.size());
          first.push_back(std::uint32_t(u));
          second.push_back(g.arc_target[a]);
          length.push_back(g.length(u, g.arc_target[a]));
        }
    // The reverse arc v -> u (u < v): find v in u's sorted row.
    for(std::size_t v = 0; v < n; ++v)
      for(std::size_t a = g.row_begin[v]; a < g.row_begin[v + 1]; ++a) {
        const std::uint32_t u = g.arc_target[a];
        if(u < v) {
          const auto b = g.arc_target.begin() + std::ptrdiff_t(g.row_begin[u]);
          const auto e = g.arc_target.begin() + std::ptrdiff_t(g.row_begin[u + 1]);
          arc_edge[a] = arc_edge[std::size_t(std::lower_bound(b, e, std::uint32_t(v)) - g.arc_target.begin())];
        }
      }
  }
  std::size_t size() const { return first.size(); }
};

/// First-in-first-out list of edge numbers, each edge at most once (O(1) tag).
class Fifo
{
public:
  explicit Fifo(std::size_t m) : ring_(m), queued_(m, 1), count_(m)
  {
    for(std::size_t e = 0; e < m; ++e)
      ring_[e] = std::uint32_t(e);
  }
  bool empty() const { return count_ == 0; }
  std::uint32_t pop() // untags the edge: it may be queued again while processed
  {
    const std::uint32_t e = ring_[head_];
    head_ = head_ + 1 == ring_.size() ? 0 : head_ + 1;
    --count_;
    queued_[e] = 0;
    return e;
  }
  void push(std::uint32_t e)
  {
    if(queued_[e])
      return;
    queued_[e] = 1;
    const std::size_t tail = head_ + count_;
    ring_[tail >= ring_.size() ? tail - ring_.size() : tail] = e;
    ++count_;
  }

private:
  std::vector<std::uint32_t> ring_;
  std::vector<unsigned char> queued_;
  std::size_t head_ = 0, count_;
};

struct Result
{
  std::size_t edge_visits = 0; // (i): edges popped; (ii): law applications / arc relaxations
  std::size_t sweeps = 0;      // (ii) only; the last sweep is the one that changed nothing
  std::size_t changes = 0;     // new values computed (each a rebuilt tensor, for tensors)
  bool converged = true;
};

template <int D>
void push_edges_of(const Edge_graph<D>& g, const Edge_list& edges, std::uint32_t v, Fifo& list)
{
  for(std::size_t a = g.row_begin[v]; a < g.row_begin[v + 1]; ++a)
    list.push(edges.arc_edge[a]);
}

// ---------------------------------------------------------------------------
// (i) The paper's first-in-first-out edge list.

/// Tensors: `law` is a model of EdgeGradationLaw (e.g. Seed_gradation_law);
/// uniform ratio, nothing frozen. Stops after `maximum_visits` edge visits.
template <class Law, int D>
Result fifo_metric(const Edge_graph<D>& g, const Edge_list& edges, const Law& law,
                   const Gradation_settings& settings, double log_ratio,
                   std::vector<typename Law::Metric>& values, std::size_t maximum_visits)
{
  typedef typename Law::FT FT;
  typedef typename Law::Vector Vector;
  typedef typename Law::Metric Metric;
  typedef typename Law::Vertex_cache Cache;
  Result result;
  if(edges.size() == 0)
    return result;
  Fifo list(edges.size());
  Metric new_p = values[0], new_q = values[0];
  while(!list.empty()) {
    if(result.edge_visits == maximum_visits) {
      result.converged = false;
      break;
    }
    const std::uint32_t e = list.pop();
    ++result.edge_visits;
    const std::uint32_t p = edges.first[e], q = edges.second[e];
    Edge_view<FT, Vector> view{FT(edges.length[e]), FT(log_ratio), Vector()};
    for(int i = 0; i < D; ++i)
      view.vector[i] = FT(g.position[q][std::size_t(i)] - g.position[p][std::size_t(i)]);
    // The eigen-decomposition of both ends, at every visit.
    const Cache cp = law.make_cache(values[p], settings);
    const Cache cq = law.make_cache(values[q], settings);
    const unsigned outcome = law(view, Vertex_view<Metric, Cache>{values[p], cp, p, false},
                                 Vertex_view<Metric, Cache>{values[q], cq, q, false}, new_p, new_q, settings);
    if(outcome & first_end_changed) {
      values[p] = new_p;
      ++result.changes;
      push_edges_of(g, edges, p, list);
    }
    if(outcome & second_end_changed) {
      values[q] = new_q;
      ++result.changes;
      push_edges_of(g, edges, q, list);
    }
  }
  return result;
}

/// Scalars: h_q = min(h_q, h_p + L ln gamma0), both ways.
template <int D>
Result fifo_size(const Edge_graph<D>& g, const Edge_list& edges, double log_ratio, std::vector<double>& h)
{
  Result result;
  if(edges.size() == 0)
    return result;
  Fifo list(edges.size());
  while(!list.empty()) {
    const std::uint32_t e = list.pop();
    ++result.edge_visits;
    const std::uint32_t p = edges.first[e], q = edges.second[e];
    const double c = edges.length[e] * log_ratio;
    if(h[q] + c < h[p]) {
      h[p] = h[q] + c;
      ++result.changes;
      push_edges_of(g, edges, p, list);
    } else if(h[p] + c < h[q]) {
      h[q] = h[p] + c;
      ++result.changes;
      push_edges_of(g, edges, q, list);
    }
  }
  return result;
}

// ---------------------------------------------------------------------------
// (ii) Jacobi sweeps.

/// Tensors: each sweep grades every vertex against the old values of its
/// neighbours (the per-edge law, the neighbour frozen), then swaps.
template <class Law, int D>
Result jacobi_metric(const Edge_graph<D>& g, const Law& law, const Gradation_settings& settings,
                     double log_ratio, std::vector<typename Law::Metric>& values, std::size_t maximum_sweeps)
{
  typedef typename Law::FT FT;
  typedef typename Law::Vector Vector;
  typedef typename Law::Metric Metric;
  typedef typename Law::Vertex_cache Cache;
  typedef Vertex_view<Metric, Cache> View;
  const std::size_t n = g.number_of_vertices();
  Result result;
  result.converged = false;
  if(n == 0)
    return result;
  std::vector<Metric> next(values);
  std::vector<Cache> old_cache(n);
  Metric new_v = values[0], unused = values[0];
  while(result.sweeps < maximum_sweeps) {
    ++result.sweeps;
    for(std::size_t v = 0; v < n; ++v)
      old_cache[v] = law.make_cache(values[v], settings);
    std::size_t changed = 0;
    for(std::size_t v = 0; v < n; ++v) {
      Metric current = values[v];
      Cache current_cache = old_cache[v];
      bool v_changed = false;
      for(std::size_t a = g.row_begin[v]; a < g.row_begin[v + 1]; ++a) {
        const std::uint32_t u = g.arc_target[a];
        Edge_view<FT, Vector> view{FT(g.length(v, u)), FT(log_ratio), Vector()};
        for(int i = 0; i < D; ++i)
          view.vector[i] = FT(g.position[u][std::size_t(i)] - g.position[v][std::size_t(i)]);
        ++result.edge_visits;
        const unsigned outcome = law(view, View{current, current_cache, v, false},
                                     View{values[u], old_cache[u], u, true}, new_v, unused, settings);
        if(outcome & first_end_changed) {
          current = new_v;
          current_cache = law.make_cache(current, settings);
          v_changed = true;
          ++result.changes;
        }
      }
      next[v] = current;
      changed += v_changed ? 1 : 0;
    }
    values.swap(next);
    if(changed == 0) {
      result.converged = true;
      break;
    }
  }
  return result;
}

/// Scalars: h_new(v) = min(h_old(v), min_u h_old(u) + L ln gamma0).
template <int D>
Result jacobi_size(const Edge_graph<D>& g, double log_ratio, std::vector<double>& h, std::size_t maximum_sweeps)
{
  const std::size_t n = g.number_of_vertices();
  Result result;
  result.converged = false;
  std::vector<double> next(h);
  // The lengths once, not at every sweep (the snapshot does not store them).
  std::vector<double> length(g.number_of_arcs());
  for(std::size_t v = 0; v < n; ++v)
    for(std::size_t a = g.row_begin[v]; a < g.row_begin[v + 1]; ++a)
      length[a] = g.length(v, g.arc_target[a]);
  while(result.sweeps < maximum_sweeps) {
    ++result.sweeps;
    std::size_t changed = 0;
    for(std::size_t v = 0; v < n; ++v) {
      double best = h[v];
      for(std::size_t a = g.row_begin[v]; a < g.row_begin[v + 1]; ++a) {
        const double candidate = h[g.arc_target[a]] + length[a] * log_ratio;
        if(candidate < best)
          best = candidate;
      }
      result.edge_visits += g.row_begin[v + 1] - g.row_begin[v];
      next[v] = best;
      changed += best < h[v] ? 1 : 0;
      result.changes += best < h[v] ? 1 : 0;
    }
    h.swap(next);
    if(changed == 0) {
      result.converged = true;
      break;
    }
  }
  return result;
}

} // namespace baseline

#endif // MESH_GRADATION_BENCHMARK_BASELINES_H
