// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// mesh_gradation: grades the size or metric field of a Medit .sol file on its
// .mesh, writes the graded field (.sol) and/or a ParaView file (.vtu), and
// prints a short report. See `mesh_gradation --help`.

#include "medit_measures.h"

#include <CGAL/Mesh_gradation.h>
#include <CGAL/Mesh_gradation/IO/Medit.h>
#include <CGAL/Mesh_gradation/IO/Medit_mesh.h>
#include <CGAL/Mesh_gradation/IO/write_vtu.h>

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace MG = CGAL::Mesh_gradation;
namespace MIO = CGAL::Mesh_gradation::IO;

namespace {

const char* const help_text =
  "Usage: mesh_gradation [options] MESH.mesh FIELD.sol\n"
  "\n"
  "Grades the field of FIELD.sol (Medit ASCII SolAtVertices: type 1, one size per vertex,\n"
  "or type 3, a metric tensor per vertex) on the vertices and edges of MESH.mesh (Medit\n"
  "ASCII, 2D or 3D), so that sizes vary by at most a factor gamma0 per edge length.\n"
  "Size fields are graded exactly (grade_size_field); tensor fields with a law\n"
  "(grade_metric_field).\n"
  "\n"
  "Options:\n"
  "  -o, --output FILE.sol       write the graded field (Medit ASCII, 17 digits)\n"
  "      --vtu FILE.vtu          write the mesh, the graded field, the modified vertices\n"
  "                              and each edge's gamma before/after (ParaView)\n"
  "  -g, --gradation-ratio G     gamma0 > 1 (default 1.5)\n"
  "      --law NAME              tensor fields: seed (default), isotropic, physical,\n"
  "                              metric, mixed\n"
  "      --mixed-weight T        physical weight of the mixed law (default 0.125)\n"
  "      --never-coarser on|off  tensor fields: no directional size ever grows (default on;\n"
  "                              off: the seed paper's literal law)\n"
  "      --maximum-edge-visits N tensor fields: stop after N edge visits\n"
  "                              (default max(10^6, 1000 x edges))\n"
  "      --isotropy-tolerance T  tensor fields: shape tolerance in [1e-12, 1e-5] (default 1e-6)\n"
  "      --overwrite             let an output file replace an input file\n"
  "  -q, --quiet                 no report\n"
  "  -h, --help                  this text\n"
  "\n"
  "The seed law's anisotropy respect ratio is not an option: it follows from the\n"
  "aspect ratios at the two ends of each edge (seed paper, eq. 9).\n"
  "Report: gamma of an edge pq of length L is exp(|h_p - h_q| / L), h the size (for a\n"
  "tensor, the size along the edge); the metric complexity is the sum over vertices of\n"
  "sqrt(det M) times the vertex's share of its triangles (2D) or tetrahedra (3D).\n"
  "\n"
  "Exit status: 0 done; 1 bad input file or value (one line naming the file and line);\n"
  "2 bad command line; 3 the visit cap stopped the grading (the outputs are written).\n";

struct Options
{
  std::string mesh_file, sol_file, output_sol, output_vtu;
  double gamma0 = 1.5;
  std::string law = "seed";
  double mixed_weight = 0.125;
  bool never_coarser = true;
  std::size_t maximum_edge_visits = 0; // 0: the library's default
  double isotropy_tolerance = 1e-6;
  bool overwrite = false, quiet = false;
  bool tensor_option_given = false;
};

struct Usage_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

double parse_double(const std::string& option, const char* text)
{
  char* end = nullptr;
  const double x = std::strtod(text, &end);
  if(end == text || *end != '\0')
    throw Usage_error(option + " expects a number, got '" + text + "'");
  return x;
}

Options parse_command_line(int argc, char** argv, bool& help)
{
  Options o;
  std::vector<std::string> positional;
  help = false;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> const char* {
      if(i + 1 >= argc)
        throw Usage_error(a + " expects a value");
      return argv[++i];
    };
    if(a == "-h" || a == "--help")
      help = true;
    else if(a == "-o" || a == "--output")
      o.output_sol = value();
    else if(a == "--vtu")
      o.output_vtu = value();
    else if(a == "-g" || a == "--gradation-ratio")
      o.gamma0 = parse_double(a, value());
    else if(a == "--law") {
      o.law = value();
      if(o.law != "seed" && o.law != "isotropic" && o.law != "physical" && o.law != "metric" && o.law != "mixed")
        throw Usage_error("unknown law '" + o.law + "' (seed, isotropic, physical, metric, mixed)");
      o.tensor_option_given = true;
    } else if(a == "--mixed-weight") {
      o.mixed_weight = parse_double(a, value());
      o.tensor_option_given = true;
    } else if(a == "--never-coarser") {
      const std::string v = value();
      if(v != "on" && v != "off")
        throw Usage_error("--never-coarser expects on or off, got '" + v + "'");
      o.never_coarser = v == "on";
      o.tensor_option_given = true;
    } else if(a == "--maximum-edge-visits") {
      const double n = parse_double(a, value());
      if(!(n >= 1) || n != std::floor(n))
        throw Usage_error("--maximum-edge-visits expects a positive integer");
      o.maximum_edge_visits = std::size_t(n);
      o.tensor_option_given = true;
    } else if(a == "--isotropy-tolerance") {
      o.isotropy_tolerance = parse_double(a, value());
      o.tensor_option_given = true;
    } else if(a == "--overwrite")
      o.overwrite = true;
    else if(a == "-q" || a == "--quiet")
      o.quiet = true;
    else if(!a.empty() && a[0] == '-')
      throw Usage_error("unknown option '" + a + "'");
    else
      positional.push_back(a);
  }
  if(help)
    return o;
  if(positional.size() != 2)
    throw Usage_error("expected a .mesh and a .sol file (see --help)");
  o.mesh_file = positional[0];
  o.sol_file = positional[1];
  return o;
}

bool same_file(const std::string& a, const std::string& b)
{
  std::error_code ec;
  if(std::filesystem::exists(a, ec) && std::filesystem::exists(b, ec))
    return std::filesystem::equivalent(a, b, ec);
  return std::filesystem::weakly_canonical(a, ec) == std::filesystem::weakly_canonical(b, ec);
}

void check_outputs(const Options& o)
{
  for(const std::string* out : {&o.output_sol, &o.output_vtu}) {
    if(out->empty())
      continue;
    if(!o.overwrite)
      for(const std::string* in : {&o.mesh_file, &o.sol_file})
        if(same_file(*out, *in))
          throw Usage_error("the output " + *out + " is the input " + *in + " (use --overwrite to replace it)");
  }
  if(!o.output_sol.empty() && !o.output_vtu.empty() && same_file(o.output_sol, o.output_vtu))
    throw Usage_error("-o and --vtu name the same file");
}

struct Report
{
  std::size_t vertices = 0, edges = 0, modified = 0, visits = 0;
  bool converged = true;
  double gamma_before = 1, gamma_after = 1, complexity_before = 0, complexity_after = 0;
  int cell_dimension = 0;
  double grading_seconds = 0;
};

template <class Field>
std::vector<unsigned char> modified_flags(const std::vector<Field>& before, const std::vector<Field>& after)
{
  std::vector<unsigned char> f(before.size());
  for(std::size_t i = 0; i < f.size(); ++i)
    f[i] = before[i] != after[i];
  return f;
}

// Fills the measures of the report and writes the outputs, for sizes or metrics alike.
template <class Field>
void measure_and_write(const Options& o, const MIO::Medit_mesh& mesh, const MIO::Medit_sol& input_sol,
                       const std::vector<Field>& before, const std::vector<Field>& after,
                       const MIO::Medit_sol& output_sol, Report& r)
{
  const medit_measures::Edge_list edges = MIO::unique_edges(mesh);
  const std::vector<double> g0 = medit_measures::edge_gammas(mesh, edges, before);
  const std::vector<double> g1 = medit_measures::edge_gammas(mesh, edges, after);
  r.gamma_before = medit_measures::largest(g0);
  r.gamma_after = medit_measures::largest(g1);
  const std::vector<double> volumes = medit_measures::vertex_volumes(mesh, r.cell_dimension);
  r.complexity_before = medit_measures::complexity(volumes, r.cell_dimension, before);
  r.complexity_after = medit_measures::complexity(volumes, r.cell_dimension, after);
  if(!o.output_sol.empty()) {
    MIO::Medit_sol s = output_sol;
    s.version = input_sol.version;
    MIO::write_medit_sol(o.output_sol, s);
  }
  if(!o.output_vtu.empty()) {
    const std::vector<unsigned char> modified = modified_flags(before, after);
    MIO::Vtu_fields f;
    f.modified = &modified;
    f.edges = &edges;
    f.gamma_before = &g0;
    f.gamma_after = &g1;
    MIO::write_vtu(o.output_vtu, mesh, after, f);
  }
}

template <class Function>
void with_law(const Options& o, Function&& f, std::integral_constant<int, 2>)
{
  typedef MG::Eigen_metric_kernel<double, 2> K;
  if(o.law == "seed") f(MG::Seed_gradation_law<K>());
  else if(o.law == "isotropic") f(MG::Isotropic_gradation_law<K>());
  else if(o.law == "physical") f(MG::Physical_space_gradation_law<K>());
  else if(o.law == "metric") f(MG::Metric_space_gradation_law<K>());
  else f(MG::Mixed_space_gradation_law<K>(o.mixed_weight));
}

template <class Function>
void with_law(const Options& o, Function&& f, std::integral_constant<int, 3>)
{
  typedef MG::Eigen_metric_kernel<double, 3> K;
  if(o.law == "seed") f(MG::Seed_gradation_law<K>());
  else if(o.law == "isotropic") f(MG::Isotropic_gradation_law<K>());
  else if(o.law == "physical") f(MG::Physical_space_gradation_law<K>());
  else if(o.law == "metric") f(MG::Metric_space_gradation_law<K>());
  else f(MG::Mixed_space_gradation_law<K>(o.mixed_weight));
}

template <int D>
void grade(const Options& o, const MIO::Medit_mesh& mesh, const MIO::Medit_sol& sol, Report& r)
{
  const auto points = MIO::medit_point_map<D>(mesh);
  MG::Gradation_report g;
  if(sol.type == MIO::Medit_sol_type::scalar) {
    if(o.tensor_option_given)
      throw Usage_error("--law, --mixed-weight, --never-coarser, --maximum-edge-visits and --isotropy-tolerance "
                        "apply to tensor fields; " + o.sol_file + " holds sizes, which are graded exactly");
    const std::vector<double> before = MIO::sizes_from_sol(sol);
    std::vector<double> h = before;
    const auto start = std::chrono::steady_clock::now();
    g = MG::grade_size_field(mesh, boost::make_iterator_property_map(h.begin(), boost::identity_property_map()),
                             MG::parameters::gradation_ratio(o.gamma0).vertex_point_map(points));
    r.grading_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    measure_and_write(o, mesh, sol, before, h, MIO::sol_from_sizes(h, mesh.dimension), r);
  } else {
    typedef Eigen::Matrix<double, D, D> Metric;
    const std::vector<Metric> before = MIO::metrics_from_sol<D>(sol);
    std::vector<Metric> M = before;
    with_law(o, [&](auto law) {
      const std::size_t cap = o.maximum_edge_visits > 0
                                ? o.maximum_edge_visits
                                : (std::max)(std::size_t(1000000), 1000 * MIO::unique_edges(mesh).size());
      const auto start = std::chrono::steady_clock::now();
      g = MG::grade_metric_field(mesh, boost::make_iterator_property_map(M.begin(), boost::identity_property_map()),
                                 MG::parameters::gradation_ratio(o.gamma0)
                                   .vertex_point_map(points)
                                   .gradation_law(law)
                                   .never_coarser(o.never_coarser)
                                   .isotropy_tolerance(o.isotropy_tolerance)
                                   .maximum_edge_visits(cap));
      r.grading_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }, std::integral_constant<int, D>());
    measure_and_write(o, mesh, sol, before, M, MIO::sol_from_metrics<D>(M), r);
  }
  r.vertices = g.number_of_vertices;
  r.edges = g.number_of_edges;
  r.modified = g.modified_vertices;
  r.visits = g.edge_visits;
  r.converged = g.converged;
}

void print_report(const Options& o, const MIO::Medit_mesh& mesh, const MIO::Medit_sol& sol, const Report& r,
                  double total_seconds)
{
  const bool tensor = sol.type == MIO::Medit_sol_type::tensor;
  std::printf("mesh_gradation: %s (%dD), %s (%s)\n", o.mesh_file.c_str(), mesh.dimension, o.sol_file.c_str(),
              tensor ? "metric tensors" : "sizes");
  if(tensor)
    std::printf("  law %s, gradation ratio %g, never coarser %s\n", o.law.c_str(), o.gamma0,
                o.never_coarser ? "on" : "off");
  else
    std::printf("  exact size gradation, gradation ratio %g\n", o.gamma0);
  std::printf("  vertices              %zu\n", r.vertices);
  std::printf("  edges                 %zu\n", r.edges);
  std::printf("  modified vertices     %zu\n", r.modified);
  std::printf("  largest edge gamma    before %.6g  after %.6g\n", r.gamma_before, r.gamma_after);
  if(r.cell_dimension > 0)
    std::printf("  metric complexity     before %.6g  after %.6g\n", r.complexity_before, r.complexity_after);
  else
    std::printf("  metric complexity     n/a (no triangles or tetrahedra)\n");
  std::printf("  edge visits           %zu%s\n", r.visits, r.converged ? "" : "  (stopped by the visit cap)");
  std::printf("  time                  grading %.3g s, total %.3g s\n", r.grading_seconds, total_seconds);
  for(const std::string* out : {&o.output_sol, &o.output_vtu})
    if(!out->empty())
      std::printf("  wrote                 %s\n", out->c_str());
}

} // namespace

int main(int argc, char** argv)
{
  const auto start = std::chrono::steady_clock::now();
  Options o;
  try {
    bool help = false;
    o = parse_command_line(argc, argv, help);
    if(help) {
      std::fputs(help_text, stdout);
      return EXIT_SUCCESS;
    }
    check_outputs(o);
  } catch(const Usage_error& e) {
    std::fprintf(stderr, "mesh_gradation: %s\n", e.what());
    return 2;
  }
  try {
    MIO::Medit_mesh mesh;
    MIO::read_medit_mesh(o.mesh_file, mesh);
    MIO::Medit_sol sol;
    MIO::read_medit_sol(o.sol_file, mesh, sol);
    Report r;
    if(mesh.dimension == 2)
      grade<2>(o, mesh, sol, r);
    else
      grade<3>(o, mesh, sol, r);
    if(!o.quiet)
      print_report(o, mesh, sol, r, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    return r.converged ? EXIT_SUCCESS : 3;
  } catch(const Usage_error& e) {
    std::fprintf(stderr, "mesh_gradation: %s\n", e.what());
    return 2;
  } catch(const std::exception& e) {
    // Medit_parse_error says "file:line: message"; Invalid_input_error names the parameter or vertex.
    std::fprintf(stderr, "mesh_gradation: %s\n", e.what());
    return 1;
  }
}
