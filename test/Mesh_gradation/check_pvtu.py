#!/usr/bin/env python3
# Copyright (c) 2026 The Mesh_gradation authors.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Opens the .pvtu file that the example distributed_grading wrote with VTK's own
# parallel XML reader (Debian: python3-vtk9), as ParaView does, and checks that it
# is one dataset: CELLS cells in all (each element once: the ghosts are not
# written), a cell array "process" holding each of 0 .. PROCESSES - 1, and the
# point arrays "size" (finite, > 0), "metric" and "aspect_ratio".
#
# Usage: check_pvtu.py FILE.pvtu CELLS PROCESSES

import math
import sys

from vtkmodules.vtkIOXML import vtkXMLPUnstructuredGridReader


def main():
    file_name, cells, processes = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
    reader = vtkXMLPUnstructuredGridReader()
    reader.SetFileName(file_name)
    reader.Update()
    grid = reader.GetOutput()
    problems = []
    if grid.GetNumberOfCells() != cells:
        problems.append(f"{grid.GetNumberOfCells()} cells, expected {cells}")
    process = grid.GetCellData().GetArray("process")
    if process is None:
        problems.append("no cell array 'process'")
    else:
        seen = {int(process.GetValue(i)) for i in range(process.GetNumberOfTuples())}
        if seen != set(range(processes)):
            problems.append(f"cell array 'process' holds {sorted(seen)}, expected 0 .. {processes - 1}")
    for name in ("size", "metric", "aspect_ratio"):
        if grid.GetPointData().GetArray(name) is None:
            problems.append(f"no point array '{name}'")
    size = grid.GetPointData().GetArray("size")
    if size is not None:
        for i in range(size.GetNumberOfTuples()):
            x = size.GetValue(i)
            if not (math.isfinite(x) and x > 0):
                problems.append(f"size {x} at point {i}")
                break
    for p in problems:
        print(f"{file_name}: {p}")
    print(f"{file_name}: {grid.GetNumberOfPoints()} points, {grid.GetNumberOfCells()} cells"
          + ("" if problems else ", as expected"))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
