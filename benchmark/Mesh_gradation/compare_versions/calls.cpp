// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// One version of the package's calls, compiled twice by build.sh: once with
// -DOLD_VERSION against an older checkout's include/ (its namespace renamed,
// so that both versions link into one program), once against this one's.

#ifdef OLD_VERSION
#define Mesh_gradation Mesh_gradation_old
#define GRADE_CUBE grade_cube_old
#else
#define GRADE_CUBE grade_cube_new
#endif

#include "structured_cube_mesh.h"

#include <CGAL/Mesh_gradation.h>

#include <boost/property_map/property_map.hpp>

#include <chrono>
#include <vector>

/// Grades `metrics` (case 0: serial, 1: parallel) or `sizes` (2: serial,
/// 3: parallel) on the cube, γ0 = 1.5; returns the milliseconds and sets
/// `edge_visits`.
double GRADE_CUBE(const Cube_mesh& cube, std::vector<Eigen::Matrix3d>& metrics, std::vector<double>& sizes,
                  int which, std::size_t& edge_visits)
{
  namespace MG = CGAL::Mesh_gradation;
  const auto identity = boost::typed_identity_property_map<std::size_t>();
  const auto metric_map = boost::make_iterator_property_map(metrics.begin(), identity);
  const auto size_map = boost::make_iterator_property_map(sizes.begin(), identity);
  const auto np = MG::parameters::gradation_ratio(1.5);
  const auto start = std::chrono::steady_clock::now();
  MG::Gradation_report report;
  if(which == 0)
    report = MG::grade_metric_field(cube, metric_map, np);
  else if(which == 1)
    report = MG::grade_metric_field<CGAL::Parallel_tag>(cube, metric_map, np);
  else if(which == 2)
    report = MG::grade_size_field(cube, size_map, np);
  else
    report = MG::grade_size_field<CGAL::Parallel_tag>(cube, size_map, np);
  edge_visits = report.edge_visits;
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}
