// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The span-and-intersect laws (physical, metric and mixed space) through the
// same traversal: their closed forms on a 1D chain, the per-axis scalar oracle,
// the invariants on random ellipsoids; local regrading; required sizes.

#include "graph_helpers.h"
#include "tensor_helpers.h"
#include "test_harness.h"

#include <CGAL/Mesh_gradation.h>

#include <cmath>
#include <vector>

namespace MG = CGAL::Mesh_gradation;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_2 Point_2;
typedef K::Point_3 Point_3;
typedef MG::Eigen_metric_kernel<double, 2> K2;
typedef MG::Eigen_metric_kernel<double, 3> K3;
using graph_helpers::Graph;
using graph_helpers::grade_in_orders_of;
using graph_helpers::Indexed_graph;
using graph_helpers::point_map;
using graph_helpers::random_delaunay_3;
using graph_helpers::vector_map;
using graph_helpers::worst_coarsening;
using tensor_helpers::metric_from;
using tensor_helpers::random_ellipsoid_field;
using tensor_helpers::random_rotation;
using tensor_helpers::random_sizes;

namespace {

// Points x_k = k * spacing on the x axis, edges (k, k+1).
struct Chain
{
  std::vector<Point_2> points;
  Graph g;
  Chain(int n, double spacing) : g(std::size_t(n))
  {
    for(int k = 0; k < n; ++k)
      points.emplace_back(k * spacing, 0);
    for(int k = 0; k + 1 < n; ++k)
      boost::add_edge(std::size_t(k), std::size_t(k + 1), g);
  }
};

Eigen::Matrix2d diagonal_2(double hx, double hy) { return Eigen::Vector2d(1 / (hx * hx), 1 / (hy * hy)).asDiagonal(); }
double size_x(const Eigen::Matrix2d& M) { return 1 / std::sqrt(M(0, 0)); }
double size_y(const Eigen::Matrix2d& M) { return 1 / std::sqrt(M(1, 1)); }

// A source (0.01, 0.05) at x = 0 on a chain of spacing 0.01, isotropic size 1 elsewhere.
std::vector<Eigen::Matrix2d> chain_field(int n)
{
  std::vector<Eigen::Matrix2d> M(std::size_t(n), diagonal_2(1, 1));
  M[0] = diagonal_2(0.01, 0.05);
  return M;
}

} // namespace

TEST_CASE("metric-space law on a 1D chain: h_x grows by L ln(gamma0), the aspect ratio is kept exactly")
{
  const int n = 40;
  const double L = 0.01, beta = std::log(2.);
  const Chain chain(n, L);
  std::vector<Eigen::Matrix2d> M = chain_field(n);
  const auto r = MG::grade_metric_field(chain.g, vector_map(M, chain.g),
    MG::parameters::vertex_point_map(point_map(chain.points, chain.g)).gradation_ratio(2.)
      .gradation_law(MG::Metric_space_gradation_law<K2>()));
  CHECK(r.converged);
  std::size_t kept = 0, bad = 0;
  for(int k = 0; k < n; ++k) {
    const double hx = 0.01 + k * L * beta; // the x sizes never reach the background's 1
    bad += std::abs(size_x(M[std::size_t(k)]) - hx) > 1e-12 * hx;
    bad += std::abs(M[std::size_t(k)](0, 1)) > 0;
    if(5 * hx < 1) { // below the background: the aspect ratio 5 is kept
      bad += std::abs(size_y(M[std::size_t(k)]) / size_x(M[std::size_t(k)]) - 5) > 1e-12;
      ++kept;
    } else {
      bad += std::abs(size_y(M[std::size_t(k)]) - 1) > 1e-14;
    }
  }
  CHECK(bad == 0);
  CHECK(kept == 28);
}

TEST_CASE("mixed law on a 1D chain: along the edge h_x + L ln(gamma0), across it the weighted product")
{
  const int n = 40;
  const double L = 0.01, beta = std::log(2.), t = 0.125;
  const Chain chain(n, L);
  std::vector<Eigen::Matrix2d> M = chain_field(n);
  MG::grade_metric_field(chain.g, vector_map(M, chain.g),
    MG::parameters::vertex_point_map(point_map(chain.points, chain.g)).gradation_ratio(2.)
      .gradation_law(MG::Mixed_space_gradation_law<K2>(t)));
  // ell = L / h_x along the chain, so g_x = 1 + L beta / h_x for every t, and
  // g_y = (1 + L beta / h_y)^t (1 + L beta / h_x)^(1 - t).
  double hx = 0.01, hy = 0.05;
  std::size_t bad = 0;
  for(int k = 0; k < n; ++k) {
    bad += std::abs(size_x(M[std::size_t(k)]) - hx) > 1e-12 * hx;
    bad += std::abs(size_y(M[std::size_t(k)]) - std::min(hy, 1.)) > 1e-12 * hy;
    const double next_hy = hy * std::pow(1 + L * beta / hy, t) * std::pow(1 + L * beta / hx, 1 - t);
    hx += L * beta;
    hy = next_hy;
  }
  CHECK(bad == 0);
  // The physical weight must lie in [0, 1].
  CHECK_THROWS(MG::Mixed_space_gradation_law<K2>(1.5), std::invalid_argument);
  CHECK_THROWS(MG::Mixed_space_gradation_law<K2>(std::nan("")), std::invalid_argument);
}

TEST_CASE("physical-space law on axis-aligned fields equals three scalar gradations (3D Delaunay)")
{
  std::mt19937 rng(21);
  const auto dt = random_delaunay_3(600, 5);
  Indexed_graph ig(dt.points.size(), dt.edges);
  std::vector<Eigen::Vector3d> h0;
  for(std::size_t i = 0; i < dt.points.size(); ++i)
    h0.push_back(random_sizes(rng));
  for(double gamma0 : {1.3, 2.0}) {
    std::vector<Eigen::Matrix3d> M;
    for(const auto& h : h0)
      M.push_back(metric_from<3>(Eigen::Matrix3d::Identity(), h));
    const auto np = MG::parameters::vertex_point_map(point_map(dt.points, ig.g)).gradation_ratio(gamma0);
    const auto r = MG::grade_metric_field(ig.g, vector_map(M, ig.g),
                                          np.gradation_law(MG::Physical_space_gradation_law<K3>()));
    CHECK(r.converged && r.modified_vertices > 100);
    for(int axis = 0; axis < 3; ++axis) {
      std::vector<double> h(h0.size());
      for(std::size_t i = 0; i < h.size(); ++i)
        h[i] = h0[i][axis];
      MG::grade_size_field(ig.g, vector_map(h, ig.g), np);
      std::size_t bad = 0;
      for(std::size_t i = 0; i < h.size(); ++i)
        bad += std::abs(1 / std::sqrt(M[i](axis, axis)) - h[i]) > 1e-12 * h[i] ||
               std::abs(M[i](axis, (axis + 1) % 3)) > 1e-15 * M[i].norm();
      CHECK(bad == 0);
    }
  }
}

TEST_CASE("every law on random ellipsoids: converged, never coarser, gamma0 bound, idempotent, rotation")
{
  std::mt19937 rng(22);
  const auto dt = random_delaunay_3(500, 6);
  Indexed_graph ig(dt.points.size(), dt.edges);
  const std::vector<Eigen::Matrix3d> M0 = random_ellipsoid_field(dt.points.size(), rng, 0.02, 0.2);
  const Eigen::Matrix3d Q = random_rotation(rng);
  std::vector<Point_3> rotated_points;
  for(const Point_3& p : dt.points) {
    const Eigen::Vector3d x = Q * Eigen::Vector3d(p.x(), p.y(), p.z());
    rotated_points.emplace_back(x[0], x[1], x[2]);
  }
  const K3 k;
  const double gamma0 = 1.4;
  for(double t : {1., 0., 0.125}) {
    const MG::Metric_intersection_gradation_law<K3> law(t);
    const auto np = MG::parameters::vertex_point_map(point_map(dt.points, ig.g)).gradation_ratio(gamma0).gradation_law(law);
    std::vector<Eigen::Matrix3d> M = M0;
    const auto r = MG::grade_metric_field(ig.g, vector_map(M, ig.g), np);
    CHECK(r.converged && r.modified_vertices > 200);
    std::cout << "  t = " << t << ": " << double(r.edge_visits) / double(r.number_of_edges) << " visits per edge, "
              << r.modified_vertices << " of " << r.number_of_vertices << " vertices modified\n";
    double worst = 0;
    for(std::size_t i = 0; i < M.size(); ++i)
      worst = std::min(worst, worst_coarsening(M0[i], M[i]));
    CHECK(worst > -1e-12);
    // The law's own bound holds on every edge, both ways: the span of one end
    // is nowhere finer than the other end (to 1e-9).
    std::size_t violated = 0;
    for(const auto& e : dt.edges) {
      const Eigen::Vector3d x(dt.points[e.second].x() - dt.points[e.first].x(),
                              dt.points[e.second].y() - dt.points[e.first].y(),
                              dt.points[e.second].z() - dt.points[e.first].z());
      const auto sp = k.decompose(M[e.first]), sq = k.decompose(M[e.second]);
      violated += k.is_finer_somewhere(law.span(sp, x, x.norm(), std::log(gamma0)), sq, 1e-9);
      violated += k.is_finer_somewhere(law.span(sq, x, x.norm(), std::log(gamma0)), sp, 1e-9);
    }
    CHECK(violated == 0);
    std::vector<Eigen::Matrix3d> again = M;
    CHECK(MG::grade_metric_field(ig.g, vector_map(again, ig.g), np).modified_vertices == 0);
    CHECK(again == M);
    // Rotation equivariance, in the orders of the unrotated points (the
    // public call orders its visits by the points it grades).
    std::vector<Eigen::Matrix3d> rotated;
    for(const auto& X : M0)
      rotated.push_back(Q * X * Q.transpose());
    CHECK(grade_in_orders_of(dt.points, dt.points, dt.edges, M0, law, gamma0) == M);
    rotated = grade_in_orders_of(dt.points, rotated_points, dt.edges, rotated, law, gamma0);
    std::size_t differ = 0;
    for(std::size_t i = 0; i < M.size(); ++i)
      differ += (rotated[i] - Q * M[i] * Q.transpose()).norm() > 1e-8 * M[i].norm();
    CHECK(differ == 0);
  }
}

TEST_CASE("intersection laws keep frozen vertices and let them act as sources")
{
  const int n = 20;
  const Chain chain(n, 0.01);
  std::vector<Eigen::Matrix2d> M = chain_field(n);
  M[5] = diagonal_2(2, 2); // frozen and coarse: kept, and nothing passes through it
  std::vector<unsigned char> frozen(std::size_t(n), 0);
  frozen[5] = 1;
  const auto before = M;
  MG::grade_metric_field(chain.g, vector_map(M, chain.g),
    MG::parameters::vertex_point_map(point_map(chain.points, chain.g)).gradation_ratio(2.)
      .vertex_is_frozen_map(vector_map(frozen, chain.g)).gradation_law(MG::Physical_space_gradation_law<K2>()));
  CHECK(M[5] == before[5]);
  CHECK(std::abs(size_x(M[4]) - (0.01 + 4 * 0.01 * std::log(2.))) < 1e-14);
  // Beyond the frozen vertex the field only feels the frozen one's own size 2:
  // the background size 1 stays.
  CHECK(size_x(M[6]) == 1 && size_y(M[6]) == 1);
}

// ---------------------------------------------------------------- local regrading

TEST_CASE("local regrading: sizes equal a full regrading bit for bit, at a fraction of the visits")
{
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> u(0, 1);
  const auto dt = random_delaunay_3(3000, 7);
  Indexed_graph ig(dt.points.size(), dt.edges);
  const auto np = MG::parameters::vertex_point_map(point_map(dt.points, ig.g)).gradation_ratio(1.3);
  std::vector<double> h(dt.points.size());
  for(double& x : h)
    x = u(rng) < 0.02 ? 0.002 : 0.05 + u(rng);
  MG::grade_size_field(ig.g, vector_map(h, ig.g), np);
  // Change 30 vertices: 15 finer, 15 coarser (their neighbours must bring those back).
  std::vector<std::size_t> changed;
  for(int i = 0; i < 30; ++i) {
    const std::size_t v = std::size_t(u(rng) * double(h.size()));
    h[v] *= i % 2 ? 0.05 : 20.;
    changed.push_back(v);
  }
  std::vector<double> full = h, local = h;
  const auto rf = MG::grade_size_field(ig.g, vector_map(full, ig.g), np);
  const auto rl = MG::grade_size_field(ig.g, vector_map(local, ig.g), np.changed_vertices(changed));
  CHECK(local == full);
  CHECK(rl.modified_vertices == rf.modified_vertices && rl.modified_vertices >= 15);
  std::cout << "  sizes: " << rl.edge_visits << " arc visits locally, " << rf.edge_visits << " in full\n";
  CHECK(rl.edge_visits * 2 < rf.edge_visits);
  // A descriptor that is not a vertex is named.
  CHECK_THROWS(MG::grade_size_field(ig.g, vector_map(local, ig.g), np.changed_vertices(std::vector<std::size_t>{h.size() + 3})),
               MG::Invalid_input_error);
}

TEST_CASE("local regrading of tensors: axis-aligned exactly as a full regrading; ellipsoids keep the invariants")
{
  std::mt19937 rng(24);
  std::uniform_real_distribution<double> u(0, 1);
  const auto dt = random_delaunay_3(2000, 8);
  Indexed_graph ig(dt.points.size(), dt.edges);
  const double gamma0 = 1.5;
  const auto np = MG::parameters::vertex_point_map(point_map(dt.points, ig.g)).gradation_ratio(gamma0);
  for(int field = 0; field < 2; ++field) {
    const bool axis_aligned = field == 0;
    std::vector<Eigen::Matrix3d> M;
    for(std::size_t i = 0; i < dt.points.size(); ++i) {
      const double h = 0.02 + 0.2 * u(rng);
      M.push_back(axis_aligned ? metric_from<3>(Eigen::Matrix3d::Identity(), random_sizes(rng))
                               : metric_from<3>(random_rotation(rng), Eigen::Vector3d(h, h * (1 + 4 * u(rng)), h * (1 + 20 * u(rng)))));
    }
    const MG::Physical_space_gradation_law<K3> physical;
    const auto law_np = np.gradation_law(physical);
    // Axis-aligned: the default (seed) law; ellipsoids: the physical-space law.
    const auto grade = [&](std::vector<Eigen::Matrix3d>& X, const std::vector<std::size_t>* changed) {
      if(axis_aligned)
        return changed ? MG::grade_metric_field(ig.g, vector_map(X, ig.g), np.changed_vertices(*changed))
                       : MG::grade_metric_field(ig.g, vector_map(X, ig.g), np);
      return changed ? MG::grade_metric_field(ig.g, vector_map(X, ig.g), law_np.changed_vertices(*changed))
                     : MG::grade_metric_field(ig.g, vector_map(X, ig.g), law_np);
    };
    grade(M, nullptr);
    std::vector<std::size_t> changed;
    for(int i = 0; i < 20; ++i) {
      const std::size_t v = std::size_t(u(rng) * double(M.size()));
      M[v] *= i % 2 ? 100. : 0.01; // 10x finer or 10x coarser
      changed.push_back(v);
    }
    std::vector<Eigen::Matrix3d> full = M, local = M;
    const auto rf = grade(full, nullptr);
    const auto rl = grade(local, &changed);
    CHECK(rl.converged && rl.modified_vertices >= 10);
    std::cout << "  " << (axis_aligned ? "axis-aligned, seed law" : "ellipsoids, physical law") << ": "
              << rl.edge_visits << " edge visits locally, " << rf.edge_visits << " in full\n";
    CHECK(rl.edge_visits * 2 < rf.edge_visits);
    double differ = 0, worst = 0;
    for(std::size_t i = 0; i < M.size(); ++i) {
      differ = std::max(differ, (local[i] - full[i]).norm() / full[i].norm());
      worst = std::min(worst, worst_coarsening(M[i], local[i]));
    }
    std::cout << "    largest relative difference from the full regrading: " << differ << "\n";
    if(axis_aligned)
      CHECK(differ < 1e-12);
    CHECK(worst > -1e-12);
    // Nothing left to do: a full grading of the local result changes nothing.
    std::vector<Eigen::Matrix3d> again = local;
    CHECK(grade(again, nullptr).modified_vertices == 0);
  }
}

// ---------------------------------------------------------------- required sizes

TEST_CASE("frozen sizes propagating both ways (frozen_vertex_gradation_ratio): 1D chain closed form")
{
  const int n = 30;
  const double L = 0.1;
  const Chain chain(n, L);
  std::vector<double> h0(std::size_t(n), 0.01);
  std::vector<unsigned char> frozen(std::size_t(n), 0);
  h0[0] = 1;      // a large required size: its neighbours are enlarged
  frozen[0] = 1;
  h0[20] = 0.02;  // a small required size with a slower ratio than gamma0: its neighbours shrink
  frozen[20] = 1;
  for(int k = 21; k < n; ++k)
    h0[std::size_t(k)] = 0.5;
  const double gamma0 = 1.5, gamma_f = 1.2;
  std::vector<double> h = h0;
  const auto np = MG::parameters::vertex_point_map(point_map(chain.points, chain.g))
                    .vertex_is_frozen_map(vector_map(frozen, chain.g)).gradation_ratio(gamma0);
  MG::grade_size_field(chain.g, vector_map(h, chain.g), np.frozen_vertex_gradation_ratio(gamma_f));
  // The closed form: clamp into the frozen bounds (distances not through the
  // other frozen vertex), then the Dijkstra closed form with gamma0.
  const double bf = std::log(gamma_f), b0 = std::log(gamma0);
  std::vector<double> clamped = h0;
  for(int k = 1; k < n; ++k) {
    if(k == 20)
      continue;
    double lower = -1, upper = 1e300;
    if(k < 20) {
      lower = std::max(lower, 1 - bf * L * k);
      upper = std::min(upper, 1 + bf * L * k);
    }
    lower = std::max(lower, 0.02 - bf * L * std::abs(k - 20));
    upper = std::min(upper, 0.02 + bf * L * std::abs(k - 20));
    clamped[std::size_t(k)] = std::min(std::max(h0[std::size_t(k)], lower), upper);
  }
  const auto blocked = [](int j, int k) { // a frozen vertex strictly between j and k
    return (std::min(j, k) < 20 && 20 < std::max(j, k)) || (std::min(j, k) < 0 && 0 < std::max(j, k));
  };
  std::size_t bad = 0, enlarged = 0;
  for(int k = 0; k < n; ++k) {
    double expected = clamped[std::size_t(k)];
    if(k != 0 && k != 20) // frozen vertices keep their sizes
      for(int j = 0; j < n; ++j)
        if(!blocked(j, k))
          expected = std::min(expected, clamped[std::size_t(j)] + b0 * L * std::abs(k - j));
    bad += std::abs(h[std::size_t(k)] - expected) > 1e-12;
    enlarged += h[std::size_t(k)] > h0[std::size_t(k)];
  }
  CHECK(bad == 0);
  CHECK(enlarged >= 10);
  CHECK(h[0] == 1 && h[20] == 0.02);
  // Without the parameter nothing is enlarged.
  std::vector<double> one_sided = h0;
  MG::grade_size_field(chain.g, vector_map(one_sided, chain.g), np);
  for(int k = 0; k < n; ++k)
    CHECK(one_sided[std::size_t(k)] <= h0[std::size_t(k)]);
  CHECK_THROWS(MG::grade_size_field(chain.g, vector_map(h, chain.g), np.frozen_vertex_gradation_ratio(1.)),
               MG::Invalid_input_error);
}

namespace {
// A law that is not monotone: the free end of an edge takes the frozen end's
// metric. On a chain 0 - 1 - 2 with both ends frozen at different metrics the
// middle goes back and forth between them, forever: a cycle over two edges,
// which no edge alone shows (each visit changes vertex 1).
struct Copying_law : MG::Isotropic_gradation_law<K2>
{
  template <class EdgeView, class VertexView>
  unsigned operator()(const EdgeView&, const VertexView& p, const VertexView& q, Metric& new_p, Metric& new_q,
                      const MG::Gradation_settings&) const
  {
    if(p.frozen && !q.frozen && q.metric != p.metric) {
      new_q = p.metric;
      return MG::second_end_changed;
    }
    if(q.frozen && !p.frozen && p.metric != q.metric) {
      new_p = q.metric;
      return MG::first_end_changed;
    }
    return MG::no_change;
  }
};
} // namespace

TEST_CASE("a cycle over two edges (a vertex back to a tensor it had) stops the run early, reported as cycling")
{
  const Chain chain(3, 1.);
  std::vector<unsigned char> frozen{1, 0, 1};
  const std::vector<Eigen::Matrix2d> input{metric_from<2>(tensor_helpers::rotation_2(10), Eigen::Vector2d(1, 0.5)),
                                           diagonal_2(1, 1),
                                           metric_from<2>(tensor_helpers::rotation_2(70), Eigen::Vector2d(1, 0.25))};
  const auto np = MG::parameters::vertex_point_map(point_map(chain.points, chain.g))
                    .vertex_is_frozen_map(vector_map(frozen, chain.g))
                    .gradation_law(Copying_law())
                    .maximum_edge_visits(100000);
  // The literal mode keeps the history from the start: vertex 1 takes one end's
  // tensor, then the other's, and its return to the first is refused.
  std::vector<Eigen::Matrix2d> M = input;
  const auto r = MG::grade_metric_field(chain.g, vector_map(M, chain.g), np.never_coarser(false));
  std::cout << "  literal mode: " << r.edge_visits << " visits, " << r.stalled_edges << " stalled, "
            << r.cycling_edges << " cycling\n";
  CHECK(!r.converged && !r.visit_cap_reached);
  CHECK(r.stalled_edges == 1 && r.cycling_edges == 1);
  CHECK(r.edge_visits <= 4);
  CHECK(M[0] == input[0] && M[2] == input[2]);
  CHECK(M[1] == input[0] || M[1] == input[2]);
  // The default mode keeps it once the run has made 16 visits per edge.
  std::vector<Eigen::Matrix2d> D = input;
  const auto rd = MG::grade_metric_field(chain.g, vector_map(D, chain.g), np);
  std::cout << "  default mode: " << rd.edge_visits << " visits, " << rd.stalled_edges << " stalled, "
            << rd.cycling_edges << " cycling\n";
  CHECK(!rd.converged && !rd.visit_cap_reached);
  CHECK(rd.stalled_edges == 1 && rd.cycling_edges == 1);
  CHECK(rd.edge_visits >= 32 && rd.edge_visits <= 36);
  // A law that converges reports no cycling edge.
  std::vector<Eigen::Matrix2d> S = input;
  const auto rs = MG::grade_metric_field(chain.g, vector_map(S, chain.g),
                                         MG::parameters::vertex_point_map(point_map(chain.points, chain.g)).never_coarser(false));
  CHECK(rs.converged && rs.stalled_edges == 0 && rs.cycling_edges == 0);
}

TEST_MAIN()
