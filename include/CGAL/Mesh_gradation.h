// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Umbrella header of the Mesh_gradation package.

#ifndef CGAL_MESH_GRADATION_H
#define CGAL_MESH_GRADATION_H

#include <CGAL/Mesh_gradation/Edge_law_interface.h>
#include <CGAL/Mesh_gradation/Eigen_metric_kernel.h>
#include <CGAL/Mesh_gradation/Gradation_graph_traits.h>
#include <CGAL/Mesh_gradation/Gradation_report.h>
#include <CGAL/Mesh_gradation/Gradation_visitor_base.h>
#include <CGAL/Mesh_gradation/Invalid_input_error.h>
#include <CGAL/Mesh_gradation/Isotropic_gradation_law.h>
#include <CGAL/Mesh_gradation/Metric_intersection_gradation_law.h>
#include <CGAL/Mesh_gradation/Seed_gradation_law.h>
#include <CGAL/Mesh_gradation/Triangulation_3_graph_traits.h>
#include <CGAL/Mesh_gradation/grade_metric_field.h>
#include <CGAL/Mesh_gradation/grade_size_field.h>
#include <CGAL/Mesh_gradation/parameters.h>

#endif // CGAL_MESH_GRADATION_H
