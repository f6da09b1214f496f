// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_GRADATION_INVALID_INPUT_ERROR_H
#define CGAL_MESH_GRADATION_INVALID_INPUT_ERROR_H

#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Mesh_gradation {

/// \ingroup PkgMeshGradationReports
/// The one exception type of the package for bad input (user manual, section \ref MGErrors).
///
/// It names what is wrong: a named parameter (`parameter()`, e.g.
/// `"gradation_ratio"`), and where a vertex is at fault its number
/// (`vertex_index()`: its position in the graph's vertex enumeration, counting
/// from 0) and position (`position()`, empty if unknown). `what()` says all of
/// it in one sentence. When it is thrown, the caller's map has not been touched.
class Invalid_input_error : public std::invalid_argument
{
public:
  /// The value of `vertex_index()` when no single vertex is at fault.
  static constexpr std::size_t no_vertex = (std::numeric_limits<std::size_t>::max)();

  /// An error with the sentence `message` (returned by `what()`), the name of the
  /// faulty input `parameter`, and, where one vertex is at fault, its number and position.
  Invalid_input_error(const std::string& message, std::string parameter,
                      std::size_t vertex_index = no_vertex,
                      std::vector<double> position = {})
    : std::invalid_argument(message), parameter_(std::move(parameter)),
      vertex_index_(vertex_index), position_(std::move(position))
  {}

  /// The name of the faulty input: a named parameter, the field argument
  /// (`"sizes"`, `"metrics"`), or `"graph"` for an inconsistent graph.
  const std::string& parameter() const { return parameter_; }
  /// `true` if the error concerns one vertex.
  bool has_vertex() const { return vertex_index_ != no_vertex; }
  /// The vertex's number in the graph's vertex enumeration, or `no_vertex`.
  std::size_t vertex_index() const { return vertex_index_; }
  /// The vertex's coordinates (2 or 3 of them), or empty.
  const std::vector<double>& position() const { return position_; }

private:
  std::string parameter_;
  std::size_t vertex_index_;
  std::vector<double> position_;
};

} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_INVALID_INPUT_ERROR_H
