#!/usr/bin/env python3
# Copyright (c) 2026 The Mesh_gradation authors.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Opens every .vtu file that test_io wrote with VTK's own XML reader (Debian:
# python3-vtk9) and compares it with <file>.expected.json, the package's values
# written beside it by the test: the point count, each cell's VTK type, and each
# point and cell array (name, components, values). An array in the file that
# is not expected, an expected one missing, a .vtu without its .json, or fewer
# files than the test writes, fail.
#
# Usage: check_vtu_files.py DIRECTORY MINIMUM_NUMBER_OF_FILES

import json
import math
import pathlib
import sys

from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader


def arrays_of(data):
    return {data.GetArrayName(i): data.GetArray(i) for i in range(data.GetNumberOfArrays())}


def check_file(vtu, expected):
    problems = []
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(str(vtu))
    reader.Update()
    if reader.GetErrorCode() != 0:
        return [f"VTK's reader failed (error code {reader.GetErrorCode()})"]
    grid = reader.GetOutput()
    if grid.GetNumberOfPoints() != expected["points"]:
        problems.append(f"{grid.GetNumberOfPoints()} points, expected {expected['points']}")
    types = [grid.GetCellType(i) for i in range(grid.GetNumberOfCells())]
    if types != [int(t) for t in expected["cell_types"]]:
        problems.append(f"cell types {types}, expected {expected['cell_types']}")
    for kind, data in (("point_data", grid.GetPointData()), ("cell_data", grid.GetCellData())):
        found = arrays_of(data)
        wanted = expected[kind]
        if sorted(found) != sorted(wanted):
            problems.append(f"{kind} arrays {sorted(found)}, expected {sorted(wanted)}")
        for name, want in wanted.items():
            array = found.get(name)
            if array is None:
                continue
            if array.GetNumberOfComponents() != want["components"]:
                problems.append(f"{name}: {array.GetNumberOfComponents()} components, expected {want['components']}")
                continue
            values = [array.GetComponent(t, c) for t in range(array.GetNumberOfTuples())
                      for c in range(array.GetNumberOfComponents())]
            if len(values) != len(want["values"]):
                problems.append(f"{name}: {len(values)} values, expected {len(want['values'])}")
                continue
            for i, (got, exp) in enumerate(zip(values, want["values"])):
                # 17 significant digits are written: VTK's parser may round the last one.
                if not math.isclose(got, exp, rel_tol=1e-15, abs_tol=0.0):
                    problems.append(f"{name}[{i}] = {got!r}, expected {exp!r}")
                    break
    return problems


def main():
    directory = pathlib.Path(sys.argv[1])
    minimum = int(sys.argv[2])
    files = sorted(directory.glob("*.vtu"))
    failures = 0
    for vtu in files:
        reference = vtu.with_name(vtu.name + ".expected.json")
        if not reference.exists():
            print(f"{vtu}: no {reference.name} beside it")
            failures += 1
            continue
        problems = check_file(vtu, json.loads(reference.read_text()))
        print(f"{vtu.name}: " + ("ok" if not problems else "; ".join(problems)))
        failures += bool(problems)
    if len(files) < minimum:
        print(f"{len(files)} .vtu files in {directory}, expected at least {minimum} (did test_io run?)")
        failures += 1
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
