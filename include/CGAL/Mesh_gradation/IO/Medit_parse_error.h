// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_GRADATION_IO_MEDIT_PARSE_ERROR_H
#define CGAL_MESH_GRADATION_IO_MEDIT_PARSE_ERROR_H

#include <CGAL/Mesh_gradation/Invalid_input_error.h>

#include <cstddef>
#include <string>

namespace CGAL {
namespace Mesh_gradation {
namespace IO {

/// \ingroup PkgMeshGradationIO
/// Bad input in a Medit file: what the readers of `<CGAL/Mesh_gradation/IO/Medit.h>`
/// throw. It is an `Invalid_input_error` whose `parameter()` is the file name;
/// `line()` is the line (from 1) where the fault was found, 0 when it concerns
/// the whole file (missing, unreadable, binary). `what()` is one line:
/// `"file:line: message"` (or `"file: message"` when `line()` is 0).
/// When it is thrown, the caller's objects have not been touched.
class Medit_parse_error : public Invalid_input_error
{
public:
  /// The error `message` found at `line` (0: the whole file) of `file_name`.
  Medit_parse_error(const std::string& file_name, std::size_t line, const std::string& message)
    : Invalid_input_error(located(file_name, line, message), file_name), line_(line), message_(message)
  {}

  /// The file name.
  const std::string& file_name() const { return parameter(); }
  /// The line (from 1) where the fault was found, 0 when it concerns the whole file.
  std::size_t line() const { return line_; }
  /// The message without the location.
  const std::string& message() const { return message_; }

private:
  static std::string located(const std::string& file_name, std::size_t line, const std::string& message)
  {
    return file_name + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + message;
  }

  std::size_t line_;
  std::string message_;
};

} // namespace IO
} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_IO_MEDIT_PARSE_ERROR_H
