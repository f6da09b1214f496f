// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Takes the snapshot (Edge_graph) of any graph that has a model of
// GradationGraphTraits: one pass over the vertices, one over their points,
// one over the edges, then compressed rows without duplicate edges or loops,
// each in the order its edges were enumerated (not sorted: Edge_graph.h).
// Lengths are not stored (see Edge_graph.h). In a parallel call, the points
// are read, the arcs placed in their rows and the repeats dropped on several
// threads, and work that needs only the points runs beside the enumeration of
// the edges, which the mesh's traits do on one thread, or on several if they
// can enumerate them in parts; the result is the same, or the same
// renumbered if the caller asks for it (Graph_snapshot.h), up to the order
// within each row where the edges come in parts (their order then depends on
// the number of parts): the same once the rows are sorted.

#ifndef CGAL_MESH_GRADATION_INTERNAL_BUILD_EDGE_GRAPH_H
#define CGAL_MESH_GRADATION_INTERNAL_BUILD_EDGE_GRAPH_H

#include <CGAL/Mesh_gradation/Invalid_input_error.h>
#include <CGAL/Mesh_gradation/internal/Edge_graph.h>
#include <CGAL/Mesh_gradation/internal/Vertex_numbering.h>
#include <CGAL/Mesh_gradation/internal/error_messages.h>
#include <CGAL/Mesh_gradation/internal/Large_vector.h>
#include <CGAL/Mesh_gradation/internal/parallel_for.h>
#include <CGAL/Mesh_gradation/internal/point_access.h>

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_gradation {
namespace internal {

/// Whether `Traits` has the optional member `for_each_edge_in_part(g, part,
/// parts, f)`, which enumerates the edges in parts that may run at once.
template <class Traits, class Graph, class = void>
struct Has_edge_parts : std::false_type {};

template <class Traits, class Graph>
struct Has_edge_parts<Traits, Graph,
                      std::void_t<decltype(Traits::for_each_edge_in_part(
                        std::declval<const Graph&>(), std::size_t(0), std::size_t(1),
                        std::declval<void (*)(const typename Traits::vertex_descriptor&,
                                              const typename Traits::vertex_descriptor&)>()))> >
  : std::true_type
{};

/// Calls `f(pair)` for the pairs at positions [begin, end) of the lists taken
/// one after the other, first to last if `Forward`, else last to first. (`f`
/// is taken by value, and should capture by value what its loop reads: held
/// by reference, each would be read again after every store of a vertex
/// number, which may alias it, and the placement below would read them again
/// for every arc it writes.)
template <bool Forward, class PairLists, class F>
void for_each_pair_between(const PairLists& lists, std::size_t begin, std::size_t end, F f)
{
  std::size_t list_begin = 0; // the position of the list's first pair
  std::vector<std::pair<std::size_t, std::size_t> > local(lists.size()); // [begin, end) within each list
  for(std::size_t l = 0; l < lists.size(); ++l) {
    const std::size_t list_end = list_begin + lists[l].size();
    local[l] = {(std::min)((std::max)(begin, list_begin), list_end) - list_begin,
                (std::max)((std::min)(end, list_end), list_begin) - list_begin};
    list_begin = list_end;
  }
  for(std::size_t k = 0; k < lists.size(); ++k) {
    const std::size_t l = Forward ? k : lists.size() - 1 - k;
    const auto* const list = lists[l].data();
    if constexpr(Forward)
      for(std::size_t e = local[l].first; e < local[l].second; ++e)
        f(list[e]);
    else
      for(std::size_t e = local[l].second; e-- > local[l].first;)
        f(list[e]);
  }
}

/// Moves the enumerated edges (`pairs`, lists of them), the degrees (`degree[u + 1]`), the
/// descriptors and the points to the numbering given as the old numbers by
/// new number, on several threads.
template <class Id, class Pairs, class Descriptors, class Positions>
void renumber_pairs(const Large_vector<Id>& old_number, Pairs& pairs, Large_vector<std::size_t>& degree,
                    Descriptors& vertex_list, Positions& position)
{
  const std::size_t n = old_number.size();
  Large_vector<Id> new_number;
  Large_vector<std::size_t> new_degree;
  Descriptors new_list;
  Positions new_position;
  new_number.resize(n); // all filled below
  new_degree.resize(n + 1);
  new_list.resize(n);
  new_position.resize(n);
  new_degree[0] = 0;
  for_each_range_in_parallel(n, [&](std::size_t begin, std::size_t end) {
    for(std::size_t i = begin; i < end; ++i) {
      const Id old = old_number[i];
      new_number[old] = Id(i);
      new_degree[i + 1] = degree[old + 1];
      new_list[i] = vertex_list[old];
      new_position[i] = position[old];
    }
  });
  for(auto& list : pairs)
    for_each_range_in_parallel(list.size(), [&](std::size_t begin, std::size_t end) {
      for(std::size_t e = begin; e < end; ++e)
        list[e] = {new_number[list[e].first], new_number[list[e].second]};
    });
  degree = std::move(new_degree);
  vertex_list = std::move(new_list);
  position = std::move(new_position);
}

/// Fills `graph` and `vertex_list` (the descriptors, by number). The vertices
/// are enumerated on the calling thread, and the edges too unless the traits
/// enumerate them in parts; with `Parallel`, the points are read, the parts
/// enumerated, the arcs placed and the repeats dropped on several threads, and
/// `beside_edges()` (which may read `graph.position` only) runs on another
/// thread during the edge pass; without, after it. Then `renumber()` may
/// return a new numbering, as the old numbers by new number (empty: the
/// numbers stay those of the enumeration); the arcs are placed in it.
template <int Dimension, class Traits, bool Parallel, class Graph, class VertexPointMap, class GeomTraits,
          class Numbering, class BesideEdges, class Renumber>
void build_edge_graph(const Graph& g, const VertexPointMap& vpm, const GeomTraits& gt,
                      Numbering& numbering, const char* function_name,
                      Large_vector<typename Traits::vertex_descriptor>& vertex_list,
                      Edge_graph<Dimension>& graph, const BesideEdges& beside_edges, const Renumber& renumber)
{
  typedef Metric_geometry<Dimension> Geometry;
  typedef std::uint32_t Id;

  // Vertices: number and coordinates.
  vertex_list.clear();
  graph.position.clear();
  {
    // Counted first, so that these arrays are not copied over and over as
    // they grow one vertex at a time.
    const auto range = Traits::vertices(g);
    const std::size_t count = std::size_t(std::distance(range.begin(), range.end()));
    vertex_list.reserve(count);
    graph.position.reserve(count);
    numbering.reserve(count);
  }
  for(const auto& v : Traits::vertices(g)) {
    const std::size_t number = vertex_list.size();
    if(number >= no_number)
      throw Invalid_input_error(std::string(function_name) +
                                  ": more than 2^32 - 1 vertices are not supported",
                                "graph");
    numbering.insert(v, Id(number));
    vertex_list.push_back(v);
  }
  const std::size_t n = vertex_list.size();
  // The coordinates, on several threads with `Parallel` (the point map is
  // only read). An error names the first vertex by number, as one pass would.
  graph.position.resize(n);
  std::atomic<std::size_t> first_not_finite(n);
  for_each_range<Parallel>(n, [&](std::size_t begin, std::size_t end) {
    for(std::size_t i = begin; i < end; ++i) {
      const auto xyz = Geometry::coordinates(Geometry::bare_point(gt, get(vpm, vertex_list[i])));
      graph.position[i] = xyz;
      if(!std::all_of(xyz.begin(), xyz.end(), [](double c) { return std::isfinite(c); }))
        keep_smallest(first_not_finite, i);
    }
  });
  if(first_not_finite < n) {
    const auto& xyz = graph.position[first_not_finite];
    throw Invalid_input_error(std::string(function_name) + ": " + describe_vertex(first_not_finite, xyz) +
                                " has a non-finite coordinate (vertex_point_map)",
                              "vertex_point_map", first_not_finite, {xyz.begin(), xyz.end()});
  }
  const std::uint32_t duplicate = numbering.finish();
  if(duplicate != no_number) {
    const auto& xyz = graph.position[duplicate];
    if(Numbering::uses_index_map())
      throw Invalid_input_error(std::string(function_name) + ": " + describe_vertex(duplicate, xyz) +
                                  " has the same vertex_index_map value as another vertex",
                                "vertex_index_map", duplicate, {xyz.begin(), xyz.end()});
    throw Invalid_input_error(std::string(function_name) + ": the graph lists " +
                                describe_vertex(duplicate, xyz) + " twice among its vertices",
                              "graph", duplicate, {xyz.begin(), xyz.end()});
  }

  // Edges, as pairs of numbers, and the degrees; loops dropped. (Volume
  // meshes have about 7 edges per vertex; reserving address space only costs
  // what is touched.) On a large mesh the snapshot is bound by memory
  // traffic, not arithmetic, so every array below is written once and no
  // scratch array is kept that can be avoided.
  // With `Parallel`, traits that enumerate their edges in parts (an optional
  // member, see GradationGraphTraits) enumerate them on several threads, two
  // parts per thread (the blocks are cut beside them), each part into its own
  // list and degree counts, added up after. (The counts are 32-bit: a part's
  // two-sided count of one vertex would need 32 GiB of its pairs to overflow.)
  auto& row = graph.row_begin;
  Large_vector<Id> target;
  typedef Large_vector<std::pair<Id, Id> > Pair_list;
  constexpr bool in_parts = Parallel && Has_edge_parts<Traits, Graph>::value;
  const std::size_t edge_parts = in_parts ? (std::min)(2 * number_of_threads(), std::size_t(8)) : 1;
  std::vector<Pair_list> pairs(edge_parts); // by part, in order; freed once placed
  const auto enumerate = [&](std::size_t part, auto& count) {
    Pair_list& list = pairs[part];
    list.reserve(8 * n / edge_parts);
    const auto add = [&](const auto& a, const auto& b) {
      const Id u = numbering.find(a), v = numbering.find(b);
      if(u == no_number || v == no_number)
        throw Invalid_input_error(std::string(function_name) +
                                    ": an edge has an end that is not among the graph's vertices"
                                    " (or the vertex_index_map is inconsistent)",
                                  "graph");
      if(u != v) {
        list.emplace_back(u, v);
        ++count[u + 1];
        ++count[v + 1];
      }
    };
    if constexpr(in_parts)
      Traits::for_each_edge_in_part(g, part, edge_parts, add);
    else
      Traits::for_each_edge(g, add);
  };
  const auto edge_pass = [&] {
    row.assign(n + 1, std::size_t(0));
    if(edge_parts == 1) {
      enumerate(0, row);
      return;
    }
    std::vector<Large_vector<Id> > count(edge_parts);
    for_each_index_in_parallel(edge_parts, [&](std::size_t part) {
      count[part].assign(n + 1, Id(0));
      enumerate(part, count[part]);
    });
    for_each_range_in_parallel(n, [&](std::size_t begin, std::size_t end) {
      for(std::size_t part = 0; part < edge_parts; ++part)
        for(std::size_t i = begin; i < end; ++i)
          row[i + 1] += count[part][i + 1];
    });
  };
  if constexpr(Parallel)
    run_beside(edge_pass, beside_edges);
  else {
    edge_pass();
    beside_edges();
  }
  const Large_vector<Id>& old_number = renumber();
  if(!old_number.empty())
    renumber_pairs(old_number, pairs, row, vertex_list, graph.position);

  // Compressed rows: row u is [row[u], row[u + 1]) once the degrees are
  // added up. Each row's arcs are placed in the order of the edges'
  // enumeration: meshes enumerate edges nearly sorted, and sorting a sorted
  // row (when the caller asks for sorted rows) is quick.
  for(std::size_t i = 0; i < n; ++i)
    row[i + 1] += row[i];
  target.resize(row[n]); // the loops below write each entry once
  // One thread places the pairs last to first, each arc at the end of its
  // row, which moves down: row[u + 1] ends as row u's beginning. With
  // `Parallel`, the rows are cut into ranges, two threads to a range, each
  // placing only the arcs of its range's rows: one those of the first half of
  // the pairs, first to last from each row's beginning, the other those of
  // the second half, last to first from each row's end. The two meet where
  // the row's arcs of the first half end, without counting them first, and
  // the rows are those of one thread, whatever the threads. The placement is
  // bound by reading the pairs: with one thread to a range, each thread would
  // read all of them; with two, a range's threads read them once between
  // them, so that two threads read them once, as one thread does, and each
  // range added reads them once more for a share of the writes. Hence at most
  // 8 threads (4 ranges) here, and the parts of the repeats' pass below,
  // which reads only its own rows, are as many.
  const std::size_t parts = Parallel ? (std::min)(number_of_threads(), std::size_t(8)) : 1;
  std::size_t pair_count = 0;
  for(const Pair_list& list : pairs)
    pair_count += list.size();
  Id* const arcs = target.data();
  if(parts > 1) {
    // Where the threads place their rows' next arcs: the first n for those
    // that fill the rows from their beginnings, the last n from their ends.
    Large_vector<std::size_t> next_arc(2 * n);
    // (never 0: parts > 1 here, but clang warns of a division by zero where
    // parts is the constant 1 of a sequential instantiation)
    const std::size_t ranges = (std::max)(parts / 2, std::size_t(1));
    for_each_index_in_parallel(2 * ranges, [&](std::size_t task) {
      const Id first_row = Id(task / 2 * n / ranges), last_row = Id((task / 2 + 1) * n / ranges);
      const auto mine = [first_row, last_row](Id u) { return u >= first_row && u < last_row; };
      const bool from_end = task % 2 == 1;
      std::size_t* const next = next_arc.data() + (from_end ? n : 0);
      std::copy(row.begin() + first_row + from_end, row.begin() + last_row + from_end, next + first_row);
      if(!from_end)
        for_each_pair_between<true>(pairs, 0, pair_count / 2, [=](const std::pair<Id, Id>& e) {
          if(mine(e.first))
            arcs[next[e.first]++] = e.second;
          if(mine(e.second))
            arcs[next[e.second]++] = e.first;
        });
      else
        for_each_pair_between<false>(pairs, pair_count / 2, pair_count, [=](const std::pair<Id, Id>& e) {
          if(mine(e.first))
            arcs[--next[e.first]] = e.second;
          if(mine(e.second))
            arcs[--next[e.second]] = e.first;
        });
    });
  } else {
    std::size_t* const next = row.data() + 1; // next[u]: where row u's arcs begin, so far
    for_each_pair_between<false>(pairs, 0, pair_count, [=](const std::pair<Id, Id>& e) {
      arcs[--next[e.first]] = e.second;
      arcs[--next[e.second]] = e.first;
    });
    std::copy(row.begin() + 1, row.end(), row.begin());
    row[n] = target.size();
  }
  decltype(pairs)().swap(pairs);

  // Repeats (3D triangulations report an edge from each cell around it) are
  // dropped by marking each neighbour with the row that saw it: each row
  // keeps the first arc to each neighbour, in the order placed, and is
  // written down over the arcs dropped before it, in the same pass (not a
  // std::remove per row and a second pass over the rows). The rows keep the
  // order in which their arcs were placed: the Dijkstra does not need them
  // sorted, and sorting them here (by transposing) would be another pass
  // over every arc. Marks per part: each part's rows in their own
  // pass, on its own thread with `Parallel`, written down within the part;
  // then each part moves down to the end of the one before. Meshes that
  // report each edge once have no repeat, and nothing moves.
  std::vector<std::size_t> part_begin(parts), part_end(parts);
  for(std::size_t part = 0; part < parts; ++part)
    part_begin[part] = row[part * n / parts];
  const auto drop_repeats = [&](std::size_t part) {
    const std::size_t first_row = part * n / parts, last_row = (part + 1) * n / parts;
    Large_vector<Id> seen_by;
    seen_by.assign(n, Id(no_number));
    std::size_t out = part_begin[part], begin = part_begin[part];
    for(std::size_t u = first_row; u < last_row; ++u) {
      // Read before the next row overwrites it; row[last_row] is the next
      // part's first row, which no part writes.
      const std::size_t end = row[u + 1];
      if(u != first_row)
        row[u] = out;
      for(std::size_t a = begin; a < end; ++a) {
        const Id v = target[a];
        if(seen_by[v] != Id(u)) {
          seen_by[v] = Id(u);
          target[out++] = v;
        }
      }
      begin = end;
    }
    part_end[part] = out;
  };
  if(parts > 1)
    for_each_index_in_parallel(parts, drop_repeats);
  else
    drop_repeats(0);
  std::size_t out = part_end[0];
  for(std::size_t part = 1; part < parts; ++part) {
    const std::size_t first_row = part * n / parts, last_row = (part + 1) * n / parts;
    const std::size_t shift = part_begin[part] - out;
    if(shift != 0) {
      std::copy(target.begin() + std::ptrdiff_t(part_begin[part]), target.begin() + std::ptrdiff_t(part_end[part]),
                target.begin() + std::ptrdiff_t(out));
      for_each_range<Parallel>(last_row - first_row, [&](std::size_t begin, std::size_t end) {
        for(std::size_t u = first_row + begin; u < first_row + end; ++u)
          row[u] -= shift;
      });
    }
    out += part_end[part] - part_begin[part];
  }
  row[n] = out;
  target.resize(out);
  target.shrink_to_fit();
  graph.arc_target = std::move(target);
}

} // namespace internal
} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_INTERNAL_BUILD_EDGE_GRAPH_H
