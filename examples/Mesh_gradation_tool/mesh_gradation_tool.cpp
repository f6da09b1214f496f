// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// mesh_gradation: grades the size or metric field of a Medit .sol file on its
// .mesh, writes the graded field (.sol) and/or ParaView files (.vtu: the mesh
// with point data, the edges with their gamma), and prints a short report.
// See `mesh_gradation --help` (options, what each law bounds, exit status).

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
#include <cerrno>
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
  "Outputs (at least one, or --report-only; all are written, or none):\n"
  "  -o, --output FILE.sol       the graded field (Medit ASCII, 17 digits)\n"
  "      --vtu FILE.vtu          the mesh's cells with the graded field as point data\n"
  "                              (size, metric, aspect_ratio, modified) for ParaView\n"
  "      --edge-vtu FILE.vtu     the edges as line cells with each edge's gamma before\n"
  "                              and after (cell data; for tensors both measures below)\n"
  "      --report-only           grade and print the report, write nothing\n"
  "Options:\n"
  "  -g, --gradation-ratio G     gamma0, a number > 1 (default 1.5)\n"
  "      --law NAME              tensor fields: seed (default), isotropic, physical,\n"
  "                              metric, mixed\n"
  "      --mixed-weight T        physical weight of the mixed law, in [0, 1] (default 0.125)\n"
  "      --never-coarser on|off  tensor fields: no directional size ever grows (default on;\n"
  "                              off: the seed paper's literal law)\n"
  "      --maximum-edge-visits N tensor fields: stop after N edge visits, N >= 1\n"
  "                              (default max(10^6, 1000 x edges); with --never-coarser\n"
  "                              off max(10^6, 10 x edges))\n"
  "      --isotropy-tolerance T  tensor fields: shape tolerance in [1e-12, 1e-5] (default 1e-6)\n"
  "      --overwrite             let an output file replace an input file\n"
  "  -q, --quiet                 no report\n"
  "  -h, --help                  this text\n"
  "\n"
  "What each law bounds by gamma0 (the report prints it as \"gamma the law bounds\"):\n"
  "  sizes      gamma = exp(|h_p - h_q| / L) on every edge pq of length L, exactly.\n"
  "  seed       along each pair of principal directions it matches between the two ends\n"
  "             (the leader's directions, the follower's turned toward them):\n"
  "             exp(|h_leader - h_follower| / L), largest over the pairs. The sizes along\n"
  "             other directions, the edge's own included, are not bounded: an oblique\n"
  "             direction of a thin ellipse changes size faster than its principal sizes.\n"
  "  isotropic  exp(|h_p - h_q| / L) with h the smallest size of each tensor.\n"
  "  physical, metric, mixed\n"
  "             the whole tensor: each end's tensor, grown along the edge by gamma (the\n"
  "             law's span), is nowhere finer than the other end's; the measure is the\n"
  "             smallest such gamma.\n"
  "The report also prints, for tensors, gamma along each edge's own direction,\n"
  "exp(|h_p(u) - h_q(u)| / L) with h(u) = 1 / sqrt(u^T M u), u the edge's direction,\n"
  "which no tensor law bounds in general. Each line gives the largest value and the\n"
  "number (and share) of edges above gamma0 by more than 1e-9 (rounding), before and\n"
  "after grading.\n"
  "The metric complexity is the sum over vertices of sqrt(det M) times the vertex's\n"
  "share of its triangles (2D) or tetrahedra (3D).\n"
  "The seed law's anisotropy respect ratio is not an option: it follows from the\n"
  "aspect ratios at the two ends of each edge (seed paper, eq. 9).\n"
  "\n"
  "Exit status:\n"
  "  0  done, all outputs written (edges the law could not change, \"stalled\", are\n"
  "     reported by a warning on standard error)\n"
  "  1  an input file is bad (one line: file:line: what is wrong), or its field is\n"
  "     not valid; nothing written\n"
  "  2  bad command line: an unknown option, a value out of range, no output, an\n"
  "     output that cannot be written or would replace an input; no file is read\n"
  "     (except to tell a size field from a tensor field) and nothing written\n"
  "  3  the visit cap (--maximum-edge-visits or its default) stopped the grading:\n"
  "     a warning on standard error; the outputs are written (not fully graded)\n"
  "  4  writing an output failed after grading; no output is left behind\n";

const int exit_done = 0, exit_bad_input = 1, exit_usage = 2, exit_visit_cap = 3, exit_write_failed = 4;

struct Options
{
  std::string mesh_file, sol_file, output_sol, output_vtu, output_edge_vtu;
  bool report_only = false;
  double gamma0 = 1.5;
  std::string law = "seed";
  double mixed_weight = 0.125;
  bool never_coarser = true;
  std::size_t maximum_edge_visits = 0; // 0: the library's default
  double isotropy_tolerance = 1e-6;
  bool overwrite = false, quiet = false;
  bool tensor_option_given = false;

  std::vector<const std::string*> outputs() const
  {
    std::vector<const std::string*> all;
    for(const std::string* out : {&output_sol, &output_vtu, &output_edge_vtu})
      if(!out->empty())
        all.push_back(out);
    return all;
  }
};

struct Usage_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

struct Write_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

// A number for `option`, or a usage error naming the option and what it must be.
double parse_number(const std::string& option, const char* text, const char* what)
{
  char* end = nullptr;
  const double x = std::strtod(text, &end);
  if(end == text || *end != '\0' || !std::isfinite(x))
    throw Usage_error(option + " must be " + what + ", got '" + text + "'");
  return x;
}

std::string shortest(double x)
{
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%g", x);
  return buffer;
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
    auto out_of_range = [&](const char* what, double x) {
      throw Usage_error(a + " must be " + what + ", got " + shortest(x));
    };
    if(a == "-h" || a == "--help")
      help = true;
    else if(a == "-o" || a == "--output")
      o.output_sol = value();
    else if(a == "--vtu")
      o.output_vtu = value();
    else if(a == "--edge-vtu")
      o.output_edge_vtu = value();
    else if(a == "--report-only")
      o.report_only = true;
    else if(a == "-g" || a == "--gradation-ratio") {
      o.gamma0 = parse_number(a, value(), "a number > 1");
      if(!(o.gamma0 > 1))
        out_of_range("a number > 1", o.gamma0);
    } else if(a == "--law") {
      o.law = value();
      if(o.law != "seed" && o.law != "isotropic" && o.law != "physical" && o.law != "metric" && o.law != "mixed")
        throw Usage_error("--law must be seed, isotropic, physical, metric or mixed, got '" + o.law + "'");
      o.tensor_option_given = true;
    } else if(a == "--mixed-weight") {
      o.mixed_weight = parse_number(a, value(), "a number in [0, 1]");
      if(!(o.mixed_weight >= 0 && o.mixed_weight <= 1))
        out_of_range("a number in [0, 1]", o.mixed_weight);
      o.tensor_option_given = true;
    } else if(a == "--never-coarser") {
      const std::string v = value();
      if(v != "on" && v != "off")
        throw Usage_error("--never-coarser must be on or off, got '" + v + "'");
      o.never_coarser = v == "on";
      o.tensor_option_given = true;
    } else if(a == "--maximum-edge-visits") {
      const double n = parse_number(a, value(), "an integer >= 1");
      if(!(n >= 1) || n != std::floor(n) || n > 1e18)
        out_of_range("an integer >= 1", n);
      o.maximum_edge_visits = std::size_t(n);
      o.tensor_option_given = true;
    } else if(a == "--isotropy-tolerance") {
      o.isotropy_tolerance = parse_number(a, value(), "a number in [1e-12, 1e-5]");
      if(!(o.isotropy_tolerance >= 1e-12 && o.isotropy_tolerance <= 1e-5))
        out_of_range("a number in [1e-12, 1e-5]", o.isotropy_tolerance);
      o.tensor_option_given = true;
    } else if(a == "--overwrite")
      o.overwrite = true;
    else if(a == "-q" || a == "--quiet")
      o.quiet = true;
    else if(a.size() > 1 && a[0] == '-')
      throw Usage_error("unknown option '" + a + "' (see --help)");
    else
      positional.push_back(a);
  }
  if(help)
    return o;
  if(positional.size() != 2)
    throw Usage_error("expected a .mesh and a .sol file, got " + std::to_string(positional.size()) +
                      " file name" + (positional.size() == 1 ? "" : "s") + " (see --help)");
  o.mesh_file = positional[0];
  o.sol_file = positional[1];
  if(o.outputs().empty() && !o.report_only)
    throw Usage_error("nothing to write: give -o FILE.sol, --vtu FILE.vtu or --edge-vtu FILE.vtu "
                      "(or --report-only to grade and print the report only)");
  if(!o.outputs().empty() && o.report_only)
    throw Usage_error("--report-only writes nothing, but an output file is given");
  return o;
}

bool same_file(const std::string& a, const std::string& b)
{
  std::error_code ec;
  if(std::filesystem::exists(a, ec) && std::filesystem::exists(b, ec))
    return std::filesystem::equivalent(a, b, ec);
  return std::filesystem::weakly_canonical(a, ec) == std::filesystem::weakly_canonical(b, ec);
}

// The temporary name an output is written under before all are renamed.
std::string temporary_name(const std::string& out) { return out + ".incomplete"; }

// Before anything is read: no output replaces an input (unless --overwrite), no two
// outputs are the same file, and each output can be created (its temporary file is
// created and removed again).
void check_outputs(const Options& o)
{
  const std::vector<const std::string*> outs = o.outputs();
  for(std::size_t i = 0; i < outs.size(); ++i) {
    const std::string& out = *outs[i];
    if(!o.overwrite)
      for(const std::string* in : {&o.mesh_file, &o.sol_file})
        if(same_file(out, *in))
          throw Usage_error("the output " + out + " is the input " + *in + " (use --overwrite to replace it)");
    for(std::size_t j = 0; j < i; ++j)
      if(same_file(out, *outs[j]))
        throw Usage_error("two outputs name the same file, " + out);
    std::error_code ec;
    if(std::filesystem::is_directory(out, ec))
      throw Usage_error("cannot write the output " + out + ": it is a directory");
    const std::string tmp = temporary_name(out);
    if(std::FILE* f = std::fopen(tmp.c_str(), "wb")) {
      std::fclose(f);
      std::remove(tmp.c_str());
    } else
      throw Usage_error("cannot write the output " + out + ": " + std::strerror(errno));
  }
}

// The outputs, each written under its temporary name; renamed in commit() only
// when all were written, removed otherwise (including when an exception leaves).
class Output_set
{
public:
  explicit Output_set(const Options& o) : o_(o) {}
  ~Output_set()
  {
    if(!committed_)
      for(const std::string& t : written_)
        std::remove(t.c_str());
  }

  // Runs `write(temporary name)` for the output `out`, if given.
  template <class Write>
  void write(const std::string& out, Write&& write)
  {
    if(out.empty())
      return;
    const std::string tmp = temporary_name(out);
    written_.push_back(tmp);
    try {
      write(tmp);
    } catch(const std::exception& e) {
      throw Write_error(std::string("cannot write ") + out + ": " + e.what());
    }
  }

  void commit()
  {
    const std::vector<const std::string*> outs = o_.outputs();
    for(const std::string* out : outs) {
      std::error_code ec;
      std::filesystem::rename(temporary_name(*out), *out, ec);
      if(ec)
        throw Write_error("cannot rename " + temporary_name(*out) + " to " + *out + ": " + ec.message());
    }
    committed_ = true;
  }

private:
  const Options& o_;
  std::vector<std::string> written_;
  bool committed_ = false;
};

// A per-edge measure before and after.
struct Measure
{
  double largest_before = 1, largest_after = 1;
  std::size_t above_before = 0, above_after = 0;
  bool given = false;
};

struct Report
{
  std::size_t vertices = 0, edges = 0, modified = 0, visits = 0, stalled = 0, cap = 0;
  bool converged = true;
  Measure law, edge_direction; // for sizes, `law` is the exact gamma and edge_direction is not given
  double complexity_before = 0, complexity_after = 0;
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

Measure measure(const std::vector<double>& before, const std::vector<double>& after, double gamma0)
{
  Measure m;
  m.given = true;
  const double bound = gamma0 * (1 + 1e-9);
  m.largest_before = medit_measures::largest(before);
  m.largest_after = medit_measures::largest(after);
  m.above_before = medit_measures::count_above(before, bound);
  m.above_after = medit_measures::count_above(after, bound);
  return m;
}

// Fills the measures of the report and writes the outputs (all or none), for sizes or
// metrics alike. `law_gammas(field)` is the measure the law bounds.
template <class Field, class Law_gammas>
void measure_and_write(const Options& o, const MIO::Medit_mesh& mesh, const MIO::Medit_sol& input_sol,
                       const std::vector<Field>& before, const std::vector<Field>& after,
                       const MIO::Medit_sol& output_sol, Law_gammas&& law_gammas, Report& r)
{
  const bool tensor = input_sol.type == MIO::Medit_sol_type::tensor;
  const medit_measures::Edge_list edges = MIO::unique_edges(mesh);
  const std::vector<double> e0 = medit_measures::edge_gammas(mesh, edges, before);
  const std::vector<double> e1 = medit_measures::edge_gammas(mesh, edges, after);
  std::vector<double> l0, l1;
  if(tensor) {
    l0 = law_gammas(before);
    l1 = law_gammas(after);
    r.law = measure(l0, l1, o.gamma0);
    r.edge_direction = measure(e0, e1, o.gamma0);
  } else
    r.law = measure(e0, e1, o.gamma0);
  const std::vector<double> volumes = medit_measures::vertex_volumes(mesh, r.cell_dimension);
  r.complexity_before = medit_measures::complexity(volumes, r.cell_dimension, before);
  r.complexity_after = medit_measures::complexity(volumes, r.cell_dimension, after);

  Output_set outputs(o);
  outputs.write(o.output_sol, [&](const std::string& file) {
    MIO::Medit_sol s = output_sol;
    s.version = input_sol.version;
    MIO::write_medit_sol(file, s);
  });
  outputs.write(o.output_vtu, [&](const std::string& file) {
    const std::vector<unsigned char> modified = modified_flags(before, after);
    MIO::Vtu_fields f;
    f.modified = &modified;
    MIO::write_vtu(file, mesh, after, f);
  });
  outputs.write(o.output_edge_vtu, [&](const std::string& file) {
    std::vector<MIO::Vtu_edge_array> arrays;
    if(tensor)
      arrays = {{"law_gamma_before", l0}, {"law_gamma_after", l1},
                {"edge_direction_gamma_before", e0}, {"edge_direction_gamma_after", e1}};
    else
      arrays = {{"gamma_before", e0}, {"gamma_after", e1}};
    MIO::write_edge_vtu(file, mesh, edges, arrays);
  });
  outputs.commit();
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
    const std::vector<double> before = MIO::sizes_from_sol(sol);
    std::vector<double> h = before;
    const auto start = std::chrono::steady_clock::now();
    g = MG::grade_size_field(mesh, boost::make_iterator_property_map(h.begin(), boost::identity_property_map()),
                             MG::parameters::gradation_ratio(o.gamma0).vertex_point_map(points));
    r.grading_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    measure_and_write(o, mesh, sol, before, h, MIO::sol_from_sizes(h, mesh.dimension),
                      [](const std::vector<double>&) { return std::vector<double>(); }, r);
  } else {
    typedef Eigen::Matrix<double, D, D> Metric;
    const std::vector<Metric> before = MIO::metrics_from_sol<D>(sol);
    std::vector<Metric> M = before;
    with_law(o, [&](auto law) {
      r.cap = o.maximum_edge_visits > 0 ? o.maximum_edge_visits
                                        : (std::max)(std::size_t(1000000), (o.never_coarser ? 1000 : 10) *
                                                                                 MIO::unique_edges(mesh).size());
      const auto start = std::chrono::steady_clock::now();
      g = MG::grade_metric_field(mesh, boost::make_iterator_property_map(M.begin(), boost::identity_property_map()),
                                 MG::parameters::gradation_ratio(o.gamma0)
                                   .vertex_point_map(points)
                                   .gradation_law(law)
                                   .never_coarser(o.never_coarser)
                                   .isotropy_tolerance(o.isotropy_tolerance)
                                   .maximum_edge_visits(r.cap));
      r.grading_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      measure_and_write(o, mesh, sol, before, M, MIO::sol_from_metrics<D>(M),
                        [&](const std::vector<Metric>& field) {
                          return medit_measures::law_gammas<D>(mesh, MIO::unique_edges(mesh), field, law,
                                                               o.isotropy_tolerance, o.gamma0);
                        }, r);
    }, std::integral_constant<int, D>());
  }
  r.vertices = g.number_of_vertices;
  r.edges = g.number_of_edges;
  r.modified = g.modified_vertices;
  r.visits = g.edge_visits;
  r.stalled = g.stalled_edges;
  r.converged = g.converged;
}

const char* law_bound_text(const std::string& law)
{
  if(law == "seed")
    return "along the pairs of principal directions the seed law matches";
  if(law == "isotropic")
    return "of the smallest size of each tensor";
  return "of the whole tensor (the smallest gamma of the law's span)";
}

void print_measure(const char* label, const Measure& m, std::size_t edges, double gamma0)
{
  const double percent = edges > 0 ? 100. / double(edges) : 0.;
  std::printf("  %-22s largest %.6g -> %.6g; edges above %g: %zu (%.3g %%) -> %zu (%.3g %%) of %zu\n", label,
              m.largest_before, m.largest_after, gamma0, m.above_before, percent * double(m.above_before),
              m.above_after, percent * double(m.above_after), edges);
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
  std::printf("  vertices               %zu\n", r.vertices);
  std::printf("  edges                  %zu\n", r.edges);
  std::printf("  modified vertices      %zu\n", r.modified);
  std::printf("  gamma of an edge pq of length L: exp(|h_p - h_q| / L); before -> after grading\n");
  if(tensor) {
    print_measure("gamma the law bounds", r.law, r.edges, o.gamma0);
    std::printf("  %-22s (%s)\n", "", law_bound_text(o.law));
    print_measure("gamma along the edge", r.edge_direction, r.edges, o.gamma0);
    std::printf("  %-22s (h the size along the edge's own direction; %s)\n", "",
                o.law == "seed" || o.law == "isotropic" ? "this law does not bound it"
                                                        : "bounded only through the whole tensor");
  } else
    print_measure("gamma (bounded)", r.law, r.edges, o.gamma0);
  if(r.cell_dimension > 0)
    std::printf("  metric complexity      %.6g -> %.6g\n", r.complexity_before, r.complexity_after);
  else
    std::printf("  metric complexity      n/a (no triangles or tetrahedra)\n");
  std::printf("  edge visits            %zu%s\n", r.visits, r.converged ? "" : "  (not converged, see the warning)");
  std::printf("  time                   grading %.3g s, total %.3g s\n", r.grading_seconds, total_seconds);
  for(const std::string* out : o.outputs()) {
    std::error_code ec;
    const auto bytes = std::filesystem::file_size(*out, ec);
    std::printf("  wrote                  %s (%.3g MB)\n", out->c_str(), ec ? 0. : double(bytes) / 1e6);
  }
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
      return exit_done;
    }
    check_outputs(o);
  } catch(const Usage_error& e) {
    std::fprintf(stderr, "mesh_gradation: %s\n", e.what());
    return exit_usage;
  }
  try {
    MIO::Medit_mesh mesh;
    MIO::read_medit_mesh(o.mesh_file, mesh);
    MIO::Medit_sol sol;
    MIO::read_medit_sol(o.sol_file, mesh, sol);
    if(sol.type == MIO::Medit_sol_type::scalar && o.tensor_option_given)
      throw Usage_error("--law, --mixed-weight, --never-coarser, --maximum-edge-visits and --isotropy-tolerance "
                        "apply to tensor fields; " + o.sol_file + " holds sizes, which are graded exactly");
    Report r;
    if(mesh.dimension == 2)
      grade<2>(o, mesh, sol, r);
    else
      grade<3>(o, mesh, sol, r);
    if(!o.quiet)
      print_report(o, mesh, sol, r, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    std::fflush(stdout);
    if(!r.converged && r.visits >= r.cap && r.cap > 0) {
      std::fprintf(stderr,
                   "mesh_gradation: warning: the visit cap (%zu edge visits, --maximum-edge-visits) stopped the "
                   "grading before it converged; the outputs are written but not fully graded (exit status 3)\n",
                   r.cap);
      return exit_visit_cap;
    }
    if(r.stalled > 0)
      std::fprintf(stderr,
                   "mesh_gradation: warning: %zu edges stalled (the law asked for a change that rounding could not "
                   "make); they may stay above gamma0\n",
                   r.stalled);
    return exit_done;
  } catch(const Usage_error& e) {
    std::fprintf(stderr, "mesh_gradation: %s\n", e.what());
    return exit_usage;
  } catch(const Write_error& e) {
    std::fprintf(stderr, "mesh_gradation: %s (no output written)\n", e.what());
    return exit_write_failed;
  } catch(const std::exception& e) {
    // Medit_parse_error says "file:line: message"; Invalid_input_error names the parameter or vertex.
    std::fprintf(stderr, "mesh_gradation: %s\n", e.what());
    return exit_bad_input;
  }
}
