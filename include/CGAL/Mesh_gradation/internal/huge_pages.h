// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Large arrays on transparent huge pages. A gradation call writes arrays of
// tens of megabytes once, right after allocating them, so first-touch page
// faults are a large part of a fast call: on a 2-core VM, 10-14 us per 4 KiB
// page made them two thirds of a scalar call on a million vertices
// (benchmark/README.md). Where the kernel has transparent huge pages in
// "madvise" mode (a common default), a hint gets 2 MiB pages, one fault each.
// Define CGAL_MESH_GRADATION_NO_HUGE_PAGES to turn the hint off.
//
// A large temporary freed during a call is a second matter: taken from the
// heap (where a process that freed a large mesh has room), its pages stay
// resident after it is freed, and the call's peak grows by what later arrays
// do not reuse (31 MiB on a million-point Delaunay mesh). Mapped_allocator maps
// such arrays from the kernel and unmaps them when they are freed.
// CGAL_MESH_GRADATION_NO_HUGE_PAGES also turns the mapping off (operator new).
//
// The snapshot's arrays, the sizes and the queues of the Dijkstra are
// Mapped_vector's: from 2 MiB they are mapped whole 2 MiB pages at a time
// (heap arrays, and mappings of other lengths, are not aligned to them, and
// their ends fault in 4 KiB at a time), and resize() writes nothing, so that
// the loop that fills an array is its first touch, not a zero-fill before it.
// On a million-vertex cube, a parallel call went from about 8000 faults to
// 1200 (benchmark/README.md).
//
// An array that several threads fill in scattered order (the snapshot's arcs)
// is populated first, on one thread. On a 2-vCPU VM whose balloon hands freed
// memory back to the host, two threads faulting such memory at once made the
// arcs' placement three times slower in most calls; one thread faulting it
// all did not (benchmark/README.md).

#ifndef CGAL_MESH_GRADATION_INTERNAL_HUGE_PAGES_H
#define CGAL_MESH_GRADATION_INTERNAL_HUGE_PAGES_H

#include <cstddef>
#include <cstdint>
#include <iterator>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

#if defined(__linux__) && !defined(CGAL_MESH_GRADATION_NO_HUGE_PAGES)
#include <sys/mman.h>
#endif

namespace CGAL {
namespace Mesh_gradation {
namespace internal {

#if defined(__linux__) && !defined(CGAL_MESH_GRADATION_NO_HUGE_PAGES)
/// madvise() on the whole 4 KiB pages of [p, p + bytes), for arrays of 2 MiB
/// or more; returns whether the kernel accepted it.
inline bool advise_whole_pages(const void* p, std::size_t bytes, int advice)
{
  constexpr std::uintptr_t page = 4096, smallest = std::uintptr_t(2) << 20;
  if(bytes < smallest)
    return false;
  const std::uintptr_t begin = (reinterpret_cast<std::uintptr_t>(p) + page - 1) & ~(page - 1);
  const std::uintptr_t end = (reinterpret_cast<std::uintptr_t>(p) + bytes) & ~(page - 1);
  return madvise(reinterpret_cast<void*>(begin), end - begin, advice) == 0;
}
#endif

/// Asks the kernel to back the whole 4 KiB pages of [p, p + bytes) with huge
/// pages when they are first touched. Only a hint: without effect off Linux,
/// for arrays under 2 MiB, or where the kernel declines.
inline void advise_huge_pages(const void* p, std::size_t bytes)
{
#if defined(__linux__) && defined(MADV_HUGEPAGE) && !defined(CGAL_MESH_GRADATION_NO_HUGE_PAGES)
  (void)advise_whole_pages(p, bytes, MADV_HUGEPAGE);
#else
  (void)p;
  (void)bytes;
#endif
}

/// Faults in the whole 4 KiB pages of [p, p + bytes) now, on this thread, for
/// writing (MADV_POPULATE_WRITE, Linux 5.14 and later). Only a hint, like
/// advise_huge_pages(): returns whether the kernel did it; without effect for
/// arrays under 2 MiB. The range must be mapped; what it holds is kept.
inline bool populate_pages(void* p, std::size_t bytes)
{
#if defined(__linux__) && defined(MADV_POPULATE_WRITE) && !defined(CGAL_MESH_GRADATION_NO_HUGE_PAGES)
  return advise_whole_pages(p, bytes, MADV_POPULATE_WRITE);
#else
  (void)p;
  (void)bytes;
  return false;
#endif
}

/// `v.reserve(n)`, with new storage advised for huge pages before anything
/// is written to it (`v`'s elements are then moved there). Storage that is
/// large enough is kept.
template <class T, class Allocator>
void reserve_on_huge_pages(std::vector<T, Allocator>& v, std::size_t n)
{
  if(v.capacity() >= n)
    return;
  std::vector<T, Allocator> larger(v.get_allocator());
  larger.reserve(n);
  advise_huge_pages(larger.data(), n * sizeof(T));
  larger.insert(larger.end(), std::make_move_iterator(v.begin()), std::make_move_iterator(v.end()));
  v.swap(larger);
}

/// `v.assign(n, value)` on storage advised for huge pages.
template <class T, class Allocator>
void assign_on_huge_pages(std::vector<T, Allocator>& v, std::size_t n, const T& value)
{
  v.clear();
  reserve_on_huge_pages(v, n);
  v.assign(n, value);
}

/// A standard allocator whose arrays of 2 MiB or more are mapped from the
/// kernel (and advised for huge pages), and unmapped when freed, on Linux;
/// `operator new` elsewhere and for smaller arrays. A mapping's length is a
/// whole number of 2 MiB pages, which Linux then aligns to them: otherwise
/// the unaligned head and tail of every array fault in 4 KiB at a time (8000
/// faults, 13 us each, in a parallel call on a million vertices).
template <class T>
struct Mapped_allocator
{
  typedef T value_type;

  Mapped_allocator() = default;
  template <class U>
  Mapped_allocator(const Mapped_allocator<U>&) noexcept
  {}

  T* allocate(std::size_t n)
  {
    if(n > std::size_t(-1) / sizeof(T))
      throw std::bad_array_new_length();
#if defined(__linux__) && !defined(CGAL_MESH_GRADATION_NO_HUGE_PAGES)
    if(is_mapped(n)) {
      void* p = mmap(nullptr, mapped_bytes(n), PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
      if(p == MAP_FAILED)
        throw std::bad_alloc();
      advise_huge_pages(p, mapped_bytes(n));
      return static_cast<T*>(p);
    }
#endif
    return static_cast<T*>(::operator new(n * sizeof(T)));
  }

  void deallocate(T* p, std::size_t n) noexcept
  {
#if defined(__linux__) && !defined(CGAL_MESH_GRADATION_NO_HUGE_PAGES)
    if(is_mapped(n)) {
      (void)munmap(p, mapped_bytes(n));
      return;
    }
#endif
    ::operator delete(p);
    (void)n;
  }

  /// Construction without a value default-initialises: trivial elements are
  /// left unwritten, so that `resize()` touches no page.
  template <class U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible<U>::value)
  {
    ::new(static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args)
  {
    ::new(static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }

  template <class U>
  bool operator==(const Mapped_allocator<U>&) const noexcept
  {
    return true;
  }
  template <class U>
  bool operator!=(const Mapped_allocator<U>&) const noexcept
  {
    return false;
  }

private:
  static bool is_mapped(std::size_t n) { return n * sizeof(T) >= (std::size_t(2) << 20); }
  static std::size_t mapped_bytes(std::size_t n)
  {
    constexpr std::size_t huge_page = std::size_t(2) << 20;
    return (n * sizeof(T) + huge_page - 1) / huge_page * huge_page;
  }
};

/// A vector on Mapped_allocator: `resize()` leaves trivial elements unwritten,
/// so that the loop that fills them is their first touch. Every element must
/// be written before it is read; `assign()`, `push_back()` and the rest are
/// those of `std::vector`.
template <class T>
using Mapped_vector = std::vector<T, Mapped_allocator<T> >;

} // namespace internal
} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_INTERNAL_HUGE_PAGES_H
