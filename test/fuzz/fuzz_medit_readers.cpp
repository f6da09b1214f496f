// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// libFuzzer target: the Medit ASCII readers. The input is split at its first
// NUL byte into a .mesh text and a .sol text, written to files in a private
// temporary directory, and read with IO::read_medit_mesh and
// IO::read_medit_sol (with and without the mesh). Each read must either
// succeed or throw IO::Medit_parse_error / Invalid_input_error; any other
// exception, a crash or a sanitizer report is a finding. When both files read,
// the field is graded on the mesh (small meshes only): again a valid result
// or Invalid_input_error, never a crash, and a finite result.
//
// The declared-count case: an input that starts with '%' is written with 1 MB
// of blank lines after each text, so that a section may declare up to a
// million entries (the readers refuse a count above the bytes left in the
// file) in a file that holds few. run_fuzzers.sh runs this target with -malloc_limit_mb=16: a
// reader that reserved the declared count (48 bytes a 3D tensor, 288 a
// hexahedron kept verbatim) would allocate more, and libFuzzer reports it.

#include <CGAL/Mesh_gradation.h>
#include <CGAL/Mesh_gradation/IO/Medit.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <unistd.h>

namespace MG = CGAL::Mesh_gradation;

namespace {

const std::string& directory()
{
  static const std::string d = [] {
    char pattern[] = "/tmp/mg_fuzz_medit_XXXXXX";
    const char* made = mkdtemp(pattern);
    if(!made)
      std::abort();
    return std::string(made);
  }();
  return d;
}

void write(const std::string& path, const char* data, std::size_t size, bool padded)
{
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(data, std::streamsize(size));
  if(padded) {
    static const std::string blank_lines(std::size_t(1) << 20, '\n');
    out.write(blank_lines.data(), std::streamsize(blank_lines.size()));
  }
}

template <int D>
void grade(const MG::IO::Medit_mesh& mesh, const MG::IO::Medit_sol& sol)
{
  const auto points = MG::IO::medit_point_map<D>(mesh);
  if(sol.type == MG::IO::Medit_sol_type::scalar) {
    std::vector<double> h = MG::IO::sizes_from_sol(sol);
    if(h.size() != mesh.number_of_vertices())
      return;
    MG::grade_size_field(mesh, boost::make_iterator_property_map(h.begin(), boost::identity_property_map()),
                         MG::parameters::vertex_point_map(points));
    for(double x : h)
      if(!std::isfinite(x) || !(x > 0))
        std::abort();
  } else if(sol.dimension == D) {
    auto M = MG::IO::metrics_from_sol<D>(sol);
    if(M.size() != mesh.number_of_vertices())
      return;
    MG::grade_metric_field(mesh, boost::make_iterator_property_map(M.begin(), boost::identity_property_map()),
                           MG::parameters::vertex_point_map(points).maximum_edge_visits(100000));
    for(const auto& X : M)
      if(!X.allFinite())
        std::abort();
  }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const char* text = reinterpret_cast<const char*>(data);
  const bool padded = size > 0 && text[0] == '%';
  if(padded)
    ++text, --size;
  std::size_t split = 0;
  while(split < size && text[split] != '\0')
    ++split;
  const std::string mesh_path = directory() + "/in.mesh", sol_path = directory() + "/in.sol";
  write(mesh_path, text, split, padded);
  write(sol_path, text + (split < size ? split + 1 : size), split < size ? size - split - 1 : 0, padded);

  MG::IO::Medit_mesh mesh;
  bool mesh_ok = true;
  try {
    MG::IO::read_medit_mesh(mesh_path, mesh);
  } catch(const MG::Invalid_input_error&) { // Medit_parse_error derives from it
    mesh_ok = false;
  }
  MG::IO::Medit_sol sol;
  try {
    MG::IO::read_medit_sol(sol_path, sol);
  } catch(const MG::Invalid_input_error&) {
  }
  if(!mesh_ok)
    return 0;
  MG::IO::Medit_sol sol_on_mesh;
  try {
    MG::IO::read_medit_sol(sol_path, mesh, sol_on_mesh);
  } catch(const MG::Invalid_input_error&) {
    return 0;
  }
  if(mesh.number_of_vertices() > 300)
    return 0;
  try {
    if(mesh.dimension == 2)
      grade<2>(mesh, sol_on_mesh);
    else
      grade<3>(mesh, sol_on_mesh);
  } catch(const MG::Invalid_input_error&) {
  }
  return 0;
}
