// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Named parameters of the package (CGAL's "open chaining" recipe).
//
// CGAL's list of named parameters is closed, so the package has its own class
// template, derived from CGAL's `Named_function_parameters`, whose members
// return the package's class again: the package's parameters and all of CGAL's
// chain with dots in any order, and the result still is-a CGAL named-parameter
// object, so CGAL's `get_parameter()` / `choose_parameter()` read it unchanged.
//
//   namespace MG = CGAL::Mesh_gradation;
//   MG::grade_size_field(g, sizes, MG::parameters::gradation_ratio(1.5).vertex_point_map(vpm));
//   MG::grade_size_field(g, sizes, MG::parameters::vertex_point_map(vpm).gradation_ratio(1.5));
//
// A plain CGAL chain (`CGAL::parameters::vertex_point_map(vpm)`) is accepted
// too; `to_cgal(np)` turns a chain back into CGAL's own class for CGAL
// functions with competing overloads.

#ifndef CGAL_MESH_GRADATION_PARAMETERS_H
#define CGAL_MESH_GRADATION_PARAMETERS_H

#include <CGAL/Named_function_parameters.h>

namespace CGAL {
namespace Mesh_gradation {

// Tags of the package's own parameters. They live here, never in CGAL::internal_np.
namespace internal_np {
#define CGAL_MESH_GRADATION_PARAMETER_LIST(X)                                  \
  X(gradation_ratio_t, gradation_ratio, gradation_ratio)                 \
  X(vertex_gradation_ratio_t, vertex_gradation_ratio, vertex_gradation_ratio_map) \
  X(vertex_is_frozen_t, vertex_is_frozen, vertex_is_frozen_map)                \
  X(metric_kernel_t, metric_kernel, metric_kernel)                             \
  X(gradation_law_t, gradation_law, gradation_law)                             \
  X(isotropy_tolerance_t, isotropy_tolerance, isotropy_tolerance)              \
  X(never_coarser_t, never_coarser, never_coarser)                             \
  X(maximum_edge_visits_t, maximum_edge_visits, maximum_edge_visits)          \
  X(changed_vertices_t, changed_vertices, changed_vertices)                    \
  X(frozen_vertex_gradation_ratio_t, frozen_vertex_gradation_ratio, frozen_vertex_gradation_ratio) \
  X(validate_input_t, validate_input, validate_input)                          \
  X(communicator_t, communicator, communicator)                                \
  X(vertex_global_id_t, vertex_global_id, vertex_global_id_map)

#define CGAL_MESH_GRADATION_DECLARE_TAG(X, Y, Z) enum X { Y };
CGAL_MESH_GRADATION_PARAMETER_LIST(CGAL_MESH_GRADATION_DECLARE_TAG)
#undef CGAL_MESH_GRADATION_DECLARE_TAG
} // namespace internal_np

/// \ingroup PkgMeshGradationNamedParameters
/// The package's named-parameter chain: a `CGAL::Named_function_parameters`
/// whose members return this class, so that every parameter chains.
///
/// For each of the package's parameters (`gradation_ratio`, `vertex_gradation_ratio_map`,
/// `vertex_is_frozen_map`, `metric_kernel`, `gradation_law`, `isotropy_tolerance`,
/// `never_coarser`, `maximum_edge_visits`, `changed_vertices`,
/// `frozen_vertex_gradation_ratio`, `validate_input`, and `communicator` and
/// `vertex_global_id_map` of a distributed run, `<CGAL/Mesh_gradation/distributed.h>`) and for each of CGAL's (the list
/// of `<CGAL/STL_Extension/internal/parameters_interface.h>`: `vertex_point_map`,
/// `vertex_index_map`, `geom_traits`, `visitor`, ...), the class has a member function
/// of that name that returns the chain with the parameter appended, as
/// `parameters::gradation_ratio(1.3).vertex_point_map(vpm).never_coarser(false)`.
/// The chain is-a `CGAL::Named_function_parameters`: CGAL's `get_parameter()` and
/// `choose_parameter()` read it unchanged, and `parameters::to_cgal()` gives it back as
/// CGAL's own class (user manual, section \ref MGParameters).
///
/// \tparam T the type of the value of the last parameter.
/// \tparam Tag the tag of the last parameter.
/// \tparam Base the rest of the chain.
template <typename T, typename Tag, typename Base = CGAL::internal_np::No_property>
struct Named_function_parameters : CGAL::Named_function_parameters<T, Tag, Base>
{
  typedef CGAL::Named_function_parameters<T, Tag, Base> cgal_type;
  typedef Named_function_parameters<T, Tag, Base> self;

  Named_function_parameters() : cgal_type() {}
  Named_function_parameters(const T& v) : cgal_type(v) {}
  Named_function_parameters(const T& v, const Base& b) : cgal_type(v, b) {}

#define CGAL_MESH_GRADATION_MEMBER(X, Y, Z)                                    \
  template <typename K>                                                        \
  Named_function_parameters<K, internal_np::X, self> Z(const K& k) const       \
  {                                                                            \
    return Named_function_parameters<K, internal_np::X, self>(k, *this);       \
  }
  CGAL_MESH_GRADATION_PARAMETER_LIST(CGAL_MESH_GRADATION_MEMBER)
#undef CGAL_MESH_GRADATION_MEMBER

  // All of CGAL's parameters, regenerated from CGAL's own list (which has no
  // include guard on purpose). CGAL 6 adds the `*_with_compatibility*` forms.
#define CGAL_MESH_GRADATION_CGAL_MEMBER(X, Y, Z)                               \
  template <typename K>                                                        \
  Named_function_parameters<K, CGAL::internal_np::X, self> Z(const K& k) const \
  {                                                                            \
    return Named_function_parameters<K, CGAL::internal_np::X, self>(k, *this); \
  }
#define CGAL_add_named_parameter(X, Y, Z) CGAL_MESH_GRADATION_CGAL_MEMBER(X, Y, Z)
#define CGAL_add_named_parameter_with_compatibility(X, Y, Z) CGAL_MESH_GRADATION_CGAL_MEMBER(X, Y, Z)
#define CGAL_add_named_parameter_with_compatibility_cref_only(X, Y, Z) CGAL_MESH_GRADATION_CGAL_MEMBER(X, Y, Z)
#define CGAL_add_named_parameter_with_compatibility_ref_only(X, Y, Z) CGAL_MESH_GRADATION_CGAL_MEMBER(X, Y, Z)
#define CGAL_add_extra_named_parameter_with_compatibility(X, Y, Z) CGAL_MESH_GRADATION_CGAL_MEMBER(X, Y, Z)
#include <CGAL/STL_Extension/internal/parameters_interface.h>
#undef CGAL_add_named_parameter
#undef CGAL_add_named_parameter_with_compatibility
#undef CGAL_add_named_parameter_with_compatibility_cref_only
#undef CGAL_add_named_parameter_with_compatibility_ref_only
#undef CGAL_add_extra_named_parameter_with_compatibility
#undef CGAL_MESH_GRADATION_CGAL_MEMBER
};

namespace parameters {

using CGAL::parameters::choose_parameter;
using CGAL::parameters::get_parameter;
using CGAL::parameters::get_parameter_reference;
using CGAL::parameters::is_default_parameter;

typedef CGAL::Mesh_gradation::Named_function_parameters<bool, CGAL::internal_np::all_default_t>
  Default_named_parameters;

/// \ingroup PkgMeshGradationNamedParameters
/// The empty chain: every parameter takes its default value.
inline Default_named_parameters default_values() { return Default_named_parameters(); }

// Free functions that start a chain, for the package's parameters ...
#define CGAL_MESH_GRADATION_FREE(X, Y, Z)                                      \
  template <typename K>                                                        \
  CGAL::Mesh_gradation::Named_function_parameters<K, internal_np::X> Z(const K& k) \
  {                                                                            \
    return CGAL::Mesh_gradation::Named_function_parameters<K, internal_np::X>(k); \
  }
CGAL_MESH_GRADATION_PARAMETER_LIST(CGAL_MESH_GRADATION_FREE)
#undef CGAL_MESH_GRADATION_FREE

// ... and for CGAL's, so that a chain started here may continue with the package's.
#define CGAL_MESH_GRADATION_CGAL_FREE(X, Y, Z)                                 \
  template <typename K>                                                        \
  CGAL::Mesh_gradation::Named_function_parameters<K, CGAL::internal_np::X> Z(const K& k) \
  {                                                                            \
    return CGAL::Mesh_gradation::Named_function_parameters<K, CGAL::internal_np::X>(k); \
  }
#define CGAL_add_named_parameter(X, Y, Z) CGAL_MESH_GRADATION_CGAL_FREE(X, Y, Z)
#define CGAL_add_named_parameter_with_compatibility(X, Y, Z) CGAL_MESH_GRADATION_CGAL_FREE(X, Y, Z)
#define CGAL_add_named_parameter_with_compatibility_cref_only(X, Y, Z) CGAL_MESH_GRADATION_CGAL_FREE(X, Y, Z)
#define CGAL_add_named_parameter_with_compatibility_ref_only(X, Y, Z) CGAL_MESH_GRADATION_CGAL_FREE(X, Y, Z)
#define CGAL_add_extra_named_parameter_with_compatibility(X, Y, Z) CGAL_MESH_GRADATION_CGAL_FREE(X, Y, Z)
#include <CGAL/STL_Extension/internal/parameters_interface.h>
#undef CGAL_add_named_parameter
#undef CGAL_add_named_parameter_with_compatibility
#undef CGAL_add_named_parameter_with_compatibility_cref_only
#undef CGAL_add_named_parameter_with_compatibility_ref_only
#undef CGAL_add_extra_named_parameter_with_compatibility
#undef CGAL_MESH_GRADATION_CGAL_FREE

/// Appends one of the package's parameters to any chain, including a chain
/// of CGAL's own class: `gradation_ratio(CGAL::parameters::geom_traits(k), 2.)`.
#define CGAL_MESH_GRADATION_APPEND(X, Y, Z)                                    \
  template <typename T, typename Tag, typename Base, typename K>               \
  CGAL::Mesh_gradation::Named_function_parameters<K, internal_np::X,           \
                                                  CGAL::Named_function_parameters<T, Tag, Base> > \
  Z(const CGAL::Named_function_parameters<T, Tag, Base>& np, const K& k)       \
  {                                                                            \
    return CGAL::Mesh_gradation::Named_function_parameters<K, internal_np::X,  \
      CGAL::Named_function_parameters<T, Tag, Base> >(k, np);                  \
  }
CGAL_MESH_GRADATION_PARAMETER_LIST(CGAL_MESH_GRADATION_APPEND)
#undef CGAL_MESH_GRADATION_APPEND

/// \ingroup PkgMeshGradationNamedParameters
/// The same chain as CGAL's own class, for CGAL functions whose overloads
/// do not accept a derived class (e.g. `CGAL::Polygon_mesh_processing::area()`).
template <typename T, typename Tag, typename Base>
const CGAL::Named_function_parameters<T, Tag, Base>&
to_cgal(const CGAL::Named_function_parameters<T, Tag, Base>& np)
{
  return np;
}

} // namespace parameters
} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_PARAMETERS_H
