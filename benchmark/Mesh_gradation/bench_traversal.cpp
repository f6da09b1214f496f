// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The general traversal of grade_metric_field (the fields that are not
// diagonal), through the public call, on three mesh families and three
// fields, for the seed law and the physical-space law, sequential or parallel.
//
// Meshes (--mesh, a comma-separated list):
//  - cube:N        the structured cube of examples/Mesh_gradation/structured_cube_mesh.h, (N+1)^3 vertices,
//  - delaunay:P    a Delaunay_triangulation_3 of P uniform random points in the unit cube,
//  - mesh3:F:S     a Mesh_3 mesh (sequential, so the same mesh each time) of the polyhedral
//                  domain in the .off file F, cell size S times its bounding box's diagonal.
// Each is copied into a plain edge list (edge_list_mesh.h; the cube in the order
// of its own traits), so that every call times the gradation on the same kind
// of input. With --cache DIR the Delaunay and Mesh_3 edge lists are saved in DIR
// and read back by later runs (a 1.3M-vertex Mesh_3 mesh takes minutes).
//
// Fields (--fields), on the points scaled to the unit cube:
//  - ex1rot      the seed's example 1 rotated by 30 degrees about (1, 1, 1): at x, the sizes
//                of example 1 at R^T (x - c) + c (c the centre), as the tensor R D R^T;
//  - ellipsoids  bench_parallel's random ellipsoids (sizes h, h(1 + 4a), h(1 + 20b),
//                h in [0.01, 0.11], random rotations), by vertex number;
//  - shell       a spherical boundary layer: centre c, radius 0.3, normal size
//                min(0.1, 0.002 + 2 |r - 0.3|) along the radial direction, 0.1 across.
// Laws (--laws): seed (the default law), physical (Physical_space_gradation_law).
// Threads (--threads): 1 is the Sequential_tag call; T > 1 the Parallel_tag call
// inside a tbb::task_arena of T threads; 1p the Parallel_tag call on one thread
// (its result should be the same as on T threads; the sequential one may differ).
//
// One line per case: median (min-max) of --runs calls, each on a fresh copy of
// the field, and the median of their processor times (all threads: on a shared
// machine it counts the work done, not the waiting); edge visits per edge; ns
// per visit (the whole call's processor time over its visits, so the snapshot
// is in it); modified vertices; converged; the peak memory beyond the input
// (VmHWM over the resident size just before the call, after malloc_trim, the
// largest over the runs) in bytes per vertex and per edge; and a 64-bit hash of
// the output tensors' bits, the same for every run, else "runs differ".
//
// Usage: bench_traversal [--mesh cube:40,delaunay:100000,mesh3:data/elephant.off:0.0022]
//                        [--fields ex1rot,ellipsoids,shell] [--laws seed,physical]
//                        [--threads 1,1p,2] [--gamma 1.5] [--runs 3] [--seed S] [--cache DIR]
//                        [--no-header]

#include "edge_list_mesh.h"
#include "command_line.h"
#include "measurement.h"
#include "mesh_3_of_polyhedron.h"
#include "random_fields.h"
#include "structured_cube_mesh.h"

#include <CGAL/Mesh_gradation.h>

#include <CGAL/Bbox_3.h>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <boost/property_map/property_map.hpp>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/task_arena.h>
#endif

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace MG = CGAL::Mesh_gradation;
typedef MG::Eigen_metric_kernel<double, 3> K3;
typedef Eigen::Matrix3d Metric;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
using namespace measurement;

namespace {

/// How a case runs: the sequential call, or the parallel one on `count` threads.
struct Threads
{
  int count = 1;
  bool parallel = false;
  std::string label() const { return std::to_string(count) + (parallel && count == 1 ? "p" : ""); }
};

struct Options
{
  std::vector<std::string> meshes{"cube:40"};
  std::vector<std::string> fields{"ex1rot", "ellipsoids", "shell"};
  std::vector<std::string> laws{"seed"};
  std::vector<Threads> threads{Threads()};
  double gamma0 = 1.5;
  int runs = 3;
  unsigned seed = 20261214; // bench_parallel's
  std::string cache;
  bool header = true;
};

Options parse(int argc, char** argv)
{
  Options o;
  Command_line line(argc, argv,
                    "[--mesh cube:N,delaunay:P,mesh3:FILE.off:SIZE] [--fields ex1rot,ellipsoids,shell]\n"
                    "          [--laws seed,physical] [--threads 1,1p,2] [--gamma 1.5] [--runs 3] [--seed S]\n"
                    "          [--cache DIR] [--no-header]");
  line.option("--mesh", o.meshes)
    .option("--fields", o.fields)
    .option("--laws", o.laws)
    .custom("--threads",
            [&o](const std::string& value) {
              o.threads.clear();
              for(const std::string& t : split_list(value)) {
                Threads threads;
                threads.parallel = t == "1p";
                if(!threads.parallel && !read_integer(t, threads.count))
                  return false;
                threads.parallel = threads.parallel || threads.count > 1;
                o.threads.push_back(threads);
              }
              return !o.threads.empty();
            })
    .option("--gamma", o.gamma0)
    .option("--runs", o.runs)
    .option("--seed", o.seed)
    .option("--cache", o.cache)
    .flag("--no-header", o.header, false)
    .parse()
    .require(o.gamma0 > 1, "--gamma must be greater than 1")
    .require(o.runs >= 1, "--runs must be at least 1");
  for(const std::string& f : o.fields)
    line.require(f == "ex1rot" || f == "ellipsoids" || f == "shell", "unknown field " + f);
  for(const std::string& l : o.laws)
    line.require(l == "seed" || l == "physical", "unknown law " + l);
  for(const Threads& t : o.threads) {
    line.require(t.count >= 1, "--threads must be at least 1");
#ifndef CGAL_LINKED_WITH_TBB
    line.require(!t.parallel, "built without TBB: --threads 1 only");
#endif
  }
  return o;
}

// ---------------------------------------------------------------------------
// Meshes.


Edge_list_mesh delaunay_mesh(std::size_t number_of_points, unsigned seed)
{
  std::mt19937_64 rng(seed + 1); // bench_parallel's points
  std::uniform_real_distribution<double> uniform(0, 1);
  std::vector<K::Point_3> points;
  points.reserve(number_of_points);
  for(std::size_t i = 0; i < number_of_points; ++i) {
    const double x = uniform(rng), y = uniform(rng), z = uniform(rng);
    points.emplace_back(x, y, z);
  }
  const CGAL::Delaunay_triangulation_3<K> dt(points.begin(), points.end());
  return edge_list_of(dt);
}

bool mesh_3_mesh(const std::string& file, double relative_size, Edge_list_mesh& mesh)
{
  return mesh_3_of_polyhedron<CGAL::Sequential_tag>(
    file, relative_size, [&mesh](const auto& c3t3, const CGAL::Bbox_3&) { mesh = edge_list_of(c3t3.triangulation()); });
}

/// The mesh named `name`, from the cache if it is there; false (with a message) if it cannot be made.
bool make_mesh(const std::string& name, const Options& o, Edge_list_mesh& mesh)
{
  const std::size_t colon = name.find(':');
  const std::string family = name.substr(0, colon);
  const std::string rest = colon == std::string::npos ? std::string() : name.substr(colon + 1);
  if(family == "cube" && std::atoi(rest.c_str()) > 0) {
    mesh = edge_list_of_numbered(Cube_mesh(std::atoi(rest.c_str())));
    return true;
  }
  std::string file_name = name;
  for(char& c : file_name)
    if(c == '/' || c == ':')
      c = '_';
  const std::string cache_file = o.cache.empty() ? std::string() : o.cache + "/" + file_name + ".edges";
  if(!cache_file.empty() && load_edge_list(mesh, cache_file)) {
    std::printf("# %s: read from %s\n", name.c_str(), cache_file.c_str());
    return true;
  }
  const auto start = Clock::now();
  if(family == "delaunay" && std::atof(rest.c_str()) >= 4)
    mesh = delaunay_mesh(std::size_t(std::atof(rest.c_str())), o.seed);
  else if(family == "mesh3" && rest.rfind(':') != std::string::npos &&
          std::atof(rest.c_str() + rest.rfind(':') + 1) > 0) {
    if(!mesh_3_mesh(rest.substr(0, rest.rfind(':')), std::atof(rest.c_str() + rest.rfind(':') + 1), mesh))
      return false;
  } else {
    std::fprintf(stderr, "bench_traversal: bad mesh %s (cube:N, delaunay:P or mesh3:FILE.off:SIZE)\n", name.c_str());
    return false;
  }
  std::printf("# %s: generated in %.1f s\n", name.c_str(), seconds_since(start));
  if(!cache_file.empty()) {
    if(save_edge_list(mesh, cache_file))
      std::printf("# %s: saved to %s\n", name.c_str(), cache_file.c_str());
    else
      std::fprintf(stderr, "bench_traversal: cannot write %s\n", cache_file.c_str());
  }
  return true;
}

// ---------------------------------------------------------------------------
// Fields, by vertex number.

/// The points scaled to the unit cube, axis by axis.
std::vector<Eigen::Vector3d> unit_positions(const Edge_list_mesh& mesh)
{
  const CGAL::Bbox_3 box = CGAL::bbox_3(mesh.points.begin(), mesh.points.end());
  std::vector<Eigen::Vector3d> x(mesh.points.size());
  for(std::size_t v = 0; v < x.size(); ++v)
    for(int i = 0; i < 3; ++i)
      x[v][i] = box.max(i) > box.min(i) ? (mesh.points[v][i] - box.min(i)) / (box.max(i) - box.min(i)) : 0.5;
  return x;
}

Metric symmetric(const Metric& S) { return 0.5 * (S + S.transpose()); }

std::vector<Metric> rotated_example_1(const std::vector<Eigen::Vector3d>& x)
{
  const Metric R = Eigen::AngleAxisd(std::acos(-1.0) / 6, Eigen::Vector3d(1, 1, 1).normalized()).toRotationMatrix();
  const Eigen::Vector3d c(0.5, 0.5, 0.5);
  std::vector<Metric> M(x.size());
  for(std::size_t v = 0; v < x.size(); ++v) {
    const Eigen::Vector3d y = R.transpose() * (x[v] - c) + c;
    M[v] = symmetric(R * diagonal_metric(example_1_sizes(Cube_mesh::Point(y[0], y[1], y[2]))) * R.transpose());
  }
  return M;
}


std::vector<Metric> shell_field(const std::vector<Eigen::Vector3d>& x)
{
  const Eigen::Vector3d c(0.5, 0.5, 0.5);
  const double radius = 0.3, h_t = 0.1;
  std::vector<Metric> M(x.size());
  for(std::size_t v = 0; v < x.size(); ++v) {
    const Eigen::Vector3d d = x[v] - c;
    const double r = d.norm();
    const double h_n = (std::min)(h_t, 0.002 + 2 * std::abs(r - radius));
    const Metric isotropic = Metric::Identity() / (h_t * h_t);
    if(!(r > 0) || h_n == h_t) {
      M[v] = isotropic;
      continue;
    }
    const Eigen::Vector3d u = d / r;
    const Metric uu = u * u.transpose(); // symmetric bit for bit
    M[v] = uu / (h_n * h_n) + (Metric::Identity() - uu) / (h_t * h_t);
  }
  return M;
}

/// FNV-1a over the bits of the tensors' 9 coefficients.
std::uint64_t checksum(const std::vector<Metric>& M)
{
  std::uint64_t hash = 14695981039346656037ull;
  for(const Metric& m : M)
    for(int k = 0; k < 9; ++k) {
      std::uint64_t bits;
      const double value = m.data()[k];
      std::memcpy(&bits, &value, sizeof bits);
      for(int byte = 0; byte < 8; ++byte) {
        hash ^= (bits >> (8 * byte)) & 0xff;
        hash *= 1099511628211ull;
      }
    }
  return hash;
}

// ---------------------------------------------------------------------------

template <class NamedParameters>
MG::Gradation_report grade(const Edge_list_mesh& mesh, std::vector<Metric>& field, const Threads& threads,
                           const NamedParameters& np)
{
  const auto map = boost::make_iterator_property_map(field.begin(), boost::typed_identity_property_map<std::size_t>());
#ifdef CGAL_LINKED_WITH_TBB
  if(threads.parallel) {
    MG::Gradation_report report;
    tbb::task_arena(threads.count).execute([&] { report = MG::grade_metric_field<CGAL::Parallel_tag>(mesh, map, np); });
    return report;
  }
#endif
  (void)threads;
  return MG::grade_metric_field(mesh, map, np);
}

/// The processor time of the process, all threads, in seconds.
double processor_seconds()
{
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

struct Result
{
  Timing time, processor;
  MG::Gradation_report report;
  double extra_mib = 0;
  std::uint64_t checksum = 0;
  bool runs_agree = true;
};

template <class NamedParameters>
Result run_case(const Edge_list_mesh& mesh, const std::vector<Metric>& input, const Threads& threads, int runs,
                const NamedParameters& np)
{
  Result result;
  std::vector<double> times, processor;
  std::vector<Metric> field;
  for(int r = 0; r < runs; ++r) {
    field = input;
    const Memory_phase memory;
    const double processor_start = processor_seconds();
    const auto start = Clock::now();
    result.report = grade(mesh, field, threads, np);
    times.push_back(seconds_since(start));
    processor.push_back(processor_seconds() - processor_start);
    result.extra_mib = (std::max)(result.extra_mib, memory.extra());
    const std::uint64_t hash = checksum(field);
    if(r > 0 && hash != result.checksum)
      result.runs_agree = false;
    result.checksum = hash;
  }
  result.time = Timing(times);
  result.processor = Timing(processor);
  return result;
}

void print_header()
{
  std::printf("| mesh | vertices | edges | field | law | threads | median s (min-max) | CPU s | visits/edge "
              "| ns/visit (CPU) | modified vertices | converged | extra B/vertex | extra B/edge | checksum |\n"
              "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  std::fflush(stdout);
}

void print_row(const std::string& mesh, const std::string& field, const std::string& law, const Threads& threads,
               const Result& r)
{
  const double n = double(r.report.number_of_vertices), m = double(r.report.number_of_edges);
  const double visits = double(r.report.edge_visits);
  const double extra_bytes = r.extra_mib * 1048576.;
  char hash[40];
  std::snprintf(hash, sizeof hash, "%016llx%s", static_cast<unsigned long long>(r.checksum),
                r.runs_agree ? "" : " runs differ");
  std::printf("| %s | %.0f | %.0f | %s | %s | %s | %.3f (%.3f-%.3f) | %.3f | %.2f | %.1f | %zu | %s | %.0f | %.1f | %s |\n",
              mesh.c_str(), n, m, field.c_str(), law.c_str(), threads.label().c_str(), r.time.median, r.time.min, r.time.max,
              r.processor.median, m > 0 ? visits / m : 0., visits > 0 ? 1e9 * r.processor.median / visits : 0., r.report.modified_vertices,
              r.report.converged ? "yes" : "NO", n > 0 ? extra_bytes / n : 0., m > 0 ? extra_bytes / m : 0., hash);
  std::fflush(stdout);
}

} // namespace

int main(int argc, char** argv)
{
  const Options o = parse(argc, argv);
  bool ok = true;
  if(o.header) {
    std::printf("# bench_traversal: gamma0 %g, %d runs per case\n", o.gamma0, o.runs);
    print_header();
  }
  for(const std::string& name : o.meshes) {
    Edge_list_mesh mesh;
    if(!make_mesh(name, o, mesh)) {
      ok = false;
      continue;
    }
    const std::vector<Eigen::Vector3d> x = unit_positions(mesh);
    for(const std::string& f : o.fields) {
      const std::vector<Metric> input = f == "ex1rot"       ? rotated_example_1(x)
                                        : f == "ellipsoids" ? ellipsoid_field(x.size(), o.seed)
                                                            : shell_field(x);
      for(const std::string& law : o.laws)
        for(const Threads& threads : o.threads) {
          const auto seed_law = MG::parameters::gradation_ratio(o.gamma0);
          const Result r =
            law == "seed"
              ? run_case(mesh, input, threads, o.runs, seed_law)
              : run_case(mesh, input, threads, o.runs,
                         MG::parameters::gradation_ratio(o.gamma0).gradation_law(MG::Physical_space_gradation_law<K3>()));
          ok = ok && r.report.converged && r.runs_agree;
          print_row(name, f, law, threads, r);
        }
    }
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
