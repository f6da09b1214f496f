/*!
\ingroup PkgMeshGradationConcepts
\cgalConcept

The concept `MetricKernel` describes the tensor algebra of anisotropic
gradation, apart from any graph: metric tensors, their spectral form, the
shape classes, directional sizes, the pairing and blending of principal frames
used by the seed law, the intersection of two metrics, and log-Euclidean
interpolation.

A <i>metric</i> is a symmetric positive definite `dimension` x `dimension`
matrix \f$ M = E \, \mathrm{diag}(1/h_i^2) \, E^T \f$: the columns \f$ e_i \f$
of the orthonormal matrix \f$ E \f$ are the principal directions, and
\f$ h_i \f$ the <i>sizes</i> (desired edge lengths) along them. The size along a
unit vector \f$ v \f$ is \f$ h_M(v) = 1/\sqrt{v^T M v} \f$ (eq. 2 of the seed
paper). Sizes are only ever compared, reduced, and turned into metrics again;
the kernel itself never touches a graph.

`CGAL::Mesh_gradation::grade_metric_field()` default-constructs the kernel
given by the named parameter `metric_kernel` (default
`CGAL::Mesh_gradation::Eigen_metric_kernel<double, d>`, with `d` the dimension
of the points), checks every input tensor with `check()`, symmetrizes nearly
symmetric ones with `symmetrized()`, and hands the kernel to the default law,
`CGAL::Mesh_gradation::Seed_gradation_law`, which uses everything else listed
here except `intersect(const Metric&, const Metric&)`, `log()`, `exp()`,
`interpolate()` and `directional_size(const Metric&, const Vector&)`; these are
offered to users, e.g. to interpolate a graded field between the vertices of a
background mesh. `CGAL::Mesh_gradation::Isotropic_gradation_law` uses only
`decompose()` and `isotropic()`.

A parallel run (`CGAL::Parallel_tag`) calls the same kernel object from several
threads at once (`check()` and `diagonal_of()` while reading the tensors, the
rest through the law): its member functions must not modify shared state.

<b>Interface of the nested types.</b> The seed law and `grade_metric_field()`
use `Vector`, `Metric` and `Frame` through the subset of Eigen's dense-matrix
interface that the Eigen model provides: element access `v[i]`, `dot()`,
`cross()` (3D), `normalized()`, `setConstant()`, construction of a 3D `Vector`
from three numbers, columns `E.col(j)` of a `Frame`, the arithmetic operators,
and, for `Metric`, `transpose()`, `==` and `!=` (a tensor is written back only
if it compares different from its input). In practice another model wraps
Eigen's fixed-size types as well.

<b>Dimension.</b> `dimension` is 2 or 3. Surfaces embedded in \f$ R^3 \f$ use
3D metrics. The functions marked <i>3D only</i> below fail to compile in 2D
(spheroids exist in 3D only).

\cgalHasModel `CGAL::Mesh_gradation::Eigen_metric_kernel<FT, D>`

\sa `EdgeGradationLaw`
\sa `CGAL::Mesh_gradation::grade_metric_field()`
*/
class MetricKernel
{
public:
  /// \name Types
  /// @{

  /// The number type (`double` for the package's default).
  typedef unspecified_type FT;

  /// The dimension, 2 or 3.
  static constexpr int dimension = unspecified;

  /// A vector of `dimension` coordinates.
  typedef unspecified_type Vector;

  /// A symmetric `dimension` x `dimension` matrix: the metric tensor. It is the
  /// value type of the metric map passed to `grade_metric_field()` (or a type
  /// the map's values convert to).
  typedef unspecified_type Metric;

  /// A `dimension` x `dimension` matrix whose columns are orthonormal directions.
  typedef unspecified_type Frame;

  /*!
  A metric as principal directions and sizes. It must have the following
  public members:

  - `Frame frame`: the principal directions, as columns;
  - `Vector sizes`: the size along each column of `frame`, sorted from the
    largest to the smallest (`sizes[0] >= ... >= sizes[dimension-1]`);
  - `CGAL::Mesh_gradation::Shape_class shape`: `ellipsoid` unless set by `classify()`;
  - `int axis`: for a spheroid, the index (0 or 2) of the column of `frame`
    that is its axis; -1 otherwise;
  - `FT aspect_ratio() const`: `sizes[0] / sizes[dimension-1]`, at least 1;
  - `FT plane_size() const`: for a spheroid, the size shared by its two plane
    directions (meaningless for other shapes).
  */
  typedef unspecified_type Spectral_form;

  /// @}

  /// \name Creation
  /// A model is `DefaultConstructible` and `CopyConstructible`.
  /// @{

  /// The default constructor; `grade_metric_field()` default-constructs the kernel
  /// when the named parameter `metric_kernel` is not given.
  MetricKernel();

  /// @}

  /// \name Spectral form
  /// @{

  /// Eigen-decomposition of `M`: sizes \f$ h_i = 1/\sqrt{\lambda_i} \f$ sorted
  /// decreasingly, with their directions; the result is unclassified
  /// (`shape == ellipsoid`, `axis == -1`).
  /// \pre `M` is symmetric positive definite.
  Spectral_form decompose(const Metric& M) const;

  /// Returns \f$ E \, \mathrm{diag}(1/h_i^2) \, E^T \f$, exactly symmetric
  /// (eq. 12 of the seed paper, with the square the paper omits).
  Metric compose(const Frame& E, const Vector& sizes) const;

  /// Returns `compose(s.frame, s.sizes)`.
  Metric compose(const Spectral_form& s) const;

  /// Returns the isotropic metric of size `h`, \f$ I / h^2 \f$.
  Metric isotropic(FT h) const;

  /// <i>Optional</i>: writes the diagonal of `M` to `lambda` and returns `true` if every
  /// off-diagonal entry of `M` is zero. With `diagonal_metric()`, and `FT` = `double`, it lets
  /// `grade_metric_field()` grade a diagonal field exactly, axis by axis (user manual, section
  /// \ref MGDiagonal); a kernel without them always goes through the traversal.
  bool diagonal_of(const Metric& M, Vector& lambda) const;

  /// <i>Optional</i>, with `diagonal_of()`: returns the diagonal metric
  /// \f$ \mathrm{diag}(\lambda_i) \f$.
  Metric diagonal_metric(const Vector& lambda) const;

  /*!
  Classifies `s` with the relative tolerance `tau` and snaps its sizes.
  With the sizes \f$ h_1 \ge h_2 \ge h_3 \f$ of `s`:
  - <i>isotropic</i> if \f$ h_1/h_3 - 1 \le \tau \f$; every size becomes the smallest, \f$ h_3 \f$;
  - otherwise, in 3D, a <i>spheroid</i> if \f$ h_1/h_2 - 1 \le \tau \f$ or
    \f$ h_2/h_3 - 1 \le \tau \f$ (if both, the closer pair, the upper one on a
    tie): the near-equal pair is the <i>plane</i>, both of its sizes become the
    smaller of the two, and `axis` is the index of the other size (2 if the
    plane is \f$ h_1, h_2 \f$, 0 if it is \f$ h_2, h_3 \f$);
  - otherwise an <i>ellipsoid</i> (in 2D, every anisotropic metric).

  Snapping only lowers sizes, so the metric composed from the result is
  never coarser than the input in any direction.
  */
  Spectral_form classify(Spectral_form s, FT tau) const;

  /// @}

  /// \name Sizes
  /// @{

  /// The size along the unit vector `v`: \f$ 1/\sqrt{v^T M v} \f$.
  FT directional_size(const Metric& M, const Vector& v) const;

  /// The same from a spectral form:
  /// \f$ 1/\sqrt{\sum_i (v \cdot e_i)^2 / h_i^2} \f$ (with the snapped sizes
  /// if `s` was classified).
  FT directional_size(const Spectral_form& s, const Vector& v) const;

  /// The anisotropy respect ratio of eq. 9,
  /// \f$ \alpha = (R_f - 1) R_l / ((R_l - 1) R_f) \f$, for a leader of aspect
  /// ratio \f$ R_l \f$ and a follower of aspect ratio \f$ R_f \le R_l \f$.
  /// Returns 0 if \f$ R_f \le 1 \f$ and 1 if \f$ R_f \ge R_l \f$.
  FT anisotropy_respect_ratio(FT leader_ratio, FT follower_ratio) const;

  /// @}

  /// \name Frames
  /// @{

  /*!
  Pairs each direction `i` of `leader` with direction `pi(i)` of `follower`
  (figure 8 of the seed paper): `pi` is the permutation that minimises the
  largest angle between paired lines; among equally good permutations, the
  first in lexicographic order. The sign of each paired follower direction is
  flipped if needed so that every paired angle is at most 90 degrees. Returns
  the follower's directions reordered: column `i` is paired with column `i` of
  `leader`. If `permutation` is not null, `(*permutation)[i] = pi(i)`.
  */
  Frame pair_directions(const Frame& leader, const Frame& follower,
                        std::array<int, dimension>* permutation = nullptr) const;

  /*!
  <i>3D only:</i> gives a spheroid of unit axis `axis` the frame fixed by
  another tensor's orthonormal `directions` (figure 9 of the seed paper): the
  axis is paired with the closest of the three directions (largest
  \f$ |\cos| \f$; on a tie, the first), the two others are projected onto the
  spheroid's plane and replaced by the closest orthonormal pair in that plane,
  \f$ U (U^T U)^{-1/2} \f$ with \f$ U \f$ the 3x2 matrix of the projections.
  Column `j` of the result is paired with column `j` of `directions`, with
  non-negative cosine. If `axis_column` is not null, `*axis_column` is the
  index of the direction paired with the axis.
  */
  Frame complete_spheroid_frame(const Vector& axis, const Frame& directions,
                                int* axis_column = nullptr) const;

  /*!
  <i>3D only:</i> two spheroids of unit axes `a` and `b` whose axes are 45
  degrees or more apart complete each other: each one's plane gets the
  projection of the other's axis and the cross product. Returns the two
  frames, paired column by column: \f$ (a, \pi_a(b), a \times \pi_a(b)) \f$ for
  the first and \f$ (\pi_b(a), b, \pm\, \pi_b(a) \times b) \f$ for the second,
  where \f$ \pi_a \f$ is the normalised projection onto the plane orthogonal to
  `a`, and the sign of the last column makes it agree with the first frame's.
  \pre `a` and `b` are not parallel.
  */
  std::pair<Frame, Frame> complete_spheroid_pair(const Vector& a, const Vector& b) const;

  /// Eq. 10 applied to paired frames: \f$ e_f' = (1 - \alpha) e_l + \alpha e_f \f$
  /// column by column, followed by `closest_orthonormal_frame()` (the blended
  /// vectors are not orthonormal). Returns `leader` itself if `alpha == 0`, and
  /// `follower_paired` itself if `alpha == 1` or if the two frames are equal.
  /// \pre `(1 - alpha) * leader + alpha * follower_paired` is nonsingular, as it is for frames paired by
  /// `pair_directions()`, `complete_spheroid_frame()` or `complete_spheroid_pair()`.
  Frame blend_frames(const Frame& leader, const Frame& follower_paired, FT alpha) const;

  /// The orthonormal matrix closest to `B` in the Frobenius norm: the
  /// orthogonal factor \f$ Q \f$ of the polar decomposition \f$ B = Q H \f$, equal to
  /// \f$ U V^T \f$ for the singular value decomposition \f$ B = U S V^T \f$.
  /// The Eigen model computes it by Newton's iteration
  /// \f$ Q \leftarrow (Q + Q^{-T})/2 \f$ from \f$ Q = B \f$.
  /// \pre `B` is nonsingular.
  Frame closest_orthonormal_frame(const Frame& B) const;

  /// An orthonormal frame whose column `index` is the unit vector `axis`; the
  /// other columns are a deterministic function of `axis`.
  Frame frame_with_axis(const Vector& axis, int index) const;

  /// @}

  /// \name Operations on metrics
  /// @{

  /*!
  Intersection of `A` and `B` by simultaneous reduction. The Eigen model uses
  the symmetric form \f$ A^{1/2} Q \max(1, \Lambda) Q^T A^{1/2} \f$ with
  \f$ A^{-1/2} B A^{-1/2} = Q \Lambda Q^T \f$. The result \f$ C \f$ satisfies
  \f$ C \succeq A \f$ and \f$ C \succeq B \f$ in the Loewner order, i.e. along
  every direction it is at least as fine as both. It is a minimal such upper
  bound; in general no least one exists (equivalently: the unit ball of
  \f$ C \f$ is a maximal ellipsoid inside both unit balls, and no largest
  one exists). It can be finer than both inputs in some directions. It must be
  conservative in floating point too: the Eigen model's result, for `double` and
  `float`, is certified above both inputs on the stored numbers (\f$ C - A \f$ and
  \f$ C - B \f$, formed exactly, are positive semi-definite), whatever their
  spreads and scales; the seed law's never-coarser guarantee rests on it
  (user manual, section \ref MGDeviations).
  */
  Metric intersect(const Metric& A, const Metric& B) const;

  /*!
  Whether `B` is finer than `A` along some direction by more than the relative
  size `tolerance`, beyond what rounding can decide: the largest eigenvalue of
  \f$ A^{-1/2} B A^{-1/2} \f$ exceeds \f$ (1 + \mathrm{tolerance})^2 \f$ by more
  than a rounding bound that also covers what `intersect()` can leave short.
  The span-and-intersect laws use it to decide whether to change a vertex, so
  that a field they graded is an exact fixed point.
  */
  bool is_finer_somewhere(const Spectral_form& B, const Spectral_form& A, FT tolerance) const;

  /// The same with `A` given by its spectral form,
  /// \f$ A = E \, \mathrm{diag}(1/h_i^2) \, E^T \f$ (`E` orthonormal, `sizes`
  /// the \f$ h_i \f$), which saves a decomposition when `A` has just been
  /// composed. The seed law uses it to intersect a rebuilt follower with its
  /// previous metric `B`.
  Metric intersect(const Frame& E, const Vector& sizes, const Metric& B) const;

  /// Matrix logarithm of a symmetric positive definite matrix, via its spectrum.
  Metric log(const Metric& M) const;

  /// Matrix exponential of a symmetric matrix, via its spectrum.
  Metric exp(const Metric& S) const;

  /// Log-Euclidean interpolation \f$ \exp(\sum_i w_i \log M_i) \f$ over a range of
  /// `(weight, metric)` pairs (e.g. `std::pair<double, Metric>`); the weights should sum to 1.
  template <class WeightedMetricRange>
  Metric interpolate(const WeightedMetricRange& weighted_metrics) const;

  /// Log-Euclidean interpolation between two metrics,
  /// \f$ \exp((1-t) \log A + t \log B) \f$: `t = 0` gives `A`, `t = 1` gives `B`.
  Metric interpolate(const Metric& A, const Metric& B, FT t) const;

  /// @}

  /// \name Validation
  /// @{

  /// Returns an empty string if `M` is a valid metric: every entry finite,
  /// symmetric within `symmetry_tolerance` relative to its Frobenius norm
  /// (\f$ \|M - M^T\| \le tol \, \|M\| \f$), positive definite, with eigenvalues
  /// in the range the model's algebra can multiply without overflow or denormals
  /// (the Eigen model: between the square roots of the smallest normal and of the
  /// largest `FT`, i.e. sizes between about \f$ 10^{-77} \f$ and \f$ 10^{77} \f$ for
  /// `double`). Otherwise returns the reason, phrased to follow "the metric of
  /// vertex ... " in an error message (e.g. `"is not symmetric"`).
  /// `grade_metric_field()` calls it with the default tolerance.
  std::string check(const Metric& M, FT symmetry_tolerance = FT(1e-10)) const;

  /// Returns \f$ (M + M^T)/2 \f$.
  static Metric symmetrized(const Metric& M);

  /// @}
};
