// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Named parameters that every entry point reads the same way, checked.

#ifndef CGAL_MESH_GRADATION_INTERNAL_COMMON_PARAMETERS_H
#define CGAL_MESH_GRADATION_INTERNAL_COMMON_PARAMETERS_H

#include <CGAL/Mesh_gradation/Invalid_input_error.h>
#include <CGAL/Mesh_gradation/internal/error_messages.h>
#include <CGAL/Mesh_gradation/parameters.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/number_utils.h>

#include <boost/property_map/property_map.hpp>

#include <cmath>
#include <string>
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

/// The global ratio gamma0, checked: finite and > 1.
template <class NamedParameters>
double checked_gradation_ratio(const NamedParameters& np, const char* function_name)
{
  const double gamma0 = CGAL::parameters::choose_parameter(
    CGAL::parameters::get_parameter(np, Mesh_gradation::internal_np::gradation_ratio), 1.5);
  if(!(gamma0 > 1.) || !std::isfinite(gamma0))
    throw Invalid_input_error(std::string(function_name) + ": gradation_ratio is " +
                                describe_value(gamma0) + "; it must be finite and > 1",
                              "gradation_ratio");
  return gamma0;
}

/// ln(gamma) of each vertex from a vertex_gradation_ratio_map, checked.
template <class Snapshot, class RatioMap>
std::vector<double> checked_vertex_log_ratios(const Snapshot& s, const RatioMap& ratios,
                                              const char* function_name)
{
  std::vector<double> log_ratio(s.number_of_vertices());
  for(std::size_t i = 0; i < log_ratio.size(); ++i) {
    const double gamma = CGAL::to_double(get(ratios, s.vertices[i]));
    if(!(gamma > 1.) || !std::isfinite(gamma))
      throw Invalid_input_error(std::string(function_name) + ": " +
                                  describe_vertex(i, s.graph.position[i]) +
                                  " has gradation ratio " + describe_value(gamma) +
                                  " in vertex_gradation_ratio_map; it must be finite and > 1",
                                "vertex_gradation_ratio_map", i,
                                {s.graph.position[i].begin(), s.graph.position[i].end()});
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

} // namespace internal

} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_INTERNAL_COMMON_PARAMETERS_H
