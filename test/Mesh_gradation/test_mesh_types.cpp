// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// grade_size_field on every supported mesh family, each through the one
// generic code path, compared with a brute-force reference built from the
// mesh's own API (its own edge enumeration and a std::map numbering).

#include "test_harness.h"

#include <CGAL/Mesh_gradation.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/Linear_cell_complex_for_combinatorial_map.h>
#include <CGAL/boost/graph/graph_traits_Linear_cell_complex_for_combinatorial_map.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/graph_traits_Delaunay_triangulation_2.h>
#include <CGAL/boost/graph/graph_traits_Constrained_Delaunay_triangulation_2.h>
#include <CGAL/boost/graph/graph_traits_Regular_triangulation_2.h>
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Regular_triangulation_2.h>
#include <CGAL/Triangulation_3.h>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Regular_triangulation_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Labeled_mesh_domain_3.h>
#include <CGAL/make_mesh_3.h>

#include <boost/graph/adjacency_list.hpp>
#include <boost/property_map/property_map.hpp>

#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <random>
#include <string>
#include <vector>

namespace MG = CGAL::Mesh_gradation;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_2 Point_2;
typedef K::Point_3 Point_3;

namespace {

const double gamma0 = 1.8;

std::array<double, 3> xyz(const Point_2& p) { return {p.x(), p.y(), 0.}; }
std::array<double, 3> xyz(const Point_3& p) { return {p.x(), p.y(), p.z()}; }
std::array<double, 3> xyz(const K::Weighted_point_2& p) { return xyz(p.point()); }
std::array<double, 3> xyz(const K::Weighted_point_3& p) { return xyz(p.point()); }

double distance(const std::array<double, 3>& a, const std::array<double, 3>& b)
{
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

// A random size per vertex, with a few very small ones so that much changes.
double initial_size(std::mt19937& rng)
{
  std::uniform_real_distribution<double> u(0, 1);
  return u(rng) < 0.05 ? 0.001 + 0.01 * u(rng) : 0.2 + u(rng);
}

// Reference: Bellman-Ford on the mesh's own vertex and edge enumeration.
template <class Descriptor, class Point_of>
std::map<Descriptor, double> reference_grading(const std::vector<Descriptor>& vertices,
                                               const std::vector<std::pair<Descriptor, Descriptor> >& edges,
                                               Point_of point_of, std::map<Descriptor, double> h)
{
  const double beta = std::log(gamma0);
  for(bool changed = true; changed;) {
    changed = false;
    for(const auto& e : edges) {
      const double L = distance(xyz(point_of(e.first)), xyz(point_of(e.second)));
      double& a = h[e.first];
      double& b = h[e.second];
      if(b + L * beta < a) { a = b + L * beta; changed = true; }
      if(a + L * beta < b) { b = a + L * beta; changed = true; }
    }
  }
  (void)vertices;
  return h;
}

// Grades with an associative map and compares with the reference.
template <class Graph, class Descriptor, class Point_of, class NP>
void check_against_reference(const Graph& g, const std::vector<Descriptor>& vertices,
                             const std::vector<std::pair<Descriptor, Descriptor> >& edges,
                             Point_of point_of, const NP& np, std::size_t expected_vertices)
{
  std::mt19937 rng(42);
  std::map<Descriptor, double> h0;
  for(const Descriptor& v : vertices)
    h0[v] = initial_size(rng);
  const auto expected = reference_grading(vertices, edges, point_of, h0);

  std::map<Descriptor, double> h = h0;
  const MG::Gradation_report r = MG::grade_size_field(g, boost::make_assoc_property_map(h), np);
  CHECK(r.converged);
  CHECK(r.number_of_vertices == expected_vertices);
  CHECK(r.number_of_vertices == vertices.size());
  CHECK(r.number_of_edges == edges.size()); // each edge once, whatever the traits report
  std::size_t modified = 0, mismatches = 0;
  for(const Descriptor& v : vertices) {
    if(std::abs(h[v] - expected.at(v)) > 1e-12 * expected.at(v))
      ++mismatches;
    modified += h[v] < h0[v];
  }
  CHECK(mismatches == 0);
  CHECK(modified > vertices.size() / 10); // the field really was steep
  CHECK(r.modified_vertices == modified);
}

template <class Graph>
void check_bgl_graph(const Graph& g, std::size_t expected_vertices)
{
  typedef typename boost::graph_traits<Graph>::vertex_descriptor vertex_descriptor;
  std::vector<vertex_descriptor> vs(vertices(g).begin(), vertices(g).end());
  std::vector<std::pair<vertex_descriptor, vertex_descriptor> > es;
  for(auto e : edges(g))
    es.emplace_back(source(e, g), target(e, g));
  const auto vpm = get(CGAL::vertex_point, g);
  check_against_reference(g, vs, es, [&](vertex_descriptor v) { return get(vpm, v); },
                          MG::parameters::gradation_ratio(gamma0), expected_vertices);
}

template <class Triangulation>
void check_triangulation_3(const Triangulation& tr, std::size_t expected_vertices)
{
  typedef typename Triangulation::Vertex_handle Vertex_handle;
  std::vector<Vertex_handle> vs;
  for(Vertex_handle v : tr.finite_vertex_handles())
    vs.push_back(v);
  std::vector<std::pair<Vertex_handle, Vertex_handle> > es;
  for(const auto& e : tr.finite_edges())
    es.emplace_back(e.first->vertex(e.second), e.first->vertex(e.third));
  check_against_reference(tr, vs, es, [](Vertex_handle v) { return v->point(); },
                          MG::parameters::gradation_ratio(gamma0), expected_vertices);
}

std::vector<Point_3> random_points_3(int n, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Point_3> pts;
  for(int i = 0; i < n; ++i)
    pts.emplace_back(u(rng), u(rng), u(rng));
  return pts;
}

std::vector<Point_2> random_points_2(int n, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Point_2> pts;
  for(int i = 0; i < n; ++i)
    pts.emplace_back(u(rng), u(rng));
  return pts;
}

const std::string sphere_file = std::string(MESH_GRADATION_DATA_DIR) + "/sphere966.off";

} // namespace

TEST_CASE("Surface_mesh, including one with removed vertices")
{
  CGAL::Surface_mesh<Point_3> sm;
  CHECK(CGAL::IO::read_polygon_mesh(sphere_file, sm));
  CHECK(num_vertices(sm) == 926);
  check_bgl_graph(sm, 926);
  // Garbage: indices beyond the live count.
  CGAL::Euler::remove_center_vertex(halfedge(*std::next(vertices(sm).begin(), 10), sm), sm);
  CHECK(sm.has_garbage());
  check_bgl_graph(sm, 925);
  // A Surface_mesh property map works as the size map.
  auto size = sm.add_property_map<CGAL::Surface_mesh<Point_3>::Vertex_index, double>("v:size", 1.).first;
  size[*vertices(sm).begin()] = 0.01;
  const auto r = MG::grade_size_field(sm, size, MG::parameters::gradation_ratio(gamma0));
  CHECK(r.modified_vertices > 0);
  CHECK(size[*vertices(sm).begin()] == 0.01);
}

TEST_CASE("Polyhedron_3")
{
  CGAL::Polyhedron_3<K> poly;
  CHECK(CGAL::IO::read_polygon_mesh(sphere_file, poly));
  check_bgl_graph(poly, 926);
}

TEST_CASE("Linear_cell_complex_for_combinatorial_map")
{
  typedef CGAL::Linear_cell_complex_traits<3, K> Traits;
  CGAL::Linear_cell_complex_for_combinatorial_map<2, 3, Traits, CGAL::Linear_cell_complex_bgl_min_items> lcc;
  CHECK(CGAL::IO::read_polygon_mesh(sphere_file, lcc));
  check_bgl_graph(lcc, 926);
}

TEST_CASE("Delaunay, constrained Delaunay and regular triangulations in 2D")
{
  const auto pts = random_points_2(500, 1);
  CGAL::Delaunay_triangulation_2<K> dt(pts.begin(), pts.end());
  check_bgl_graph(dt, 500);

  CGAL::Constrained_Delaunay_triangulation_2<K> cdt;
  cdt.insert(pts.begin(), pts.end());
  cdt.insert_constraint(Point_2(0.1, 0.1), Point_2(0.9, 0.8));
  check_bgl_graph(cdt, cdt.number_of_vertices());

  std::vector<K::Weighted_point_2> wpts;
  for(const Point_2& p : pts)
    wpts.emplace_back(p, 0.0001);
  CGAL::Regular_triangulation_2<K> rt(wpts.begin(), wpts.end());
  check_bgl_graph(rt, rt.number_of_vertices());
}

TEST_CASE("boost::adjacency_list with listS vertices and a user point map")
{
  typedef boost::adjacency_list<boost::listS, boost::listS, boost::undirectedS> Graph;
  typedef boost::graph_traits<Graph>::vertex_descriptor vertex_descriptor;
  CGAL::Delaunay_triangulation_2<K> dt;
  const auto pts = random_points_2(300, 2);
  dt.insert(pts.begin(), pts.end());
  Graph g;
  std::map<CGAL::Delaunay_triangulation_2<K>::Vertex_handle, vertex_descriptor> to_graph;
  std::map<vertex_descriptor, Point_2> point;
  for(auto v : dt.finite_vertex_handles()) {
    to_graph[v] = boost::add_vertex(g);
    point[to_graph[v]] = v->point();
  }
  std::vector<std::pair<vertex_descriptor, vertex_descriptor> > es;
  for(auto e : dt.finite_edges()) {
    const auto a = to_graph[e.first->vertex(dt.cw(e.second))], b = to_graph[e.first->vertex(dt.ccw(e.second))];
    boost::add_edge(a, b, g);
    es.emplace_back(a, b);
  }
  std::vector<vertex_descriptor> vs(vertices(g).first, vertices(g).second);
  check_against_reference(g, vs, es, [&](vertex_descriptor v) { return point.at(v); },
                          MG::parameters::gradation_ratio(gamma0).vertex_point_map(boost::make_assoc_property_map(point)),
                          300);
}

TEST_CASE("Triangulation_3, Delaunay_triangulation_3, Regular_triangulation_3")
{
  const auto pts = random_points_3(800, 3);
  CGAL::Triangulation_3<K> t(pts.begin(), pts.end());
  check_triangulation_3(t, 800);
  CGAL::Delaunay_triangulation_3<K> dt(pts.begin(), pts.end());
  check_triangulation_3(dt, 800);
  std::vector<K::Weighted_point_3> wpts;
  for(const Point_3& p : pts)
    wpts.emplace_back(p, 0.);
  CGAL::Regular_triangulation_3<K> rt(wpts.begin(), wpts.end());
  check_triangulation_3(rt, rt.number_of_vertices());
}

namespace {
typedef CGAL::Triangulation_vertex_base_with_info_3<double, K> Vb;
typedef CGAL::Triangulation_data_structure_3<Vb, CGAL::Delaunay_triangulation_cell_base_3<K> > Tds;
typedef CGAL::Delaunay_triangulation_3<K, Tds> Dt;

// A read-write map on the vertices' info(), as users of Triangulation_vertex_base_with_info_3 write.
struct Info_map
{
  typedef Dt::Vertex_handle key_type;
  typedef double value_type;
  typedef double& reference;
  typedef boost::read_write_property_map_tag category;
  friend double get(Info_map, key_type v) { return v->info(); }
  friend void put(Info_map, key_type v, double x) { v->info() = x; }
};
} // namespace

TEST_CASE("degenerate 3D triangulations: coplanar points (dimension 2), collinear (1), one vertex")
{
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Point_3> plane, line;
  for(int i = 0; i < 300; ++i) {
    plane.emplace_back(u(rng), u(rng), 0.5);
    line.emplace_back(u(rng), 0.25, 0.75);
  }
  CGAL::Delaunay_triangulation_3<K> flat(plane.begin(), plane.end()), thin(line.begin(), line.end());
  CHECK(flat.dimension() == 2 && thin.dimension() == 1);
  check_triangulation_3(flat, 300);
  check_triangulation_3(thin, 300);
  CGAL::Delaunay_triangulation_3<K> single;
  const auto v = single.insert(Point_3(1, 2, 3));
  std::map<CGAL::Delaunay_triangulation_3<K>::Vertex_handle, double> h{{v, 0.5}};
  const auto r = MG::grade_size_field(single, boost::make_assoc_property_map(h));
  CHECK(r.number_of_vertices == 1 && r.number_of_edges == 0 && h[v] == 0.5);
}

TEST_CASE("Delaunay_triangulation_3: vertex info as the size map; two builds agree")
{
  auto pts = random_points_3(1000, 4);
  Dt a(pts.begin(), pts.end());
  std::reverse(pts.begin(), pts.end());
  Dt b;
  for(const Point_3& p : pts) // one by one, another memory layout
    b.insert(p);
  auto field = [](const Point_3& p) { return 0.01 + 4 * std::abs(p.x() - 0.5) * std::abs(p.y() - 0.3); };
  for(Dt* t : {&a, &b})
    for(auto v : t->finite_vertex_handles())
      v->info() = field(v->point());
  MG::grade_size_field(a, Info_map(), MG::parameters::gradation_ratio(1.3));
  MG::grade_size_field(b, Info_map(), MG::parameters::gradation_ratio(1.3));
  std::map<Point_3, double> from_a;
  for(auto v : a.finite_vertex_handles())
    from_a[v->point()] = v->info();
  std::size_t differ = 0, changed = 0;
  for(auto v : b.finite_vertex_handles()) {
    differ += from_a.at(v->point()) != v->info();
    changed += v->info() != field(v->point());
  }
  CHECK(differ == 0);
  CHECK(changed > 100);
}

TEST_CASE("Mesh_complex_3_in_triangulation_3 from Mesh_3 (the complex and its triangulation)")
{
  typedef CGAL::Labeled_mesh_domain_3<K> Mesh_domain;
  typedef CGAL::Mesh_triangulation_3<Mesh_domain>::type Tr;
  typedef CGAL::Mesh_complex_3_in_triangulation_3<Tr> C3t3;
  typedef CGAL::Mesh_criteria_3<Tr> Mesh_criteria;
  auto sphere = [](const Point_3& p) { return CGAL::squared_distance(p, Point_3(CGAL::ORIGIN)) - 1.; };
  Mesh_domain domain = Mesh_domain::create_implicit_mesh_domain(sphere, K::Sphere_3(CGAL::ORIGIN, 4.));
  namespace P = CGAL::parameters;
  Mesh_criteria criteria(P::facet_angle = 25, P::facet_size = 0.3, P::facet_distance = 0.05,
                         P::cell_radius_edge_ratio = 3, P::cell_size = 0.3);
  const C3t3 c3t3 = CGAL::make_mesh_3<C3t3>(domain, criteria, P::no_perturb(), P::no_exude());
  const Tr& tr = c3t3.triangulation();
  static_assert(MG::internal::Has_edge_parts<MG::Gradation_graph_traits<C3t3>, C3t3>::value,
                "a complex lists its triangulation's edges in parts");
  CHECK(tr.number_of_vertices() > 100);
  check_triangulation_3(tr, tr.number_of_vertices());

  // The complex itself is accepted and grades its triangulation.
  std::map<Tr::Vertex_handle, double> h1, h2;
  std::mt19937 rng(7);
  for(auto v : tr.finite_vertex_handles())
    h1[v] = h2[v] = initial_size(rng);
  MG::grade_size_field(c3t3, boost::make_assoc_property_map(h1), MG::parameters::gradation_ratio(gamma0));
  MG::grade_size_field(tr, boost::make_assoc_property_map(h2), MG::parameters::gradation_ratio(gamma0));
  CHECK(h1 == h2);
}

TEST_CASE("vertices found by address: runs of any length, pages shared by many, strays and repeats")
{
  // 40-byte elements, a triangulation vertex's size: runs of 1 to 300
  // elements with gaps, so that some pages hold one run and some a dozen,
  // inserted block after block from the last (the table sorts them).
  struct Element
  {
    double x[5];
  };
  std::vector<Element> storage(30000);
  std::vector<std::uint32_t> expected(storage.size(), MG::internal::no_number);
  std::vector<std::pair<std::size_t, std::size_t> > runs; // [begin, end)
  std::mt19937 rng(3);
  for(std::size_t i = 1; i < storage.size();) {
    const std::size_t length = rng() % 3 == 0 ? 1 + rng() % 3 : 1 + rng() % 300;
    runs.emplace_back(i, (std::min)(storage.size(), i + length));
    i += length + 1 + rng() % 2; // a gap of one or two elements
  }
  MG::internal::Address_numbering<Element> numbering;
  std::uint32_t number = 0;
  for(auto r = runs.rbegin(); r != runs.rend(); ++r)
    for(std::size_t i = r->first; i < r->second; ++i) {
      numbering.insert(&storage[i], number);
      expected[i] = number++;
    }
  CHECK(numbering.finish() == MG::internal::no_number);
  std::size_t wrong = 0;
  for(std::size_t i = 0; i < storage.size(); ++i) {
    wrong += numbering.find(&storage[i]) != expected[i];
    // Inside an element, not at its start: not an element.
    const char* inside = reinterpret_cast<const char*>(&storage[i]) + 8;
    wrong += numbering.find(reinterpret_cast<const Element*>(inside)) != MG::internal::no_number;
  }
  const Element outside[2] = {};
  CHECK(wrong == 0 && number > 20000 && numbering.find(&outside[1]) == MG::internal::no_number);
  // An element listed twice (a second run inside the first): its second number.
  MG::internal::Address_numbering<Element> twice;
  for(std::uint32_t i = 0; i < 3; ++i)
    twice.insert(&storage[5 + i], i);
  twice.insert(&storage[6], 3);
  CHECK(twice.finish() == 3);
  MG::internal::Address_numbering<Element> empty;
  CHECK(empty.finish() == MG::internal::no_number && empty.find(&storage[0]) == MG::internal::no_number);
}

TEST_MAIN()
