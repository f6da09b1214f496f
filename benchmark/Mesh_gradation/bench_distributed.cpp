// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Distributed grading: exchange rounds, bytes exchanged and time, for P
// processes (run it under mpiexec -n P; run_distributed_benchmark.sh runs
// P = 1, 2, 4).
//
// Meshes: a structured cube of N^3 cells ((N+1)^3 vertices; each vertex joined
// to its 7 forward neighbours), cut into P slabs of planes that share their
// boundary plane, each process building its slab only; or an edge list file
// (edge_list_mesh.h; bench_traversal's cache of the Mesh_3 elephant), cut
// along a Hilbert order of the vertices, each edge going to the part of its
// end with the smaller id.
//
// Fields, functions of the global id (copies agree): `sizes` random in
// [0.01, 0.11]; `feature` 0.001 at vertex 0, 1 elsewhere (every shortest path
// starts at one corner, so it crosses every slab); `ellipsoids` random rotated
// ellipsoids (random_fields.h's distribution).
//
// Usage: mpiexec -n P bench_distributed (--cube N | --edges FILE) --field sizes|feature|ellipsoids
//                                       [--repeats R]
// Prints, from process 0, one line per repeat and the medians: the wall time
// of the call (the slowest process) and the processor time of the busiest
// process (the wall time it would take with a core per process, on a machine
// shared with other work), the rounds, the bytes per round, and the extra
// copies (vertices held by several processes, counted once per extra process).

#include <CGAL/Mesh_gradation.h>
#include <CGAL/Mesh_gradation/distributed.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Spatial_sort_traits_adapter_3.h>
#include <CGAL/hilbert_sort.h>

#include <boost/mpi.hpp>
#include <boost/property_map/property_map.hpp>

#include "command_line.h"
#include "edge_list_mesh.h"

#include <algorithm>
#include <ctime>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <numeric>
#include <random>
#include <string>
#include <vector>

namespace MG = CGAL::Mesh_gradation;

namespace {

struct Part
{
  Edge_list_mesh mesh;
  std::vector<std::uint64_t> global_id;
};

// Planes [k0, k1] of the cube; the edges that start in planes [k0, k1), and
// in plane k1 too for the last slab.
Part cube_slab(int n, int rank, int processes)
{
  const int k0 = rank * n / processes, k1 = (rank + 1) * n / processes;
  const auto id = [n](int i, int j, int k) { return std::uint64_t((std::int64_t(k) * (n + 1) + j) * (n + 1) + i); };
  Part p;
  for(int k = k0; k <= k1; ++k)
    for(int j = 0; j <= n; ++j)
      for(int i = 0; i <= n; ++i) {
        p.mesh.points.emplace_back(double(i) / n, double(j) / n, double(k) / n);
        p.global_id.push_back(id(i, j, k));
      }
  const auto local = [&](int i, int j, int k) { return std::uint32_t(id(i, j, k) - id(0, 0, k0)); };
  const int last = rank == processes - 1 ? k1 : k1 - 1;
  for(int k = k0; k <= last; ++k)
    for(int j = 0; j <= n; ++j)
      for(int i = 0; i <= n; ++i)
        for(int d = 1; d < 8; ++d) {
          const int a = i + (d & 1), b = j + ((d >> 1) & 1), c = k + ((d >> 2) & 1);
          if(a <= n && b <= n && c <= n && c <= k1)
            p.mesh.edges.emplace_back(local(i, j, k), local(a, b, c));
        }
  return p;
}

// The whole edge list, cut along a Hilbert order of its vertices.
Part edge_list_part(const Edge_list_mesh& whole, int rank, int processes)
{
  typedef CGAL::Simple_cartesian<double> K;
  const std::size_t n = whole.points.size();
  std::vector<K::Point_3> points;
  for(const auto& q : whole.points)
    points.emplace_back(q.x(), q.y(), q.z());
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t(0));
  typedef boost::iterator_property_map<const K::Point_3*, boost::typed_identity_property_map<std::size_t> > Map;
  CGAL::hilbert_sort(order.begin(), order.end(), CGAL::Spatial_sort_traits_adapter_3<K, Map>(Map(points.data())));
  std::vector<int> part_of(n);
  for(std::size_t k = 0; k < n; ++k)
    part_of[order[k]] = int(k * std::size_t(processes) / n);
  std::vector<std::uint32_t> local(n, std::uint32_t(-1));
  Part p;
  const auto add = [&](std::uint32_t v) {
    if(local[v] == std::uint32_t(-1)) {
      local[v] = 0;
    }
  };
  std::vector<std::pair<std::uint32_t, std::uint32_t> > mine;
  for(const auto& e : whole.edges)
    if(part_of[std::min(e.first, e.second)] == rank) {
      mine.push_back(e);
      add(e.first);
      add(e.second);
    }
  for(std::size_t v = 0; v < n; ++v)
    if(part_of[v] == rank)
      add(std::uint32_t(v));
  for(std::size_t v = 0; v < n; ++v)
    if(local[v] == 0) {
      local[v] = std::uint32_t(p.mesh.points.size());
      p.mesh.points.push_back(whole.points[v]);
      p.global_id.push_back(v);
    }
  for(const auto& e : mine)
    p.mesh.edges.emplace_back(local[e.first], local[e.second]);
  return p;
}

double uniform_of(std::uint64_t id, std::uint64_t salt)
{
  std::mt19937_64 rng(id * 0x9e3779b97f4a7c15ull + salt);
  return std::uniform_real_distribution<double>(0, 1)(rng);
}

Eigen::Matrix3d ellipsoid_of(std::uint64_t id)
{
  std::mt19937_64 rng(id + 12345);
  std::uniform_real_distribution<double> uniform(0, 1);
  std::normal_distribution<double> gaussian;
  const double h = 0.01 + 0.1 * uniform(rng);
  const double a = uniform(rng), b = uniform(rng);
  const Eigen::Vector3d size(h, h * (1 + 4 * a), h * (1 + 20 * b));
  const double qw = gaussian(rng), qx = gaussian(rng), qy = gaussian(rng), qz = gaussian(rng);
  const Eigen::Matrix3d R = Eigen::Quaterniond(qw, qx, qy, qz).normalized().toRotationMatrix();
  const Eigen::Matrix3d S = R * size.cwiseProduct(size).cwiseInverse().asDiagonal() * R.transpose();
  return 0.5 * (S + S.transpose());
}

} // namespace

int main(int argc, char** argv)
{
  boost::mpi::environment env(argc, argv);
  boost::mpi::communicator world;
  int cube = 0, repeats = 3;
  std::string edges_file, field;
  measurement::Command_line line(argc, argv,
                                 "(--cube N | --edges FILE) --field sizes|feature|ellipsoids [--repeats R]");
  line.option("--cube", cube)
    .option("--edges", edges_file)
    .choice("--field", field, {"sizes", "feature", "ellipsoids"})
    .option("--repeats", repeats)
    .parse()
    .require((cube > 0) != !edges_file.empty(), "give --cube N (N > 0) or --edges FILE")
    .require(!field.empty(), "give --field")
    .require(repeats >= 1, "--repeats must be >= 1");

  Part part;
  if(cube > 0) {
    part = cube_slab(cube, world.rank(), world.size());
  } else {
    Edge_list_mesh whole;
    if(!load_edge_list(whole, edges_file)) {
      std::cerr << "bench_distributed: cannot read " << edges_file << "\n";
      return 1;
    }
    part = edge_list_part(whole, world.rank(), world.size());
  }
  const std::size_t n = part.mesh.points.size();
  const boost::typed_identity_property_map<std::size_t> index;
  const auto ids = boost::make_iterator_property_map(part.global_id.begin(), index);
  const auto np = MG::parameters::gradation_ratio(1.5).communicator(world).vertex_global_id_map(ids);

  std::vector<double> seconds, cpu_seconds;
  MG::Gradation_report report;
  for(int r = 0; r < repeats; ++r) {
    std::vector<double> h;
    std::vector<Eigen::Matrix3d> M;
    for(std::size_t i = 0; i < n; ++i) {
      const std::uint64_t id = part.global_id[i];
      if(field == "sizes")
        h.push_back(0.01 + 0.1 * uniform_of(id, 1));
      else if(field == "feature")
        h.push_back(id == 0 ? 0.001 : 1.);
      else
        M.push_back(ellipsoid_of(id));
    }
    world.barrier();
    const double start = MPI_Wtime();
    const std::clock_t cpu_start = std::clock();
    if(field == "ellipsoids")
      report = MG::grade_metric_field(part.mesh, boost::make_iterator_property_map(M.begin(), index), np);
    else
      report = MG::grade_size_field(part.mesh, boost::make_iterator_property_map(h.begin(), index), np);
    const double mine = MPI_Wtime() - start;
    const double my_cpu = double(std::clock() - cpu_start) / CLOCKS_PER_SEC;
    double slowest = 0, slowest_cpu = 0;
    boost::mpi::reduce(world, mine, slowest, boost::mpi::maximum<double>(), 0);
    boost::mpi::reduce(world, my_cpu, slowest_cpu, boost::mpi::maximum<double>(), 0);
    seconds.push_back(slowest);
    cpu_seconds.push_back(slowest_cpu);
    const std::uint64_t local_vertices = n;
    std::uint64_t held = 0;
    boost::mpi::reduce(world, local_vertices, held, std::plus<std::uint64_t>(), 0);
    if(world.rank() == 0)
      std::cout << "P " << world.size() << " field " << field << " repeat " << r << ": " << slowest << " s, "
                << slowest_cpu << " s of processor time on the busiest process, "
                << report.exchange_rounds << " rounds, "
                << double(report.exchanged_bytes) / double(report.exchange_rounds) << " bytes per round, "
                << held - report.number_of_vertices << " extra copies, "
                << double(report.edge_visits) / double(report.number_of_edges) << " visits per edge, "
                << report.number_of_vertices << " vertices, " << report.number_of_edges << " edges"
                << (report.converged ? "" : ", NOT converged") << "\n";
  }
  std::sort(seconds.begin(), seconds.end());
  std::sort(cpu_seconds.begin(), cpu_seconds.end());
  if(world.rank() == 0)
    std::cout << "median P " << world.size() << " field " << field << ": " << seconds[seconds.size() / 2]
              << " s wall, " << cpu_seconds[cpu_seconds.size() / 2] << " s of processor time on the busiest process\n";
  return 0;
}
