// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The seed law, derived: a derived law does not inherit the base's per-axis
// declaration, so grade_metric_field() runs the first-in-first-out worklist
// with it on diagonal fields too, and tests of the worklist can use the
// seed's example 1.

#ifndef MESH_GRADATION_TEST_WORKLIST_SEED_LAW_H
#define MESH_GRADATION_TEST_WORKLIST_SEED_LAW_H

#include <CGAL/Mesh_gradation/Eigen_metric_kernel.h>
#include <CGAL/Mesh_gradation/Seed_gradation_law.h>

struct Worklist_seed_law : CGAL::Mesh_gradation::Seed_gradation_law<CGAL::Mesh_gradation::Eigen_metric_kernel<double, 3> >
{};

#endif // MESH_GRADATION_TEST_WORKLIST_SEED_LAW_H
