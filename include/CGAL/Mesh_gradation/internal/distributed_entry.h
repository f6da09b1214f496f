// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Where the entry points hand a call with a `communicator` to the distributed
// run. Its definitions are in <CGAL/Mesh_gradation/distributed.h>, which needs
// Boost.MPI, so that only the callers who pass a communicator include MPI. A
// call with a communicator and without that header fails to link, on these names.

#ifndef CGAL_MESH_GRADATION_INTERNAL_DISTRIBUTED_ENTRY_H
#define CGAL_MESH_GRADATION_INTERNAL_DISTRIBUTED_ENTRY_H

#include <CGAL/Mesh_gradation/Gradation_report.h>
#include <CGAL/Mesh_gradation/parameters.h>

namespace CGAL {
namespace Mesh_gradation {
namespace internal {

/// Whether the named parameters hold a `communicator`.
template <class NamedParameters>
constexpr bool is_distributed()
{
  return !CGAL::parameters::is_default_parameter<NamedParameters, internal_np::communicator_t>::value;
}

template <class ConcurrencyTag, class Graph, class SizeMap, class NamedParameters>
Gradation_report grade_size_field_distributed(const Graph& g, SizeMap sizes, const NamedParameters& np);

template <class ConcurrencyTag, class Graph, class MetricMap, class NamedParameters>
Gradation_report grade_metric_field_distributed(const Graph& g, MetricMap metrics, const NamedParameters& np);

} // namespace internal
} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_INTERNAL_DISTRIBUTED_ENTRY_H
