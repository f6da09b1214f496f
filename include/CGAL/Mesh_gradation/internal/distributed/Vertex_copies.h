// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Which vertices of this process have copies on other processes, and where.
// Each global id has a home process: the ids' range, from the smallest to the
// largest on any process, is cut into P equal ranges. Every process tells the
// homes of its ids that it holds them, in increasing id, and each home merges
// what it receives (sorted runs: no sort) and answers the holders of an id held
// more than once with the other holders. Two processes then list the vertices
// they share in the same order (increasing global id), so that an exchange
// sends values alone, without ids. Partitioners number the vertices of a part
// together, so most ids have the part's own process as home.

#ifndef CGAL_MESH_GRADATION_INTERNAL_DISTRIBUTED_VERTEX_COPIES_H
#define CGAL_MESH_GRADATION_INTERNAL_DISTRIBUTED_VERTEX_COPIES_H

#include <CGAL/Mesh_gradation/internal/Edge_graph.h>
#include <CGAL/Mesh_gradation/internal/distributed/mpi_exchange.h>

#include <algorithm>
#include <limits>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_gradation {
namespace internal {
namespace distributed {

/// A well-spread hash (splitmix64's finalizer), so that the pairs of ids of
/// structured meshes spread evenly over the homes of edges.
inline std::uint64_t mixed(std::uint64_t x)
{
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

/// The home process of a hashed key (the pairs of ids of edges: they have no
/// order that equal ranges would cut evenly).
inline int home_of(std::uint64_t key, int processes) { return int(mixed(key) % std::uint64_t(processes)); }

/// The home of each id: P equal ranges of [smallest, largest].
struct Id_ranges
{
  std::uint64_t smallest = 0, width = 1;
  int processes = 1;
  int home(std::uint64_t id) const { return (std::min)(processes - 1, int((id - smallest) / width)); }
};

/// Collective.
inline Id_ranges id_ranges(MPI_Comm comm, const std::vector<std::uint64_t>& id,
                           const std::vector<std::uint32_t>& by_id)
{
  std::uint64_t mine[2] = {(std::numeric_limits<std::uint64_t>::max)(), 0}, all[2];
  if(!by_id.empty()) {
    mine[0] = id[by_id.front()];
    mine[1] = id[by_id.back()];
  }
  MPI_Allreduce(&mine[0], &all[0], 1, MPI_UINT64_T, MPI_MIN, comm);
  MPI_Allreduce(&mine[1], &all[1], 1, MPI_UINT64_T, MPI_MAX, comm);
  Id_ranges r;
  r.processes = size_of(comm);
  r.smallest = all[0] <= all[1] ? all[0] : 0;
  r.width = (all[0] <= all[1] ? (all[1] - all[0]) / std::uint64_t(r.processes) : 0) + 1;
  return r;
}

/// The vertices in increasing id (ids distinct): the identity where the
/// numbering follows the ids already, as partitioners number parts.
inline std::vector<std::uint32_t> order_by_id(const std::vector<std::uint64_t>& id)
{
  std::vector<std::uint32_t> by_id(id.size());
  for(std::size_t i = 0; i < id.size(); ++i)
    by_id[i] = std::uint32_t(i);
  if(!std::is_sorted(id.begin(), id.end())) {
    std::vector<std::pair<std::uint64_t, std::uint32_t> > pairs(id.size());
    for(std::size_t i = 0; i < id.size(); ++i)
      pairs[i] = {id[i], std::uint32_t(i)};
    std::sort(pairs.begin(), pairs.end());
    for(std::size_t k = 0; k < id.size(); ++k)
      by_id[k] = pairs[k].second;
  }
  return by_id;
}

struct Holder
{
  std::uint64_t id;
  std::int64_t process;
};

struct Id_pair
{
  std::uint64_t first, second;
  bool operator<(const Id_pair& o) const { return first < o.first || (first == o.first && second < o.second); }
  bool operator==(const Id_pair& o) const { return first == o.first && second == o.second; }
};

struct Vertex_copies
{
  /// The processes that share a vertex with this one, in increasing order.
  std::vector<int> neighbours;
  /// By neighbour: the vertices shared with it, in increasing global id.
  std::vector<std::vector<std::uint32_t> > shared;
  /// The vertices that have copies elsewhere, in increasing number, and for
  /// each the copies as (neighbour, position in `shared[neighbour]`) pairs
  /// in increasing neighbour (a CSR: copies of shared_vertices[s] are
  /// copy[copy_begin[s]] to copy[copy_begin[s + 1]]).
  std::vector<std::uint32_t> shared_vertices;
  std::vector<std::size_t> copy_begin;
  std::vector<std::pair<std::uint32_t, std::uint32_t> > copy;
  /// 1 where this process is the lowest that holds the vertex: where it is counted.
  std::vector<unsigned char> owned;
  /// 1 where the vertex has copies elsewhere.
  std::vector<unsigned char> is_shared;
  /// The number of distinct global ids whose home is this process.
  std::uint64_t ids_at_home = 0;
};

/// Collective. `id[i]` is the global id of vertex i, distinct on this
/// process, and `by_id` the vertices in increasing id.
inline Vertex_copies find_vertex_copies(MPI_Comm comm, const std::vector<std::uint64_t>& id,
                                        const std::vector<std::uint32_t>& by_id)
{
  const int p = size_of(comm), r = rank_of(comm);
  const std::size_t n = id.size();
  const Id_ranges ranges = id_ranges(comm, id, by_id);
  std::vector<std::vector<std::uint64_t> > to_home(p);
  for(const std::uint32_t i : by_id)
    to_home[ranges.home(id[i])].push_back(id[i]);
  const std::vector<std::vector<std::uint64_t> > at_home = all_to_all(comm, to_home);
  to_home = {};

  // One sorted run per sender, merged (ties by sender, which comes in order).
  Vertex_copies c;
  std::vector<Holder> holders;
  std::vector<std::size_t> run_begin{0};
  for(int q = 0; q < p; ++q) {
    for(const std::uint64_t x : at_home[q])
      holders.push_back({x, q});
    run_begin.push_back(holders.size());
  }
  const auto before = [](const Holder& a, const Holder& b) {
    return a.id < b.id || (a.id == b.id && a.process < b.process);
  };
  for(std::size_t step = 1; step < std::size_t(p); step *= 2)
    for(std::size_t q = 0; q + step < std::size_t(p); q += 2 * step)
      std::inplace_merge(holders.begin() + std::ptrdiff_t(run_begin[q]),
                         holders.begin() + std::ptrdiff_t(run_begin[q + step]),
                         holders.begin() + std::ptrdiff_t(run_begin[(std::min)(q + 2 * step, std::size_t(p))]),
                         before);
  std::vector<std::vector<Holder> > answers(p);
  for(std::size_t a = 0; a < holders.size();) {
    std::size_t b = a + 1;
    while(b < holders.size() && holders[b].id == holders[a].id)
      ++b;
    ++c.ids_at_home;
    for(std::size_t x = a; x < b && b - a > 1; ++x)
      for(std::size_t y = a; y < b; ++y)
        if(x != y)
          answers[std::size_t(holders[x].process)].push_back(holders[y]);
    a = b;
  }
  holders = {};
  const std::vector<std::vector<Holder> > other_holders = all_to_all(comm, answers);
  answers = {};

  // (neighbour process, vertex) pairs, then grouped by neighbour in increasing id.
  std::vector<std::pair<int, std::uint32_t> > pairs;
  for(const auto& from_home : other_holders)
    for(const Holder& h : from_home) {
      const auto it = std::lower_bound(by_id.begin(), by_id.end(), h.id,
                                       [&](std::uint32_t i, std::uint64_t x) { return id[i] < x; });
      pairs.emplace_back(int(h.process), *it);
    }
  std::sort(pairs.begin(), pairs.end(), [&](const auto& a, const auto& b) {
    return a.first < b.first || (a.first == b.first && id[a.second] < id[b.second]);
  });
  c.owned.assign(n, 1);
  c.is_shared.assign(n, 0);
  for(const auto& [q, i] : pairs) {
    if(c.neighbours.empty() || c.neighbours.back() != q) {
      c.neighbours.push_back(q);
      c.shared.emplace_back();
    }
    c.shared.back().push_back(i);
    c.is_shared[i] = 1;
    if(q < r)
      c.owned[i] = 0;
  }

  // Each shared vertex's copies, by neighbour.
  for(std::uint32_t i = 0; i < n; ++i)
    if(c.is_shared[i])
      c.shared_vertices.push_back(i);
  std::vector<std::size_t> slot(n, 0), count(c.shared_vertices.size(), 0);
  for(std::size_t s = 0; s < c.shared_vertices.size(); ++s)
    slot[c.shared_vertices[s]] = s;
  for(const auto& list : c.shared)
    for(const std::uint32_t i : list)
      ++count[slot[i]];
  c.copy_begin.assign(c.shared_vertices.size() + 1, 0);
  for(std::size_t s = 0; s < count.size(); ++s)
    c.copy_begin[s + 1] = c.copy_begin[s] + count[s];
  c.copy.resize(c.copy_begin.back());
  std::vector<std::size_t> next(c.copy_begin.begin(), c.copy_begin.end() - 1);
  for(std::uint32_t k = 0; k < c.shared.size(); ++k)
    for(std::uint32_t j = 0; j < c.shared[k].size(); ++j)
      c.copy[next[slot[c.shared[k][j]]]++] = {k, j};
  return c;
}

/// Collective: the number of distinct edges of the whole mesh, each counted
/// once. An edge with an end that has no copy is on this process only; the
/// others are counted at the home of their pair of ids.
template <int Dimension>
std::uint64_t count_distinct_edges(MPI_Comm comm, const Edge_graph<Dimension>& graph,
                                   const std::vector<std::uint64_t>& id, const Vertex_copies& c)
{
  const int p = size_of(comm);
  std::uint64_t here_only = 0;
  std::vector<std::vector<Id_pair> > to_home(p);
  for(std::uint32_t u = 0; u < graph.number_of_vertices(); ++u)
    for(std::size_t a = graph.row_begin[u]; a < graph.row_begin[u + 1]; ++a) {
      const std::uint32_t v = graph.arc_target[a];
      if(v <= u)
        continue;
      if(!c.is_shared[u] || !c.is_shared[v]) {
        ++here_only;
        continue;
      }
      const Id_pair key{(std::min)(id[u], id[v]), (std::max)(id[u], id[v])};
      to_home[home_of(mixed(key.first) ^ key.second, p)].push_back(key);
    }
  const auto at_home = all_to_all(comm, to_home);
  std::vector<Id_pair> keys;
  for(const auto& from : at_home)
    keys.insert(keys.end(), from.begin(), from.end());
  std::sort(keys.begin(), keys.end());
  const std::uint64_t distinct = std::uint64_t(std::unique(keys.begin(), keys.end()) - keys.begin());
  return sum_over_processes(comm, {here_only + distinct})[0];
}

} // namespace distributed
} // namespace internal
} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_INTERNAL_DISTRIBUTED_VERTEX_COPIES_H
