// Documentation only: the functions of <CGAL/Mesh_gradation/parameters.h> that
// the header generates with X-macros (CGAL_MESH_GRADATION_PARAMETER_LIST), which
// doxygen cannot expand, and the members of its chain class.

namespace CGAL {
namespace Mesh_gradation {

/*!
\typedef CGAL::Mesh_gradation::Named_function_parameters::cgal_type
The base class, `CGAL::Named_function_parameters<T, Tag, Base>`: CGAL's
`get_parameter()` and `choose_parameter()` read a chain through it.
*/

/*!
\typedef CGAL::Mesh_gradation::Named_function_parameters::self
This class.
*/

/*!
\fn CGAL::Mesh_gradation::Named_function_parameters::Named_function_parameters()
The empty chain (for `parameters::Default_named_parameters`).
*/

/*!
\fn CGAL::Mesh_gradation::Named_function_parameters::Named_function_parameters(const T& v)
A chain of one parameter of value `v`; the free functions of namespace `parameters` call it.
*/

/*!
\fn CGAL::Mesh_gradation::Named_function_parameters::Named_function_parameters(const T& v, const Base& b)
The parameter of value `v` appended to the chain `b`; the member functions call it.
*/

namespace parameters {

/*!
\typedef CGAL::Mesh_gradation::parameters::Default_named_parameters
\ingroup PkgMeshGradationNamedParameters
The type of the empty chain, `default_values()`: the default of the functions'
`NamedParameters` template parameter.
*/

/// \addtogroup PkgMeshGradationNamedParameters
/// @{

/*!
Starts a chain with the ratio \f$ \gamma_0 \f$ (documented with `grade_size_field()` and `grade_metric_field()`).
Like every function of this group, it returns a `CGAL::Mesh_gradation::Named_function_parameters`
(a `CGAL::Named_function_parameters`) on which the package's parameters and all of CGAL's
can follow with dots, and it has a two-argument form, `gradation_ratio(np, value)`, that appends
the parameter to any chain `np`, including one of CGAL's own class:
`gradation_ratio(CGAL::parameters::geom_traits(k), 2.)`.
\tparam K a number type (the value is converted to `double`).
*/
template <typename K>
unspecified_type gradation_ratio(const K& value);

/// A ratio per vertex that replaces \f$ \gamma_0 \f$ (documented with `grade_size_field()` and `grade_metric_field()`).
/// \tparam K a model of `ReadablePropertyMap` from the vertex descriptor to a number.
template <typename K>
unspecified_type vertex_gradation_ratio_map(const K& map);

/// The vertices whose value must not change (documented with `grade_size_field()` and `grade_metric_field()`).
/// \tparam K a model of `ReadablePropertyMap` from the vertex descriptor to `bool`.
template <typename K>
unspecified_type vertex_is_frozen_map(const K& map);

/// The tensor algebra (documented with `grade_metric_field()`).
/// \tparam K a model of `MetricKernel`.
template <typename K>
unspecified_type metric_kernel(const K& kernel);

/// The per-edge law (documented with `grade_metric_field()`).
/// \tparam K a model of `EdgeGradationLaw`.
template <typename K>
unspecified_type gradation_law(const K& law);

/// The relative tolerance of the shape classes (documented with `grade_metric_field()`).
/// \tparam K `double`.
template <typename K>
unspecified_type isotropy_tolerance(const K& tau);

/// The never-coarser mode (documented with `grade_metric_field()`).
/// \tparam K `bool`.
template <typename K>
unspecified_type never_coarser(const K& on);

/// The cap on edge visits (documented with `grade_metric_field()`).
/// \tparam K an integer type.
template <typename K>
unspecified_type maximum_edge_visits(const K& cap);

/// Local regrading: the vertices whose values changed (documented with `grade_size_field()` and `grade_metric_field()`).
/// \tparam K a range of vertex descriptors.
template <typename K>
unspecified_type changed_vertices(const K& range);

/// Required sizes that propagate both ways, `grade_size_field()` only
/// (documented with `grade_size_field()`).
/// \tparam K a number type.
template <typename K>
unspecified_type frozen_vertex_gradation_ratio(const K& gamma_f);

/// Whether the per-vertex values are checked (documented with `grade_size_field()` and `grade_metric_field()`).
/// \tparam K `bool`.
template <typename K>
unspecified_type validate_input(const K& on);

/// @}

} // namespace parameters
} // namespace Mesh_gradation
} // namespace CGAL
