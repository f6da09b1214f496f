// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The traversal of the seed paper's figure 11, as corrected by the
// specification (the manual, section MGTraversal), for any per-edge law:
//  - the queue starts with every edge sorted by (smaller, larger) vertex number,
//  - first in, first out; each edge at most once in the queue (an O(1) tag),
//  - an edge is untagged *before* it is processed, so that an edge whose
//    processing changes one of its own ends is queued again like the others,
//  - when a vertex changes, its edges are queued in the order of their other
//    end's number; the edge's smaller end first,
//  - each vertex's decomposition is cached and recomputed only when it changes,
//  - a cap on edge visits stops a run that would not end.
// Since the order is fixed by vertex numbers only, the same input gives the
// same output bit for bit, whatever the memory layout of the mesh.

#ifndef CGAL_MESH_GRADATION_INTERNAL_WORKLIST_GRADATION_H
#define CGAL_MESH_GRADATION_INTERNAL_WORKLIST_GRADATION_H

#include <CGAL/Mesh_gradation/Edge_law_interface.h>
#include <CGAL/Mesh_gradation/internal/Edge_flags.h>
#include <CGAL/Mesh_gradation/internal/Edge_graph.h>
#include <CGAL/Mesh_gradation/internal/Edge_table.h>
#include <CGAL/Mesh_gradation/internal/huge_pages.h>

#include <CGAL/assertions.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Mesh_gradation {
namespace internal {

struct Worklist_result
{
  bool converged = true;
  std::size_t edge_visits = 0;
  std::size_t stalled_edges = 0;
};

/// What a run keeps per vertex and per edge. A parallel run (`Concurrent`)
/// shares it between scopes that touch disjoint vertices and edges.
template <class Law, bool Concurrent = false>
struct Worklist_state
{
  std::vector<typename Law::Vertex_cache> cache; // decomposition of each vertex
  std::vector<unsigned char> cached;             // whether it is made yet
  Edge_flags<Concurrent> flags;                  // queued and stalled, per edge name

  Worklist_state(std::size_t n, std::size_t name_bound) : flags(name_bound)
  {
    reserve_on_huge_pages(cache, n);
    cache.resize(n);
    assign_on_huge_pages(cached, n, static_cast<unsigned char>(0));
  }
};

/// Runs the first-in, first-out queue whose `count` first entries of `ring`
/// are queued (flagged in `state.flags`), to the end or to the cap:
/// only edges (u, v) that `in_scope(u, v)` accepts are queued again, `ring` has room for
/// all of them, and `on_change(v)` is told of every vertex that changes.
/// Adds the edge visits to `visits`; returns false if the cap stopped it.
template <class Law, bool Concurrent, int Dimension, class GrowthRate, class InScope, class OnChange,
          class Progress>
bool run_queue(const Edge_graph<Dimension>& g, const Edge_table& edges, const Law& law,
               const Gradation_settings& settings, const GrowthRate& rate,
               const std::vector<unsigned char>& frozen, std::vector<typename Law::Metric>& values,
               Worklist_state<Law, Concurrent>& state, std::vector<std::uint32_t>& ring, std::size_t count,
               const InScope& in_scope, const OnChange& on_change, std::size_t maximum_visits,
               std::size_t& visits, Progress&& on_progress)
{
  typedef typename Law::Metric Metric;
  typedef typename Law::Vertex_cache Cache;
  typedef typename Law::Vector Vector;
  typedef typename Law::FT FT;
  const std::size_t capacity = ring.size();
  if(count == 0)
    return true;
  CGAL_precondition(count <= capacity);
  std::vector<Cache>& cache = state.cache;
  std::vector<unsigned char>& cached = state.cached;
  Edge_flags<Concurrent>& flags = state.flags;

  // Decompositions are made when a vertex is first met: a local regrading
  // touches few vertices.
  const auto cache_of = [&](std::uint32_t v) -> const Cache& {
    if(!cached[v]) {
      cache[v] = law.make_cache(values[v], settings);
      cached[v] = 1;
    }
    return cache[v];
  };

  // A ring buffer holds each edge at most once.
  // (Wrap-around by comparison: a division per push and pop costs more than the test.)
  std::size_t head = 0, tail = count == capacity ? 0 : count;
  const auto enqueue_edges_of = [&](std::uint32_t w) {
    edges.for_each_edge_of(w, [&](std::uint32_t e, std::uint32_t v) {
      if(in_scope(w, v) && !flags.queued(e)) { // scope first: other threads own the other edges
        flags.queue(e);
        ring[tail] = e;
        if(++tail == capacity)
          tail = 0;
        ++count;
      }
    });
  };

  // (Initialized from a vertex of the scope: other threads own the others.)
  Metric new_p = values[edges.first(ring[0])], new_q = new_p;
  std::size_t until_progress = capacity;
  bool finished = true;
  while(count > 0) {
    if(visits >= maximum_visits) {
      finished = false;
      break;
    }
    const std::uint32_t e = ring[head];
    if(++head == capacity)
      head = 0;
    --count;
    flags.unqueue(e); // before processing: the edge may need another visit
    ++visits;

    const std::uint32_t p = edges.first(e), q = edges.second(e);
    // The length as Edge_graph::length() computes it (the same bits), with
    // the edge vector it needs anyway.
    Edge_view<FT, Vector> view{FT(0), FT(rate(p, q)), Vector()};
    double squared_length = 0;
    for(int i = 0; i < Dimension; ++i) {
      const double d = g.position[p][std::size_t(i)] - g.position[q][std::size_t(i)];
      squared_length += d * d;
      view.vector[i] = FT(-d);
    }
    view.length = FT(std::sqrt(squared_length));
    const bool p_frozen = !frozen.empty() && frozen[p];
    const bool q_frozen = !frozen.empty() && frozen[q];
    const Vertex_view<Metric, Cache> vp{values[p], cache_of(p), p, p_frozen};
    const Vertex_view<Metric, Cache> vq{values[q], cache_of(q), q, q_frozen};
    unsigned outcome = law(view, vp, vq, new_p, new_q, settings);
    // A result equal to the current value bit for bit changes nothing, and
    // visiting the edge again would give it again: with extreme anisotropy,
    // rounding can make a law ask for a reduction that its never-coarser
    // intersection cannot make (found by fuzzing: one edge visited until the
    // cap). The edge is set aside as stalled; the run reports `converged ==
    // false` unless a later change of an end brings it back and it settles.
    const unsigned asked = outcome;
    if((outcome & first_end_changed) && new_p == values[p])
      outcome &= ~first_end_changed;
    if((outcome & second_end_changed) && new_q == values[q])
      outcome &= ~second_end_changed;
    if(asked != no_change && outcome == no_change)
      flags.stall(e);
    if(outcome & first_end_changed) {
      values[p] = new_p;
      cache[p] = law.make_cache(values[p], settings);
      enqueue_edges_of(p);
      on_change(p);
    }
    if(outcome & second_end_changed) {
      values[q] = new_q;
      cache[q] = law.make_cache(values[q], settings);
      enqueue_edges_of(q);
      on_change(q);
    }
    if(--until_progress == 0) {
      until_progress = capacity;
      on_progress(visits, count);
    }
  }
  on_progress(visits, count);
  return finished;
}

/// Grades `values` in place with `law`. `rate(u, v)` gives ln(gamma0) of an
/// edge; `frozen` is empty or one flag per vertex; `changed` is empty (every
/// edge starts in the queue) or one flag per vertex (local regrading: only the
/// edges of the flagged vertices start in the queue, still in canonical
/// order); `on_progress(visits, queued)` is called after every `edges` visits.
template <class Law, int Dimension, class GrowthRate, class Progress>
Worklist_result run_worklist(const Edge_graph<Dimension>& g, const Edge_table& edges, const Law& law,
                             const Gradation_settings& settings, const GrowthRate& rate,
                             const std::vector<unsigned char>& frozen,
                             const std::vector<unsigned char>& changed,
                             std::vector<typename Law::Metric>& values, std::size_t maximum_visits,
                             Progress&& on_progress)
{
  const std::size_t n = g.number_of_vertices(), m = edges.size();
  Worklist_result result;
  if(m == 0)
    return result;
  Worklist_state<Law> state(n, edges.name_bound());
  std::vector<std::uint32_t> ring;
  assign_on_huge_pages(ring, m, std::uint32_t(0));
  std::size_t count = 0;
  edges.for_each_edge([&](std::uint32_t e, std::uint32_t u, std::uint32_t v) {
    if(changed.empty() || changed[u] || changed[v]) {
      ring[count++] = e;
      state.flags.queue(e);
    }
  });
  result.converged = run_queue(g, edges, law, settings, rate, frozen, values, state, ring, count, Every_arc(),
                               Ignore_vertex(), maximum_visits, result.edge_visits, on_progress);
  result.stalled_edges = state.flags.number_of_stalled();
  if(result.stalled_edges > 0)
    result.converged = false;
  return result;
}

} // namespace internal
} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_INTERNAL_WORKLIST_GRADATION_H
