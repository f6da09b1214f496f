// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The parallel traversal (CGAL::Parallel_tag). The vertices are cut into
// blocks, slabs of space (see Vertex_blocks), and every edge belongs to one
// *scope*:
//  - the inside of a block (both ends in it),
//  - the seam between two neighbouring slabs,
//  - the rest (edges that span more than one slab).
// A round runs four phases: the insides of all blocks, the even seams, the odd
// seams, the rest. The scopes of one phase share no vertex, so each runs the
// serial algorithm on its own edges in its own thread, with no lock and no
// race; a scope starts from what changed since it last ran (for sizes its
// changed vertices, for tensors its edges with a changed end, swept in the
// orders of the scope's own vertices). Rounds repeat until one changes nothing.
//
// Determinism: the blocks depend on the points only, and each scope's run
// only on what the earlier phases left, so the result is the same whatever
// the number of threads and the scheduling. For sizes, the fixed point of the
// per-edge law is unique (rounding is monotone), so the result is the serial
// one bit for bit; for tensors the fixed point depends on the order, and the
// result is another one that meets the same invariants.

#ifndef CGAL_MESH_GRADATION_INTERNAL_PARALLEL_GRADATION_H
#define CGAL_MESH_GRADATION_INTERNAL_PARALLEL_GRADATION_H

#include <CGAL/Mesh_gradation/internal/Edge_graph.h>
#include <CGAL/Mesh_gradation/internal/Edge_table.h>
#include <CGAL/Mesh_gradation/internal/Vertex_blocks.h>
#include <CGAL/Mesh_gradation/internal/exact_size_gradation.h>
#include <CGAL/Mesh_gradation/internal/Large_vector.h>
#include <CGAL/Mesh_gradation/internal/parallel_for.h>
#include <CGAL/Mesh_gradation/internal/sweep_traversal.h>

#include <CGAL/tags.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_gradation {
namespace internal {

/// Whether a concurrency tag asks for the parallel traversal.
template <class ConcurrencyTag>
constexpr bool parallel_traversal()
{
  constexpr bool parallel = std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value;
#ifndef CGAL_LINKED_WITH_TBB
  static_assert(!parallel, "Parallel_tag is enabled but TBB is unavailable.");
#endif
  return parallel;
}

/// The rounds of phases, for either kind of field. `run_scope(scope, phase_id,
/// budget, visits)` runs one scope and returns whether it changed a vertex
/// (whose stamp it then sets to phase_id); it sets `finished` to false if the
/// budget stopped it. Returns whether the cap stopped the run.
template <class RunScope, class Progress>
bool run_rounds(const Vertex_blocks& blocks, std::size_t maximum_visits, std::size_t& total_visits,
                const RunScope& run_scope, Progress&& on_progress)
{
  int phase_id = 0;
  for(;;) {
    bool changed = false;
    for(int phase = 0; phase < 4; ++phase) {
      const std::vector<std::size_t> scopes = blocks.scopes_of_phase(phase);
      ++phase_id;
      std::vector<std::size_t> visits(scopes.size(), 0);
      std::vector<unsigned char> scope_changed(scopes.size(), 0), finished(scopes.size(), 1);
      // Each scope may spend what is left of the cap: the total can pass the
      // cap by what the other scopes of the last phase spent.
      const std::size_t budget = maximum_visits - total_visits;
      for_each_index_in_parallel(scopes.size(), [&](std::size_t i) {
        bool scope_finished = true;
        scope_changed[i] = run_scope(scopes[i], phase_id, budget, visits[i], scope_finished);
        finished[i] = scope_finished;
      });
      for(std::size_t i = 0; i < scopes.size(); ++i) {
        total_visits += visits[i];
        changed = changed || scope_changed[i];
      }
      on_progress(total_visits, std::size_t(0));
      if(std::find(finished.begin(), finished.end(), 0) != finished.end() || total_visits >= maximum_visits)
        return true;
    }
    if(!changed)
      return false;
  }
}

/// The vertices with an edge in each scope that is not a block's inside (a
/// block's inside has all the block's members), by scope, the insides' lists
/// empty; by increasing number where the blocks' members are (not for
/// merged() blocks, whose traversals do not need it). Each block finds its
/// own, and the lists of the two blocks of a seam are merged.
template <int Dimension>
std::vector<std::vector<std::uint32_t> > seam_and_rest_vertices(const Edge_graph<Dimension>& graph,
                                                                 const Vertex_blocks& blocks)
{
  const std::size_t count = blocks.count(), rest = blocks.rest();
  std::vector<std::vector<std::uint32_t> > ends(blocks.number_of_scopes());
  struct Block_ends
  {
    std::vector<std::uint32_t> lower_seam, upper_seam, long_edges; // with b - 1, with b + 1, the rest
  };
  std::vector<Block_ends> found(count);
  for_each_index_in_parallel(count, [&](std::size_t b) {
    Block_ends& mine = found[b];
    for(const std::uint32_t u : blocks.members(b)) {
      bool lower = false, upper = false, farther = false;
      for(std::size_t a = graph.row_begin[u]; a < graph.row_begin[u + 1]; ++a) {
        const std::size_t c = blocks.block(graph.arc_target[a]);
        if(c != b) {
          lower = lower || c + 1 == b;
          upper = upper || c == b + 1;
          farther = farther || (c + 1 != b && c != b + 1);
        }
      }
      if(lower)
        mine.lower_seam.push_back(u);
      if(upper)
        mine.upper_seam.push_back(u);
      if(farther)
        mine.long_edges.push_back(u);
    }
  });
  for_each_index_in_parallel(count > 0 ? count - 1 : 0, [&](std::size_t b) {
    std::vector<std::uint32_t>& seam = ends[count + b];
    const std::vector<std::uint32_t>& below = found[b].upper_seam;
    const std::vector<std::uint32_t>& above = found[b + 1].lower_seam;
    seam.resize(below.size() + above.size());
    std::merge(below.begin(), below.end(), above.begin(), above.end(), seam.begin());
  });
  if(count > 1) {
    for(const Block_ends& mine : found)
      ends[rest].insert(ends[rest].end(), mine.long_edges.begin(), mine.long_edges.end());
    std::sort(ends[rest].begin(), ends[rest].end());
  }
  return ends;
}

/// The tensor traversal sweeps the graph's blocks merged into at most this
/// many: a front crosses the blocks one round at a time, and each block it
/// enters is swept again, so fewer, thicker blocks cost fewer visits (the
/// fronts of the seed's example 1 cross the whole mesh). A constant, so that
/// the result does not depend on the number of threads.
constexpr std::size_t maximum_tensor_blocks = 4;

/// The parallel version of run_sweep_traversal(), same arguments and
/// guarantees but the processing order (see the top of this file), on the
/// blocks of the graph merged into at most maximum_tensor_blocks: each scope
/// is swept as the serial traversal sweeps the whole graph, in the orders of
/// its own vertices.
template <class Law, int Dimension, class GrowthRate, class Progress>
Traversal_result run_sweep_traversal_in_parallel(const Traversal_input<Law, Dimension, GrowthRate>& input,
                                                 const Vertex_blocks& graph_blocks,
                                                 const std::vector<unsigned char>& changed,
                                                 std::size_t maximum_visits, Progress&& on_progress)
{
  const Vertex_blocks blocks = graph_blocks.merged(maximum_tensor_blocks);
  const Edge_graph<Dimension>& g = input.graph;
  const Edge_table& edges = input.edges;
  const std::size_t n = g.number_of_vertices();
  Traversal_result result;
  if(edges.size() == 0)
    return result;
  const std::size_t number_of_scopes = blocks.number_of_scopes();
  const std::vector<std::vector<std::uint32_t> > ends = seam_and_rest_vertices(g, blocks);
  const auto vertices_of = [&](std::size_t s) {
    return s < blocks.count() ? blocks.members(s)
                              : Vertex_blocks::Vertex_range(ends[s].data(), ends[s].data() + ends[s].size());
  };
  const Sweep_orders<Dimension> all(g);
  std::vector<Sweep_orders<Dimension> > orders(number_of_scopes);
  for_each_index_in_parallel(number_of_scopes,
                             [&](std::size_t s) { orders[s] = Sweep_orders<Dimension>(all, vertices_of(s)); });

  Traversal_state<Law, true> state(n, edges.name_bound());
  if(!input.settings.never_coarser)
    state.start_history(); // before the threads: their scopes share it

  // The phase that last changed each vertex (0: the input; -1 for the
  // vertices a local regrading need not look at), and that last ran each scope.
  std::vector<int> stamp(n, changed.empty() ? 0 : -1);
  for(std::size_t v = 0; v < changed.size(); ++v)
    if(changed[v])
      stamp[v] = 0;
  std::vector<int> last_run(number_of_scopes, -1);

  const auto run_scope = [&](std::size_t s, int phase_id, std::size_t budget, std::size_t& visits,
                             bool& finished) {
    const auto in_scope = [&](std::uint32_t u, std::uint32_t v) { return blocks.scope(u, v) == s; };
    // The scope's edges with an end changed since it last ran start dirty.
    std::size_t dirty = 0;
    for(const std::uint32_t v : vertices_of(s))
      if(stamp[v] > last_run[s])
        dirty += flag_edges_of(v, g, edges, state, in_scope);
    bool scope_changed = false;
    const auto on_change = [&](std::uint32_t v) {
      stamp[v] = phase_id;
      scope_changed = true;
    };
    finished = run_sweeps(input, state, orders[s], dirty, in_scope, on_change, budget, visits,
                          [](std::size_t, std::size_t) {});
    last_run[s] = phase_id;
    return scope_changed;
  };
  result.capped = run_rounds(blocks, maximum_visits, result.edge_visits, run_scope, on_progress);
  state.count_stalled(result.stalled_edges, result.cycling_edges);
  result.converged = !result.capped && result.stalled_edges == 0;
  return result;
}

/// The parallel version of grade_sizes_exactly(): the same result, bit for
/// bit. Its blocks and seams depend on the graph only, so one object grades
/// any number of size fields on it (the axes of a diagonal field).
template <int Dimension>
class Parallel_size_grading
{
public:
  /// On the blocks of `graph`, which must outlive the object, as the graph.
  Parallel_size_grading(const Edge_graph<Dimension>& graph, const Vertex_blocks& blocks)
    : graph_(graph), blocks_(blocks), ends_(seam_and_rest_vertices(graph, blocks))
  {}

  /// Grades `h` in place, as grade_sizes_exactly(); returns the arcs examined.
  template <class GrowthRate, class Sizes>
  std::size_t operator()(const GrowthRate& rate, const std::vector<unsigned char>& frozen, Sizes& h,
                         const std::vector<unsigned char>& seeds = {}) const
  {
    const std::size_t n = graph_.number_of_vertices();
    Large_vector<int> stamp;
    stamp.assign(n, seeds.empty() ? 0 : -1);
    for(std::size_t v = 0; v < seeds.size(); ++v)
      if(seeds[v])
        stamp[v] = 0;
    std::vector<int> last_run(blocks_.number_of_scopes(), -1);

    const auto run_scope = [&](std::size_t s, int phase_id, std::size_t, std::size_t& visits, bool&) {
      const int since = last_run[s];
      const std::vector<std::uint32_t>& ends = ends_[s];
      const Vertex_blocks::Vertex_range candidates =
        s < blocks_.count() ? blocks_.members(s) : Vertex_blocks::Vertex_range(ends.data(), ends.data() + ends.size());
      const auto for_each_seed = [&](const auto& f) {
        for(const std::uint32_t v : candidates)
          if(stamp[v] > since)
            f(v);
      };
      bool scope_changed = false;
      const auto in_scope = [&](std::uint32_t u, std::uint32_t v) { return blocks_.scope(u, v) == s; };
      const auto on_lowered = [&](std::uint32_t v) {
        stamp[v] = phase_id;
        scope_changed = true;
      };
      visits += grade_sizes_from(graph_, rate, frozen, h, for_each_seed, in_scope, on_lowered);
      last_run[s] = phase_id;
      return scope_changed;
    };
    std::size_t visits = 0;
    run_rounds(blocks_, std::size_t(-1), visits, run_scope, [](std::size_t, std::size_t) {});
    return visits;
  }

private:
  const Edge_graph<Dimension>& graph_;
  const Vertex_blocks& blocks_;
  std::vector<std::vector<std::uint32_t> > ends_;
};

template <int Dimension, class GrowthRate, class Sizes>
std::size_t grade_sizes_in_parallel(const Edge_graph<Dimension>& graph, const Vertex_blocks& blocks,
                                    const GrowthRate& rate, const std::vector<unsigned char>& frozen, Sizes& h,
                                    const std::vector<unsigned char>& seeds = {})
{
  return Parallel_size_grading<Dimension>(graph, blocks)(rate, frozen, h, seeds);
}

} // namespace internal
} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_INTERNAL_PARALLEL_GRADATION_H
