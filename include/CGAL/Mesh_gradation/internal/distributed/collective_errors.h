// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Errors of a distributed run are collective: a step that throws on one
// process makes every process throw the same exception (that of the lowest
// process that failed), so that no process waits forever in a later exchange.

#ifndef CGAL_MESH_GRADATION_INTERNAL_DISTRIBUTED_COLLECTIVE_ERRORS_H
#define CGAL_MESH_GRADATION_INTERNAL_DISTRIBUTED_COLLECTIVE_ERRORS_H

#include <CGAL/Mesh_gradation/Invalid_input_error.h>
#include <CGAL/Mesh_gradation/internal/distributed/mpi_exchange.h>

#include <cstdint>
#include <cstring>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Mesh_gradation {
namespace internal {
namespace distributed {

/// What failed on one process, in a form that travels as bytes.
struct Failure
{
  bool invalid_input = true; // else a std::runtime_error
  std::string message, parameter;
  std::uint64_t vertex = Invalid_input_error::no_vertex;
  std::vector<double> position;

  std::vector<unsigned char> bytes() const
  {
    const std::uint64_t header[5] = {invalid_input ? 1u : 0u, message.size(), parameter.size(), position.size(),
                                     vertex};
    std::vector<unsigned char> out(sizeof header + message.size() + parameter.size() +
                                   position.size() * sizeof(double));
    std::size_t at = 0;
    const auto put = [&out, &at](const void* data, std::size_t n) {
      if(n > 0)
        std::memcpy(out.data() + at, data, n);
      at += n;
    };
    put(header, sizeof header);
    put(message.data(), message.size());
    put(parameter.data(), parameter.size());
    put(position.data(), position.size() * sizeof(double));
    return out;
  }

  static Failure from_bytes(const std::vector<unsigned char>& in)
  {
    Failure f;
    std::uint64_t header[5];
    std::size_t at = 0;
    const auto get = [&](void* data, std::size_t n) {
      if(n > 0)
        std::memcpy(data, in.data() + at, n);
      at += n;
    };
    get(header, sizeof header);
    f.invalid_input = header[0] != 0;
    f.message.resize(std::size_t(header[1]));
    get(&f.message[0], f.message.size());
    f.parameter.resize(std::size_t(header[2]));
    get(&f.parameter[0], f.parameter.size());
    f.position.resize(std::size_t(header[3]));
    get(f.position.data(), f.position.size() * sizeof(double));
    f.vertex = header[4];
    return f;
  }

  [[noreturn]] void raise() const
  {
    if(invalid_input)
      throw Invalid_input_error(message, parameter, std::size_t(vertex), position);
    throw std::runtime_error(message);
  }
};

/// Runs `step()` on every process. If it throws on some, every process
/// throws the exception of the lowest of them; `name_vertex(number)` turns
/// the number of the faulty vertex in that process's graph into the text and
/// the id that the shared error gives (its global id).
template <class Step, class NameVertex>
void collectively(MPI_Comm comm, const Step& step, const NameVertex& name_vertex)
{
  Failure failure;
  bool failed = false;
  try {
    step();
  } catch(const Invalid_input_error& e) {
    failed = true;
    failure.message = e.what();
    failure.parameter = e.parameter();
    failure.position = e.position();
    if(e.has_vertex())
      name_vertex(e.vertex_index(), failure);
  } catch(const std::exception& e) {
    failed = true;
    failure.invalid_input = false;
    failure.message = e.what();
  }
  const int p = size_of(comm), r = rank_of(comm);
  const int first = minimum_over_processes(comm, failed ? r : p);
  if(first == p)
    return;
  Failure::from_bytes(broadcast(comm, first, failed && first == r ? failure.bytes() : std::vector<unsigned char>()))
    .raise();
}

} // namespace distributed
} // namespace internal
} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_INTERNAL_DISTRIBUTED_COLLECTIVE_ERRORS_H
