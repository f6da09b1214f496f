// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The traversal of the tensor gradation, for any per-edge law (user manual,
// section MGTraversal). Every edge starts dirty. Passes walk the vertices in
// the order of a direction d, forwards then backwards, the directions in turn
// (four diagonals in 3D, two in 2D); at each vertex v a pass visits each dirty
// edge (v, w) whose other end w comes later in the pass. A visit clears the
// edge's flag first (a visit may change one of its own ends and leave it
// unsatisfied), applies the law, and flags again the edges of an end that
// changed. The run ends when no edge is dirty, or at the cap on visits.
//
// Why sweeps: a front that the law propagates across the mesh is settled in
// one pass along a direction that it follows, where first-in-first-out needs
// a round per few layers of vertices (visits per edge that grow with the
// mesh). Four diagonals, both ways, cover every front direction within 55
// degrees; a single direction can leave a long tail of passes.
//
// The order of the vertices along d is (d . x, number), with the vertices
// numbered along a Hilbert curve (Hilbert_numbering.h), so the result is a
// function of the points, the edges and the field, bit for bit. Within a
// vertex, its edges come by the other end's number. The law is always called
// with the edge's smaller number first.
//
// Runs that cannot progress stop early. A visit whose result leaves both ends
// as they were, bit for bit, sets its edge aside (stalled). A change that
// would return a vertex to a tensor it held before one of its last four
// changes is refused, and an edge whose changes are all refused is set aside
// too (cycling): the changes of several edges can undo each other (the
// literal law turns a follower back and forth). In the default mode the
// package's laws only make a tensor finer, exactly (metric_intersection.h),
// so a tensor never returns; the history is then kept only once a
// sequential run has made 16 visits per edge (for laws that are not
// monotone), and from the start in the literal mode.

#ifndef CGAL_MESH_GRADATION_INTERNAL_SWEEP_TRAVERSAL_H
#define CGAL_MESH_GRADATION_INTERNAL_SWEEP_TRAVERSAL_H

#include <CGAL/Mesh_gradation/Edge_law_interface.h>
#include <CGAL/Mesh_gradation/internal/Edge_flags.h>
#include <CGAL/Mesh_gradation/internal/Edge_graph.h>
#include <CGAL/Mesh_gradation/internal/Edge_table.h>

#include <CGAL/assertions.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_gradation {
namespace internal {

struct Traversal_result
{
  bool converged = true;
  bool capped = false; // the cap on visits stopped the run
  std::size_t edge_visits = 0;
  std::size_t stalled_edges = 0;
  std::size_t cycling_edges = 0; // of the stalled edges, those set aside for a refused return
};

/// The last few tensors each vertex held before its changes, as hashes of
/// their bytes, to refuse a change that returns a vertex to one of them.
/// Empty until `start()`.
class Return_history
{
public:
  static constexpr int depth = 4;

  bool started() const { return !seen_.empty(); }
  void start(std::size_t number_of_vertices, std::size_t name_bound)
  {
    seen_.assign(number_of_vertices, std::array<std::uint32_t, depth>{});
    cycling_.assign(name_bound, 0);
  }

  /// A 32-bit hash of the bytes of a D x D value's entries, never 0 (0 marks
  /// an empty slot).
  template <int D, class Metric>
  static std::uint32_t hash(const Metric& value)
  {
    std::uint64_t h = 1469598103934665603ull; // FNV-1a
    for(int i = 0; i < D; ++i)
      for(int j = 0; j < D; ++j) {
        const auto entry = value(i, j);
        unsigned char bytes[sizeof(entry)];
        std::memcpy(bytes, &entry, sizeof(entry));
        for(const unsigned char b : bytes)
          h = (h ^ b) * 1099511628211ull;
      }
    const std::uint32_t folded = std::uint32_t(h ^ (h >> 32));
    return folded == 0 ? 1u : folded;
  }
  /// Whether `value` is among the tensors v held before its recorded changes.
  bool held_before(std::uint32_t v, std::uint32_t value_hash) const
  {
    for(const std::uint32_t h : seen_[v])
      if(h == value_hash)
        return true;
    return false;
  }
  /// Records that v leaves the tensor of hash `old_hash`.
  void leave(std::uint32_t v, std::uint32_t old_hash)
  {
    std::array<std::uint32_t, depth>& s = seen_[v];
    for(int i = depth - 1; i > 0; --i)
      s[std::size_t(i)] = s[std::size_t(i - 1)];
    s[0] = old_hash;
  }
  /// Marks the stalled edge of name e as set aside for a refused return,
  /// until it is flagged again (clear_cycling() on both its arcs).
  void mark_cycling(std::uint32_t e) { cycling_[e] = 1; }
  void clear_cycling(std::uint32_t a)
  {
    if(!cycling_.empty())
      cycling_[a] = 0;
  }
  std::size_t number_of_cycling() const
  {
    std::size_t count = 0;
    for(const unsigned char c : cycling_)
      count += c;
    return count;
  }

private:
  std::vector<std::array<std::uint32_t, depth> > seen_;
  std::vector<unsigned char> cycling_; // per edge name: set aside for a refused return
};

/// What the traversal reads, and the values it grades in place.
template <class Law, int Dimension, class GrowthRate>
struct Traversal_input
{
  const Edge_graph<Dimension>& graph;
  const Edge_table& edges;
  const Law& law;
  const Gradation_settings& settings;
  const GrowthRate& rate;                   // ln(gamma0) of an edge
  const std::vector<unsigned char>& frozen; // empty, or one flag per vertex
  std::vector<typename Law::Metric>& values;
};

/// What a run keeps per vertex and per edge. A parallel run (`Concurrent`)
/// shares it between scopes that touch disjoint vertices and edges.
template <class Law, bool Concurrent = false>
struct Traversal_state
{
  std::vector<typename Law::Vertex_cache> cache; // decomposition of each vertex
  std::vector<unsigned char> cached;             // whether it is made yet
  // Whether a vertex may have a dirty edge: a pass looks at the edges of
  // these only, so that a pass over a nearly settled mesh costs little.
  std::vector<unsigned char> maybe_dirty;
  Edge_flags<Concurrent> flags; // dirty per arc (both arcs of an edge), stalled per edge name
  Return_history history;       // started by the literal mode, or by a long run
  std::size_t name_bound;

  Traversal_state(std::size_t n, std::size_t name_bound_)
    : cache(n), cached(n, 0), maybe_dirty(n, 0), flags(name_bound_), name_bound(name_bound_)
  {}

  void start_history() { history.start(cache.size(), name_bound); }

  /// The stalled edges, and those of them set aside for a refused return.
  void count_stalled(std::size_t& stalled, std::size_t& cycling) const
  {
    stalled = flags.number_of_stalled();
    cycling = stalled > 0 ? history.number_of_cycling() : 0;
  }
};

/// The orders of the passes: for each direction d, the vertices sorted by
/// (d . x, number), and each vertex's rank in that order. The ranks, not the
/// points, decide what comes later in a pass, so that the orders of one set
/// of points can drive the traversal of another (the test of rotation
/// equivariance grades rotated points in the orders of the original ones).
/// The orders of a part of the vertices (a scope of the parallel traversal)
/// share the ranks of all.
template <int Dimension>
class Sweep_orders
{
public:
  static constexpr int number_of_directions = Dimension == 2 ? 2 : 4;
  typedef std::array<std::vector<std::uint32_t>, number_of_directions> Lists;

  /// d . x for the directions (1,1,1), (1,1,-1), (1,-1,1), (-1,1,1) in 3D,
  /// (1,1), (1,-1) in 2D.
  static double key(int d, const std::array<double, Dimension>& x)
  {
    if constexpr(Dimension == 2)
      return d == 0 ? x[0] + x[1] : x[0] - x[1];
    else
      switch(d) {
      case 0: return x[0] + x[1] + x[2];
      case 1: return x[0] + x[1] - x[2];
      case 2: return x[0] - x[1] + x[2];
      default: return -x[0] + x[1] + x[2];
      }
  }

  Sweep_orders() = default;

  /// The orders of all the vertices of `g`.
  explicit Sweep_orders(const Edge_graph<Dimension>& g)
  {
    const std::size_t n = g.number_of_vertices();
    auto rank = std::make_shared<Lists>();
    std::vector<std::pair<double, std::uint32_t> > keyed(n);
    for(int d = 0; d < number_of_directions; ++d) {
      for(std::size_t v = 0; v < n; ++v)
        keyed[v] = std::make_pair(key(d, g.position[v]), std::uint32_t(v));
      std::sort(keyed.begin(), keyed.end());
      std::vector<std::uint32_t>& order = order_[std::size_t(d)];
      std::vector<std::uint32_t>& r = (*rank)[std::size_t(d)];
      order.resize(n);
      r.resize(n);
      for(std::size_t i = 0; i < n; ++i) {
        order[i] = keyed[i].second;
        r[keyed[i].second] = std::uint32_t(i);
      }
    }
    rank_ = std::move(rank);
  }

  /// The orders of `members` (no repeats) among those of `all`.
  template <class Range>
  Sweep_orders(const Sweep_orders& all, const Range& members) : rank_(all.rank_)
  {
    for(int d = 0; d < number_of_directions; ++d) {
      std::vector<std::uint32_t>& order = order_[std::size_t(d)];
      order.assign(members.begin(), members.end());
      const std::vector<std::uint32_t>& r = (*rank_)[std::size_t(d)];
      std::sort(order.begin(), order.end(), [&r](std::uint32_t u, std::uint32_t v) { return r[u] < r[v]; });
    }
  }

  /// The vertices in the order of direction d.
  const std::vector<std::uint32_t>& order(int d) const { return order_[std::size_t(d)]; }
  /// The position of v in the order of direction d among all the vertices.
  std::uint32_t rank(int d, std::uint32_t v) const { return (*rank_)[std::size_t(d)][v]; }

private:
  Lists order_;
  std::shared_ptr<const Lists> rank_;
};

/// Flags the edges (x, y) of `x` that `in_scope(x, y)` accepts; returns how
/// many were not flagged yet. An edge is flagged on both its arcs, so that a
/// pass reads the flag of an arc where it meets it, without looking for the
/// edge's name (its upper arc, Edge_table.h); the stalled flag is the name's.
template <class Law, bool Concurrent, int Dimension, class InScope>
std::size_t flag_edges_of(std::uint32_t x, const Edge_graph<Dimension>& g, const Edge_table& edges,
                          Traversal_state<Law, Concurrent>& state, const InScope& in_scope)
{
  std::size_t flagged = 0;
  for(std::size_t a = g.row_begin[x]; a < g.row_begin[x + 1]; ++a) {
    const std::uint32_t y = g.arc_target[a];
    if(in_scope(x, y) && !state.flags.queued(std::uint32_t(a))) { // scope first: other threads own the other edges
      const std::uint32_t reverse = edges.reverse_arc(x, a);
      state.flags.queue(std::uint32_t(a)); // which also forgets that the edge stalled
      state.flags.queue(reverse);
      state.history.clear_cycling(std::uint32_t(a));
      state.history.clear_cycling(reverse);
      state.maybe_dirty[y] = 1;
      ++flagged;
    }
  }
  if(flagged > 0)
    state.maybe_dirty[x] = 1;
  return flagged;
}

/// Runs the passes of `orders` until none of the `dirty` flagged edges is
/// left, or to the cap: only edges (u, v) that `in_scope(u, v)` accepts are
/// visited and flagged, and `on_change(v)` is told of every vertex that
/// changes. Adds the edge visits to `visits`; returns false if the cap
/// stopped it. `on_progress(visits, dirty)` is called every `edges.size()` visits.
template <class Law, int Dimension, class GrowthRate, bool Concurrent, class InScope, class OnChange, class Progress>
bool run_sweeps(const Traversal_input<Law, Dimension, GrowthRate>& input, Traversal_state<Law, Concurrent>& state,
                const Sweep_orders<Dimension>& orders, std::size_t dirty, const InScope& in_scope,
                const OnChange& on_change, std::size_t maximum_visits, std::size_t& visits, Progress&& on_progress)
{
  typedef typename Law::Metric Metric;
  typedef typename Law::Vertex_cache Cache;
  typedef typename Law::Vector Vector;
  typedef typename Law::FT FT;
  if(dirty == 0)
    return true;
  const Edge_graph<Dimension>& g = input.graph;
  const Edge_table& edges = input.edges;
  const Law& law = input.law;
  const Gradation_settings& settings = input.settings;
  std::vector<Metric>& values = input.values;
  std::vector<Cache>& cache = state.cache;
  std::vector<unsigned char>& maybe_dirty = state.maybe_dirty;

  // Decompositions are made when a vertex is first met: a local regrading
  // touches few vertices.
  const auto cache_of = [&](std::uint32_t v) -> const Cache& {
    if(!state.cached[v]) {
      cache[v] = law.make_cache(values[v], settings);
      state.cached[v] = 1;
    }
    return cache[v];
  };
  const auto changed = [&](std::uint32_t v, const Metric& value) {
    if(state.history.started())
      state.history.leave(v, Return_history::hash<Dimension>(values[v]));
    values[v] = value;
    cache[v] = law.make_cache(values[v], settings);
    dirty += flag_edges_of(v, g, edges, state, in_scope);
    on_change(v);
  };

  Metric new_p, new_q;
  std::size_t until_progress = edges.size();
  // Visits edge e = (p, q), p < q, whose lower arc is `lower`.
  const auto visit = [&](std::uint32_t e, std::uint32_t lower, std::uint32_t p, std::uint32_t q) {
    state.flags.unqueue(e); // before the law: the edge may need another visit
    state.flags.unqueue(lower);
    --dirty;
    ++visits;
    // The length as Edge_graph::length() computes it (the same bits), with
    // the edge vector it needs anyway.
    Edge_view<FT, Vector> view{FT(0), FT(input.rate(p, q)), Vector()};
    double squared_length = 0;
    for(int i = 0; i < Dimension; ++i) {
      const double d = g.position[p][std::size_t(i)] - g.position[q][std::size_t(i)];
      squared_length += d * d;
      view.vector[i] = FT(-d);
    }
    view.length = FT(std::sqrt(squared_length));
    const bool p_frozen = !input.frozen.empty() && input.frozen[p];
    const bool q_frozen = !input.frozen.empty() && input.frozen[q];
    const Vertex_view<Metric, Cache> vp{values[p], cache_of(p), p, p_frozen};
    const Vertex_view<Metric, Cache> vq{values[q], cache_of(q), q, q_frozen};
    unsigned outcome = law(view, vp, vq, new_p, new_q, settings);
    // A result equal to the current value bit for bit changes nothing, and
    // visiting the edge again would give it again: with extreme anisotropy,
    // rounding can make a law ask for a reduction that its never-coarser
    // intersection cannot make. The edge is set aside as stalled; the run
    // reports `converged == false` unless a later change of an end flags it
    // again and it settles.
    const unsigned asked = outcome;
    if((outcome & first_end_changed) && new_p == values[p])
      outcome &= ~first_end_changed;
    if((outcome & second_end_changed) && new_q == values[q])
      outcome &= ~second_end_changed;
    // A change back to a tensor the end held before is refused (see the top
    // of this file).
    bool refused = false;
    if(state.history.started()) {
      if((outcome & first_end_changed) && state.history.held_before(p, Return_history::hash<Dimension>(new_p))) {
        outcome &= ~first_end_changed;
        refused = true;
      }
      if((outcome & second_end_changed) && state.history.held_before(q, Return_history::hash<Dimension>(new_q))) {
        outcome &= ~second_end_changed;
        refused = true;
      }
    }
    if(asked != no_change && outcome == no_change) {
      state.flags.stall(e);
      if(refused)
        state.history.mark_cycling(e);
    }
    if(outcome & first_end_changed)
      changed(p, new_p);
    if(outcome & second_end_changed)
      changed(q, new_q);
    if(--until_progress == 0) {
      until_progress = edges.size();
      on_progress(visits, dirty);
    }
  };

  // Sequential runs keep the history of returns once they have made this many
  // visits (a parallel run decides before it starts: its scopes share it).
  const std::size_t history_from = Concurrent || state.history.started() ? std::size_t(-1) : 16 * edges.size();
  bool capped = false;
  for(int pass = 0; dirty > 0 && !capped; ++pass) {
    const int d = (pass / 2) % Sweep_orders<Dimension>::number_of_directions;
    const bool forward = pass % 2 == 0;
    const std::vector<std::uint32_t>& order = orders.order(d);
    const std::size_t count = order.size();
    for(std::size_t i = 0; i < count && dirty > 0 && !capped; ++i) {
      const std::uint32_t v = order[forward ? i : count - 1 - i];
      if(!maybe_dirty[v])
        continue;
      maybe_dirty[v] = 0; // set again by any edge of v flagged below
      const std::uint32_t v_rank = orders.rank(d, v);
      bool left_dirty = false;
      for(std::size_t a = g.row_begin[v]; a < g.row_begin[v + 1] && !capped; ++a) {
        const std::uint32_t w = g.arc_target[a];
        if(!in_scope(v, w) || !state.flags.queued(std::uint32_t(a)))
          continue;
        const std::uint32_t w_rank = orders.rank(d, w);
        if(forward ? w_rank < v_rank : w_rank > v_rank) {
          left_dirty = true; // for a later pass
          continue;
        }
        if(visits >= maximum_visits) {
          capped = true;
          left_dirty = true;
          continue;
        }
        if constexpr(!Concurrent)
          if(visits == history_from)
            state.start_history();
        const std::uint32_t reverse = edges.reverse_arc(v, a);
        if(v < w)
          visit(std::uint32_t(a), reverse, v, w);
        else
          visit(reverse, std::uint32_t(a), w, v);
      }
      if(left_dirty)
        maybe_dirty[v] = 1;
    }
  }
  on_progress(visits, dirty);
  return !capped;
}

/// Grades `input.values` in place, in the passes of `orders` (of all the
/// vertices). `changed` is empty (every edge starts dirty) or one flag per
/// vertex (local regrading: only the edges of the flagged vertices start dirty).
template <class Law, int Dimension, class GrowthRate, class Progress>
Traversal_result run_sweep_traversal(const Traversal_input<Law, Dimension, GrowthRate>& input,
                                     const Sweep_orders<Dimension>& orders,
                                     const std::vector<unsigned char>& changed, std::size_t maximum_visits,
                                     Progress&& on_progress)
{
  const std::size_t n = input.graph.number_of_vertices();
  Traversal_result result;
  if(input.edges.size() == 0)
    return result;
  Traversal_state<Law> state(n, input.edges.name_bound());
  if(!input.settings.never_coarser)
    state.start_history();
  std::size_t dirty = 0;
  for(std::uint32_t u = 0; u < n; ++u)
    if(changed.empty() || changed[u])
      dirty += flag_edges_of(u, input.graph, input.edges, state, Every_arc());
  result.capped = !run_sweeps(input, state, orders, dirty, Every_arc(), Ignore_vertex(), maximum_visits,
                              result.edge_visits, on_progress);
  state.count_stalled(result.stalled_edges, result.cycling_edges);
  result.converged = !result.capped && result.stalled_edges == 0;
  return result;
}

} // namespace internal
} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_INTERNAL_SWEEP_TRAVERSAL_H
