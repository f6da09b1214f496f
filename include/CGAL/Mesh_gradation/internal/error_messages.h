// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Wording shared by the package's error messages.

#ifndef CGAL_MESH_GRADATION_INTERNAL_ERROR_MESSAGES_H
#define CGAL_MESH_GRADATION_INTERNAL_ERROR_MESSAGES_H

#include <array>
#include <cstddef>
#include <sstream>
#include <string>

namespace CGAL {
namespace Mesh_gradation {
namespace internal {

/// "vertex 12 at (0.5, 0.25, 1)"
template <std::size_t Dimension>
std::string describe_vertex(std::size_t number, const std::array<double, Dimension>& xyz)
{
  std::ostringstream out;
  out.precision(17);
  out << "vertex " << number << " at (";
  for(std::size_t i = 0; i < Dimension; ++i)
    out << (i ? ", " : "") << xyz[i];
  out << ")";
  return out.str();
}

inline std::string describe_value(double x)
{
  std::ostringstream out;
  out.precision(17);
  out << x;
  return out.str();
}

} // namespace internal
} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_INTERNAL_ERROR_MESSAGES_H
