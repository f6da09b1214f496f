// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Grading a field on a mesh partitioned across MPI processes. Every process
// reads the Medit mesh and field, keeps its own part (a Hilbert-order split of
// the elements with a ghost layer, or slabs along x), grades its part with the
// same call as a sequential run plus two parameters (the communicator and the
// global ids), and writes its part to a .vtu file; process 0 writes a .pvtu
// file that ParaView opens as one dataset, with the process as a cell array.
//
// Usage: mpiexec -n P distributed_grading mesh.mesh field.sol [options]
//   -g, --gradation-ratio G   gamma0 (default 1.5)
//   --slabs                   slabs along x instead of the Hilbert split
//   --no-ghosts               parts that share interface vertices only
//   -o, --output PREFIX       PREFIX.pvtu and PREFIX_<process>.vtu (default: graded)
//
// A user whose mesh is partitioned already (by ParMETIS, Zoltan, ...) skips
// the reading and cutting: each process passes its own part and the global id
// of each of its vertices, as grade() below does.

#include <CGAL/Mesh_gradation.h>
#include <CGAL/Mesh_gradation/IO/Medit.h>
#include <CGAL/Mesh_gradation/IO/write_vtu.h>
#include <CGAL/Mesh_gradation/distributed.h>

#include <boost/mpi.hpp>
#include <boost/property_map/property_map.hpp>

#include "medit_partition.h"

#include <cstdint>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

namespace MG = CGAL::Mesh_gradation;
namespace MIO = CGAL::Mesh_gradation::IO;
namespace MP = medit_partition;

namespace {

// Grades `values` (one per vertex of the part) collectively.
template <class Value, class Grade>
MG::Gradation_report grade(const MP::Medit_part& part, std::vector<Value>& values, double gamma0,
                           const boost::mpi::communicator& world, const Grade& grade_field)
{
  const boost::typed_identity_property_map<std::size_t> index;
  auto field = boost::make_iterator_property_map(values.begin(), index);
  auto global_id = boost::make_iterator_property_map(part.global_id.begin(), index);
  return grade_field(part.mesh, field,
                     MG::parameters::gradation_ratio(gamma0).communicator(world).vertex_global_id_map(global_id));
}

// The part's own elements only, for the file: its ghosts are written by their owner.
MIO::Medit_mesh owned_elements(MIO::Medit_mesh m, std::size_t owned)
{
  if(!m.tetrahedra.empty())
    m.tetrahedra.resize(owned);
  else
    m.triangles.resize(owned);
  m.edges.clear();
  if(!m.tetrahedra.empty())
    m.triangles.clear();
  return m;
}

int usage(const boost::mpi::communicator& world)
{
  if(world.rank() == 0)
    std::cerr << "Usage: mpiexec -n P distributed_grading mesh.mesh field.sol [-g G] [--slabs] [--no-ghosts]"
                 " [-o PREFIX]\n";
  return 2;
}

} // namespace

int main(int argc, char** argv)
{
  boost::mpi::environment env(argc, argv);
  boost::mpi::communicator world;
  std::vector<std::string> files;
  double gamma0 = 1.5;
  bool slabs = false, ghosts = true;
  std::string prefix = "graded";
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if((a == "-g" || a == "--gradation-ratio") && i + 1 < argc) {
      char* end = nullptr;
      gamma0 = std::strtod(argv[++i], &end);
      if(*end != '\0' || !(gamma0 > 1))
        return usage(world);
    } else if(a == "--slabs")
      slabs = true;
    else if(a == "--no-ghosts")
      ghosts = false;
    else if((a == "-o" || a == "--output") && i + 1 < argc)
      prefix = argv[++i];
    else if(!a.empty() && a[0] != '-')
      files.push_back(a);
    else
      return usage(world);
  }
  if(files.size() != 2)
    return usage(world);

  try {
    MIO::Medit_mesh whole;
    MIO::Medit_sol sol;
    MIO::read_medit_mesh(files[0], whole);
    MIO::read_medit_sol(files[1], whole, sol);
    const std::vector<int> part_of = MP::element_parts(
      whole, world.size(), slabs ? MP::Partition_kind::slabs : MP::Partition_kind::hilbert);
    const MP::Medit_part part = MP::extract_part(whole, part_of, world.rank(), ghosts);

    // The part's values, by its vertices' global ids (their numbers in the file).
    const std::size_t k = sol.components();
    MIO::Medit_sol part_sol = sol;
    part_sol.values.clear();
    for(const std::uint64_t id : part.global_id)
      part_sol.values.insert(part_sol.values.end(), sol.values.begin() + std::ptrdiff_t(id * k),
                             sol.values.begin() + std::ptrdiff_t((id + 1) * k));

    const std::string piece = prefix + "_" + std::to_string(world.rank()) + ".vtu";
    MIO::Vtu_fields fields;
    fields.process = world.rank();
    const MIO::Medit_mesh written = owned_elements(part.mesh, part.owned_elements);
    MG::Gradation_report report;
    const auto grade_sizes = [](const auto& g, auto map, const auto& np) { return MG::grade_size_field(g, map, np); };
    const auto grade_metrics = [](const auto& g, auto map, const auto& np) {
      return MG::grade_metric_field(g, map, np);
    };
    if(sol.type == MIO::Medit_sol_type::scalar) {
      std::vector<double> h = MIO::sizes_from_sol(part_sol);
      report = grade(part, h, gamma0, world, grade_sizes);
      MIO::write_vtu(piece, written, h, fields);
    } else if(sol.dimension == 3) {
      std::vector<Eigen::Matrix3d> M = MIO::metrics_from_sol<3>(part_sol);
      report = grade(part, M, gamma0, world, grade_metrics);
      MIO::write_vtu(piece, written, M, fields);
    } else {
      // 2D tensors need the mesh's 2D points.
      std::vector<Eigen::Matrix2d> M = MIO::metrics_from_sol<2>(part_sol);
      const boost::typed_identity_property_map<std::size_t> index;
      auto field = boost::make_iterator_property_map(M.begin(), index);
      report = MG::grade_metric_field(part.mesh, field,
                                      MG::parameters::gradation_ratio(gamma0)
                                        .communicator(world)
                                        .vertex_global_id_map(boost::make_iterator_property_map(part.global_id.begin(), index))
                                        .vertex_point_map(MIO::medit_point_map<2>(part.mesh)));
      MIO::write_vtu(piece, written, M, fields);
    }

    if(world.rank() == 0) {
      std::vector<std::string> pieces;
      for(int r = 0; r < world.size(); ++r) {
        const std::string name = prefix + "_" + std::to_string(r) + ".vtu";
        pieces.push_back(name.substr(name.find_last_of('/') + 1));
      }
      MIO::write_pvtu(prefix + ".pvtu", pieces, sol.type != MIO::Medit_sol_type::scalar);
      std::cout << "graded on " << world.size() << " processes: " << report.number_of_vertices << " vertices, "
                << report.number_of_edges << " edges, " << report.modified_vertices << " modified, "
                << report.exchange_rounds << " exchange rounds, " << report.exchanged_bytes << " bytes exchanged, "
                << (report.converged ? "converged" : "NOT converged") << "\n"
                << "wrote " << prefix << ".pvtu and " << world.size() << " pieces " << prefix << "_<process>.vtu\n";
    }
    return report.converged ? 0 : 3;
  } catch(const std::exception& e) {
    // Reading errors are the same on every process (the same files); gradation errors are collective.
    if(world.rank() == 0)
      std::cerr << "distributed_grading: " << e.what() << "\n";
    return 1;
  }
}
