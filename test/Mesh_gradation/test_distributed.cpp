// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Distributed grading (distributed.h), run by CTest under mpiexec with 1 to 4
// processes. Every process builds the same whole mesh (a 2D Delaunay
// triangulation, a Mesh_3 complex, a Surface_mesh), cuts it the same way
// (slabs without ghosts, a Hilbert split with a ghost layer), grades its own
// part collectively (as a Boost graph, a Medit mesh, a Surface_mesh), and
// checks against the sequential run on the whole mesh (its Medit form: the
// same edges), which every process can make itself:
// - sizes and diagonal tensors: equal to the sequential result, bit for bit;
// - tensors: the result gathered on process 0 is a fixed point of the
//   sequential grading of the whole mesh (every edge within the law's bound),
//   never coarser, copies equal bit for bit, idempotent and deterministic;
// - errors on one process are thrown on all, with the global id and the process;
// - the report describes the whole mesh.

#include <CGAL/Mesh_gradation.h>
#include <CGAL/Mesh_gradation/distributed.h>

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Labeled_mesh_domain_3.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/graph_traits_Delaunay_triangulation_2.h>

#include <boost/graph/adjacency_list.hpp>
#include <boost/mpi.hpp>
#include <boost/serialization/vector.hpp>
#include <boost/property_map/function_property_map.hpp>

#include "medit_partition.h"

#include "fuzz/invariant_checks.h"
#include "tensor_helpers.h"
#include "test_harness.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iostream>
#include <map>
#include <random>
#include <sstream>
#include <vector>

namespace MG = CGAL::Mesh_gradation;
namespace MIO = CGAL::Mesh_gradation::IO;
namespace MP = medit_partition;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;

namespace {

const boost::mpi::communicator& world()
{
  static const boost::mpi::communicator w;
  return w;
}

// ------------------------------------------------------------------ whole meshes

typedef CGAL::Delaunay_triangulation_2<K> Delaunay_2;

Delaunay_2 delaunay_2(std::size_t n)
{
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<K::Point_2> points;
  for(std::size_t i = 0; i < n; ++i)
    points.emplace_back(u(rng), u(rng));
  return Delaunay_2(points.begin(), points.end());
}

typedef CGAL::Labeled_mesh_domain_3<K> Domain;
typedef CGAL::Mesh_triangulation_3<Domain>::type Tr;
typedef CGAL::Mesh_complex_3_in_triangulation_3<Tr> C3t3;

// A Mesh_3 complex: the Delaunay tetrahedra of random points in a cube, all in subdomain 1.
void complex_3(std::size_t n, C3t3& c3t3)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  for(std::size_t i = 0; i < n; ++i)
    c3t3.triangulation().insert(Tr::Point(u(rng), u(rng), u(rng)));
  for(auto c : c3t3.triangulation().finite_cell_handles())
    c3t3.add_to_complex(c, 1);
}

typedef CGAL::Surface_mesh<K::Point_3> Surface_mesh;
typedef Surface_mesh::Vertex_index SM_vertex;

// A torus, n x m quads cut in triangles.
Surface_mesh torus(int n, int m)
{
  Surface_mesh sm;
  std::vector<SM_vertex> v;
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < m; ++j) {
      const double a = 2 * M_PI * i / n, b = 2 * M_PI * j / m;
      v.push_back(sm.add_vertex(K::Point_3((2 + std::cos(b)) * std::cos(a), (2 + std::cos(b)) * std::sin(a),
                                           std::sin(b))));
    }
  const auto at = [&](int i, int j) { return v[std::size_t(((i + n) % n) * m + (j + m) % m)]; };
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < m; ++j) {
      sm.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      sm.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  return sm;
}

// The Medit form of a mesh whose vertices are numbered 0..n-1 by `number`.
template <class Points, class Elements>
MIO::Medit_mesh medit_of(int dimension, const Points& points, const Elements& elements)
{
  MIO::Medit_mesh m;
  m.dimension = dimension;
  m.points = points;
  m.point_references.assign(points.size(), 0);
  for(const auto& e : elements) {
    if(e.size() == 4) {
      MIO::Medit_element<4> t;
      std::copy(e.begin(), e.end(), t.vertices.begin());
      m.tetrahedra.push_back(t);
    } else {
      MIO::Medit_element<3> t;
      std::copy(e.begin(), e.end(), t.vertices.begin());
      m.triangles.push_back(t);
    }
  }
  return m;
}

// ------------------------------------------------------------------ fields

// A size per whole-mesh vertex, spread over two orders of magnitude, with no order.
std::vector<double> whole_sizes(std::size_t n)
{
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-2, 0);
  std::vector<double> h(n);
  for(double& x : h)
    x = 0.5 * std::pow(10., u(rng));
  return h;
}

template <int D>
using Metric = Eigen::Matrix<double, D, D>;

template <int D>
std::vector<Metric<D> > whole_metrics(std::size_t n, bool diagonal)
{
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> size(0.01, 0.3), angle(0, 180);
  std::vector<Metric<D> > M(n);
  for(auto& X : M) {
    Metric<D> L = Metric<D>::Zero();
    for(int d = 0; d < D; ++d)
      L(d, d) = 1. / std::pow(size(rng), 2);
    if(diagonal)
      X = L;
    else if constexpr(D == 2) {
      const Eigen::Matrix2d R = tensor_helpers::rotation_2(angle(rng));
      X = R * L * R.transpose();
    } else {
      const Eigen::Matrix3d R = tensor_helpers::random_rotation(rng);
      X = R * L * R.transpose();
    }
  }
  return M;
}

// ------------------------------------------------------------------ parts

// The part of this process as each mesh type of the tests holds it: a Boost
// graph for the Delaunay triangulation, a Medit mesh for the Mesh_3 complex,
// a Surface_mesh for the Surface_mesh.
enum class Part_type
{
  boost_graph,
  medit,
  surface_mesh
};

// Grades this process's part of `whole` with values `field` (whole-mesh
// numbering) in the part type `type`; returns the part's graded values in the
// part's order, and its global ids.
// The dimension of a tensor, 0 for a size.
template <class Value>
constexpr int dimension_of()
{
  if constexpr(std::is_same<Value, double>::value)
    return 0;
  else
    return Value::RowsAtCompileTime;
}

template <class Value, class Grade>
MG::Gradation_report grade_part(Part_type type, const MP::Medit_part& part, std::vector<Value>& values,
                                const Grade& grade)
{
  constexpr int D = dimension_of<Value>();
  const MIO::Medit_mesh& m = part.mesh;
  const std::size_t n = m.points.size();
  if constexpr(D == 2) {
    if(type != Part_type::boost_graph)
      throw std::logic_error("test: 2D tensors on a 3D part");
  }
  if constexpr(D != 2) if(type == Part_type::medit) {
    auto vmap = boost::make_iterator_property_map(values.begin(), boost::typed_identity_property_map<std::size_t>());
    auto ids = boost::make_iterator_property_map(part.global_id.begin(),
                                                 boost::typed_identity_property_map<std::size_t>());
    return grade(m, vmap, MG::parameters::communicator(world()).vertex_global_id_map(ids));
  }
  if constexpr(D != 3) if(type == Part_type::boost_graph) {
    // 2D points, edges of the part's triangles.
    typedef boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS> Graph;
    Graph g(n);
    for(const auto& t : m.triangles)
      for(int a = 0; a < 3; ++a)
        boost::add_edge(t.vertices[std::size_t(a)], t.vertices[std::size_t((a + 1) % 3)], g);
    std::vector<K::Point_2> points;
    for(const auto& p : m.points)
      points.emplace_back(p[0], p[1]);
    const auto index = get(boost::vertex_index, g);
    return grade(g, boost::make_iterator_property_map(values.begin(), index),
                 MG::parameters::communicator(world())
                   .vertex_global_id_map(boost::make_iterator_property_map(part.global_id.begin(), index))
                   .vertex_point_map(boost::make_iterator_property_map(points.begin(), index)));
  }
  if constexpr(D == 2) {
    return {};
  } else {
  Surface_mesh sm;
  for(const auto& p : m.points)
    sm.add_vertex(K::Point_3(p[0], p[1], p[2]));
  for(const auto& t : m.triangles)
    if(sm.add_face(SM_vertex(Surface_mesh::size_type(t.vertices[0])), SM_vertex(Surface_mesh::size_type(t.vertices[1])),
                   SM_vertex(Surface_mesh::size_type(t.vertices[2]))) == Surface_mesh::null_face())
      throw std::runtime_error("test: a part's triangle does not fit in a Surface_mesh");
  auto vmap = sm.add_property_map<SM_vertex, Value>("v:value").first;
  auto ids = sm.add_property_map<SM_vertex, std::uint64_t>("v:global_id").first;
  for(std::size_t i = 0; i < n; ++i) {
    vmap[SM_vertex(Surface_mesh::size_type(i))] = values[i];
    ids[SM_vertex(Surface_mesh::size_type(i))] = part.global_id[i];
  }
  const MG::Gradation_report r = grade(sm, vmap, MG::parameters::communicator(world()).vertex_global_id_map(ids));
  for(std::size_t i = 0; i < n; ++i)
    values[i] = vmap[SM_vertex(Surface_mesh::size_type(i))];
  return r;
  }
}

template <class Value>
std::vector<Value> values_of_part(const MP::Medit_part& part, const std::vector<Value>& whole)
{
  std::vector<Value> v;
  for(const std::uint64_t id : part.global_id)
    v.push_back(whole[std::size_t(id)]);
  return v;
}

// The values of all processes by global id, on process 0 (and whether the
// copies of each vertex were equal, bit for bit); empty elsewhere.
template <class Value>
std::vector<Value> gather_on_0(const MP::Medit_part& part, const std::vector<Value>& values, std::size_t n,
                               bool& copies_equal)
{
  std::vector<double> mine;
  for(std::size_t i = 0; i < values.size(); ++i) {
    mine.push_back(double(part.global_id[i]));
    const double* x = reinterpret_cast<const double*>(&values[i]);
    mine.insert(mine.end(), x, x + sizeof(Value) / sizeof(double));
  }
  std::vector<std::vector<double> > all;
  boost::mpi::gather(world(), mine, all, 0);
  copies_equal = true;
  std::vector<Value> whole;
  if(world().rank() != 0)
    return whole;
  whole.resize(n);
  std::vector<unsigned char> seen(n, 0);
  const std::size_t stride = 1 + sizeof(Value) / sizeof(double);
  for(const auto& from : all)
    for(std::size_t k = 0; k + stride <= from.size(); k += stride) {
      const std::size_t id = std::size_t(from[k]);
      Value v;
      std::memcpy(reinterpret_cast<double*>(&v), &from[k + 1], sizeof(Value));
      if(seen[id] && std::memcmp(&whole[id], &v, sizeof(Value)) != 0)
        copies_equal = false;
      whole[id] = v;
      seen[id] = 1;
    }
  return whole;
}

bool on_every_process(bool ok) { return boost::mpi::all_reduce(world(), ok, std::logical_and<bool>()); }

struct Setup
{
  std::string name;
  Part_type type;
  MIO::Medit_mesh whole;
  MP::Partition_kind kind;
  bool ghosts;
};

std::vector<Setup> setups()
{
  std::vector<Setup> s;
  {
    const Delaunay_2 dt = delaunay_2(1500);
    std::map<Delaunay_2::Vertex_handle, std::size_t> number;
    std::vector<std::array<double, 3> > points;
    for(auto v : dt.finite_vertex_handles()) {
      number[v] = points.size();
      points.push_back({v->point().x(), v->point().y(), 0.});
    }
    std::vector<std::vector<std::size_t> > triangles;
    for(auto f : dt.finite_face_handles())
      triangles.push_back(std::vector<std::size_t>{number[f->vertex(0)], number[f->vertex(1)], number[f->vertex(2)]});
    MIO::Medit_mesh m = medit_of(2, points, triangles);
    s.push_back({"Delaunay_triangulation_2, slabs", Part_type::boost_graph, m, MP::Partition_kind::slabs, false});
    s.push_back({"Delaunay_triangulation_2, Hilbert + ghosts", Part_type::boost_graph, m, MP::Partition_kind::hilbert,
                 true});
  }
  {
    C3t3 c3t3;
    complex_3(1200, c3t3);
    std::map<Tr::Vertex_handle, std::size_t> number;
    std::vector<std::array<double, 3> > points;
    for(auto v : c3t3.triangulation().finite_vertex_handles()) {
      number[v] = points.size();
      points.push_back({v->point().x(), v->point().y(), v->point().z()});
    }
    std::vector<std::vector<std::size_t> > tets;
    for(auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c)
      tets.push_back(std::vector<std::size_t>{number[c->vertex(0)], number[c->vertex(1)], number[c->vertex(2)],
                                              number[c->vertex(3)]});
    MIO::Medit_mesh m = medit_of(3, points, tets);
    s.push_back({"Mesh_complex_3_in_triangulation_3, slabs", Part_type::medit, m, MP::Partition_kind::slabs, false});
    s.push_back({"Mesh_complex_3_in_triangulation_3, Hilbert + ghosts", Part_type::medit, m,
                 MP::Partition_kind::hilbert, true});
  }
  {
    const Surface_mesh sm = torus(40, 16);
    std::vector<std::array<double, 3> > points;
    for(auto v : sm.vertices())
      points.push_back({sm.point(v).x(), sm.point(v).y(), sm.point(v).z()});
    std::vector<std::vector<std::size_t> > triangles;
    for(auto f : sm.faces()) {
      std::vector<std::size_t> t;
      for(auto v : CGAL::vertices_around_face(sm.halfedge(f), sm))
        t.push_back(std::size_t(v));
      triangles.push_back(t);
    }
    MIO::Medit_mesh m = medit_of(3, points, triangles);
    s.push_back({"Surface_mesh, slabs", Part_type::surface_mesh, m, MP::Partition_kind::slabs, false});
    s.push_back({"Surface_mesh, Hilbert + ghosts", Part_type::surface_mesh, m, MP::Partition_kind::hilbert, true});
  }
  return s;
}

const std::vector<Setup>& all_setups()
{
  static const std::vector<Setup> s = setups();
  return s;
}

MP::Medit_part my_part(const Setup& s, int rank)
{
  return MP::extract_part(s.whole, MP::element_parts(s.whole, world().size(), s.kind), rank, s.ghosts);
}

// The sequential grading of the whole mesh, on the mesh's Medit form (the
// same edges as the mesh itself).
template <class Value, class Grade>
MG::Gradation_report grade_whole(const Setup& s, std::vector<Value>& values, const Grade& grade)
{
  constexpr int D = dimension_of<Value>();
  auto vmap = boost::make_iterator_property_map(values.begin(), boost::typed_identity_property_map<std::size_t>());
  if constexpr(D != 3)
    if(s.type == Part_type::boost_graph)
      return grade(s.whole, vmap, MG::parameters::vertex_point_map(MIO::medit_point_map<2>(s.whole)));
  if constexpr(D != 2)
    return grade(s.whole, vmap, MG::parameters::vertex_point_map(MIO::medit_point_map<3>(s.whole)));
  else
    throw std::logic_error("test: 2D tensors on a 3D mesh");
}

const auto grade_sizes = [](const auto& g, auto map, const auto& np) {
  return MG::grade_size_field(g, map, np.gradation_ratio(1.2));
};

} // namespace

// ------------------------------------------------------------------ the cases

TEST_CASE("sizes: the sequential result on the whole mesh, bit for bit, and a report of the whole mesh")
{
  for(const Setup& s : all_setups()) {
    const std::size_t n = s.whole.points.size();
    const std::vector<double> input = whole_sizes(n);
    std::vector<double> sequential = input;
    const MG::Gradation_report whole = grade_whole(s, sequential, grade_sizes);
    const MP::Medit_part part = my_part(s, world().rank());
    std::vector<double> h = values_of_part(part, input);
    const MG::Gradation_report r = grade_part(s.type, part, h, grade_sizes);
    std::size_t differ = 0;
    for(std::size_t i = 0; i < h.size(); ++i)
      differ += h[i] != sequential[std::size_t(part.global_id[i])];
    CHECK(on_every_process(differ == 0));
    CHECK(r.number_of_vertices == n && r.number_of_edges == whole.number_of_edges);
    CHECK(r.modified_vertices == whole.modified_vertices && whole.modified_vertices > n / 5);
    CHECK(r.converged && r.exchange_rounds >= 1);
    CHECK(world().size() > 1 || r.exchange_rounds == 1);
    // The same report on every process.
    CHECK(on_every_process(boost::mpi::all_reduce(world(), r.edge_visits, boost::mpi::maximum<std::size_t>()) ==
                           r.edge_visits));
    // Idempotent: a second run changes nothing.
    std::vector<double> again = h;
    CHECK(grade_part(s.type, part, again, grade_sizes).modified_vertices == 0);
    CHECK(again == h);
    if(world().rank() == 0)
      std::cout << "  " << s.name << ": " << r.exchange_rounds << " rounds, " << r.exchanged_bytes << " bytes, "
                << r.number_of_vertices << " vertices, " << r.number_of_edges << " edges, " << r.modified_vertices
                << " modified\n";
  }
}

TEST_CASE("sizes with the parallel traversal inside each process: the same bits")
{
  // Without TBB, Parallel_if_available_tag is the sequential traversal.
  const auto grade_in_parallel = [](const auto& g, auto map, const auto& np) {
    return MG::grade_size_field<CGAL::Parallel_if_available_tag>(g, map, np.gradation_ratio(1.2));
  };
  const Setup& s = all_setups()[3]; // the Mesh_3 complex, Hilbert + ghosts
  const std::vector<double> input = whole_sizes(s.whole.points.size());
  std::vector<double> sequential = input;
  grade_whole(s, sequential, grade_sizes);
  const MP::Medit_part part = my_part(s, world().rank());
  std::vector<double> h = values_of_part(part, input);
  grade_part(s.type, part, h, grade_in_parallel);
  std::size_t differ = 0;
  for(std::size_t i = 0; i < h.size(); ++i)
    differ += h[i] != sequential[std::size_t(part.global_id[i])];
  CHECK(on_every_process(differ == 0));
}

template <int D, class Law>
void check_tensors(const Setup& s, const Law& law, const std::string& law_name)
{
  const auto grade = [&law](const auto& g, auto map, const auto& np) {
    return MG::grade_metric_field(g, map, np.gradation_ratio(1.5).gradation_law(law));
  };
  const std::size_t n = s.whole.points.size();
  const std::vector<Metric<D> > input = whole_metrics<D>(n, false);
  const MP::Medit_part part = my_part(s, world().rank());
  std::vector<Metric<D> > M = values_of_part(part, input);
  const MG::Gradation_report r = grade_part(s.type, part, M, grade);
  CHECK(r.converged && r.stalled_edges == 0 && r.number_of_vertices == n);
  // Deterministic: the same bits again.
  std::vector<Metric<D> > second = values_of_part(part, input);
  grade_part(s.type, part, second, grade);
  CHECK(on_every_process(second == M));
  // Idempotent.
  std::vector<Metric<D> > again = M;
  CHECK(grade_part(s.type, part, again, grade).modified_vertices == 0);
  CHECK(on_every_process(again == M));
  // Gathered on process 0: copies equal, never coarser, and a fixed point of
  // the sequential grading of the whole mesh (every edge within the law's bound).
  bool copies_equal = false;
  const std::vector<Metric<D> > gathered = gather_on_0(part, M, n, copies_equal);
  bool ok = copies_equal;
  double farthest = 0;
  if(world().rank() == 0) {
    // Never coarser, exactly (in rationals), as the sequential run promises.
    std::size_t coarser = 0;
    for(std::size_t i = 0; i < n; ++i)
      coarser += !invariant_checks::is_exactly_not_coarser(input[i], gathered[i]);
    std::vector<Metric<D> > fixed = gathered;
    ok = ok && grade_whole(s, fixed, grade).modified_vertices == 0 && coarser == 0;
    std::vector<Metric<D> > sequential = input;
    grade_whole(s, sequential, grade);
    std::vector<double> difference;
    for(std::size_t i = 0; i < n; ++i)
      difference.push_back((gathered[i] - sequential[i]).norm() / sequential[i].norm());
    std::sort(difference.begin(), difference.end());
    farthest = difference.back();
    std::cout << "  " << s.name << ", " << law_name << ": " << r.exchange_rounds << " rounds, "
              << double(r.edge_visits) / double(r.number_of_edges) << " visits per edge; relative difference"
              << " from the sequential result: median " << difference[n / 2] << ", 90 % " << difference[9 * n / 10]
              << ", largest " << farthest << ", equal at "
              << 100. * double(std::lower_bound(difference.begin(), difference.end(), 1e-300) - difference.begin()) /
                   double(n)
              << " % of the vertices\n";
  }
  CHECK(boost::mpi::all_reduce(world(), ok, std::logical_and<bool>()));
  if(world().size() == 1)
    CHECK(boost::mpi::all_reduce(world(), farthest, boost::mpi::maximum<double>()) == 0.);
}

TEST_CASE("rotated tensors: within the law's bound on the whole mesh, never coarser, copies equal, deterministic")
{
  for(const Setup& s : all_setups()) {
    if(s.type == Part_type::boost_graph) {
      typedef MG::Eigen_metric_kernel<double, 2> K2;
      check_tensors<2>(s, MG::Seed_gradation_law<K2>(), "seed law");
      check_tensors<2>(s, MG::Physical_space_gradation_law<K2>(), "physical-space law");
    } else {
      typedef MG::Eigen_metric_kernel<double, 3> K3;
      check_tensors<3>(s, MG::Seed_gradation_law<K3>(), "seed law");
      check_tensors<3>(s, MG::Physical_space_gradation_law<K3>(), "physical-space law");
    }
  }
}

template <int D>
void check_diagonal(const Setup& s)
{
  const auto grade = [](const auto& g, auto map, const auto& np) {
    return MG::grade_metric_field(g, map, np.gradation_ratio(1.3));
  };
  const std::size_t n = s.whole.points.size();
  const std::vector<Metric<D> > input = whole_metrics<D>(n, true);
  std::vector<Metric<D> > sequential = input;
  const MG::Gradation_report whole = grade_whole(s, sequential, grade);
  const MP::Medit_part part = my_part(s, world().rank());
  std::vector<Metric<D> > M = values_of_part(part, input);
  const MG::Gradation_report r = grade_part(s.type, part, M, grade);
  std::size_t differ = 0;
  for(std::size_t i = 0; i < M.size(); ++i)
    differ += M[i] != sequential[std::size_t(part.global_id[i])];
  CHECK(on_every_process(differ == 0));
  CHECK(r.modified_vertices == whole.modified_vertices && whole.modified_vertices > 0);
}

TEST_CASE("diagonal tensors: the sequential result, bit for bit")
{
  for(const Setup& s : all_setups())
    if(s.type == Part_type::boost_graph)
      check_diagonal<2>(s);
    else
      check_diagonal<3>(s);
}

// Runs `call` on every process and checks that each throws an
// Invalid_input_error for `parameter` naming global id `id` and process
// `process`, with `values` unchanged.
template <class Call, class Values>
void expect_collective_error(const Call& call, const Values& values, const std::string& parameter, std::uint64_t id,
                             int process, const std::string& words)
{
  const Values before = values;
  bool thrown = false;
  try {
    call();
  } catch(const MG::Invalid_input_error& e) {
    thrown = true;
    const std::string what = e.what();
    const std::string named = "process " + std::to_string(process) + " of " + std::to_string(world().size());
    CHECK(e.parameter() == parameter);
    CHECK(e.vertex_index() == id);
    CHECK(what.find("global id " + std::to_string(id)) != std::string::npos);
    CHECK(what.find(named) != std::string::npos);
    CHECK(what.find(words) != std::string::npos);
    CHECK(e.position().size() >= 2);
    if(world().rank() == 0)
      std::cout << "  " << what << "\n";
  }
  CHECK(on_every_process(thrown));
  // Bit for bit (a NaN is not equal to itself).
  CHECK(std::memcmp(values.data(), before.data(), values.size() * sizeof(values[0])) == 0);
}

TEST_CASE("bad input on one process: the same error on every process, the maps untouched")
{
  const Setup& s = all_setups()[2]; // the Mesh_3 complex, slabs
  const std::size_t n = s.whole.points.size();
  const int p = world().size(), rank = world().rank();
  const int last = p - 1;
  std::vector<MP::Medit_part> parts;
  for(int q = 0; q < p; ++q)
    parts.push_back(my_part(s, q));
  const MP::Medit_part& part = parts[std::size_t(rank)];
  const std::vector<double> input = values_of_part(part, whole_sizes(n));
  auto ids = boost::make_iterator_property_map(part.global_id.begin(),
                                               boost::typed_identity_property_map<std::size_t>());
  const auto np = MG::parameters::communicator(world()).vertex_global_id_map(ids);

  // A NaN size on the last process.
  {
    std::vector<double> h = input;
    if(rank == last)
      h[0] = std::nan("");
    auto map = boost::make_iterator_property_map(h.begin(), boost::typed_identity_property_map<std::size_t>());
    expect_collective_error([&] { MG::grade_size_field(part.mesh, map, np); }, h, "sizes",
                            parts[std::size_t(last)].global_id[0], last, "has size nan");
  }
  // A non-positive tensor on the last process.
  {
    std::vector<Metric<3> > M = values_of_part(part, whole_metrics<3>(n, false));
    if(rank == last)
      M[1] = -M[1];
    auto map = boost::make_iterator_property_map(M.begin(), boost::typed_identity_property_map<std::size_t>());
    expect_collective_error([&] { MG::grade_metric_field(part.mesh, map, np); }, M, "metrics",
                            parts[std::size_t(last)].global_id[1], last, "positive");
  }
  // A repeated id on the last process.
  {
    std::vector<std::uint64_t> repeated = part.global_id;
    if(rank == last)
      repeated[1] = repeated[0];
    std::vector<double> h = input;
    auto map = boost::make_iterator_property_map(h.begin(), boost::typed_identity_property_map<std::size_t>());
    auto bad_ids = boost::make_iterator_property_map(repeated.begin(),
                                                     boost::typed_identity_property_map<std::size_t>());
    expect_collective_error(
      [&] {
        MG::grade_size_field(part.mesh, map, MG::parameters::communicator(world()).vertex_global_id_map(bad_ids));
      },
      h, "vertex_global_id_map", parts[std::size_t(last)].global_id[0], last, "same global id");
  }
  // A missing id on process 0: the id map throws for its vertex 2.
  {
    const auto throwing = boost::make_function_property_map<std::size_t, std::uint64_t>([&](std::size_t v) {
      if(rank == 0 && v == 2)
        throw std::out_of_range("no id for this vertex");
      return part.global_id[v];
    });
    std::vector<double> h = input;
    auto map = boost::make_iterator_property_map(h.begin(), boost::typed_identity_property_map<std::size_t>());
    bool thrown = false;
    try {
      MG::grade_size_field(part.mesh, map, MG::parameters::communicator(world()).vertex_global_id_map(throwing));
    } catch(const MG::Invalid_input_error& e) {
      thrown = e.parameter() == "vertex_global_id_map" &&
               std::string(e.what()).find("no global id") != std::string::npos &&
               std::string(e.what()).find("process 0 of") != std::string::npos;
    }
    CHECK(on_every_process(thrown));
    CHECK(h == input);
  }
  // A ratio that differs on one process.
  if(p > 1) {
    std::vector<double> h = input;
    auto map = boost::make_iterator_property_map(h.begin(), boost::typed_identity_property_map<std::size_t>());
    bool thrown = false;
    try {
      MG::grade_size_field(part.mesh, map, np.gradation_ratio(rank == last ? 1.6 : 1.5));
    } catch(const MG::Invalid_input_error& e) {
      thrown = e.parameter() == "gradation_ratio" && std::string(e.what()).find("differs") != std::string::npos;
    }
    CHECK(on_every_process(thrown));
    CHECK(h == input);
  }
  // Copies that differ: process 0 changes the size of a vertex it shares with process 1.
  if(p > 1) {
    std::uint64_t shared = std::uint64_t(-1);
    for(const std::uint64_t a : parts[0].global_id)
      if(std::binary_search(parts[1].global_id.begin(), parts[1].global_id.end(), a)) {
        shared = a;
        break;
      }
    CHECK(shared != std::uint64_t(-1));
    std::vector<double> h = input;
    if(rank == 0)
      for(std::size_t i = 0; i < h.size(); ++i)
        if(part.global_id[i] == shared)
          h[i] *= 2;
    auto map = boost::make_iterator_property_map(h.begin(), boost::typed_identity_property_map<std::size_t>());
    expect_collective_error([&] { MG::grade_size_field(part.mesh, map, np); }, h, "sizes", shared, 0, "differ");
  }
}

int main(int argc, char** argv)
{
  boost::mpi::environment env(argc, argv);
  // One report, from process 0; failures are printed by every process.
  std::ostringstream quiet;
  std::streambuf* out = std::cout.rdbuf();
  if(world().rank() != 0)
    std::cout.rdbuf(quiet.rdbuf());
  const int status = test_harness::run_all(argc, argv);
  std::cout.rdbuf(out);
  // Every process agrees on the outcome, so that mpiexec's status is the test's.
  return boost::mpi::all_reduce(world(), status, boost::mpi::maximum<int>());
}
