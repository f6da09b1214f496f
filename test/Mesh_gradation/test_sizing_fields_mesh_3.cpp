// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Mesh_3 meshing a sphere with a Graded_sizing_field_3, sequential or (with
// MESH_GRADATION_TEST_PARALLEL_MESH_3) with Parallel_tag: its edges follow the
// graded sizes. (Apart from the field's own tests, test_sizing_fields.cpp:
// Mesh_3 makes these the heavier translation units.)

#include "test_harness.h"

#include <CGAL/Mesh_gradation.h>
#include <CGAL/Mesh_gradation/Graded_sizing_field_3.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Labeled_mesh_domain_3.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/make_mesh_3.h>

#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <thread>
#include <type_traits>
#include <utility>
#include <vector>

namespace MG = CGAL::Mesh_gradation;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point_3;
typedef MG::Graded_sizing_field_3<K> Sizing_field;

namespace {

// Sizes small near the pole (1, 0, 0) and large elsewhere: steeper than ln(1.5) = 0.405.
double steep_size(const Point_3& p)
{
  return 0.03 + 0.8 * std::sqrt(CGAL::squared_distance(p, Point_3(1, 0, 0)));
}

} // namespace

namespace {

// Forwards Mesh_3's queries to a graded field and records which threads asked.
struct Thread_recording_field
{
  typedef double FT;
  const Sizing_field* field;
  std::shared_ptr<std::mutex> mutex = std::make_shared<std::mutex>();
  std::shared_ptr<std::set<std::thread::id>> threads = std::make_shared<std::set<std::thread::id>>();

  template <class Index>
  double operator()(const Point_3& p, int dimension, const Index& index) const
  {
    {
      std::lock_guard<std::mutex> lock(*mutex);
      threads->insert(std::this_thread::get_id());
    }
    return (*field)(p, dimension, index);
  }
};

// Meshes the unit sphere with a graded field and checks that the edges follow
// the graded sizes; with Parallel_tag, Mesh_3 queries the field from TBB's threads.
template <class Concurrency_tag>
void mesh_sphere_with_graded_field()
{
  typedef CGAL::Labeled_mesh_domain_3<K> Domain;
  typedef typename CGAL::Mesh_triangulation_3<Domain, CGAL::Default, Concurrency_tag>::type Tr;
  typedef CGAL::Mesh_complex_3_in_triangulation_3<Tr> C3t3;
  typedef CGAL::Mesh_criteria_3<Tr> Criteria;
  namespace P = CGAL::parameters;
  const auto sphere = [](const Point_3& p) { return p.x() * p.x() + p.y() * p.y() + p.z() * p.z() - 1; };
  const Domain domain = Domain::create_implicit_mesh_domain(sphere, K::Sphere_3(CGAL::ORIGIN, 4.),
                                                            P::relative_error_bound = 1e-6);
  MG::Adaptive_sampling sampling;
  sampling.cells_per_side = 8;
  sampling.maximum_depth = 3;
  const Sizing_field field = MG::make_graded_sizing_field_3<K>(CGAL::Bbox_3(-1.1, -1.1, -1.1, 1.1, 1.1, 1.1),
                                                               steep_size, MG::parameters::gradation_ratio(1.5), sampling);
  const Thread_recording_field recording{&field};
  const Criteria criteria(P::facet_angle = 25, P::facet_size = recording, P::facet_distance = 0.02,
                          P::cell_radius_edge_ratio = 3, P::cell_size = recording);
  CGAL::get_default_random() = CGAL::Random(0);
  const C3t3 c3t3 = CGAL::make_mesh_3<C3t3>(domain, criteria, P::no_perturb(), P::no_exude());
  CHECK(c3t3.number_of_cells_in_complex() > 500);
  // Mesh_3 bounds the circumradius R of every cell by the size at its
  // circumcenter, so an edge is at most 2R; the graded size changes by at most
  // R ln(gamma0) from there to the edge's midpoint, so L / h(midpoint) <= 2 / (1 - ln 1.5) = 3.4.
  double ratio_near = 0, ratio_far = 0, length_near = 0, length_far = 0, largest_ratio = 0;
  std::size_t n_near = 0, n_far = 0;
  const Tr& tr = c3t3.triangulation();
  for(auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c)
    for(int i = 0; i < 4; ++i)
      for(int j = i + 1; j < 4; ++j) {
        const Point_3 a = tr.point(c, i).point();
        const Point_3 b = tr.point(c, j).point();
        const Point_3 m = CGAL::midpoint(a, b);
        const double L = std::sqrt(CGAL::squared_distance(a, b));
        const double h = field(m);
        const double d = std::sqrt(CGAL::squared_distance(m, Point_3(1, 0, 0)));
        largest_ratio = std::max(largest_ratio, L / h);
        if(d < 0.3) {
          ratio_near += L / h;
          length_near += L;
          ++n_near;
        } else if(d > 1.2) {
          ratio_far += L / h;
          length_far += L;
          ++n_far;
        }
      }
  ratio_near /= double(n_near), ratio_far /= double(n_far);
  length_near /= double(n_near), length_far /= double(n_far);
  std::cout << "  " << recording.threads->size() << " thread(s) queried the field; "
            << c3t3.number_of_cells_in_complex() << " cells; edge length / graded size: mean " << ratio_near
            << " near the pole, " << ratio_far << " far from it, largest " << largest_ratio << "; mean lengths "
            << length_near << ", " << length_far << "\n";
  CHECK(largest_ratio < 2 / (1 - std::log(1.5)));
  // The edges follow the size: the same ratio band near and far, while the
  // lengths differ several times.
  CHECK(ratio_near > 0.5 && ratio_near < 1.7);
  CHECK(ratio_far > 0.5 && ratio_far < 1.7);
  CHECK(length_far > 3 * length_near);
  // The second way to build a background: the function at the vertices of this first mesh.
  const Sizing_field from_mesh = MG::make_graded_sizing_field_3(c3t3, steep_size, MG::parameters::gradation_ratio(1.5));
  CHECK(from_mesh.background().number_of_vertices() == tr.number_of_vertices());
  std::size_t coarser = 0;
  for(auto v : from_mesh.background().finite_vertex_handles())
    coarser += v->info() > steep_size(v->point());
  CHECK(coarser == 0 && from_mesh.report().modified_vertices > 0);

  // With Parallel_tag, a parallel snapshot walks Mesh_3's concurrent
  // containers from both ends (the traits' edge parts): every vertex keeps
  // the serial snapshot's neighbours. (The parallel grading of a snapshot is
  // tested in test_parallel; this file is already the slowest build of the
  // sanitizer pass: 15 minutes and 10 GB on a slow day.)
  if constexpr(std::is_same<Concurrency_tag, CGAL::Parallel_tag>::value) {
    const auto np = MG::parameters::gradation_ratio(1.2);
    typedef std::decay_t<decltype(np)> NP;
    const MG::internal::Graph_snapshot<C3t3, NP> serial(c3t3, np, "test");
    const MG::internal::Graph_snapshot<C3t3, NP, true> parallel(c3t3, np, "test");
    const auto neighbours = [](const auto& snapshot) {
      std::map<const void*, std::set<const void*> > rows;
      for(std::size_t i = 0; i < snapshot.number_of_vertices(); ++i)
        for(std::size_t a = snapshot.graph.row_begin[i]; a < snapshot.graph.row_begin[i + 1]; ++a)
          rows[&*snapshot.vertices[i]].insert(&*snapshot.vertices[snapshot.graph.arc_target[a]]);
      return rows;
    };
    CHECK(serial.graph.number_of_arcs() == 2 * tr.number_of_finite_edges() &&
          parallel.graph.number_of_arcs() == serial.graph.number_of_arcs() &&
          neighbours(parallel) == neighbours(serial));
  }
}

} // namespace

// One Mesh_3 instantiation per executable (test/CMakeLists.txt builds this
// file twice): both in one translation unit took 4.1 GB to compile.
#ifndef MESH_GRADATION_TEST_PARALLEL_MESH_3
TEST_CASE("Mesh_3 meshes a sphere with the graded field: edge lengths follow the graded sizes")
{
  mesh_sphere_with_graded_field<CGAL::Sequential_tag>();
}
#else
TEST_CASE("parallel Mesh_3 (Parallel_tag) queries the graded field from several threads: the same bounds hold")
{
  mesh_sphere_with_graded_field<CGAL::Parallel_tag>();
}
#endif

TEST_MAIN()
