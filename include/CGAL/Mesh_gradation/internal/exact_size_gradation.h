// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Exact isotropic gradation (the manual, section MGScalar). The per-edge law
// h_p = min(h_p, h_q + L ln(gamma0)) has a unique fixed point,
//
//     h(v) = min over u of ( h0(u) + ln(gamma0) * dist_G(u, v) ),
//
// the shortest-path distance from a set of sources that all start with their
// own size: one multi-source Dijkstra settles each vertex once, where the
// paper's repeated edge list needs many passes. Frozen vertices keep their
// size and still act as sources, and nothing propagates *through* them, which
// is exactly the fixed point of the per-edge law with their sizes held.
//
// Speed: the priority queue is a radix heap on the bits of the sizes, whose
// pushes and pops touch memory in order (a binary heap of every vertex misses
// the cache on each of its levels), and the arcs of the vertex settled next
// are prefetched while the current one is relaxed; results are the same bits
// as with a binary heap.

#ifndef CGAL_MESH_GRADATION_INTERNAL_EXACT_SIZE_GRADATION_H
#define CGAL_MESH_GRADATION_INTERNAL_EXACT_SIZE_GRADATION_H

#include <CGAL/Mesh_gradation/internal/Edge_graph.h>
#include <CGAL/Mesh_gradation/internal/Large_vector.h>

#include <CGAL/assertions.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <limits>
#include <vector>

// A hint to bring the cache line of `p` in; no effect on results, and nothing
// where the compiler has no prefetch (standard C++ has none: a plain load of
// the line would wait for it, which is what the hint avoids). A macro, not an
// inline function: GCC 12 -O3 judged such a wrapper free of side effects and
// dropped some of its calls.
#if defined(__GNUC__) || defined(__clang__)
#define CGAL_MESH_GRADATION_PREFETCH(p) __builtin_prefetch(p)
#else
#define CGAL_MESH_GRADATION_PREFETCH(p) ((void)(p))
#endif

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

/// The size that a vertex of size `hu` offers its neighbour at `length`, at
/// `rate`: the Dijkstra lowers the neighbour to it if it is smaller. One
/// function, so that the check of graded axes (per_axis_gradation.h) tests
/// the same bits.
inline double offered_size(double hu, double length, double rate) { return hu + length * rate; }

/// Index of the highest set bit of x != 0, counted from 1 (1..64): the
/// exponent of the double that holds the highest non-zero 32-bit half of x
/// exactly (IEEE 754 doubles, as the queue's keys assume), read from its bits.
inline int highest_bit(std::uint64_t x)
{
  const std::uint32_t high = std::uint32_t(x >> 32);
  const double half = double(high != 0 ? high : std::uint32_t(x));
  std::uint64_t bits;
  std::memcpy(&bits, &half, sizeof bits);
  return int(bits >> 52) - 1022 + (high != 0 ? 32 : 0);
}

/// The priority queue of Dijkstra on sizes: a radix heap (Ahuja, Mehlhorn,
/// Orlin and Tarjan 1990) of vertices keyed by the bit patterns of their
/// current sizes, which for non-negative doubles order like the numbers.
/// Bucket i > 0 holds the vertices whose key's highest bit differing from
/// `last_` (the last minimum) is bit i - 1, bucket 0 those equal to it; pushes
/// and pops are O(1) amortized and touch memory sequentially, where a binary
/// heap of a million entries misses the cache on each level.
///
/// Entries are bare vertex numbers (4 bytes, not key + vertex: less memory
/// traffic): a vertex whose size shrinks is pushed again, and the copies left
/// behind sit in buckets at least as high as the new one, so they surface only
/// once the vertex is settled, and are skipped then (one bit per vertex).
///
/// A radix heap only accepts keys >= last_. To know the next vertex *before*
/// relaxing the current one (so that its arcs can be prefetched), bucket 0 is
/// refilled early, which raises last_ above keys the relaxations may still
/// push; those go to a small binary heap `below_`, whose keys are all < last_
/// <= every radix key, so it is served first.
class Size_queue
{
public:
  typedef std::uint32_t Id;
  static constexpr Id none = (std::numeric_limits<Id>::max)();

  /// `sizes`: the current size of each vertex, all finite and >= 0; push a
  /// vertex after lowering its size. `smallest`: at most the size of every
  /// vertex pushed first.
  template <class Sizes>
  Size_queue(const Sizes& sizes, double smallest)
    : size_(sizes.data()), settled_((sizes.size() + 63) / 64, 0), last_(key(smallest))
  {}

  void push(Id v)
  {
    const std::uint64_t k = key(size_[v]);
    if(k >= last_) {
      bucket_[index(k)].push_back(v);
    } else {
      below_.push_back(Entry{k, v});
      std::push_heap(below_.begin(), below_.end(), later);
    }
  }

  /// Takes out an unsettled vertex of smallest size and settles it; false if
  /// there is none left.
  bool pop(Id& v)
  {
    for(;;) {
      if(!below_.empty()) {
        std::pop_heap(below_.begin(), below_.end(), later);
        v = below_.back().vertex;
        below_.pop_back();
      } else if(refill()) {
        v = bucket_[0].back();
        bucket_[0].pop_back();
      } else {
        return false;
      }
      if(!is_settled(v)) {
        settled_[v >> 6] |= std::uint64_t(1) << (v & 63);
        return true;
      }
    }
  }

  /// The vertex pop() returns next (perhaps a settled copy), or `none`.
  Id next()
  {
    if(!below_.empty())
      return below_.front().vertex;
    return refill() ? bucket_[0].back() : none;
  }

  /// The vertex `k` places after next() in the current run of equal sizes
  /// (structured meshes have long ones), or `none`. Only a prefetch hint.
  Id ahead(std::size_t k) const
  {
    const Bucket& b = bucket_[0];
    return below_.empty() && b.size() > k ? b[b.size() - 1 - k] : none;
  }

private:
  struct Entry
  {
    std::uint64_t key;
    Id vertex;
  };
  // A large vector: the seeds of a grading on a large mesh may all start in
  // one or two buckets.
  typedef Large_vector<Id> Bucket;
  struct Later
  {
    bool operator()(const Entry& a, const Entry& b) const { return a.key > b.key; }
  };
  static constexpr Later later{};

  static std::uint64_t key(double size)
  {
    CGAL_precondition(size >= 0.);
    size += 0.; // -0 -> +0
    std::uint64_t k;
    std::memcpy(&k, &size, sizeof k);
    return k;
  }
  int index(std::uint64_t k) const { return k == last_ ? 0 : highest_bit(k ^ last_); }
  bool is_settled(Id v) const { return (settled_[v >> 6] >> (v & 63)) & 1; }

  /// Makes bucket 0 non-empty if the radix heap is not; only while below_ is
  /// empty (it raises last_).
  bool refill()
  {
    if(!bucket_[0].empty())
      return true;
    for(int i = 1; i < 65; ++i) {
      Bucket& b = bucket_[i];
      if(b.empty())
        continue;
      // Drop the settled copies (their sizes may be below last_), then move
      // the rest down around the new minimum.
      std::uint64_t minimum = (std::numeric_limits<std::uint64_t>::max)();
      std::size_t live = 0;
      for(const Id v : b)
        if(!is_settled(v)) {
          b[live++] = v;
          minimum = (std::min)(minimum, key(size_[v]));
        }
      b.resize(live);
      if(live == 0)
        continue;
      last_ = minimum;
      for(const Id v : b)
        bucket_[index(key(size_[v]))].push_back(v);
      b.clear();
      return true;
    }
    return false;
  }

  const double* size_;
  std::vector<std::uint64_t> settled_; // one bit per vertex
  std::uint64_t last_ = 0;
  std::array<Bucket, 65> bucket_;
  std::vector<Entry> below_;
};

/// Dijkstra from the vertices that `for_each_seed(f)` passes to `f`, over the
/// arcs (u, v) that `in_scope(u, v)` accepts (a parallel run gives each
/// thread its own part of the graph); `on_lowered(v)` is told of every
/// vertex whose size drops. Returns the number of arcs examined.
template <int Dimension, class GrowthRate, class Sizes, class Seeds, class InScope, class OnLowered>
std::size_t grade_sizes_from(const Edge_graph<Dimension>& graph, const GrowthRate& rate,
                             const std::vector<unsigned char>& frozen, Sizes& h,
                             const Seeds& for_each_seed, const InScope& in_scope,
                             const OnLowered& on_lowered)
{
  typedef std::uint32_t Id;
  const std::size_t* row = graph.row_begin.data();
  const Id* target = graph.arc_target.data();
  const std::array<double, Dimension>* position = graph.position.data();
  const bool has_frozen = !frozen.empty();

  double smallest = std::numeric_limits<double>::infinity();
  bool any = false;
  for_each_seed([&](Id v) {
    smallest = (std::min)(smallest, h[v]);
    any = true;
  });
  if(!any)
    return 0;
  Size_queue queue(h, smallest);
  for_each_seed([&](Id v) { queue.push(v); });

  std::size_t visits = 0;
  Id u;
  while(queue.pop(u)) {
    // Prefetch the arcs and the point of the vertex settled next, and in a
    // run of equal sizes of one further ahead: which vertex comes next depends
    // on the relaxations, so without this every vertex waits for its arcs'
    // cache misses one after the other.
    for(const Id w : {queue.next(), queue.ahead(8)})
      if(w != Size_queue::none) {
        CGAL_MESH_GRADATION_PREFETCH(target + row[w]);
        CGAL_MESH_GRADATION_PREFETCH(position + w);
      }
    const Id far = queue.ahead(16); // only its row offset: it is needed first
    if(far != Size_queue::none)
      CGAL_MESH_GRADATION_PREFETCH(row + far);

    const double hu = h[u];
    visits += row[u + 1] - row[u];
    for(std::size_t a = row[u]; a < row[u + 1]; ++a) {
      const Id v = target[a];
      // The scope first: in a parallel run, other threads own the other
      // vertices. Then hu < h[v], which the candidate below needs anyway (the
      // length and rate are >= 0): about half the arcs, those to settled
      // vertices, end there without a square root.
      if(!in_scope(u, v) || !(hu < h[v]) || (has_frozen && frozen[v]))
        continue;
      const double candidate = offered_size(hu, graph.length(u, v), rate(u, v));
      if(candidate < h[v]) {
        h[v] = candidate;
        on_lowered(v);
        queue.push(v);
      }
    }
  }
  return visits;
}

/// Grades `h` (a vector of doubles, one per vertex) in place; `frozen` is
/// empty or holds one flag per vertex.
/// Sizes must be finite and >= 0, growth rates >= 0. `seeds` empty: every
/// vertex is a source; else only the flagged ones are, for a field that is
/// graded except around them (local regrading: the work is then proportional
/// to the region whose sizes shrink).
/// Returns the number of arcs examined (each edge once from each end).
template <int Dimension, class GrowthRate, class Sizes>
std::size_t grade_sizes_exactly(const Edge_graph<Dimension>& graph, const GrowthRate& rate,
                                const std::vector<unsigned char>& frozen, Sizes& h,
                                const std::vector<unsigned char>& seeds = {})
{
  const std::size_t n = graph.number_of_vertices();
  const auto for_each_seed = [&](const auto& f) {
    for(std::size_t i = 0; i < n; ++i)
      if(seeds.empty() || seeds[i])
        f(std::uint32_t(i));
  };
  return grade_sizes_from(graph, rate, frozen, h, for_each_seed, Every_arc(), Ignore_vertex());
}

} // namespace internal
} // namespace Mesh_gradation
} // namespace CGAL

#undef CGAL_MESH_GRADATION_PREFETCH

#endif // CGAL_MESH_GRADATION_INTERNAL_EXACT_SIZE_GRADATION_H
