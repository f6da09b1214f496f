// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The loop shapes the parallel code needs: over indices, over ranges of
// vertices, two calls at once, and one call beside the calling thread's
// work; counts, and the first index a loop found wrong.
// On TBB when it is linked (CGAL_LINKED_WITH_TBB), sequential otherwise, so
// that callers need no #ifdef of their own.

#ifndef CGAL_MESH_GRADATION_INTERNAL_PARALLEL_FOR_H
#define CGAL_MESH_GRADATION_INTERNAL_PARALLEL_FOR_H

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>
#include <tbb/task_arena.h>
#include <tbb/task_group.h>
#endif

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>

namespace CGAL {
namespace Mesh_gradation {
namespace internal {

/// How many threads TBB gives a parallel loop here (1 without TBB).
inline std::size_t number_of_threads()
{
#ifdef CGAL_LINKED_WITH_TBB
  return std::size_t((std::max)(1, tbb::this_task_arena::max_concurrency()));
#else
  return 1;
#endif
}

/// Calls f(i) for i in [0, k), on as many threads as TBB gives.
template <class F>
void for_each_index_in_parallel(std::size_t k, const F& f)
{
#ifdef CGAL_LINKED_WITH_TBB
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, k, 1), [&](const tbb::blocked_range<std::size_t>& r) {
    for(std::size_t i = r.begin(); i != r.end(); ++i)
      f(i);
  });
#else
  for(std::size_t i = 0; i < k; ++i)
    f(i);
#endif
}

/// Calls f(begin, end) on consecutive ranges that cover [0, k), on as many
/// threads as TBB gives: for loops over vertices, whose iterations are too
/// short to be tasks one by one.
template <class F>
void for_each_range_in_parallel(std::size_t k, const F& f)
{
#ifdef CGAL_LINKED_WITH_TBB
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, k, 4096),
                    [&](const tbb::blocked_range<std::size_t>& r) { f(r.begin(), r.end()); });
#else
  f(std::size_t(0), k);
#endif
}

/// Calls f() and g(), at the same time if TBB is there.
template <class F, class G>
void invoke_in_parallel(const F& f, const G& g)
{
#ifdef CGAL_LINKED_WITH_TBB
  tbb::parallel_invoke(f, g);
#else
  f();
  g();
#endif
}

/// Calls main() on the calling thread, and beside() on another one if TBB
/// has one free (else after main()). An exception from main() is thrown
/// first, whatever beside() did, so that errors do not depend on the threads.
template <class Main, class Beside>
void run_beside(const Main& main, const Beside& beside)
{
#ifdef CGAL_LINKED_WITH_TBB
  std::exception_ptr beside_error;
  tbb::task_group group;
  group.run([&] {
    try {
      beside();
    } catch(...) {
      beside_error = std::current_exception();
    }
  });
  try {
    main();
  } catch(...) {
    group.wait();
    throw;
  }
  group.wait();
  if(beside_error)
    std::rethrow_exception(beside_error);
#else
  main();
  beside();
#endif
}

/// Lowers `first` to `i` if `i` is smaller: loops on several threads keep
/// the first index where something is wrong, so that the error they report
/// is the one a sequential loop reports.
inline void keep_smallest(std::atomic<std::size_t>& first, std::size_t i)
{
  std::size_t seen = first.load();
  while(i < seen && !first.compare_exchange_weak(seen, i)) {
  }
}

/// for_each_range_in_parallel() if `Parallel`, else one call f(0, k).
template <bool Parallel, class F>
void for_each_range(std::size_t k, const F& f)
{
  if constexpr(Parallel)
    for_each_range_in_parallel(k, f);
  else
    f(std::size_t(0), k);
}

/// How many i in [0, k) make f(i) true, f being called once for each: in
/// order on the calling thread, or with `Parallel` on several threads.
template <bool Parallel, class F>
std::size_t count_indices(std::size_t k, const F& f)
{
  std::atomic<std::size_t> count(0);
  for_each_range<Parallel>(k, [&](std::size_t begin, std::size_t end) {
    std::size_t found = 0;
    for(std::size_t i = begin; i < end; ++i)
      if(f(i))
        ++found;
    count += found;
  });
  return count;
}

/// The first i in [0, k) that makes f(i) true, or k; with `Parallel`, found
/// on several threads (each range stops at the first it finds).
template <bool Parallel, class F>
std::size_t first_index(std::size_t k, const F& f)
{
  std::atomic<std::size_t> first(k);
  for_each_range<Parallel>(k, [&](std::size_t begin, std::size_t end) {
    for(std::size_t i = begin; i < end && i < first.load(); ++i)
      if(f(i)) {
        keep_smallest(first, i);
        return;
      }
  });
  return first;
}

} // namespace internal
} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_INTERNAL_PARALLEL_FOR_H
