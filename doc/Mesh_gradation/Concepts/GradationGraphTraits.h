/*!
\ingroup PkgMeshGradationConcepts
\cgalConcept

The concept `GradationGraphTraits` describes how gradation reads a mesh: its
vertices, its edges, and the point of each vertex. Gradation needs nothing
else: no faces, no cells, no orientation. A model is a specialization of the
class template `CGAL::Mesh_gradation::Gradation_graph_traits<Graph>` (all
members static), which every entry point of the package uses for its `Graph`.

The package provides models for every graph with Boost graph traits (primary
template: `Surface_mesh`, `Polyhedron_3`, the `Triangulation_2` family,
`Linear_cell_complex_for_combinatorial_map`, `boost::adjacency_list`, ...), for
CGAL's 3D triangulations and for `Mesh_complex_3_in_triangulation_3` (header
`<CGAL/Mesh_gradation/Triangulation_3_graph_traits.h>`), and for
`CGAL::Mesh_gradation::IO::Medit_mesh`. For a mesh type of
your own, write one specialization, as in `examples/Mesh_gradation/user_mesh_type.cpp`:

\code
namespace CGAL { namespace Mesh_gradation {
template <> struct Gradation_graph_traits<My_mesh> {
  typedef std::size_t vertex_descriptor;
  static auto vertices(const My_mesh& m);                          // a range of vertex_descriptor
  template <class F> static void for_each_edge(const My_mesh& m, F&& f);   // f(u, v) per edge
  static My_point_map vertex_point_map(const My_mesh& m);          // vertex -> Point_2 / Point_3
};
}}
\endcode

<b>Vertex numbering.</b> Vertices are numbered 0, 1, ... in the order
`vertices(g)` lists them. Results that depend on an order (tensor gradation)
depend on this numbering only, never on the order of `for_each_edge()` or of
its parts, on a `vertex_index_map` or on addresses. (For container-based
meshes the order of `vertices(g)` itself follows the container: for a
`Triangulation_3` it depends on the history of insertions and removals.)
Error messages name vertices by this number.

<b>Finding vertices.</b> To map a descriptor to its number the package uses,
in this order: the `vertex_index_map` named parameter if given; the
descriptor itself if it converts to `std::size_t` (indices); the address of
the element if the descriptor is a handle (`&*v`: elements stored in runs
of consecutive addresses, as CGAL's containers store them, are found in
constant time); else a hash map (`boost::hash<vertex_descriptor>` must exist).

\cgalHasModel `CGAL::Mesh_gradation::Gradation_graph_traits<Graph>` for a graph with Boost graph traits
\cgalHasModel `CGAL::Mesh_gradation::Gradation_graph_traits<Triangulation_3>` and its derived classes
\cgalHasModel `CGAL::Mesh_gradation::Gradation_graph_traits<Mesh_complex_3_in_triangulation_3>`
\cgalHasModel `CGAL::Mesh_gradation::Gradation_graph_traits<IO::Medit_mesh>`
*/
class GradationGraphTraits
{
public:
  /// The vertex descriptor: copyable, comparable with `==`.
  typedef unspecified_type vertex_descriptor;

  /// The vertices of `g`, each once, in the order that numbers them.
  static unspecified_range vertices(const Graph& g);

  /// Calls `f(u, v)` for each edge `uv` of `g`. An edge listed twice (in either
  /// direction) counts once; a loop `f(u, u)` is ignored. Every end must be
  /// among `vertices(g)`.
  template <class EdgeFunction>
  static void for_each_edge(const Graph& g, EdgeFunction&& f);

  /// Calls `f(u, v)` for the edges of part `part` of `parts` (`0 <= part < parts`),
  /// so that a parallel call (`CGAL::Parallel_tag`) enumerates the edges on
  /// several threads. This member is optional: without it a parallel call
  /// enumerates the edges on one thread. Together the parts list every edge, as
  /// `for_each_edge()` does (repeats and loops are allowed as there), and calls
  /// for different parts run at the same time, so they must only read `g`. The
  /// models for 3D triangulations and their complexes have it (the cells in
  /// consecutive runs), as has the mesh type of \ref Mesh_gradation/user_mesh_type.cpp.
  template <class EdgeFunction>
  static void for_each_edge_in_part(const Graph& g, std::size_t part, std::size_t parts, EdgeFunction&& f);

  /// A model of `ReadablePropertyMap` from `vertex_descriptor` to the
  /// `Point_2`, `Point_3`, `Weighted_point_2` or `Weighted_point_3` of a CGAL
  /// kernel (weights are ignored). Only called when the caller passes no
  /// `vertex_point_map` named parameter, so it may be left out if callers always do.
  static unspecified_type vertex_point_map(const Graph& g);
};
