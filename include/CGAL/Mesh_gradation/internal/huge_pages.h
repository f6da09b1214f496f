// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Transitional: the old names of Large_vector.h, until the files that still
// use them move to it.

#ifndef CGAL_MESH_GRADATION_INTERNAL_HUGE_PAGES_H
#define CGAL_MESH_GRADATION_INTERNAL_HUGE_PAGES_H

#include <CGAL/Mesh_gradation/internal/Large_vector.h>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Mesh_gradation {
namespace internal {

template <class T>
using Mapped_allocator = Large_vector_allocator<T>;

template <class T>
using Mapped_vector = Large_vector<T>;

template <class T, class Allocator>
void reserve_on_huge_pages(std::vector<T, Allocator>& v, std::size_t n)
{
  v.reserve(n);
}

template <class T, class Allocator>
void assign_on_huge_pages(std::vector<T, Allocator>& v, std::size_t n, const T& value)
{
  v.assign(n, value);
}

inline bool populate_pages(void*, std::size_t) { return false; }

} // namespace internal
} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_INTERNAL_HUGE_PAGES_H
