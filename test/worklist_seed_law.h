// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The seed law without its per-axis declaration: grade_metric_field() then
// runs the first-in-first-out worklist on diagonal fields too, so that tests
// of the worklist can use the seed's example 1.

#ifndef MESH_GRADATION_TEST_WORKLIST_SEED_LAW_H
#define MESH_GRADATION_TEST_WORKLIST_SEED_LAW_H

#include <CGAL/Mesh_gradation/Eigen_metric_kernel.h>
#include <CGAL/Mesh_gradation/Seed_gradation_law.h>

struct Worklist_seed_law : CGAL::Mesh_gradation::Seed_gradation_law<CGAL::Mesh_gradation::Eigen_metric_kernel<double, 3> >
{
  bool grades_diagonal_metrics_per_axis() const { return false; }
};

#endif // MESH_GRADATION_TEST_WORKLIST_SEED_LAW_H
