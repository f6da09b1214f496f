// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_GRADATION_DISTRIBUTED_H
#define CGAL_MESH_GRADATION_DISTRIBUTED_H

#include <CGAL/license/Mesh_gradation.h>

#include <CGAL/Mesh_gradation/grade_metric_field.h>
#include <CGAL/Mesh_gradation/grade_size_field.h>
#include <CGAL/Mesh_gradation/internal/distributed/distributed_grading.h>
#include <CGAL/Mesh_gradation/parameters.h>

#include <boost/mpi/communicator.hpp>

/*!
\file CGAL/Mesh_gradation/distributed.h
\ingroup PkgMeshGradationFunctions

\brief Grading a mesh partitioned across MPI processes (user manual, section \ref MGDistributed).

With this header, `grade_size_field()` and `grade_metric_field()` accept two more named
parameters, and then run collectively: every process of the communicator calls the same
function, with the same parameters, on its own part of the mesh, and each grades its own
copy of the field in place.

\cgalNamedParamsBegin
  \cgalParamNBegin{communicator}
    \cgalParamDescription{the processes that hold the parts; every one of them must make the call}
    \cgalParamType{`boost::mpi::communicator`}
    \cgalParamDefault{none: the call grades `g` alone, without MPI}
  \cgalParamNEnd

  \cgalParamNBegin{vertex_global_id_map}
    \cgalParamDescription{the global id of each vertex of the part. Vertices with the same id on
      several processes are copies of one vertex (interface or ghost vertices); they must have the
      same point and the same input (value, vertex ratio, frozen flag). Ids are distinct on one
      process; \f$ 2^{64} - 1 \f$ stands for none and is an error}
    \cgalParamType{a model of `ReadablePropertyMap` with the vertex descriptor as key type and an
      integer type convertible to `std::uint64_t` as value type}
    \cgalParamDefault{none: required with `communicator`}
  \cgalParamNEnd
\cgalNamedParamsEnd

A part is any set of edges of the whole mesh (the edges of a set of elements, with or without
a layer of ghost elements); every edge of the whole mesh must be in at least one part. The
result then is:
- sizes, and diagonal tensor fields (graded axis by axis): the sequential result on the whole
  mesh, bit for bit, for any partition and any number of processes;
- other tensor fields: deterministic for a given partition, never coarser, within the law's
  bound on every edge, idempotent, with equal copies bit for bit; it may differ from the
  sequential result (the order of the visits differs), as the user manual measures.

The returned `Gradation_report` describes the whole mesh and is the same on every process:
vertices and edges counted once, `modified_vertices` counted once, visits summed over the
processes, `converged` only if every process converged, and `exchange_rounds` and
`exchanged_bytes` of the exchanges.

Errors are collective: an `Invalid_input_error` on one process (a bad value, copies that
differ, a repeated or missing id, ...) is thrown on every process, the same one (that of the
lowest process that failed), and names the vertex by its global id (`vertex_index()`), the
process, and the position. No process's map is written then.

`frozen_vertex_gradation_ratio` is not available in a distributed call (a compile-time error).
*/

#endif // CGAL_MESH_GRADATION_DISTRIBUTED_H
