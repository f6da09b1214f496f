// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Robustness (issue 7): input validation and the validate_input switch, each
// bad-input case leaving the caller's whole map unchanged; extreme but valid
// input (aspect ratios to 1e8, nearly and exactly equal eigenvalues, far
// coordinates, zero-length edges, disconnected graphs, isolated vertices, a
// single vertex, an empty graph), each checked against the invariants of the
// manual, section MGInvariants; termination of the literal mode, determinism, and the
// independence of tensor results from the vertex numbering. Also: associative maps
// (an associative vertex_index_map is not read), and the Medit readers'
// allocations for a small file declaring a huge count (operator new counted).

#include "test_harness.h"
#include "tensor_helpers.h"
#include "graph_helpers.h"
#include "fuzz/invariant_checks.h"

#include <CGAL/Mesh_gradation.h>
#include <CGAL/Mesh_gradation/IO/Medit.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <boost/graph/adjacency_list.hpp>
#include <boost/property_map/function_property_map.hpp>
#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <new>
#include <numeric>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <unistd.h>

// The bytes allocated through operator new, and their peak while counting:
// what a reader allocates for a file, measured exactly (a 16-byte header
// keeps each block's size).
namespace allocation_count {
std::atomic<std::size_t> current{0}, peak{0};
inline void* allocate(std::size_t n)
{
  void* block = std::malloc(n + 16);
  if(block == nullptr)
    throw std::bad_alloc();
  *static_cast<std::size_t*>(block) = n;
  const std::size_t now = current += n;
  std::size_t seen = peak.load();
  while(now > seen && !peak.compare_exchange_weak(seen, now)) {
  }
  return static_cast<char*>(block) + 16;
}
inline void release(void* p) noexcept
{
  if(p == nullptr)
    return;
  char* block = static_cast<char*>(p) - 16;
  current -= *reinterpret_cast<std::size_t*>(block);
  std::free(block);
}
/// The peak of the bytes allocated while `f` runs, above those allocated before.
template <class F>
std::size_t peak_of(F&& f)
{
  const std::size_t before = current.load();
  peak = before;
  f();
  return peak.load() - before;
}
} // namespace allocation_count

void* operator new(std::size_t n) { return allocation_count::allocate(n); }
void* operator new[](std::size_t n) { return allocation_count::allocate(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept
{
  try {
    return allocation_count::allocate(n);
  } catch(...) {
    return nullptr;
  }
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept
{
  try {
    return allocation_count::allocate(n);
  } catch(...) {
    return nullptr;
  }
}
void operator delete(void* p) noexcept { allocation_count::release(p); }
void operator delete[](void* p) noexcept { allocation_count::release(p); }
void operator delete(void* p, std::size_t) noexcept { allocation_count::release(p); }
void operator delete[](void* p, std::size_t) noexcept { allocation_count::release(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { allocation_count::release(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { allocation_count::release(p); }

namespace MG = CGAL::Mesh_gradation;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_2 Point_2;
typedef K::Point_3 Point_3;
typedef boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS> Graph;
typedef MG::Eigen_metric_kernel<double, 2> K2;
typedef MG::Eigen_metric_kernel<double, 3> K3;
using tensor_helpers::metric_from;
using tensor_helpers::random_rotation;
using tensor_helpers::rotation_2;

namespace {

const double nan_value = std::numeric_limits<double>::quiet_NaN();
const double inf_value = std::numeric_limits<double>::infinity();

using test_harness::expect_error;

// Bitwise equality (NaN == NaN, -0 != +0): "the caller's map unchanged".
template <class T>
bool same_bits(const T& a, const T& b)
{
  return std::memcmp(static_cast<const void*>(&a), static_cast<const void*>(&b), sizeof(T)) == 0;
}
template <class Key, class T>
bool same_map(const std::map<Key, T>& a, const std::map<Key, T>& b)
{
  if(a.size() != b.size())
    return false;
  for(auto i = a.begin(), j = b.begin(); i != a.end(); ++i, ++j)
    if(i->first != j->first || !same_bits(i->second, j->second))
      return false;
  return true;
}
template <class T>
bool same_vector(const std::vector<T>& a, const std::vector<T>& b)
{
  if(a.size() != b.size())
    return false;
  for(std::size_t i = 0; i < a.size(); ++i)
    if(!same_bits(a[i], b[i]))
      return false;
  return true;
}

// ---------------------------------------------------------------- a tensor case and its invariants

template <int D>
struct Types;
template <>
struct Types<2>
{
  typedef Point_2 Point;
  typedef K2 Kernel;
  static Point point(const Eigen::Vector2d& x) { return Point(x[0], x[1]); }
};
template <>
struct Types<3>
{
  typedef Point_3 Point;
  typedef K3 Kernel;
  static Point point(const Eigen::Vector3d& x) { return Point(x[0], x[1], x[2]); }
};

template <int D>
struct Tensor_case
{
  typedef Eigen::Matrix<double, D, 1> Vector;
  typedef Eigen::Matrix<double, D, D> Metric;
  typedef typename Types<D>::Point Point;
  std::vector<Vector> x;
  std::vector<std::pair<std::size_t, std::size_t> > edges;
  std::vector<Metric> M0;

  Graph graph() const
  {
    Graph g(x.size());
    for(const auto& e : edges)
      boost::add_edge(e.first, e.second, g);
    return g;
  }
  std::vector<Point> points() const
  {
    std::vector<Point> p;
    for(const Vector& v : x)
      p.push_back(Types<D>::point(v));
    return p;
  }
};

struct Run_options
{
  double gamma0 = 1.5;
  bool never_coarser = true;
  std::size_t cap = 0; // 0: the default
};

template <int D>
MG::Gradation_report grade(const Tensor_case<D>& c, std::vector<Eigen::Matrix<double, D, D> >& M,
                           const Run_options& o = Run_options())
{
  const Graph g = c.graph();
  const auto pts = c.points();
  const auto np = MG::parameters::vertex_point_map(graph_helpers::point_map(pts, g))
                    .gradation_ratio(o.gamma0)
                    .never_coarser(o.never_coarser);
  if(o.cap)
    return MG::grade_metric_field(g, graph_helpers::vector_map(M, g), np.maximum_edge_visits(o.cap));
  return MG::grade_metric_field(g, graph_helpers::vector_map(M, g), np);
}

// The section 6 invariants of a default-mode run: converged, finite SPD,
// never coarser (exactly: M_out - M_in positive semi-definite in rationals),
// the law's own gamma0 bound on every edge, idempotent (bit for bit), and
// bit-identical on a second run. Returns the graded field.
template <int D>
std::vector<Eigen::Matrix<double, D, D> > check_invariants(const Tensor_case<D>& c, double gamma0 = 1.5)
{
  typedef Eigen::Matrix<double, D, D> Metric;
  std::vector<Metric> M = c.M0;
  Run_options o;
  o.gamma0 = gamma0;
  const MG::Gradation_report r = grade(c, M, o);
  CHECK(r.converged);
  CHECK(r.number_of_vertices == c.x.size());
  std::size_t not_spd = 0, coarser = 0;
  for(std::size_t i = 0; i < M.size(); ++i) {
    not_spd += !invariant_checks::is_finite_spd(M[i]);
    coarser += !invariant_checks::is_exactly_not_coarser(c.M0[i], M[i]);
  }
  CHECK(not_spd == 0);
  CHECK(coarser == 0);
  const MG::Seed_gradation_law<typename Types<D>::Kernel> law;
  CHECK(invariant_checks::law_bound_violations(law, c.x, c.edges, M, gamma0) == 0);
  if constexpr(D == 2) {
    // The seed law's measure, explicitly: ln gamma along the paired directions.
    std::size_t above = 0;
    for(const auto& e : c.edges) {
      const std::size_t p = (std::min)(e.first, e.second), q = (std::max)(e.first, e.second);
      const double L = (c.x[q] - c.x[p]).norm();
      if(p == q || L == 0)
        continue;
      const double slack = 1e-9 * invariant_checks::largest_size_2(M[p], M[q]) / L;
      above += invariant_checks::seed_law_log_gamma_2(M[p], M[q], true, L) > std::log(gamma0) + slack;
    }
    CHECK(above == 0);
  }
  std::vector<Metric> again = M;
  const MG::Gradation_report r2 = grade(c, again, o);
  CHECK(r2.modified_vertices == 0 && r2.converged);
  CHECK(same_vector(again, M));
  std::vector<Metric> twice = c.M0;
  grade(c, twice, o);
  CHECK(same_vector(twice, M));
  return M;
}

// A 2D grid of nx x ny vertices, spacing s, with diagonals: a triangulated square.
Tensor_case<2> grid_2(int nx, int ny, double s, Eigen::Vector2d offset = Eigen::Vector2d::Zero())
{
  Tensor_case<2> c;
  for(int j = 0; j < ny; ++j)
    for(int i = 0; i < nx; ++i)
      c.x.push_back(offset + Eigen::Vector2d(i * s, j * s));
  auto id = [&](int i, int j) { return std::size_t(j * nx + i); };
  for(int j = 0; j < ny; ++j)
    for(int i = 0; i < nx; ++i) {
      if(i + 1 < nx)
        c.edges.emplace_back(id(i, j), id(i + 1, j));
      if(j + 1 < ny)
        c.edges.emplace_back(id(i, j), id(i, j + 1));
      if(i + 1 < nx && j + 1 < ny)
        c.edges.emplace_back(id(i, j), id(i + 1, j + 1));
    }
  return c;
}

Tensor_case<3> delaunay_3(int n, unsigned seed)
{
  const auto dt = graph_helpers::random_delaunay_3(n, seed);
  Tensor_case<3> c;
  for(const Point_3& p : dt.points)
    c.x.emplace_back(p.x(), p.y(), p.z());
  c.edges = dt.edges;
  return c;
}

std::vector<Eigen::Matrix3d> random_ellipsoids(std::size_t n, unsigned seed, double spread = 20)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Eigen::Matrix3d> M;
  for(std::size_t i = 0; i < n; ++i) {
    const double h = 0.02 + 0.2 * u(rng);
    M.push_back(metric_from<3>(random_rotation(rng), Eigen::Vector3d(h, h * (1 + 4 * u(rng)), h * (1 + spread * u(rng)))));
  }
  return M;
}

// The chain of figure 12, 2D.
struct Chain_2
{
  Graph g{5};
  std::vector<Point_2> points{Point_2(0, 0), Point_2(0.3, 0), Point_2(0.6, 0), Point_2(0.9, 0), Point_2(1.2, 0)};
  Chain_2()
  {
    for(std::size_t i = 0; i < 4; ++i)
      boost::add_edge(i, i + 1, g);
  }
  auto point_map() const { return graph_helpers::point_map(points, g); }
};

Eigen::Matrix2d diag_2(double hx, double hy) { return Eigen::Vector2d(1 / (hx * hx), 1 / (hy * hy)).asDiagonal(); }

// The seed law, except that every tensor it rebuilds is NaN.
struct Nan_law : MG::Seed_gradation_law<K2>
{
  template <class EdgeView, class VertexView>
  unsigned operator()(const EdgeView& edge, const VertexView& p, const VertexView& q, Metric& new_p, Metric& new_q,
                      const MG::Gradation_settings& settings) const
  {
    const unsigned changed = MG::Seed_gradation_law<K2>::operator()(edge, p, q, new_p, new_q, settings);
    if(changed & MG::first_end_changed)
      new_p.setConstant(nan_value);
    if(changed & MG::second_end_changed)
      new_q.setConstant(nan_value);
    return changed;
  }
};

} // namespace

// ================================================================ 1. validation

TEST_CASE("associative maps: a vertex_index_map lacking a vertex is not read (nor grown); a sizes map lacking one is an error")
{
  const Chain_2 chain;
  const std::vector<double> input{0.2, 1., 1., 1., 1.};
  std::vector<double> reference = input;
  const auto plain_np = MG::parameters::vertex_point_map(chain.point_map()).gradation_ratio(3.);
  MG::grade_size_field(chain.g, boost::make_iterator_property_map(reference.begin(), get(boost::vertex_index, chain.g)),
                       plain_np);
  // A vertex_index_map over a std::map without vertex 2 (and with unusual
  // values): Boost's associative map would insert the key on reading it, so
  // the map is not read at all; the result is that of the run without it.
  for(const bool constant : {false, true}) {
    std::map<std::size_t, std::size_t> index{{0, 40}, {1, 30}, {3, 20}, {4, 10}};
    const auto index_before = index;
    std::vector<double> h = input;
    const auto sizes = boost::make_iterator_property_map(h.begin(), get(boost::vertex_index, chain.g));
    bool thrown;
    const auto e = expect_error([&] {
      if(constant)
        MG::grade_size_field(chain.g, sizes, plain_np.vertex_index_map(boost::const_associative_property_map<std::map<std::size_t, std::size_t> >(index)));
      else
        MG::grade_size_field(chain.g, sizes, plain_np.vertex_index_map(boost::make_assoc_property_map(index)));
    }, thrown);
    if(thrown)
      std::cout << "  unexpected error: " << e.what() << "\n";
    CHECK(!thrown);
    CHECK(index == index_before);
    CHECK(h == reference);
  }
  // Sizes: a std::map-backed associative_property_map without vertex 3. Boost
  // offers no way to test a key without reading it, which inserts it (a
  // documented precondition: such a map holds every vertex); the value read,
  // 0, is an error that names the vertex, and nothing is written.
  {
    std::map<std::size_t, double> h{{0, 0.2}, {1, 1.}, {2, 1.}, {4, 1.}};
    auto expected_after = h;
    expected_after[3] = 0.; // what Boost's operator[] inserted
    bool thrown;
    const auto e = expect_error([&] {
      MG::grade_size_field(chain.g, boost::make_assoc_property_map(h), plain_np);
    }, thrown);
    CHECK(thrown);
    CHECK(e.parameter() == "sizes");
    CHECK(e.vertex_index() == 3);
    CHECK(e.position().size() == 2 && e.position()[0] == 0.9 && e.position()[1] == 0);
    CHECK(std::string(e.what()).find("vertex 3 at (0.9") != std::string::npos);
    CHECK(same_map(h, expected_after)); // nothing written
    // With every key the same map grades as a vector map does.
    h[3] = 1.;
    const auto r = MG::grade_size_field(chain.g, boost::make_assoc_property_map(h), plain_np);
    CHECK(r.modified_vertices == 2 && h.size() == 5);
    CHECK_CLOSE(h[1], 0.2 + 0.3 * std::log(3.), 1e-15);
    for(std::size_t i = 0; i < 5; ++i)
      CHECK(h[i] == reference[i]);
  }
  // Complete associative maps for metrics, ratios and frozen flags: read as vector maps are.
  {
    std::map<std::size_t, Eigen::Matrix2d> M;
    std::vector<Eigen::Matrix2d> V;
    for(std::size_t i = 0; i < 5; ++i) {
      M[i] = diag_2(0.1 + 0.2 * double(i), 0.05);
      V.push_back(M[i]);
    }
    const std::map<std::size_t, double> ratios{{0, 2.}, {1, 2.}, {2, 2.}, {3, 2.}, {4, 2.}};
    std::map<std::size_t, bool> frozen{{0, true}, {1, false}, {2, false}, {3, false}, {4, false}};
    MG::grade_metric_field(chain.g, boost::make_assoc_property_map(M),
                           MG::parameters::vertex_point_map(chain.point_map())
                             .vertex_gradation_ratio_map(boost::make_assoc_property_map(ratios))
                             .vertex_is_frozen_map(boost::make_assoc_property_map(frozen)));
    const std::vector<double> ratio_vector(5, 2.);
    const std::vector<bool> frozen_vector{true, false, false, false, false};
    MG::grade_metric_field(chain.g, graph_helpers::vector_map(V, chain.g),
                           MG::parameters::vertex_point_map(chain.point_map())
                             .vertex_gradation_ratio_map(boost::make_iterator_property_map(ratio_vector.begin(), get(boost::vertex_index, chain.g)))
                             .vertex_is_frozen_map(boost::make_function_property_map<std::size_t>(
                               [&](std::size_t i) { return bool(frozen_vector[i]); })));
    bool same = M.size() == 5;
    for(std::size_t i = 0; i < 5; ++i)
      same = same && same_bits(M[i], V[i]);
    CHECK(same);
  }
}

TEST_CASE("Medit: a small file declaring a huge count fails with allocations bounded by the file's size")
{
  namespace MIO = CGAL::Mesh_gradation::IO;
  const std::filesystem::path dir =
    std::filesystem::temp_directory_path() / ("mesh_gradation_robustness_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  // A 2 MB file: its header, a section declaring nearly as many entries as it
  // has bytes (so the count passes the byte check), one entry, then blank
  // lines and End. Reserving the declared count would take 8 to 288 bytes per
  // entry (48 for a 3D tensor).
  const std::size_t padding = 2000000;
  struct Case
  {
    const char* name;
    bool is_sol;
    std::string head;
    std::string entry;
  };
  const std::vector<Case> cases = {
    {"tensors.sol", true, "MeshVersionFormatted 2\nDimension 3\nSolAtVertices\n@\n1 3\n", "1 0 1 0 0 1\n"},
    {"sizes.sol", true, "MeshVersionFormatted 2\nDimension 3\nSolAtVertices\n@\n1 1\n", "1\n"},
    {"vertices.mesh", false, "MeshVersionFormatted 2\nDimension 3\nVertices\n@\n", "0 0 0 0\n"},
    {"triangles.mesh", false, "MeshVersionFormatted 2\nDimension 3\nVertices\n3\n0 0 0 0\n1 0 0 0\n0 1 0 0\nTriangles\n@\n",
     "1 2 3 0\n"},
    {"hexahedra.mesh", false, "MeshVersionFormatted 2\nDimension 3\nHexahedra\n@\n", "1 2 3 4 5 6 7 8 0\n"},
  };
  for(const Case& c : cases) {
    const std::string declared = std::to_string(padding - 100);
    std::string text = c.head;
    text.replace(text.find('@'), 1, declared);
    text += c.entry + std::string(padding, '\n') + "End\n";
    const std::string path = (dir / c.name).string();
    {
      std::ofstream out(path, std::ios::binary);
      out << text;
    }
    bool thrown = false;
    std::string message;
    const std::size_t peak = allocation_count::peak_of([&] {
      try {
        if(c.is_sol) {
          MIO::Medit_sol sol;
          MIO::read_medit_sol(path, sol);
        } else {
          MIO::Medit_mesh mesh;
          MIO::read_medit_mesh(path, mesh);
        }
      } catch(const MIO::Medit_parse_error& e) {
        thrown = true;
        message = e.what();
      }
    });
    std::cout << "  " << c.name << ": " << text.size() << " bytes declaring " << declared << " entries: peak "
              << peak << " bytes allocated (" << double(peak) / double(text.size()) << " x the file); " << message
              << "\n";
    CHECK(thrown);
    CHECK(message.find("count larger than its entries") != std::string::npos);
    // The file's text (once) and at most its size again for the entries
    // (2.0004 times the file, measured; reserving the declared count took 8
    // times it for sizes, 48 for 3D tensors and 288 for hexahedra).
    CHECK(peak <= 3 * text.size());
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("tensors: symmetric within 1e-10 relative (at any scale), positive definite, finite; whole map unchanged")
{
  const Chain_2 chain;
  std::map<std::size_t, Eigen::Matrix2d> good;
  for(std::size_t i = 0; i < 5; ++i)
    good[i] = metric_from<2>(rotation_2(17. * double(i)), Eigen::Vector2d(0.1 + 0.2 * double(i), 0.05));
  const auto run = [&](std::map<std::size_t, Eigen::Matrix2d>& M, bool validate) {
    return MG::grade_metric_field(chain.g, boost::make_assoc_property_map(M),
                                  MG::parameters::vertex_point_map(chain.point_map()).validate_input(validate));
  };
  // The tolerance is relative to the norm: at a scale of 1e12 an asymmetry of
  // 1e-3 (1e-15 relative) passes, one of 1e-9 relative fails; likewise at 1e-12.
  for(double scale : {1e12, 1., 1e-12}) {
    std::map<std::size_t, Eigen::Matrix2d> M = good;
    for(auto& kv : M)
      kv.second *= scale;
    M[2](0, 1) *= 1 + 1e-13;
    std::map<std::size_t, Eigen::Matrix2d> ok = M;
    CHECK(run(ok, true).converged); // accepted (symmetrized; an unmodified vertex keeps the caller's value)
    for(const auto& kv : ok)
      CHECK(invariant_checks::is_finite_spd(K2::symmetrized(kv.second)));
    M[2](0, 1) += 1e-9 * M[2].norm();
    const auto before = M;
    bool thrown;
    const auto e = expect_error([&] { run(M, true); }, thrown);
    CHECK(thrown);
    CHECK(e.parameter() == "metrics" && e.vertex_index() == 2);
    CHECK(e.position().size() == 2 && e.position()[0] == 0.6);
    CHECK(std::string(e.what()).find("is not symmetric") != std::string::npos);
    CHECK(same_map(M, before));
  }
  // Not positive definite: indefinite, semi-definite, negative definite, -0 on the diagonal; non-finite.
  Eigen::Matrix2d indefinite = diag_2(1, 1);
  indefinite(1, 1) = -1e-300;
  Eigen::Matrix2d semi;
  semi << 1, 1, 1, 1;
  const Eigen::Matrix2d negative = -diag_2(1, 2);
  Eigen::Matrix2d minus_zero = diag_2(1, 1);
  minus_zero(1, 1) = -0.0;
  Eigen::Matrix2d with_inf = diag_2(1, 1);
  with_inf(0, 1) = with_inf(1, 0) = inf_value;
  Eigen::Matrix2d with_nan = diag_2(1, 1);
  with_nan(0, 0) = nan_value;
  const std::vector<std::pair<Eigen::Matrix2d, const char*> > bad{
    {indefinite, "not positive definite"}, {semi, "not positive definite"}, {negative, "not positive definite"},
    {minus_zero, "not positive definite"}, {with_inf, "non-finite"}, {with_nan, "non-finite"}};
  for(const auto& b : bad) {
    std::map<std::size_t, Eigen::Matrix2d> M = good;
    M[4] = b.first;
    const auto before = M;
    bool thrown;
    const auto e = expect_error([&] { run(M, true); }, thrown);
    CHECK(thrown);
    CHECK(e.parameter() == "metrics" && e.vertex_index() == 4);
    CHECK(e.position().size() == 2 && e.position()[0] == 1.2);
    CHECK(std::string(e.what()).find(b.second) != std::string::npos);
    CHECK(std::string(e.what()).find("vertex 4 at (1.2, 0)") != std::string::npos);
    CHECK(same_map(M, before));
  }
  // Out of the tensor algebra's range: a denormal eigenvalue (size 1e160; fuzzing
  // found NaN results from such input), an eigenvalue of 1e160 (size 1e-80).
  for(const Eigen::Matrix2d& out_of_range :
      {Eigen::Matrix2d(Eigen::Vector2d(1, 1e-320).asDiagonal()), Eigen::Matrix2d(Eigen::Vector2d(1e160, 1).asDiagonal())}) {
    std::map<std::size_t, Eigen::Matrix2d> M = good;
    M[1] = out_of_range;
    const auto before = M;
    bool thrown;
    const auto e = expect_error([&] { run(M, true); }, thrown);
    CHECK(thrown);
    CHECK(e.vertex_index() == 1 && std::string(e.what()).find("outside") != std::string::npos);
    CHECK(same_map(M, before));
  }
  // Valid although extreme: sizes of 1e70 and 1e-70 on neighbours (axis-aligned),
  // elsewhere a size of 1e70 next to 1e-3 (rotated by 41 degrees), and both
  // together on one edge (1e-70 next to the rotated 1e70 x 1e-3).
  {
    std::map<std::size_t, Eigen::Matrix2d> M = good;
    M[1] = Eigen::Vector2d(1, 1e-140).asDiagonal();
    M[2] = Eigen::Vector2d(1e140, 1).asDiagonal();
    const auto r = run(M, true);
    CHECK(r.converged && r.modified_vertices > 0);
    for(const auto& kv : M)
      CHECK(invariant_checks::is_finite_spd(kv.second));
    const Eigen::Matrix2d rotated = metric_from<2>(rotation_2(41), Eigen::Vector2d(1e70, 1e-3));
    CHECK(invariant_checks::is_finite_spd(rotated)); // exactly, although its small eigenvalue is noise
    std::map<std::size_t, Eigen::Matrix2d> R = good;
    R[3] = rotated;
    const auto rr = run(R, true);
    CHECK(rr.converged && rr.modified_vertices > 0);
    for(const auto& kv : R)
      CHECK(invariant_checks::is_finite_spd(kv.second));
    std::map<std::size_t, Eigen::Matrix2d> B = good;
    B[2] = Eigen::Vector2d(1e140, 1).asDiagonal();
    B[3] = rotated;
    const auto rb = run(B, true);
    CHECK(rb.converged && rb.modified_vertices > 0);
    for(const auto& kv : B)
      CHECK(invariant_checks::is_finite_spd(kv.second));
  }
  // Rotated by 30 degrees instead, the same tensor is not positive definite in
  // double: its eigenvalue 1e-140 is far below the rounding of its entries (1e6
  // eps), and the determinant of the stored matrix is negative (lambda_min =
  // -2.3e-12). Eigen's double solver said +4.2e-11: the tensor was accepted, and
  // next to 1e-70 the tensor algebra took the square root of its negative
  // eigenvalue (a NaN result). It is bad input.
  {
    std::map<std::size_t, Eigen::Matrix2d> M = good;
    M[2] = Eigen::Vector2d(1e140, 1).asDiagonal();
    M[3] = metric_from<2>(rotation_2(30), Eigen::Vector2d(1e70, 1e-3));
    CHECK(!invariant_checks::is_finite_spd(M[3]));
    const auto before = M;
    bool thrown;
    const auto e = expect_error([&] { run(M, true); }, thrown);
    CHECK(thrown);
    CHECK(e.vertex_index() == 3 && std::string(e.what()).find("not positive definite") != std::string::npos);
    CHECK(same_map(M, before));
  }
  // A law that gives a non-finite tensor: an error naming the vertex, and nothing is written.
  {
    std::map<std::size_t, Eigen::Matrix2d> M = good;
    M[0] = diag_2(0.01, 0.01);
    const auto before = M;
    bool thrown;
    const auto e = expect_error(
      [&] {
        MG::grade_metric_field(chain.g, boost::make_assoc_property_map(M),
                               MG::parameters::vertex_point_map(chain.point_map()).gradation_law(Nan_law()));
      },
      thrown);
    CHECK(thrown);
    CHECK(e.has_vertex() && std::string(e.what()).find("is not finite") != std::string::npos);
    CHECK(same_map(M, before));
  }
}

TEST_CASE("gamma0 and per-vertex ratios for tensors: finite and > 1, named; whole map unchanged")
{
  const Chain_2 chain;
  std::vector<Eigen::Matrix2d> good;
  for(std::size_t i = 0; i < 5; ++i)
    good.push_back(metric_from<2>(rotation_2(17. * double(i)), Eigen::Vector2d(0.1 + 0.2 * double(i), 0.05)));
  const auto vim = get(boost::vertex_index, chain.g);
  for(double gamma0 : {1., std::nextafter(1., 0.), 0., -1.5, nan_value, inf_value, -inf_value}) {
    std::vector<Eigen::Matrix2d> M = good;
    bool thrown;
    const auto e = expect_error([&] {
      MG::grade_metric_field(chain.g, boost::make_iterator_property_map(M.begin(), vim),
                             MG::parameters::vertex_point_map(chain.point_map()).gradation_ratio(gamma0));
    }, thrown);
    CHECK(thrown && e.parameter() == "gradation_ratio" && !e.has_vertex());
    CHECK(same_vector(M, good));
  }
  // A ratio map value of exactly 1, below 1, NaN, infinite: the vertex is named.
  for(double bad : {1., 0.5, nan_value, inf_value}) {
    std::vector<Eigen::Matrix2d> M = good;
    std::vector<double> ratio{2., 2., 2., bad, 2.};
    bool thrown;
    const auto e = expect_error([&] {
      MG::grade_metric_field(chain.g, boost::make_iterator_property_map(M.begin(), vim),
                             MG::parameters::vertex_point_map(chain.point_map())
                               .vertex_gradation_ratio_map(boost::make_iterator_property_map(ratio.begin(), vim)));
    }, thrown);
    CHECK(thrown && e.parameter() == "vertex_gradation_ratio_map" && e.vertex_index() == 3);
    CHECK(e.position().size() == 2 && e.position()[0] == 0.9);
    CHECK(same_vector(M, good));
  }
  // Non-finite points for tensors.
  for(double bad : {nan_value, inf_value}) {
    Chain_2 c;
    c.points[1] = Point_2(0.3, bad);
    std::vector<Eigen::Matrix2d> M = good;
    bool thrown;
    const auto e = expect_error([&] {
      MG::grade_metric_field(c.g, boost::make_iterator_property_map(M.begin(), vim),
                             MG::parameters::vertex_point_map(c.point_map()));
    }, thrown);
    CHECK(thrown && e.parameter() == "vertex_point_map" && e.vertex_index() == 1);
    CHECK(same_vector(M, good));
  }
  // The smallest ratio above 1 is valid: growth ~2.2e-16 L, the result is finite and graded.
  std::vector<Eigen::Matrix2d> M = good;
  const auto r = MG::grade_metric_field(chain.g, boost::make_iterator_property_map(M.begin(), vim),
                                        MG::parameters::vertex_point_map(chain.point_map())
                                          .gradation_ratio(std::nextafter(1., 2.)));
  CHECK(r.converged);
  for(const auto& X : M)
    CHECK(invariant_checks::is_finite_spd(X));
}

TEST_CASE("validate_input(false) skips the per-vertex checks; on valid input the result is the same bit for bit")
{
  // Valid input: identical results with and without validation (tensors and sizes).
  auto c = delaunay_3(300, 3);
  c.M0 = random_ellipsoids(c.x.size(), 4);
  const Graph g = c.graph();
  const auto pts = c.points();
  std::vector<Eigen::Matrix3d> on = c.M0, off = c.M0;
  const auto np = MG::parameters::vertex_point_map(graph_helpers::point_map(pts, g)).gradation_ratio(1.4);
  const auto r_on = MG::grade_metric_field(g, graph_helpers::vector_map(on, g), np.validate_input(true));
  const auto r_off = MG::grade_metric_field(g, graph_helpers::vector_map(off, g), np.validate_input(false));
  CHECK(same_vector(on, off));
  CHECK(r_on.edge_visits == r_off.edge_visits && r_on.modified_vertices == r_off.modified_vertices);
  std::vector<double> h_on(c.x.size()), h_off;
  for(std::size_t i = 0; i < h_on.size(); ++i)
    h_on[i] = 0.01 + c.x[i].norm();
  h_off = h_on;
  MG::grade_size_field(g, graph_helpers::vector_map(h_on, g), np);
  MG::grade_size_field(g, graph_helpers::vector_map(h_off, g), np.validate_input(false));
  CHECK(same_vector(h_on, h_off));

  // Invalid values are not looked at: no exception, no crash (the result is
  // unspecified). An infinite size, not a negative one: the Dijkstra's keys
  // need sizes >= 0, which CGAL_precondition checks in debug builds.
  const Chain_2 chain;
  const auto vim = get(boost::vertex_index, chain.g);
  std::vector<double> h{0.2, 1, std::numeric_limits<double>::infinity(), 1, 1};
  CHECK_THROWS(MG::grade_size_field(chain.g, boost::make_iterator_property_map(h.begin(), vim),
                                    MG::parameters::vertex_point_map(chain.point_map())),
               MG::Invalid_input_error);
  MG::grade_size_field(chain.g, boost::make_iterator_property_map(h.begin(), vim),
                       MG::parameters::vertex_point_map(chain.point_map()).validate_input(false));
  for(const double x : h)
    CHECK(std::isfinite(x)); // the infinite size was graded down by its neighbours
  std::vector<Eigen::Matrix2d> M(5, diag_2(1, 0.1));
  M[2](0, 1) = 0.3; // not symmetric: symmetrized, not rejected
  M[0] = diag_2(0.01, 0.01);
  MG::grade_metric_field(chain.g, boost::make_iterator_property_map(M.begin(), vim),
                         MG::parameters::vertex_point_map(chain.point_map()).validate_input(false));
  for(const auto& X : M)
    CHECK(X.allFinite());
  // The parameters and the points are still checked without validation.
  CHECK_THROWS(MG::grade_size_field(chain.g, boost::make_iterator_property_map(h.begin(), vim),
                                    MG::parameters::vertex_point_map(chain.point_map()).validate_input(false)
                                      .gradation_ratio(1.)),
               MG::Invalid_input_error);
  Chain_2 bad_points;
  bad_points.points[0] = Point_2(nan_value, 0);
  CHECK_THROWS(MG::grade_metric_field(bad_points.g, boost::make_iterator_property_map(M.begin(), vim),
                                      MG::parameters::vertex_point_map(bad_points.point_map()).validate_input(false)),
               MG::Invalid_input_error);
}

// ================================================================ 2. extreme but valid input

TEST_CASE("aspect ratios up to 1e8 (sizes 1e-6 to 1e2): axis-aligned and rotated, 2D and 3D")
{
  // 2D: a 12 x 12 grid of spacing 1; a boundary layer of sizes (1e2, 1e-6) on the first column.
  for(double degrees : {0., 90., 30.}) {
    auto c = grid_2(12, 12, 1.);
    const Eigen::Matrix2d R = rotation_2(degrees);
    for(const auto& x : c.x)
      c.M0.push_back(x[0] == 0 ? metric_from<2>(R, Eigen::Vector2d(1e2, 1e-6))
                               : metric_from<2>(R, Eigen::Vector2d(1e2, 1e2 * (1 + x[1]))));
    // A rotated tensor of eigenvalues 1e12 and 1e-4 is stored to ~1e-4 absolute:
    // the small eigenvalue is barely representable; the input must still be SPD to be valid.
    bool valid = true;
    for(const auto& X : c.M0)
      valid = valid && K2().check(X).empty();
    if(!valid) {
      std::cout << "  rotated by " << degrees << " degrees: the input itself is not SPD in double, skipped\n";
      continue;
    }
    const auto M = check_invariants(c, 1.5);
    // Far from the layer the small size has grown by at most L ln(gamma0) per edge.
    const auto s = K2().decompose(M[5]);
    CHECK(s.sizes.minCoeff() >= 1e-6 && s.sizes.minCoeff() <= 1e-6 + 5 * std::log(1.5) * (1 + 1e-9));
  }
  // 3D random Delaunay, sizes from 1e-6 to 1e2 along random frames (aspect ratio up to 1e8).
  // Whether such a field converges depends on the field: of 60 random ones
  // (delaunay_3(200, s), rng(s + 1), s = 20..79), about half converge, the others
  // end with stalled edges or, 4 or 5 of them, at the cap: a leader of aspect
  // ratio near 4e4 whose rebuilt tensor Eigen's solver decomposes 1e-8 off
  // alternates between two tensors on one edge. This holds before and after the
  // accurate decomposition of aspect ratios beyond 1e6 (internal/metric_intersection.h),
  // and before and after the sweeps (manual, section MGTraversal), with other fields on
  // either side: s = 10, used with the first-in-first-out order, ends with a stalled edge
  // in the sweeps' order (as 15 of s = 10..39 do; 2 reach the cap). This field converges.
  auto c = delaunay_3(200, 11);
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(0, 1);
  for(std::size_t i = 0; i < c.x.size(); ++i) {
    const double small = std::pow(10., -6 + 3 * u(rng));
    const Eigen::Vector3d h(small, std::pow(10., -6 + 8 * u(rng)), 1e2);
    c.M0.push_back(metric_from<3>(i % 2 ? Eigen::Matrix3d(random_rotation(rng)) : Eigen::Matrix3d::Identity(), h));
  }
  std::size_t invalid = 0;
  for(auto& X : c.M0)
    if(!K3().check(X).empty()) {
      X = metric_from<3>(Eigen::Matrix3d::Identity(), Eigen::Vector3d(1e-6, 1e-2, 1e2));
      ++invalid;
    }
  std::cout << "  3D: " << invalid << " of " << c.M0.size() << " rotated inputs not SPD in double (replaced)\n";
  check_invariants(c, 1.5);
}

// Tensors of aspect ratio 1e6 (sizes s 1e-3, s 10^(-3 + 6u), s 1e3) along
// random frames, the scale s of each vertex 10^(spread (u - 1/2)): neighbours'
// scales up to 10^spread apart.
std::vector<Eigen::Matrix3d> scale_jump_field(std::size_t n, unsigned seed, double spread)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Eigen::Matrix3d> M;
  for(std::size_t i = 0; i < n; ++i) {
    const double s = std::pow(10., spread * (u(rng) - 0.5));
    M.push_back(metric_from<3>(random_rotation(rng), Eigen::Vector3d(s * 1e-3, s * std::pow(10., -3 + 6 * u(rng)), s * 1e3)));
  }
  return M;
}

TEST_CASE("gamma0 from 1.5 to 1e300 and the largest double: converged, never coarser exactly, the law's bound")
{
  // Every finite gamma0 > 1 is accepted; L ln(gamma0) is clamped to twice an
  // edge's largest size, which changes no result (manual, section MGSeedLaw).
  // A field whose sizes (1e-4 to 1e4, aspect ratios to 1e6) keep some
  // reductions even at the largest ratio (L ln(gamma0) about 70 here). Before
  // the intersections were certified, gamma0 >= 1e5 reached the cap on such
  // fields, and at gamma0 >= 1e100 vertices ended coarser than their input.
  auto c = delaunay_3(300, 40);
  c.M0 = scale_jump_field(c.x.size(), 41, 2);
  const double largest = std::numeric_limits<double>::max();
  for(const double gamma0 : {1.5, 10., 1e5, 1e10, 1e20, 1e50, 1e100, 1e150, 1e200, 1e250, 1e300, largest}) {
    std::vector<Eigen::Matrix3d> M = c.M0;
    Run_options o;
    o.gamma0 = gamma0;
    const auto r = grade(c, M, o);
    std::size_t coarser = 0;
    for(std::size_t i = 0; i < M.size(); ++i)
      coarser += !invariant_checks::is_exactly_not_coarser(c.M0[i], M[i]);
    const MG::Seed_gradation_law<K3> law;
    const std::size_t beyond = invariant_checks::law_bound_violations(law, c.x, c.edges, M, gamma0);
    std::vector<Eigen::Matrix3d> again = M;
    const auto r2 = grade(c, again, o);
    std::cout << "  gamma0 " << gamma0 << ": " << double(r.edge_visits) / double(r.number_of_edges)
              << " visits per edge, " << r.modified_vertices << " vertices changed, " << r.stalled_edges
              << " stalled\n";
    CHECK(r.converged && !r.visit_cap_reached && r.stalled_edges == 0);
    CHECK(r.edge_visits < 10 * r.number_of_edges);
    CHECK(r.modified_vertices > 0);
    CHECK(coarser == 0);
    CHECK(beyond == 0);
    CHECK(r2.converged && r2.modified_vertices == 0 && same_vector(again, M));
  }
}

TEST_CASE("neighbour scales up to 1e140 apart at aspect ratio 1e6: converged, never coarser exactly")
{
  // Before the intersections were certified, scales 1e10 apart left vertices
  // coarser than their input by up to 1.3e-4 (relative, in long double) and
  // some runs at the cap.
  for(const double spread : {10., 40., 140.}) {
    auto c = delaunay_3(300, 42);
    c.M0 = scale_jump_field(c.x.size(), 43, spread);
    std::size_t invalid = 0;
    for(const auto& X : c.M0)
      invalid += !K3().check(X).empty();
    CHECK(invalid == 0);
    check_invariants(c, 1.5);
    check_invariants(c, 1e10);
  }
}

TEST_CASE("literal mode, aspect ratio 1e8 (fuzzing): every result exactly SPD, read back with its sizes, a fixed point")
{
  // test/fuzz/corpus_edge_law/regression_literal_mode_not_spd on a chain of 4
  // vertices: vertex 0 has sizes (1e-6, 1.46e-6, 1e2), rotated by 2e-16 rad
  // (Euler angles of 2 pi), the others are isotropic of size 1e2. Each follower
  // takes its leader's frame and sizes plus L ln(gamma0). Eigen's double solver
  // gave vertex 1's rebuilt tensor, exactly SPD, an eigenvalue of -2.3e-5: its
  // size was read back as NaN (the law then compared NaN sizes on the next
  // edge), and grading the result again threw "not positive definite".
  Eigen::Matrix3d A;
  A << 0x1.d1a94a2p+39, -0x1.10e7c00b45732p-12, 0x1.00d3b971dc192p-12,
       -0x1.10e7c00b45732p-12, 0x1.b482647092c25p+38, -0x1.b1d004d8c3a82p-64,
       0x1.00d3b971dc192p-12, -0x1.b1d004d8c3a82p-64, 0x1.a36e2eb1c4331p-14;
  const double gamma0 = 1.0003293419547301;
  Tensor_case<3> c;
  for(int i = 0; i < 4; ++i) {
    c.x.push_back(-1e-4 * i * Eigen::Vector3d::Ones());
    c.M0.push_back(i == 0 ? A : Eigen::Matrix3d(Eigen::Matrix3d::Identity() * 1e-4));
    if(i > 0)
      c.edges.emplace_back(i - 1, i);
  }
  MG::Gradation_settings literal_settings;
  literal_settings.never_coarser = false;
  const auto check_literal_result = [&](const Tensor_case<3>& t, const std::vector<Eigen::Matrix3d>& M) {
    std::size_t bad = 0;
    for(const auto& X : M)
      bad += !invariant_checks::is_finite_spd(X) || !K3().check(X).empty() || !K3().decompose(X).sizes.allFinite();
    CHECK(bad == 0);
    // The law's gamma0 bound on every edge (its fixed point), and idempotence, bit for bit.
    const MG::Seed_gradation_law<K3> law;
    CHECK(invariant_checks::law_bound_violations(law, t.x, t.edges, M, gamma0, literal_settings) == 0);
    Run_options literal;
    literal.never_coarser = false;
    literal.gamma0 = gamma0;
    std::vector<Eigen::Matrix3d> again = M;
    const auto r2 = grade(t, again, literal);
    CHECK(r2.converged && r2.modified_vertices == 0);
    CHECK(same_vector(again, M));
    std::vector<Eigen::Matrix3d> twice = t.M0;
    grade(t, twice, literal);
    CHECK(same_vector(twice, M));
  };
  Run_options literal;
  literal.never_coarser = false;
  literal.gamma0 = gamma0;
  std::vector<Eigen::Matrix3d> M = c.M0;
  const auto r = grade(c, M, literal);
  CHECK(r.converged);
  check_literal_result(c, M);
  const auto s0 = K3().decompose(A);
  const double step = std::sqrt(3.) * 1e-4 * std::log(gamma0);
  double worst = 0, worst_alignment = 0;
  for(int i = 0; i < 4; ++i) {
    const auto s = K3().decompose(M[i]);
    const Eigen::Vector3d expected(1e2, s0.sizes[1] + i * step, s0.sizes[2] + i * step);
    worst = (std::max)(worst, ((s.sizes - expected).cwiseQuotient(expected)).cwiseAbs().maxCoeff());
    worst_alignment = (std::max)(worst_alignment, 1 - (s.frame.transpose() * s0.frame).cwiseAbs().diagonal().minCoeff());
  }
  std::cout << "  chain: sizes within " << worst << " (relative) of h(0) + i L ln(gamma0), frames within "
            << worst_alignment << " of vertex 0's\n";
  CHECK(worst < 1e-9);
  CHECK(worst_alignment < 1e-12);
  // The same chain with vertex 0 along random frames (aspect ratio 1e8): there
  // the literal law turns frames back and forth (it need not terminate) and
  // rounding can make a rebuilt tensor indefinite (compose() then adds a bound
  // of it). Every result is still exactly SPD and read back, run after run.
  std::mt19937 rng(70);
  std::size_t rejected = 0, converged = 0;
  literal.cap = 3000;
  for(int trial = 0; trial < 20; ++trial) {
    Tensor_case<3> t = c;
    t.M0[0] = metric_from<3>(random_rotation(rng), Eigen::Vector3d(1e-6, 1.4606739772714088e-06, 1e2));
    if(!K3().check(t.M0[0]).empty()) {
      ++rejected; // not SPD in double: bad input
      continue;
    }
    std::vector<Eigen::Matrix3d> Mt = t.M0, again = t.M0;
    const auto rt = grade(t, Mt, literal);
    std::size_t bad = 0;
    for(const auto& X : Mt)
      bad += !invariant_checks::is_finite_spd(X) || !K3().check(X).empty() || !K3().decompose(X).sizes.allFinite();
    CHECK(bad == 0);
    const auto rt2 = grade(t, again, literal);
    CHECK(same_vector(again, Mt) && rt2.edge_visits == rt.edge_visits);
    if(rt.converged) {
      ++converged;
      check_literal_result(t, Mt);
    }
  }
  std::cout << "  random frames: " << rejected << " of 20 inputs not SPD in double, " << converged
            << " of the others converged within 3000 visits\n";
}

TEST_CASE("eigenvalues equal to 1e-14 relative and exactly equal (isotropic, spheroid classes)")
{
  // 2D: exactly equal (isotropic), 1e-14 apart, 1e-7 apart (below tau = 1e-6), 1e-5 apart.
  {
    auto c = grid_2(8, 8, 0.1);
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(0, 1);
    for(std::size_t i = 0; i < c.x.size(); ++i) {
      const double h = i == 0 ? 0.01 : 0.05 + u(rng);
      const double gap[] = {0., 1e-14, 1e-7, 1e-5};
      c.M0.push_back(metric_from<2>(rotation_2(360 * u(rng)), Eigen::Vector2d(h, h * (1 + gap[i % 4]))));
    }
    check_invariants(c, 1.3);
  }
  // 3D: spheroids (two equal sizes, exactly and 1e-14 apart), isotropic, near-isotropic.
  {
    auto c = delaunay_3(250, 12);
    std::mt19937 rng(13);
    std::uniform_real_distribution<double> u(0, 1);
    for(std::size_t i = 0; i < c.x.size(); ++i) {
      const double h = 0.02 + 0.2 * u(rng);
      Eigen::Vector3d s;
      switch(i % 5) {
        case 0: s = Eigen::Vector3d(h, h, h); break;
        case 1: s = Eigen::Vector3d(h, h * (1 + 1e-14), h * (1 - 1e-14)); break;
        case 2: s = Eigen::Vector3d(h, h, 5 * h); break;
        case 3: s = Eigen::Vector3d(h, h * (1 + 1e-14), 5 * h); break;
        default: s = Eigen::Vector3d(h, 3 * h, 3 * h * (1 + 1e-14)); break;
      }
      c.M0.push_back(metric_from<3>(random_rotation(rng), s));
    }
    check_invariants(c, 1.4);
  }
}

TEST_CASE("coordinates offset by 1e6: the invariants hold, the result is that of the unshifted field to rounding")
{
  auto c = delaunay_3(250, 14);
  c.M0 = random_ellipsoids(c.x.size(), 15);
  auto shifted = c;
  for(auto& x : shifted.x)
    x += Eigen::Vector3d(1e6, -1e6, 1e6);
  const auto M = check_invariants(c, 1.4);
  const auto Ms = check_invariants(shifted, 1.4);
  // Edge vectors lose ~1e-10 relative to the offset: the results agree closely, not bit for bit.
  double worst = 0;
  for(std::size_t i = 0; i < M.size(); ++i)
    worst = (std::max)(worst, (M[i] - Ms[i]).norm() / M[i].norm());
  std::cout << "  largest relative difference, offset vs not: " << worst << "\n";
  CHECK(worst < 1e-6);
  // 2D too, with sizes.
  auto g2 = grid_2(10, 10, 0.01, Eigen::Vector2d(1e6, 1e6));
  for(std::size_t i = 0; i < g2.x.size(); ++i)
    g2.M0.push_back(metric_from<2>(rotation_2(double(i) * 7), Eigen::Vector2d(i == 0 ? 1e-3 : 0.05, 0.02)));
  check_invariants(g2, 1.2);
}

TEST_CASE("zero-length edges: sizes equalize across them; no NaN, every law")
{
  // Behaviour: an edge of length 0 allows no growth (L ln gamma0 = 0): its two
  // ends end with the same size (sizes) or the same paired sizes (tensors).
  // Vertices 1 and 2 coincide.
  const std::vector<Point_2> pts{Point_2(0, 0), Point_2(1, 0), Point_2(1, 0), Point_2(2, 0)};
  Graph g(4);
  boost::add_edge(0, 1, g);
  boost::add_edge(1, 2, g);
  boost::add_edge(2, 3, g);
  const auto pm = graph_helpers::point_map(pts, g);
  {
    std::vector<double> h{1, 1, 0.1, 1};
    const auto r = MG::grade_size_field(g, graph_helpers::vector_map(h, g), MG::parameters::vertex_point_map(pm));
    CHECK(r.converged && r.number_of_edges == 3);
    CHECK(h[1] == 0.1 && h[2] == 0.1);
    CHECK_CLOSE(h[0], 0.1 + std::log(1.5), 1e-15);
    CHECK_CLOSE(h[3], 0.1 + std::log(1.5), 1e-15);
  }
  Tensor_case<2> c;
  for(const auto& p : pts)
    c.x.emplace_back(p.x(), p.y());
  c.edges = {{0, 1}, {1, 2}, {2, 3}};
  c.M0 = {diag_2(1, 1), metric_from<2>(rotation_2(30), Eigen::Vector2d(1, 0.5)),
          metric_from<2>(rotation_2(-40), Eigen::Vector2d(0.05, 0.8)), diag_2(1, 0.9)};
  const auto M = check_invariants(c);
  for(const auto& X : M)
    CHECK(X.allFinite());
  // The law's measure across the zero-length edge: the paired sizes equal to the change tolerance.
  const MG::Seed_gradation_law<K2> law;
  CHECK(invariant_checks::law_bound_violations(law, c.x, c.edges, M, 1.5) == 0);
  // The span-and-intersect laws (they divide by L nowhere, must not give NaN).
  for(double t : {1., 0., 0.125}) {
    std::vector<Eigen::Matrix2d> X = c.M0;
    const MG::Metric_intersection_gradation_law<K2> ilaw(t);
    const auto r = MG::grade_metric_field(g, graph_helpers::vector_map(X, g),
                                          MG::parameters::vertex_point_map(pm).gradation_law(ilaw));
    CHECK(r.converged);
    for(std::size_t i = 0; i < X.size(); ++i) {
      CHECK(invariant_checks::is_finite_spd(X[i]));
      CHECK(invariant_checks::is_exactly_not_coarser(c.M0[i], X[i]));
    }
  }
  // A 3D triangulation-like graph where a third of the vertices are duplicated points.
  auto c3 = delaunay_3(120, 16);
  const std::size_t n = c3.x.size();
  for(std::size_t i = 0; i < n; i += 3) {
    c3.x.push_back(c3.x[i]);
    c3.edges.emplace_back(i, c3.x.size() - 1);
    c3.edges.emplace_back((i + 1) % n, c3.x.size() - 1);
  }
  c3.M0 = random_ellipsoids(c3.x.size(), 17);
  check_invariants(c3, 1.4);
}

TEST_CASE("disconnected graphs, isolated vertices, a single vertex, an empty graph")
{
  // Two components and three isolated vertices: components graded independently, isolated ones untouched.
  {
    auto a = grid_2(5, 5, 0.1);
    auto b = grid_2(4, 4, 0.1, Eigen::Vector2d(10, 10));
    Tensor_case<2> c = a;
    const std::size_t offset = c.x.size();
    for(const auto& x : b.x)
      c.x.push_back(x);
    for(const auto& e : b.edges)
      c.edges.emplace_back(e.first + offset, e.second + offset);
    c.x.push_back(Eigen::Vector2d(-5, -5)); // isolated
    c.x.push_back(Eigen::Vector2d(0.05, 0.05)); // isolated, inside the first component
    c.x.push_back(Eigen::Vector2d(0, 0));  // isolated, on a vertex of the first component
    for(std::size_t i = 0; i < c.x.size(); ++i)
      c.M0.push_back(metric_from<2>(rotation_2(double(i) * 11), Eigen::Vector2d(i % 7 == 0 ? 0.002 : 0.3, 0.1)));
    const auto M = check_invariants(c, 1.5);
    for(std::size_t i = c.x.size() - 3; i < c.x.size(); ++i)
      CHECK(same_bits(M[i], c.M0[i]));
    // Component b graded alone gives the same tensors bit for bit? Not required
    // (numbering differs); it must meet the invariants, which check_invariants did.
  }
  // A single vertex, no edge: nothing to do, converged.
  {
    Tensor_case<3> c;
    c.x.push_back(Eigen::Vector3d(1, 2, 3));
    c.M0.push_back(metric_from<3>(Eigen::Matrix3d::Identity(), Eigen::Vector3d(1e-6, 1, 1e2)));
    std::vector<Eigen::Matrix3d> M = c.M0;
    const auto r = grade(c, M);
    CHECK(r.converged && r.edge_visits == 0 && r.modified_vertices == 0 && r.number_of_vertices == 1 &&
          r.number_of_edges == 0);
    CHECK(same_vector(M, c.M0));
    // ... but its tensor is still validated.
    M[0](0, 0) = nan_value;
    CHECK_THROWS(grade(c, M), MG::Invalid_input_error);
    Graph g(1);
    const std::vector<Point_3> p{Point_3(1, 2, 3)};
    std::vector<double> h{0.5};
    const auto rs = MG::grade_size_field(g, graph_helpers::vector_map(h, g),
                                         MG::parameters::vertex_point_map(graph_helpers::point_map(p, g)));
    CHECK(rs.converged && rs.edge_visits == 0 && h[0] == 0.5);
  }
  // A single vertex with a loop edge: the loop is not an edge of the gradation.
  {
    Graph g(1);
    boost::add_edge(0, 0, g);
    const std::vector<Point_2> p{Point_2(0, 0)};
    std::vector<Eigen::Matrix2d> M{diag_2(1, 0.1)};
    const auto r = MG::grade_metric_field(g, graph_helpers::vector_map(M, g),
                                          MG::parameters::vertex_point_map(graph_helpers::point_map(p, g)));
    CHECK(r.converged && r.number_of_edges == 0 && M[0] == diag_2(1, 0.1));
  }
  // An empty graph: no work, converged, and bad parameters still rejected.
  {
    Graph g;
    std::vector<Point_3> p;
    std::vector<Eigen::Matrix3d> M;
    const auto np = MG::parameters::vertex_point_map(graph_helpers::point_map(p, g));
    const auto r = MG::grade_metric_field(g, graph_helpers::vector_map(M, g), np);
    CHECK(r.converged && r.edge_visits == 0 && r.number_of_vertices == 0 && r.number_of_edges == 0);
    CHECK_THROWS(MG::grade_metric_field(g, graph_helpers::vector_map(M, g), np.gradation_ratio(nan_value)),
                 MG::Invalid_input_error);
    std::map<std::size_t, Eigen::Matrix3d> none;
    CHECK(MG::grade_metric_field(g, boost::make_assoc_property_map(none), np.validate_input(false)).converged);
    CHECK(none.empty());
  }
}

// ================================================================ 3. termination and determinism

namespace {
Tensor_case<2> literal_cycle();
extern const double literal_cycle_gamma0;
} // namespace

TEST_CASE("literal mode: an input whose direction blending undoes itself stops at the cap, finite SPD, deterministic")
{
  const Tensor_case<2> c = literal_cycle();
  Run_options literal;
  literal.never_coarser = false;
  literal.gamma0 = literal_cycle_gamma0;
  for(std::size_t cap : {std::size_t(5), std::size_t(12)}) {
    literal.cap = cap;
    std::vector<Eigen::Matrix2d> M = c.M0;
    const auto r = grade(c, M, literal);
    CHECK(!r.converged);
    CHECK(r.edge_visits == cap);
    for(const auto& X : M)
      CHECK(invariant_checks::is_finite_spd(X));
    std::vector<Eigen::Matrix2d> again = c.M0;
    const auto r2 = grade(c, again, literal);
    CHECK(r2.edge_visits == r.edge_visits && r2.converged == r.converged);
    CHECK(same_vector(M, again));
  }
  // Without a cap (default: max(1e6, 1000 x edges)) the literal law settles after 20
  // visits in the sweeps' order (first in, first out needed 332825).
  literal.cap = 0;
  std::vector<Eigen::Matrix2d> M = c.M0;
  const auto r = grade(c, M, literal);
  CHECK(r.converged && r.edge_visits == 20);
  // The default mode on the same input converges quickly and meets the invariants.
  std::vector<Eigen::Matrix2d> D = c.M0;
  Run_options fine;
  fine.gamma0 = literal_cycle_gamma0;
  const auto rd = grade(c, D, fine);
  std::cout << "  default mode: " << rd.edge_visits << " visits\n";
  CHECK(rd.converged && rd.edge_visits < 100);
  check_invariants(c, literal_cycle_gamma0);
}

TEST_CASE("a stalled edge (found by fuzzing) ends the run at once, with converged == false")
{
  // Aspect ratios of about 1e5 and 1.4e3 on an edge of 1e-4 with gamma0 - 1 = 3.3e-4:
  // the law keeps asking the follower for a reduction that the never-coarser
  // intersection cannot make in double; before, the run went on to its cap
  // (a million visits) with the same tensors.
  Graph g(2);
  boost::add_edge(0, 1, g);
  const std::vector<Point_2> points{Point_2(0, 0), Point_2(-9.8544311523437509e-05, 6.9458007812500007e-06)};
  Eigen::Matrix2d A, B;
  A << 9339062014.0276451, -1632037906.5376382, -1632037906.5376382, 285205058.53546941;
  B << 107910.59175418041, -90668.278349633416, -90668.278349633416, 76180.999606196638;
  std::vector<Eigen::Matrix2d> M{A, B};
  const auto index = get(boost::vertex_index, g);
  const auto r = MG::grade_metric_field(
    g, boost::make_iterator_property_map(M.begin(), index),
    MG::parameters::vertex_point_map(boost::make_iterator_property_map(points.begin(), index))
      .gradation_ratio(1.0003293419547301));
  std::cout << "  " << r.edge_visits << " visits, " << r.stalled_edges << " stalled edge(s)\n";
  CHECK(!r.converged);
  CHECK(r.stalled_edges == 1);
  CHECK(r.edge_visits < 100);
  for(int i = 0; i < 2; ++i)
    CHECK(invariant_checks::is_finite_spd(M[i]));
  CHECK(invariant_checks::is_exactly_not_coarser(B, M[1]));
  // Run again from the result: the same stall, nothing changes.
  std::vector<Eigen::Matrix2d> again = M;
  const auto r2 = MG::grade_metric_field(
    g, boost::make_iterator_property_map(again.begin(), index),
    MG::parameters::vertex_point_map(boost::make_iterator_property_map(points.begin(), index))
      .gradation_ratio(1.0003293419547301));
  CHECK(!r2.converged && r2.stalled_edges == 1 && r2.modified_vertices == 0);
  CHECK(same_vector(again, M));
}

TEST_CASE("same input, same output: ten runs bit for bit (sizes and tensors, default and literal)")
{
  auto c = delaunay_3(300, 20);
  c.M0 = random_ellipsoids(c.x.size(), 21);
  std::vector<Eigen::Matrix3d> first = c.M0;
  const auto r1 = grade(c, first);
  Run_options literal;
  literal.never_coarser = false;
  literal.cap = 20000;
  std::vector<Eigen::Matrix3d> first_literal = c.M0;
  const auto rl = grade(c, first_literal, literal);
  for(int run = 0; run < 10; ++run) {
    std::vector<Eigen::Matrix3d> M = c.M0;
    const auto r = grade(c, M);
    CHECK(same_vector(M, first) && r.edge_visits == r1.edge_visits);
    std::vector<Eigen::Matrix3d> L = c.M0;
    const auto r_l = grade(c, L, literal);
    CHECK(same_vector(L, first_literal) && r_l.edge_visits == rl.edge_visits && r_l.converged == rl.converged);
  }
}

TEST_CASE("vertex order: tensor results do not depend on the numbering of distinct points, bit for bit")
{
  auto c = delaunay_3(300, 30);
  c.M0 = random_ellipsoids(c.x.size(), 31);
  const auto reference = check_invariants(c, 1.4);
  std::mt19937 rng(32);
  std::size_t orders_that_differ = 0;
  // The traversal numbers the vertices along a Hilbert curve of their points
  // (manual, section MGTraversal): the graph's numbering does not matter.
  for(int trial = 0; trial < 4; ++trial) {
    // Vertex i of c becomes vertex perm[i].
    std::vector<std::size_t> perm(c.x.size());
    std::iota(perm.begin(), perm.end(), std::size_t(0));
    if(trial == 0)
      std::reverse(perm.begin(), perm.end());
    else
      std::shuffle(perm.begin(), perm.end(), rng);
    Tensor_case<3> p;
    p.x.resize(c.x.size());
    p.M0.resize(c.x.size());
    for(std::size_t i = 0; i < c.x.size(); ++i) {
      p.x[perm[i]] = c.x[i];
      p.M0[perm[i]] = c.M0[i];
    }
    for(const auto& e : c.edges)
      p.edges.emplace_back(perm[e.first], perm[e.second]);
    const auto M = check_invariants(p, 1.4);
    std::size_t differ = 0;
    double largest = 0;
    for(std::size_t i = 0; i < c.x.size(); ++i) {
      const double d = (M[perm[i]] - reference[i]).norm() / reference[i].norm();
      differ += !same_bits(M[perm[i]], reference[i]);
      largest = (std::max)(largest, d);
    }
    std::cout << "  order " << trial << ": " << differ << " of " << c.x.size()
              << " tensors differ from the identity order, by up to " << largest << " (relative)\n";
    CHECK(differ == 0);
    orders_that_differ += differ > 0;
  }
  CHECK(orders_that_differ == 0);
  // Sizes do not: the exact gradation is order-independent, bit for bit.
  std::vector<double> h(c.x.size());
  for(std::size_t i = 0; i < h.size(); ++i)
    h[i] = i % 17 == 0 ? 0.001 : 0.2;
  const Graph g = c.graph();
  const auto pts = c.points();
  std::vector<double> graded = h;
  MG::grade_size_field(g, graph_helpers::vector_map(graded, g),
                       MG::parameters::vertex_point_map(graph_helpers::point_map(pts, g)));
  std::vector<std::size_t> perm(c.x.size());
  std::iota(perm.begin(), perm.end(), std::size_t(0));
  std::shuffle(perm.begin(), perm.end(), rng);
  Graph gp(c.x.size());
  for(const auto& e : c.edges)
    boost::add_edge(perm[e.first], perm[e.second], gp);
  std::vector<Point_3> pp(c.x.size());
  std::vector<double> hp(c.x.size());
  for(std::size_t i = 0; i < c.x.size(); ++i) {
    pp[perm[i]] = pts[i];
    hp[perm[i]] = h[i];
  }
  MG::grade_size_field(gp, graph_helpers::vector_map(hp, gp),
                       MG::parameters::vertex_point_map(graph_helpers::point_map(pp, gp)));
  std::size_t size_differ = 0;
  for(std::size_t i = 0; i < h.size(); ++i)
    size_differ += hp[perm[i]] != graded[i];
  CHECK(size_differ == 0);
}

namespace {
// Four vertices on a 4-cycle 0-1-2-3-0, gamma0 = 1 + 9.5e-8: the literal law
// turns directions back and forth; it needed 332825 edge visits to settle in
// first-in-first-out order, 20 in the sweeps' (the default mode: a few). Found by a random search over 200000 small 2D
// graphs (none of which looped forever: the literal mode ratchets slowly).
Tensor_case<2> literal_cycle()
{
  Tensor_case<2> c;
  c.x = {Eigen::Vector2d(0.84349278650288084, 0.46759391182864801),
         Eigen::Vector2d(0.8929578965338133, 0.054087076447971734),
         Eigen::Vector2d(0.2464628846560962, 0.41613559840031317),
         Eigen::Vector2d(0.54310673159029699, 0.22693274736776281)};
  c.edges = {{0, 1}, {1, 2}, {2, 3}, {0, 3}};
  const double m[4][3] = {{6.9051189122355989, 7.3112153655753263, 9.8868669131374247},
                          {47.004591726650617, -14.072957207534444, 6.0321065060165679},
                          {161.42227638364426, -70.840525457936678, 241.2662802101303},
                          {27.262938504250428, 10.586576345841943, 19.529466660241741}};
  for(const auto& r : m) {
    Eigen::Matrix2d M;
    M << r[0], r[1], r[1], r[2];
    c.M0.push_back(M);
  }
  return c;
}
const double literal_cycle_gamma0 = 1.0000000949334831;
} // namespace

TEST_MAIN()
