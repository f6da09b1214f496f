// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Named parameters that every entry point reads the same way, checked.

#ifndef CGAL_MESH_GRADATION_INTERNAL_COMMON_PARAMETERS_H
#define CGAL_MESH_GRADATION_INTERNAL_COMMON_PARAMETERS_H

#include <CGAL/Mesh_gradation/Invalid_input_error.h>
#include <CGAL/Mesh_gradation/internal/Graph_snapshot.h>
#include <CGAL/Mesh_gradation/internal/error_messages.h>
#include <CGAL/Mesh_gradation/internal/parallel_for.h>
#include <CGAL/Mesh_gradation/parameters.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/number_utils.h>

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <iterator>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Mesh_gradation {
namespace internal {

/// The caller's visitor, by reference: a copy of the one passed with
/// `visitor(v)`, or the caller's own object with `visitor(std::ref(v))`.
template <class Default>
Default& visitor_or(CGAL::internal_np::Param_not_found&, Default& default_visitor)
{
  return default_visitor;
}
template <class Visitor, class Default>
Visitor& visitor_or(Visitor& visitor, Default&)
{
  return visitor;
}

/// Whether the named parameters give a visitor.
template <class NamedParameters>
constexpr bool has_visitor()
{
  return !CGAL::parameters::is_default_parameter<NamedParameters, CGAL::internal_np::visitor_t>::value;
}

/// Writes the result: `commit(i)` writes vertex i's value if it changed and
/// says whether it did; returns how many it wrote. With a visitor, on the
/// calling thread, in the graph's order (a renumbered parallel snapshot
/// included), so that the hooks see what a sequential call shows them;
/// without one, on several threads with `Parallel`.
template <bool Parallel, class NamedParameters, class Snapshot, class Commit>
std::size_t commit_result(const Snapshot& s, const Commit& commit)
{
  if constexpr(has_visitor<NamedParameters>()) {
    std::size_t written = 0;
    s.for_each_in_graph_order([&](std::size_t i) { written += commit(i) ? 1 : 0; });
    return written;
  } else {
    return count_indices<Parallel>(s.number_of_vertices(), commit);
  }
}

/// `validate_input(bool)`, default `true`: whether the per-vertex checks run
/// (values of the field and of the per-vertex maps, keys of associative maps).
/// Parameters (gamma0, tolerances) and the graph's points are always checked.
template <class NamedParameters>
bool validation_enabled(const NamedParameters& np)
{
  return CGAL::parameters::choose_parameter(
    CGAL::parameters::get_parameter(np, Mesh_gradation::internal_np::validate_input), true);
}

// ---------------------------------------------------------------- associative maps
//
// Reading a `boost::associative_property_map` at a missing key inserts a
// value-initialised entry into the caller's container (std::map::operator[]),
// and a `boost::const_associative_property_map` dereferences `end()`. Neither
// class offers a way to test a key without reading it (the container is a
// private member), so a field, ratio, frozen-flag or point map given as one
// must hold every vertex: a documented precondition (user manual, section
// MGErrors). What reading a missing key gives is then checked as any value is
// (a size or a ratio of 0 is an error). A `vertex_index_map` given as one is
// not read at all (Vertex_numbering.h), since it only speeds up lookups.

/// A ratio parameter, checked: finite and > 1.
inline double checked_ratio(double gamma, const char* parameter, const char* function_name)
{
  if(!(gamma > 1.) || !std::isfinite(gamma))
    throw Invalid_input_error(std::string(function_name) + ": " + parameter + " is " + describe_value(gamma) +
                                "; it must be finite and > 1",
                              parameter);
  return gamma;
}

/// The global ratio gamma0, checked: finite and > 1.
template <class NamedParameters>
double checked_gradation_ratio(const NamedParameters& np, const char* function_name)
{
  return checked_ratio(CGAL::parameters::choose_parameter(
                         CGAL::parameters::get_parameter(np, Mesh_gradation::internal_np::gradation_ratio), 1.5),
                       "gradation_ratio", function_name);
}

/// ln(gamma) of each vertex from a vertex_gradation_ratio_map, checked.
/// Without validation the values are taken as they are.
template <class Snapshot, class RatioMap>
std::vector<double> checked_vertex_log_ratios(const Snapshot& s, const RatioMap& ratios,
                                              const char* function_name, bool validate = true)
{
  std::vector<double> log_ratio(s.number_of_vertices());
  const auto bad_ratio = [](double gamma) { return !(gamma > 1.) || !std::isfinite(gamma); };
  for(std::size_t i = 0; i < log_ratio.size(); ++i) {
    const double gamma = CGAL::to_double(get(ratios, s.vertices[i]));
    if(validate && bad_ratio(gamma)) {
      const std::size_t j = s.first_in_graph(
        i, [&](std::size_t k) { return bad_ratio(CGAL::to_double(get(ratios, s.vertices[k]))); });
      const auto& p = s.graph.position[j];
      throw Invalid_input_error(std::string(function_name) + ": " + describe_vertex(s.number_in_graph(j), p) +
                                  " has gradation ratio " +
                                  describe_value(CGAL::to_double(get(ratios, s.vertices[j]))) +
                                  " in vertex_gradation_ratio_map; it must be finite and > 1",
                                "vertex_gradation_ratio_map", s.number_in_graph(j), {p.begin(), p.end()});
    }
    log_ratio[i] = std::log(gamma);
  }
  return log_ratio;
}

/// One flag per vertex from a vertex_is_frozen_map, or none.
template <class Snapshot, class NamedParameters>
std::vector<unsigned char> frozen_flags(const Snapshot& s, const NamedParameters& np)
{
  std::vector<unsigned char> frozen;
  if constexpr(!CGAL::parameters::is_default_parameter<
                 NamedParameters, Mesh_gradation::internal_np::vertex_is_frozen_t>::value) {
    const auto frozen_map = CGAL::parameters::get_parameter(np, Mesh_gradation::internal_np::vertex_is_frozen);
    frozen.resize(s.number_of_vertices());
    for(std::size_t i = 0; i < frozen.size(); ++i)
      frozen[i] = get(frozen_map, s.vertices[i]) ? 1 : 0;
  }
  return frozen;
}

/// One flag per vertex from a `changed_vertices` range (local regrading), or
/// none. Descriptors are found by binary search among the sorted range
/// (std::less), so the cost is O(n log k) for k changed vertices.
template <class Snapshot, class NamedParameters>
std::vector<unsigned char> changed_flags(const Snapshot& s, const NamedParameters& np, const char* function_name)
{
  std::vector<unsigned char> changed;
  if constexpr(!CGAL::parameters::is_default_parameter<NamedParameters,
                                                       Mesh_gradation::internal_np::changed_vertices_t>::value) {
    typedef typename Snapshot::vertex_descriptor vertex_descriptor;
    const auto& range = CGAL::parameters::get_parameter_reference(np, Mesh_gradation::internal_np::changed_vertices);
    std::vector<vertex_descriptor> sorted(std::begin(range), std::end(range));
    std::sort(sorted.begin(), sorted.end(), std::less<vertex_descriptor>());
    sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
    changed.assign(s.number_of_vertices(), 0);
    std::size_t found = 0;
    for(std::size_t i = 0; i < changed.size(); ++i)
      if(std::binary_search(sorted.begin(), sorted.end(), s.vertices[i], std::less<vertex_descriptor>())) {
        changed[i] = 1;
        ++found;
      }
    if(found != sorted.size())
      throw Invalid_input_error(std::string(function_name) + ": changed_vertices holds " +
                                  std::to_string(sorted.size() - found) +
                                  " descriptor(s) that are not vertices of the graph",
                                "changed_vertices");
  }
  return changed;
}

} // namespace internal

} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_INTERNAL_COMMON_PARAMETERS_H
