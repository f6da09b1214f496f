// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The few MPI operations of a distributed run, on plain arrays of trivially
// copyable records (global ids, values, tensors): all-to-all with per-process
// counts, point-to-point with the neighbours, reductions, one broadcast. MPI's
// own calls rather than Boost.MPI's serialization, since the arrays are large
// and already laid out as bytes.

#ifndef CGAL_MESH_GRADATION_INTERNAL_DISTRIBUTED_MPI_EXCHANGE_H
#define CGAL_MESH_GRADATION_INTERNAL_DISTRIBUTED_MPI_EXCHANGE_H

#include <mpi.h>

#include <climits>
#include <cstring>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Mesh_gradation {
namespace internal {
namespace distributed {

inline int rank_of(MPI_Comm comm)
{
  int r = 0;
  MPI_Comm_rank(comm, &r);
  return r;
}

inline int size_of(MPI_Comm comm)
{
  int p = 1;
  MPI_Comm_size(comm, &p);
  return p;
}

/// MPI counts bytes in `int`.
inline int byte_count(std::size_t bytes)
{
  if(bytes > std::size_t(INT_MAX))
    throw std::length_error("CGAL::Mesh_gradation: a message of " + std::to_string(bytes) +
                            " bytes exceeds MPI's int count");
  return int(bytes);
}

/// Sends `out[q]` to process q and returns what each process sent here, by process.
template <class T>
std::vector<std::vector<T> > all_to_all(MPI_Comm comm, const std::vector<std::vector<T> >& out)
{
  static_assert(std::is_trivially_copyable<T>::value, "records are sent as bytes");
  const int p = size_of(comm);
  std::vector<int> send_count(p), receive_count(p), send_offset(p), receive_offset(p);
  std::size_t send_total = 0;
  for(int q = 0; q < p; ++q) {
    send_offset[q] = byte_count(send_total);
    send_count[q] = byte_count(out[q].size() * sizeof(T));
    send_total += out[q].size() * sizeof(T);
  }
  MPI_Alltoall(send_count.data(), 1, MPI_INT, receive_count.data(), 1, MPI_INT, comm);
  std::size_t receive_total = 0;
  for(int q = 0; q < p; ++q) {
    receive_offset[q] = byte_count(receive_total);
    receive_total += std::size_t(receive_count[q]);
  }
  std::vector<unsigned char> send(send_total), receive(receive_total);
  for(int q = 0; q < p; ++q)
    if(!out[q].empty())
      std::memcpy(send.data() + send_offset[q], out[q].data(), std::size_t(send_count[q]));
  MPI_Alltoallv(send.data(), send_count.data(), send_offset.data(), MPI_BYTE, receive.data(),
                receive_count.data(), receive_offset.data(), MPI_BYTE, comm);
  std::vector<std::vector<T> > in(p);
  for(int q = 0; q < p; ++q) {
    in[q].resize(std::size_t(receive_count[q]) / sizeof(T));
    if(!in[q].empty())
      std::memcpy(in[q].data(), receive.data() + receive_offset[q], std::size_t(receive_count[q]));
  }
  return in;
}

/// Sends `out[k]` to process `neighbours[k]` and receives `in[k]` (sized by
/// the caller: both sides know the counts) from it. Returns the bytes sent.
template <class T>
std::size_t exchange_with(MPI_Comm comm, const std::vector<int>& neighbours, const std::vector<std::vector<T> >& out,
                          std::vector<std::vector<T> >& in)
{
  static_assert(std::is_trivially_copyable<T>::value, "records are sent as bytes");
  const int tag = 7117; // any: the messages of one exchange are matched by process
  const std::size_t k = neighbours.size();
  std::vector<MPI_Request> requests(2 * k);
  std::size_t sent = 0;
  for(std::size_t j = 0; j < k; ++j)
    MPI_Irecv(in[j].data(), byte_count(in[j].size() * sizeof(T)), MPI_BYTE, neighbours[j], tag, comm,
              &requests[j]);
  for(std::size_t j = 0; j < k; ++j) {
    sent += out[j].size() * sizeof(T);
    MPI_Isend(out[j].data(), byte_count(out[j].size() * sizeof(T)), MPI_BYTE, neighbours[j], tag, comm,
              &requests[k + j]);
  }
  MPI_Waitall(int(requests.size()), requests.data(), MPI_STATUSES_IGNORE);
  return sent;
}

inline bool any_of_processes(MPI_Comm comm, bool mine)
{
  int in = mine ? 1 : 0, out = 0;
  MPI_Allreduce(&in, &out, 1, MPI_INT, MPI_LOR, comm);
  return out != 0;
}

inline bool all_of_processes(MPI_Comm comm, bool mine) { return !any_of_processes(comm, !mine); }

/// Sums of `values` over the processes, on every process.
inline std::vector<std::uint64_t> sum_over_processes(MPI_Comm comm, std::vector<std::uint64_t> values)
{
  std::vector<std::uint64_t> sums(values.size());
  MPI_Allreduce(values.data(), sums.data(), int(values.size()), MPI_UINT64_T, MPI_SUM, comm);
  return sums;
}

/// The smallest of the processes' `value`s, on every process.
inline int minimum_over_processes(MPI_Comm comm, int value)
{
  int smallest = value;
  MPI_Allreduce(&value, &smallest, 1, MPI_INT, MPI_MIN, comm);
  return smallest;
}

/// `bytes` of process `root`, on every process.
inline std::vector<unsigned char> broadcast(MPI_Comm comm, int root, std::vector<unsigned char> bytes)
{
  std::uint64_t count = bytes.size();
  MPI_Bcast(&count, 1, MPI_UINT64_T, root, comm);
  bytes.resize(std::size_t(count));
  MPI_Bcast(bytes.data(), byte_count(bytes.size()), MPI_BYTE, root, comm);
  return bytes;
}

} // namespace distributed
} // namespace internal
} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_INTERNAL_DISTRIBUTED_MPI_EXCHANGE_H
