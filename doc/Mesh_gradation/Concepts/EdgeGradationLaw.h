/*!
\ingroup PkgMeshGradationConcepts
\cgalConcept

The concept `EdgeGradationLaw` describes the per-edge operation of tensor
gradation: given an edge `pq` and the current metrics of its two ends, decide
which ends must be refined so that the variation of the field along the edge
is bounded, and compute their new metrics.

`CGAL::Mesh_gradation::grade_metric_field()` separates the traversal from the
law. The traversal (section \ref MGTraversal of the user manual) owns the
graph, the queue of edges and the vertex values; it calls the law on one edge
at a time, through the views `CGAL::Mesh_gradation::Edge_view` and
`CGAL::Mesh_gradation::Vertex_view`, and writes back what the law reports as
changed. The law never sees the graph; the traversal never sees the tensor
algebra. Further laws, such as the metric-intersection laws of Alauzet (2010)
in physical, metric or mixed space, are further models of this concept and
plug into the same traversal without any change to it (named parameter
`gradation_law`).

<b>Contract.</b> A model must satisfy the following; the traversal relies on
it and does not check it.
- <i>Read-only inputs.</i> The edge view, the two vertex views (metric, cache,
  number, frozen flag) and the settings are inputs only.
- <i>Write only what is reported.</i> The law writes the new metric of each end
  it reports changed (`CGAL::Mesh_gradation::first_end_changed` for `new_p`,
  `CGAL::Mesh_gradation::second_end_changed` for `new_q`), and only those: the
  traversal stores `new_p` or `new_q` exactly when the bit is set. On entry
  `new_p` and `new_q` hold unspecified values (they are scratch objects reused
  from call to call): never read them.
- <i>Frozen ends.</i> The law never reports a change of an end whose view has
  `frozen == true`. The other end may still be refined from it: a frozen
  vertex is a source that no edge can modify.
- <i>Never coarser.</i> When `settings.never_coarser` is `true`, every metric
  the law reports must be at least as fine as the end's current metric along
  every direction (\f$ M_{new} \succeq M_{old} \f$ in the Loewner order; the
  package's laws make it exact on the stored numbers by intersecting with the
  old metric, `MetricKernel::intersect()`). This is the law's duty: the
  traversal does not intersect anything. It refuses a change that would return
  a vertex to a metric it held before (user manual, section \ref MGTraversal).
- <i>Determinism.</i> The result is a function of the arguments only: no
  state carried from one call to the next, no randomness, no dependence on
  addresses. The traversal's guarantee that the same input gives the same
  output, bit for bit, relies on it. Ties that depend on which end is which
  are broken by `Vertex_view::number`.
- <i>Concurrent calls.</i> A parallel run (`CGAL::Parallel_tag`) calls the
  same law object from several threads at once, on edges with no common end:
  `operator()` and `make_cache()` must not modify shared state.
- <i>Fixed points.</i> A law should report no change when no size would change
  by more than `settings.change_tolerance` (relative), so that a converged
  field is an exact fixed point: grading it again changes nothing and visits
  each edge once. Otherwise the traversal may only stop at its visit cap.

The edge is always presented with `p` the end of smaller vertex number
(`p.number < q.number`); `edge.vector` is `x_q - x_p`.

\cgalHasModel `CGAL::Mesh_gradation::Seed_gradation_law<MetricKernel>` (the default)
\cgalHasModel `CGAL::Mesh_gradation::Isotropic_gradation_law<MetricKernel>`
\cgalHasModel `CGAL::Mesh_gradation::Metric_intersection_gradation_law<MetricKernel>` and its
`Physical_space_gradation_law`, `Metric_space_gradation_law`, `Mixed_space_gradation_law`

\sa `MetricKernel`
\sa `CGAL::Mesh_gradation::Gradation_settings`
*/
class EdgeGradationLaw
{
public:
  /// \name Types
  /// @{

  /// The number type of lengths and sizes.
  typedef unspecified_type FT;

  /// A vector of `dimension` coordinates (the type of `Edge_view::vector`).
  /// It must be default constructible and give access to coordinates with `v[i]`.
  typedef unspecified_type Vector;

  /// The metric type: the values the traversal stores, passes in `Vertex_view::metric`
  /// and receives in `new_p`, `new_q`. Copy-assignable, comparable with `!=`.
  typedef unspecified_type Metric;

  /// Per-vertex data the law derives from a metric, computed once per value
  /// (e.g. the classified spectral form), passed back in `Vertex_view::cache`.
  /// Copy-assignable.
  typedef unspecified_type Vertex_cache;

  /// The dimension of the points and metrics, 2 or 3.
  static constexpr int dimension = unspecified;

  /// @}

  /// \name Creation
  /// A model is `CopyConstructible` (the function keeps its own copy).
  /// @{

  /// Constructs the law on the metric kernel `kernel`. `grade_metric_field()`
  /// uses this constructor, with the kernel of the named parameter
  /// `metric_kernel`, when the named parameter `gradation_law` is not given;
  /// a law passed by the user is copied instead.
  explicit EdgeGradationLaw(const MetricKernel& kernel);

  /// @}

  /// \name Operations
  /// @{

  /// Returns the cache of the metric `M`. Called for a vertex when the traversal
  /// first meets it, and again each time the vertex's metric changes.
  /// `Vertex_cache` must be default constructible and copy assignable.
  Vertex_cache make_cache(const Metric& M, const CGAL::Mesh_gradation::Gradation_settings& settings) const;

  /*!
  Processes the edge `pq`.

  \param edge the edge: `edge.length` its Euclidean length \f$ L \f$,
         `edge.log_ratio` the value \f$ \beta = \ln \gamma_0 \f$ on this edge
         (with a `vertex_gradation_ratio_map`: the smaller of its two ends'),
         `edge.vector` \f$ x_q - x_p \f$.
  \param p the end of smaller number: `p.metric` its current metric, `p.cache`
         the result of `make_cache(p.metric, settings)`, `p.number` its number
         in the graph's vertex enumeration, `p.frozen` whether it may change.
  \param q the other end, likewise.
  \param new_p receives the new metric of `p`, if it changes.
  \param new_q receives the new metric of `q`, if it changes.
  \param settings isotropy tolerance, change tolerance and mode of the run.
  \returns the bitwise or of `CGAL::Mesh_gradation::first_end_changed` (for
          `p`) and `CGAL::Mesh_gradation::second_end_changed` (for `q`), or
          `CGAL::Mesh_gradation::no_change`.
  */
  template <class EdgeView, class VertexView>
  unsigned operator()(const EdgeView& edge, const VertexView& p, const VertexView& q,
                      Metric& new_p, Metric& new_q,
                      const CGAL::Mesh_gradation::Gradation_settings& settings) const;

  /// <i>Optional</i>: returns `true` if, whenever both metrics are diagonal, the law
  /// reduces each diagonal size \f$ h_k = 1/\sqrt{M_{kk}} \f$ as the isotropic law does,
  /// \f$ h_k \leftarrow \min(h_k, h'_k + L\beta) \f$ at each end against the other, and
  /// leaves the metrics diagonal. The field's fixed point is then unique, and
  /// `grade_metric_field()` computes it exactly, axis by axis, when every input metric is
  /// diagonal and the kernel reads diagonals (user manual, section \ref MGDiagonal). A law
  /// without this member, or that returns `false`, always goes through the traversal. Only a
  /// declaration in the law's own class counts, not an inherited one: the per-axis grading does
  /// not call `operator()`, so a law derived from `Seed_gradation_law` that changes it is never
  /// bypassed by mistake (and a derived law that keeps the rule declares the member again).
  bool grades_diagonal_metrics_per_axis() const;

  /// @}
};
