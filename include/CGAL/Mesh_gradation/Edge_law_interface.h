// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What the traversal hands a per-edge gradation law (concept `EdgeGradationLaw`):
// the edge, its two ends with their cached decompositions, and the settings.
// Laws never see the graph; the traversal never sees the tensor algebra.

#ifndef CGAL_MESH_GRADATION_EDGE_LAW_INTERFACE_H
#define CGAL_MESH_GRADATION_EDGE_LAW_INTERFACE_H

#include <cstddef>

namespace CGAL {
namespace Mesh_gradation {

/// Settings of a gradation run that laws read.
struct Gradation_settings
{
  /// Relative tolerance under which sizes count as equal (shape classes); in [1e-12, 1e-5].
  double isotropy_tolerance = 1e-6;
  /// Reductions of at most this relative amount are not applied, so that a
  /// converged field is an exact fixed point.
  double change_tolerance = 1e-12;
  /// Default mode: a rebuilt follower is intersected with its previous value
  /// (the leader keeps its frame and its sizes only shrink), so no directional
  /// size ever grows. `false`: the paper's literal law.
  bool never_coarser = true;
};

/// The edge pq being processed.
template <class FT, class Vector>
struct Edge_view
{
  FT length;     ///< |x_q - x_p|
  FT log_ratio;  ///< ln(gamma0) on this edge
  Vector vector; ///< x_q - x_p
};

/// One end of the edge: its current value, its cached decomposition, its number.
template <class Metric, class Cache>
struct Vertex_view
{
  const Metric& metric;
  const Cache& cache;
  std::size_t number; ///< position in the graph's vertex enumeration
  bool frozen;        ///< a frozen value must not be changed
};

/// Bits of a law's result: which ends got a new value.
enum Edge_change : unsigned
{
  no_change = 0,
  first_end_changed = 1,
  second_end_changed = 2
};

} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_EDGE_LAW_INTERFACE_H
