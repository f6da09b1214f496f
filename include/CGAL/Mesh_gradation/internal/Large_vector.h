// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The vector type of the arrays that grow with the mesh (the snapshot's rows,
// arcs and points, the blocks' members, the Dijkstra's buckets): a
// std::vector on std::allocator.
//
// Opt-in: defining CGAL_MESH_GRADATION_USE_HUGE_PAGES (before the first
// include of the package) on Linux puts these arrays, from 2 MiB, on mappings
// of their own, advised for transparent huge pages (MADV_HUGEPAGE; the kernel
// must have them in "always" or "madvise" mode). A call on a large mesh
// writes most of its arrays once, right after allocating them, so where a
// first-touch page fault is dear (as in some virtual machines), one fault per
// 2 MiB instead of one per 4 KiB can be a large part of a call; where faults
// are cheap it changes little. A mapping is also given back to the system
// when the array is freed, where a large heap block may stay resident. Only
// where the memory comes from changes: the vectors, and the results, are the
// same either way.

#ifndef CGAL_MESH_GRADATION_INTERNAL_LARGE_VECTOR_H
#define CGAL_MESH_GRADATION_INTERNAL_LARGE_VECTOR_H

#include <cstddef>
#include <memory>
#include <vector>

#if defined(CGAL_MESH_GRADATION_USE_HUGE_PAGES) && defined(__linux__)
#include <new>

#include <sys/mman.h>
#endif

namespace CGAL {
namespace Mesh_gradation {
namespace internal {

#if defined(CGAL_MESH_GRADATION_USE_HUGE_PAGES) && defined(__linux__)

/// A standard allocator whose arrays of 2 MiB or more are mapped from the
/// kernel, advised for huge pages, and unmapped when freed; `operator new`
/// for smaller ones. A mapping's length is a whole number of 2 MiB pages,
/// which Linux then aligns to them (an unaligned head and tail would fault
/// in 4 KiB at a time).
template <class T>
struct Huge_page_allocator
{
  typedef T value_type;

  Huge_page_allocator() = default;
  template <class U>
  Huge_page_allocator(const Huge_page_allocator<U>&) noexcept
  {}

  T* allocate(std::size_t n)
  {
    if(n > std::size_t(-1) / sizeof(T))
      throw std::bad_array_new_length();
    if(!is_mapped(n))
      return static_cast<T*>(::operator new(n * sizeof(T)));
    void* p = mmap(nullptr, mapped_bytes(n), PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if(p == MAP_FAILED)
      throw std::bad_alloc();
#ifdef MADV_HUGEPAGE
    (void)madvise(p, mapped_bytes(n), MADV_HUGEPAGE); // only a hint
#endif
    return static_cast<T*>(p);
  }

  void deallocate(T* p, std::size_t n) noexcept
  {
    if(is_mapped(n))
      (void)munmap(p, mapped_bytes(n));
    else
      ::operator delete(p);
  }

  template <class U>
  bool operator==(const Huge_page_allocator<U>&) const noexcept
  {
    return true;
  }
  template <class U>
  bool operator!=(const Huge_page_allocator<U>&) const noexcept
  {
    return false;
  }

private:
  static constexpr std::size_t huge_page = std::size_t(2) << 20;
  static bool is_mapped(std::size_t n) { return n * sizeof(T) >= huge_page; }
  static std::size_t mapped_bytes(std::size_t n) { return (n * sizeof(T) + huge_page - 1) / huge_page * huge_page; }
};

template <class T>
using Large_vector_allocator = Huge_page_allocator<T>;

#else

template <class T>
using Large_vector_allocator = std::allocator<T>;

#endif

/// The arrays that grow with the mesh.
template <class T>
using Large_vector = std::vector<T, Large_vector_allocator<T> >;

} // namespace internal
} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_INTERNAL_LARGE_VECTOR_H
