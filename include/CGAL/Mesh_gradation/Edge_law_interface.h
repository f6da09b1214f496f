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

/// \ingroup PkgMeshGradationLaws
/// The settings of a run of `grade_metric_field()` that a law (a model of
/// `EdgeGradationLaw`) reads; the function fills them from its named parameters.
struct Gradation_settings
{
  /// Relative tolerance under which sizes count as equal (shape classes), in
  /// \f$ [10^{-12}, 10^{-5}] \f$: the named parameter `isotropy_tolerance`.
  double isotropy_tolerance = 1e-6;
  /// Reductions of at most this relative amount are not applied, so that a
  /// converged field is an exact fixed point. Not a named parameter.
  double change_tolerance = 1e-12;
  /// Default mode: a rebuilt follower is intersected with its previous value
  /// (the leader keeps its frame and its sizes only shrink), so no directional
  /// size ever grows. `false`: the paper's literal law. The named parameter `never_coarser`.
  bool never_coarser = true;
};

/// \ingroup PkgMeshGradationLaws
/// The edge `pq` that the traversal hands a law (`p` the end of smaller vertex number).
/// \tparam FT the number type of the law's kernel.
/// \tparam Vector the kernel's vector type.
template <class FT, class Vector>
struct Edge_view
{
  FT length;     ///< the Euclidean length \f$ L = |x_q - x_p| \f$
  FT log_ratio;  ///< \f$ \beta = \ln\gamma_0 \f$ on this edge (with a per-vertex ratio map: the smaller of its two ends')
  Vector vector; ///< \f$ x_q - x_p \f$
};

/// \ingroup PkgMeshGradationLaws
/// One end of the edge that the traversal hands a law: its current value, its
/// cached decomposition, its number and whether it is frozen.
/// \tparam Metric the law's `Metric` type.
/// \tparam Cache the law's `Vertex_cache` type.
template <class Metric, class Cache>
struct Vertex_view
{
  const Metric& metric; ///< the current metric of the vertex
  const Cache& cache;   ///< `make_cache(metric, settings)` of the law, recomputed when the metric changes
  std::size_t number; ///< position in the graph's vertex enumeration
  bool frozen;        ///< a frozen value must not be changed
};

/// \ingroup PkgMeshGradationLaws
/// Bits of a law's result: which ends got a new value (combined with `|`).
enum Edge_change : unsigned
{
  no_change = 0,         ///< neither end changes
  first_end_changed = 1, ///< `p` gets `new_p`
  second_end_changed = 2 ///< `q` gets `new_q`
};

} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_EDGE_LAW_INTERFACE_H
