// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The blocks of the parallel traversal (parallel_gradation.h): slabs of
// space with equal numbers of vertices, and the scope of each edge. They
// depend on the points only, so that a parallel snapshot cuts them beside
// its edge pass (build_edge_graph.h), and the result does not depend on the
// number of threads.

#ifndef CGAL_MESH_GRADATION_INTERNAL_VERTEX_BLOCKS_H
#define CGAL_MESH_GRADATION_INTERNAL_VERTEX_BLOCKS_H

#include <CGAL/Mesh_gradation/internal/Edge_graph.h>
#include <CGAL/Mesh_gradation/internal/Large_vector.h>
#include <CGAL/Mesh_gradation/internal/parallel_for.h>

#include <boost/range/iterator_range.hpp>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_gradation {
namespace internal {

/// Sets bound[k - 1] to the element of rank q(k) = k n / count of `x` (n
/// elements) for k in (first, last), where [q(first), q(last)) holds the
/// elements of those ranks, in any order (they are reordered). Halves of the
/// range run at the same time; each bound is read before its halves move it.
inline void find_quantiles(Large_vector<double>& x, std::size_t count, std::size_t first, std::size_t last,
                           std::vector<double>& bound)
{
  if(last - first < 2)
    return;
  const std::size_t n = x.size(), middle = (first + last) / 2;
  const auto rank = [&](std::size_t k) { return x.begin() + std::ptrdiff_t(k * n / count); };
  std::nth_element(rank(first), rank(middle), rank(last));
  bound[middle - 1] = *rank(middle);
  invoke_in_parallel([&] { find_quantiles(x, count, first, middle, bound); },
                     [&] { find_quantiles(x, count, middle, last, bound); });
}

/// Blocks of vertices, and the scopes of the edges. The blocks are slabs
/// across the longest side of the bounding box (outliers aside: see
/// slab_axis()), with equal numbers of
/// vertices (quantiles of that coordinate): a slab only meets its two
/// neighbours, whatever the numbering of the vertices, so edges longer than a
/// slab are the only ones left for the rest.
/// Scopes 0..count-1: the insides of the blocks; count + b: the seam between
/// blocks b and b + 1; 2 count - 1: the rest.
class Vertex_blocks
{
public:
  /// A block's vertices, as a range of numbers.
  typedef boost::iterator_range<const std::uint32_t*> Vertex_range;

  // At most 16 blocks (enough work per phase for a few threads, few seams),
  // of at least 8192 vertices.
  static constexpr std::size_t maximum_count = 16;
  static constexpr std::size_t minimum_size = 8192;

  /// Only the number of blocks, for `n` vertices.
  static std::size_t count_for(std::size_t n)
  {
    return (std::max)(std::size_t(1), (std::min)(maximum_count, (n + minimum_size - 1) / minimum_size));
  }

  /// No block: for sequential calls, which do not use them.
  Vertex_blocks() : count_(0), member_begin_(1, 0) {}

  /// The blocks of the vertices at `position` (by number).
  template <std::size_t Dimension>
  explicit Vertex_blocks(const Large_vector<std::array<double, Dimension> >& position)
    : count_(count_for(position.size())), member_begin_(count_ + 1, 0)
  {
    const std::size_t n = position.size();
    block_.resize(n);
    if(count_ > 1) {
      const std::size_t axis = slab_axis(position);
      // The count - 1 quantiles along it.
      Large_vector<double> x;
      x.resize(n);
      for_each_range_in_parallel(n, [&](std::size_t begin, std::size_t end) {
        for(std::size_t v = begin; v < end; ++v)
          x[v] = position[v][axis];
      });
      std::vector<double> bounds(count_ - 1);
      find_quantiles(x, count_, 0, count_, bounds);
      for_each_range_in_parallel(n, [&](std::size_t begin, std::size_t end) {
        for(std::size_t v = begin; v < end; ++v)
          block_[v] = static_cast<unsigned char>(std::upper_bound(bounds.begin(), bounds.end(), position[v][axis]) -
                                                 bounds.begin());
      });
    } else {
      std::fill(block_.begin(), block_.end(), static_cast<unsigned char>(0));
    }
    // The members, block after block, in one array (one allocation, not one
    // growing list per block).
    for(std::size_t v = 0; v < n; ++v)
      ++member_begin_[block_[v] + 1];
    for(std::size_t b = 0; b < count_; ++b)
      member_begin_[b + 1] += member_begin_[b];
    std::vector<std::size_t> next(member_begin_.begin(), member_begin_.end() - 1);
    members_.resize(n);
    for(std::size_t v = 0; v < n; ++v)
      members_[next[block_[v]]++] = std::uint32_t(v);
  }

  template <int Dimension>
  explicit Vertex_blocks(const Edge_graph<Dimension>& g) : Vertex_blocks(g.position)
  {}

  /// The axis the slabs cut across: the longest side of the box of the
  /// positions (the last of equal ones) among the axes whose spread, from the
  /// 1st to the 99th percentile of a sample of at most 8192 positions, is
  /// within 5 % of the widest. A few outliers stretch the box, not the
  /// spread: a parallel Mesh_3 run keeps some of the points it put on a far
  /// sphere (10 of the 1.3 M vertices of an elephant, at a radius of about 6
  /// around a domain 1.4 across), which made the box's longest side any of
  /// the three.
  /// Where no side is much narrower in the sample (a cube, uniform points:
  /// the spreads differ only by the sample's noise), the box decides alone.
  template <std::size_t Dimension>
  static std::size_t slab_axis(const Large_vector<std::array<double, Dimension> >& position)
  {
    const std::size_t n = position.size(), stride = (std::max)(std::size_t(1), n / 8192);
    std::array<double, Dimension> lo = position[0], hi = lo, spread;
    for(const auto& p : position)
      for(std::size_t i = 0; i < Dimension; ++i) {
        lo[i] = (std::min)(lo[i], p[i]);
        hi[i] = (std::max)(hi[i], p[i]);
      }
    std::vector<double> sample;
    for(std::size_t i = 0; i < Dimension; ++i) {
      sample.clear();
      for(std::size_t v = 0; v < n; v += stride)
        sample.push_back(position[v][i]);
      const auto low = sample.begin() + std::ptrdiff_t(sample.size() / 100),
                 high = sample.end() - 1 - std::ptrdiff_t(sample.size() / 100);
      std::nth_element(sample.begin(), low, sample.end());
      const double first = *low;
      std::nth_element(low, high, sample.end());
      spread[i] = *high - first;
    }
    const double widest = *std::max_element(spread.begin(), spread.end());
    std::size_t axis = Dimension;
    for(std::size_t i = 0; i < Dimension; ++i)
      if(spread[i] >= 0.95 * widest && (axis == Dimension || hi[i] - lo[i] >= hi[axis] - lo[axis]))
        axis = i;
    return axis;
  }

  std::size_t count() const { return count_; }
  std::size_t number_of_scopes() const { return 2 * count_; }
  std::size_t block(std::uint32_t v) const { return block_[v]; }
  std::size_t rest() const { return 2 * count_ - 1; }

  std::size_t scope(std::uint32_t u, std::uint32_t v) const
  {
    std::size_t a = block_[u], b = block_[v];
    if(a > b)
      std::swap(a, b);
    return a == b ? a : (b == a + 1 ? count_ + a : rest());
  }

  /// The vertices of block `b`, by increasing number (for merged() blocks,
  /// by increasing number within each of the blocks merged).
  Vertex_range members(std::size_t b) const
  {
    return Vertex_range(members_.data() + member_begin_[b], members_.data() + member_begin_[b + 1]);
  }

  /// Whether the numbering follows the blocks: the numbers of each block's
  /// vertices span at most twice as many numbers as it has vertices, on
  /// average (a structured grid numbered along the slabs' axis; not a Mesh_3
  /// triangulation, numbered in insertion order). A block's vertex data then
  /// fit in a smaller part of the memory.
  bool numbering_follows_blocks() const
  {
    std::size_t span = 0, size = 0;
    for(std::size_t b = 0; b < count_; ++b) {
      const Vertex_range m = members(b);
      if(!m.empty()) {
        span += std::size_t(m.back() - m.front()) + 1;
        size += m.size();
      }
    }
    return span <= 2 * size;
  }

  /// Renumbers the vertices block after block, each block's in increasing
  /// order, so that every block's numbers are consecutive and the numbering
  /// follows the blocks. Returns the old numbers, by new number.
  Large_vector<std::uint32_t> renumber_block_after_block()
  {
    renumbered_ = true;
    Large_vector<std::uint32_t> old_number = std::move(members_);
    members_.resize(old_number.size()); // filled below
    for_each_index_in_parallel(count_, [&](std::size_t b) {
      for(std::size_t v = member_begin_[b]; v < member_begin_[b + 1]; ++v) {
        members_[v] = std::uint32_t(v);
        block_[v] = static_cast<unsigned char>(b);
      }
    });
    return old_number;
  }

  /// The blocks merged into `parts` runs of consecutive blocks (none if
  /// there are no more than `parts`): thicker slabs, of the same quantiles,
  /// whose seams hold fewer vertices.
  Vertex_blocks merged(std::size_t parts) const
  {
    if(parts >= count_)
      return *this;
    Vertex_blocks thick;
    thick.count_ = parts;
    thick.member_begin_.assign(parts + 1, member_begin_[count_]);
    for(std::size_t b = count_; b-- > 0;)
      thick.member_begin_[b * parts / count_] = member_begin_[b];
    thick.block_.resize(block_.size()); // filled below
    for_each_range_in_parallel(block_.size(), [&](std::size_t begin, std::size_t end) {
      for(std::size_t v = begin; v < end; ++v)
        thick.block_[v] = static_cast<unsigned char>(std::size_t(block_[v]) * parts / count_);
    });
    thick.members_ = members_;
    thick.renumbered_ = renumbered_;
    return thick;
  }

  /// Whether renumber_block_after_block() was called.
  bool renumbered() const { return renumbered_; }

  /// Whether the smallest sizes of `h` lie in few blocks: more than half of
  /// the blocks have no size within twice the smallest. A front from those
  /// few then crosses the others one round at a time, and each block it
  /// reaches redoes the work of its first round (as in the seed's example 1
  /// on a cube: a slab of small z-sizes across the blocks' axis, where the
  /// blocks' threads would only wait for the front).
  template <class Sizes>
  bool smallest_sizes_in_few_blocks(const Sizes& h) const
  {
    std::vector<double> smallest(count_, std::numeric_limits<double>::infinity());
    for_each_index_in_parallel(count_, [&](std::size_t b) {
      for(const std::uint32_t v : members(b))
        smallest[b] = (std::min)(smallest[b], double(h[v]));
    });
    const double least = *std::min_element(smallest.begin(), smallest.end());
    const std::size_t far = std::size_t(
      std::count_if(smallest.begin(), smallest.end(), [&](double s) { return s > 2 * least; }));
    return 2 * far > count_;
  }

  /// The scopes of phase 0 (insides), 1 (even seams), 2 (odd seams), 3 (rest).
  std::vector<std::size_t> scopes_of_phase(int phase) const
  {
    std::vector<std::size_t> scopes;
    if(phase == 0)
      for(std::size_t b = 0; b < count_; ++b)
        scopes.push_back(b);
    else if(phase == 1 || phase == 2)
      for(std::size_t b = std::size_t(phase - 1); b + 1 < count_; b += 2)
        scopes.push_back(count_ + b);
    else if(count_ > 1)
      scopes.push_back(rest());
    return scopes;
  }

private:
  std::size_t count_;
  Large_vector<unsigned char> block_; // block of each vertex
  std::vector<std::size_t> member_begin_; // block b's members: [member_begin_[b], member_begin_[b + 1])
  Large_vector<std::uint32_t> members_;
  bool renumbered_ = false;
};

} // namespace internal
} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_INTERNAL_VERTEX_BLOCKS_H
