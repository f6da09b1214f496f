// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The traversal's two flags per edge name, a bit each: whether the edge is
// queued, and whether its last visit stalled (asked for a change that left
// both values as they were, bit for bit). Bits, not bytes: eight times less
// memory, so that the flags of a large mesh stay in cache.
//
// In a parallel run, scopes that run at the same time change the bits of
// different edges in the same words: with `Concurrent`, each change is an
// atomic read-modify-write. Otherwise a change is a plain load and store
// (relaxed atomics compile to ordinary instructions).

#ifndef CGAL_MESH_GRADATION_INTERNAL_EDGE_FLAGS_H
#define CGAL_MESH_GRADATION_INTERNAL_EDGE_FLAGS_H

#include <atomic>
#include <bitset>
#include <cstddef>
#include <cstdint>
#include <memory>

namespace CGAL {
namespace Mesh_gradation {
namespace internal {

template <bool Concurrent>
class Edge_flags
{
public:
  /// Every flag down, for the names 0..name_bound-1.
  explicit Edge_flags(std::size_t name_bound)
    : words_((name_bound + 63) / 64), queued_(new Word[words_]), stalled_(new Word[words_])
  {
    for(std::size_t i = 0; i < words_; ++i) {
      queued_[i].store(0, std::memory_order_relaxed);
      stalled_[i].store(0, std::memory_order_relaxed);
    }
  }

  bool queued(std::uint32_t e) const { return test(queued_[e / 64], e); }

  /// Queues e, which also forgets that it stalled.
  void queue(std::uint32_t e)
  {
    set(queued_[e / 64], e);
    if(test(stalled_[e / 64], e))
      clear(stalled_[e / 64], e);
  }
  void unqueue(std::uint32_t e) { clear(queued_[e / 64], e); }
  void stall(std::uint32_t e) { set(stalled_[e / 64], e); }

  std::size_t number_of_stalled() const
  {
    std::size_t count = 0;
    for(std::size_t i = 0; i < words_; ++i)
      count += std::bitset<64>(stalled_[i].load(std::memory_order_relaxed)).count();
    return count;
  }

private:
  typedef std::atomic<std::uint64_t> Word;

  static std::uint64_t bit(std::uint32_t e) { return std::uint64_t(1) << (e % 64); }
  static bool test(const Word& w, std::uint32_t e) { return (w.load(std::memory_order_relaxed) & bit(e)) != 0; }
  static void set(Word& w, std::uint32_t e)
  {
    if constexpr(Concurrent)
      w.fetch_or(bit(e), std::memory_order_relaxed);
    else
      w.store(w.load(std::memory_order_relaxed) | bit(e), std::memory_order_relaxed);
  }
  static void clear(Word& w, std::uint32_t e)
  {
    if constexpr(Concurrent)
      w.fetch_and(~bit(e), std::memory_order_relaxed);
    else
      w.store(w.load(std::memory_order_relaxed) & ~bit(e), std::memory_order_relaxed);
  }

  std::size_t words_;
  std::unique_ptr<Word[]> queued_, stalled_;
};

} // namespace internal
} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_INTERNAL_EDGE_FLAGS_H
