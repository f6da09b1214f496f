// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Maps a vertex descriptor to its number (its position in the graph's vertex
// enumeration), fast, for the kinds of descriptors meshes use:
//  - a user's `vertex_index_map`, or an integral descriptor (Surface_mesh,
//    adjacency_list with vecS, plain indices): a direct table (an index map
//    that is one of Boost's associative property maps is not read: a key it
//    lacks would be inserted into the caller's container, Boost gives no way
//    to test one without reading it, and such a map is no faster than the
//    tables below, which are used instead);
//  - a handle (triangulations, Polyhedron_3, Linear_cell_complex): elements
//    live in runs of consecutive addresses, found through a hash table of
//    memory pages (no hashing of every vertex's pointer);
//  - anything else: a hash map.

#ifndef CGAL_MESH_GRADATION_INTERNAL_VERTEX_NUMBERING_H
#define CGAL_MESH_GRADATION_INTERNAL_VERTEX_NUMBERING_H

#include <boost/functional/hash.hpp>
#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <type_traits>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_gradation {
namespace internal {

constexpr std::uint32_t no_number = (std::numeric_limits<std::uint32_t>::max)();

/// Numbers keyed by an integer: a direct table when the keys are dense
/// (indices, possibly with the gaps of removed elements), a hash map otherwise,
/// so that no key value can cause a huge allocation. Keys equal to the
/// numbers (0, 1, 2, ... in order, as Surface_mesh and vecS graphs give) need
/// no table at all; the pending list only starts at the first key that differs.
class Integer_numbering
{
public:
  void insert(std::size_t key, std::uint32_t number)
  {
    if(identity_ && key == number) {
      identity_size_ = key + 1; // pending_ stays empty while every key equals its number
      return;
    }
    if(identity_) {
      identity_ = false;
      pending_.reserve((std::max)(reserved_, std::size_t(number) + 1));
      for(std::uint32_t i = 0; i < number; ++i)
        pending_.emplace_back(i, i);
    }
    pending_.emplace_back(key, number);
  }
  void reserve(std::size_t n) { reserved_ = n; }

  /// Builds the table; returns the number of a vertex whose key repeats an
  /// earlier one, or no_number. Call once, after the last insert().
  std::uint32_t finish()
  {
    if(identity_)
      return no_number; // numbers are distinct, so are the keys
    std::size_t largest = 0;
    for(const auto& kn : pending_)
      largest = (std::max)(largest, kn.first);
    dense_ = largest < 4 * pending_.size() + 1024;
    if(dense_)
      table_.assign(pending_.empty() ? 0 : largest + 1, no_number);
    std::uint32_t duplicate = no_number;
    for(const auto& kn : pending_) {
      const bool fresh = dense_ ? (table_[kn.first] == no_number) : sparse_.emplace(kn.first, kn.second).second;
      if(!fresh) {
        duplicate = kn.second;
        break;
      }
      if(dense_)
        table_[kn.first] = kn.second;
    }
    std::vector<std::pair<std::size_t, std::uint32_t> >().swap(pending_);
    return duplicate;
  }

  std::uint32_t find(std::size_t key) const
  {
    if(identity_)
      return key < identity_size_ ? std::uint32_t(key) : no_number;
    if(dense_)
      return key < table_.size() ? table_[key] : no_number;
    const auto it = sparse_.find(key);
    return it == sparse_.end() ? no_number : it->second;
  }

private:
  bool identity_ = true;
  std::size_t identity_size_ = 0;
  std::size_t reserved_ = 0;
  std::vector<std::pair<std::size_t, std::uint32_t> > pending_;
  bool dense_ = true;
  std::vector<std::uint32_t> table_;
  std::unordered_map<std::size_t, std::uint32_t> sparse_;
};

/// Numbers keyed by the address of an element of type T. Containers put
/// their elements in runs of consecutive addresses (a Compact_container's
/// blocks: about 350 runs for a million vertices; a list's separate
/// allocations: one element per run). A hash table maps each 4 KiB page to
/// the runs that overlap it, so that a lookup is one probe and a search among
/// the few runs of one page. (A binary search over all the runs costs a
/// cache miss per step, on every lookup of an edge scan; the lookups come in
/// no order, so a cache of the last run would miss.) Lookups only read:
/// several threads can search at once.
template <class T>
class Address_numbering
{
  struct Run
  {
    std::uintptr_t first_address;
    std::uint32_t first_number;
    std::uint32_t count;
  };
  struct Page // the runs [first_run, first_run + run_count) overlap the page
  {
    std::uintptr_t page = 0; // 0: an empty slot (no element lies in page 0)
    std::uint32_t first_run = 0;
    std::uint32_t run_count = 0;
  };

public:
  void insert(const T* element, std::uint32_t number)
  {
    const std::uintptr_t a = reinterpret_cast<std::uintptr_t>(element);
    if(!runs_.empty()) {
      Run& last = runs_.back();
      if(a == last.first_address + stride * last.count &&
         number == last.first_number + last.count) {
        ++last.count;
        return;
      }
    }
    runs_.push_back(Run{a, number, 1});
  }

  /// Sorts the runs by address and builds the page table; returns the number
  /// of an element listed twice (overlapping runs), or no_number.
  std::uint32_t finish()
  {
    std::sort(runs_.begin(), runs_.end(),
              [](const Run& x, const Run& y) { return x.first_address < y.first_address; });
    for(std::size_t i = 1; i < runs_.size(); ++i)
      if(runs_[i].first_address < end_of(runs_[i - 1]))
        return runs_[i].first_number;
    std::size_t pages = 0; // distinct pages: those of consecutive runs may be shared
    for(std::size_t i = 0; i < runs_.size(); ++i) {
      const std::uintptr_t first = i > 0 ? (std::max)(first_page(runs_[i]), last_page(runs_[i - 1]) + 1)
                                         : first_page(runs_[i]);
      pages += last_page(runs_[i]) + 1 - (std::min)(first, last_page(runs_[i]) + 1);
    }
    std::size_t slots = 16;
    while(slots < 2 * pages)
      slots *= 2;
    table_.assign(slots, Page());
    mask_ = slots - 1;
    for(std::size_t i = 0; i < runs_.size(); ++i)
      for(std::uintptr_t page = first_page(runs_[i]); page <= last_page(runs_[i]); ++page) {
        Page& slot = slot_of(page);
        if(slot.page == 0)
          slot = Page{page, std::uint32_t(i), 0};
        ++slot.run_count; // the runs are sorted: those of a page are consecutive
      }
    return no_number;
  }

  /// The number of `element`, or no_number.
  std::uint32_t find(const T* element) const
  {
    if(table_.empty())
      return no_number;
    const std::uintptr_t a = reinterpret_cast<std::uintptr_t>(element);
    const Page& slot = slot_of(a / page_size);
    if(slot.page == 0)
      return no_number;
    // The last run of the page starting at or before a.
    std::size_t first = slot.first_run, count = slot.run_count;
    while(count > 1) {
      const std::size_t half = count / 2;
      first = runs_[first + half].first_address <= a ? first + half : first;
      count -= half;
    }
    const Run& r = runs_[first];
    if(a < r.first_address || a >= end_of(r) || (a - r.first_address) % stride != 0)
      return no_number;
    return r.first_number + std::uint32_t((a - r.first_address) / stride);
  }

private:
  static constexpr std::uintptr_t stride = sizeof(T);
  static constexpr std::uintptr_t page_size = 4096;
  static std::uintptr_t end_of(const Run& r) { return r.first_address + stride * r.count; }
  static std::uintptr_t first_page(const Run& r) { return r.first_address / page_size; }
  static std::uintptr_t last_page(const Run& r) { return (end_of(r) - 1) / page_size; }

  // Linear probing from a multiplicative hash; the table is at most half full.
  template <class Self>
  static auto& slot_in(Self& self, std::uintptr_t page)
  {
    std::size_t i = std::size_t((std::uint64_t(page) * 0x9E3779B97F4A7C15ull) >> 20) & self.mask_;
    while(self.table_[i].page != 0 && self.table_[i].page != page)
      i = (i + 1) & self.mask_;
    return self.table_[i];
  }
  Page& slot_of(std::uintptr_t page) { return slot_in(*this, page); }
  const Page& slot_of(std::uintptr_t page) const { return slot_in(*this, page); }

  std::vector<Run> runs_;
  std::vector<Page> table_;
  std::size_t mask_ = 0;
};

template <class D, class = void>
struct Is_handle : std::false_type {};
template <class D>
struct Is_handle<D, std::void_t<decltype(&*std::declval<const D&>())> >
  : std::negation<std::is_void<std::remove_pointer_t<D> > > {};

template <class D, bool IsHandle>
struct Element_of { typedef int type; };
template <class D>
struct Element_of<D, true>
{
  typedef std::remove_const_t<std::remove_reference_t<decltype(*std::declval<const D&>())> > type;
};

template <class Map>
struct Is_boost_associative_map : std::false_type {};
template <class C>
struct Is_boost_associative_map<boost::associative_property_map<C> > : std::true_type {};
template <class C>
struct Is_boost_associative_map<boost::const_associative_property_map<C> > : std::true_type {};

/// Descriptor -> number, choosing the fastest table for the descriptor type.
/// `IndexMap` is `void` when the caller gave no vertex index map.
template <class VertexDescriptor, class IndexMap = void>
class Vertex_numbering
{
  static constexpr bool use_index_map = !std::is_void<IndexMap>::value && !Is_boost_associative_map<IndexMap>::value;
  static constexpr bool use_integer = !use_index_map &&
                                      std::is_convertible<VertexDescriptor, std::size_t>::value &&
                                      !std::is_pointer<VertexDescriptor>::value;
  static constexpr bool use_address = !use_index_map && !use_integer &&
                                      Is_handle<VertexDescriptor>::value;

  typedef std::conditional_t<use_index_map, IndexMap, int> Index_map_or_nothing;
  typedef std::conditional_t<std::is_void<IndexMap>::value, int, IndexMap> Given_index_map;
  static Index_map_or_nothing kept(const Given_index_map& index_map)
  {
    if constexpr(use_index_map)
      return index_map;
    else
      return (void)index_map, 0;
  }

  typedef typename Element_of<VertexDescriptor, use_address>::type Element;

public:
  Vertex_numbering() = default;
  explicit Vertex_numbering(const Given_index_map& index_map) : index_map_(kept(index_map)) {}

  void insert(const VertexDescriptor& v, std::uint32_t number)
  {
    if constexpr(use_index_map) {
      integer_.insert(static_cast<std::size_t>(get(index_map_, v)), number);
    } else if constexpr(use_integer) {
      integer_.insert(static_cast<std::size_t>(v), number);
    } else if constexpr(use_address) {
      address_.insert(&*v, number);
    } else {
      if(!hashed_.emplace(v, number).second && duplicate_ == no_number)
        duplicate_ = number;
    }
  }

  /// Room for `n` vertices (a hint).
  void reserve(std::size_t n)
  {
    if constexpr(use_index_map || use_integer)
      integer_.reserve(n);
    else if constexpr(!use_address)
      hashed_.reserve(n);
  }

  /// Call once all vertices are inserted. Returns the number of a vertex whose
  /// key (index or element) repeats an earlier one, or no_number.
  std::uint32_t finish()
  {
    if constexpr(use_index_map || use_integer)
      return integer_.finish();
    else if constexpr(use_address)
      return address_.finish();
    else
      return duplicate_;
  }

  /// True if keys come from the caller's vertex_index_map (given, and not associative).
  static constexpr bool uses_index_map() { return use_index_map; }

  /// The number of `v`, or no_number. Several threads can search at once.
  std::uint32_t find(const VertexDescriptor& v) const
  {
    if constexpr(use_index_map) {
      return integer_.find(static_cast<std::size_t>(get(index_map_, v)));
    } else if constexpr(use_integer) {
      return integer_.find(static_cast<std::size_t>(v));
    } else if constexpr(use_address) {
      return address_.find(&*v);
    } else {
      auto it = hashed_.find(v);
      return it == hashed_.end() ? no_number : it->second;
    }
  }

private:
  Index_map_or_nothing index_map_{};
  std::uint32_t duplicate_ = no_number;
  Integer_numbering integer_;
  Address_numbering<Element> address_;
  std::unordered_map<VertexDescriptor, std::uint32_t, boost::hash<VertexDescriptor> > hashed_;
};

} // namespace internal
} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_INTERNAL_VERTEX_NUMBERING_H
