// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The licence check of the package, as CGAL's packages have one
// (CGAL/license/<Package>.h): the package is distributed under the GPLv3+
// only, so there is no commercial licence to check, and the macros of CGAL's
// check only make it say so.

#ifndef CGAL_LICENSE_MESH_GRADATION_H
#define CGAL_LICENSE_MESH_GRADATION_H

#include <CGAL/config.h>
#include <CGAL/license.h>

#if defined(CGAL_LICENSE_WARNING)
CGAL_pragma_warning("You use the CGAL Mesh_gradation package under the terms of the GPLv3+.")
#endif

#ifdef CGAL_LICENSE_ERROR
#  error "You use the CGAL Mesh_gradation package under the terms of the GPLv3+. \
          You get this error, as you defined CGAL_LICENSE_ERROR."
#endif

#endif // CGAL_LICENSE_MESH_GRADATION_H
