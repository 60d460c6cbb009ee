# SPDX-License-Identifier: MIT
"""Opens every VTK file and ParaView series in a folder with ParaView's own readers (run it with
pvpython: ctest io_paraview_load_test, and the duct_cavity example test) and checks that each loads,
has points or cells, carries the named arrays with finite ranges, and that each .pvd series has as
many time steps as it lists data sets.
Usage: pvpython check_paraview.py DIR [--point NAME,NAME...] [--cell NAME,NAME...]
"""
import math
import os
import sys
import xml.etree.ElementTree as ET

from paraview import servermanager
from paraview.simple import OpenDataFile, UpdatePipeline


def fail(msg):
    print("check_paraview: FAILED: " + msg)
    sys.exit(1)


def names(args, flag):
    return args[args.index(flag) + 1].split(",") if flag in args else []


def check_arrays(label, data, attr, wanted):
    arrays = data.GetPointData() if attr == "point" else data.GetCellData()
    have = [arrays.GetArrayName(i) for i in range(arrays.GetNumberOfArrays())]
    for w in wanted:
        a = arrays.GetArray(w)
        if a is None:
            fail(f"{label}: no {attr} array '{w}' (has {have})")
        for c in range(a.GetNumberOfComponents()):
            lo, hi = a.GetRange(c)
            if not (math.isfinite(lo) and math.isfinite(hi)):
                fail(f"{label}: {attr} array '{w}' component {c} range ({lo}, {hi}) is not finite")
    return have


def main():
    args = sys.argv[1:]
    d = args[0]
    point, cell = names(args, "--point"), names(args, "--cell")
    files = sorted(f for f in os.listdir(d) if f.endswith((".vtp", ".vtr", ".pvd")))
    if not files:
        fail(f"no .vtp, .vtr or .pvd file in {d}")
    for f in files:
        path = os.path.join(d, f)
        reader = OpenDataFile(path)
        if reader is None:
            fail(f"{f}: ParaView has no reader for it")
        UpdatePipeline(proxy=reader)
        data = servermanager.Fetch(reader)
        if f.endswith(".pvd"):
            listed = len(ET.parse(path).getroot().findall("Collection/DataSet"))
            steps = len(reader.TimestepValues) if hasattr(reader.TimestepValues, "__len__") else 1
            if steps != listed:
                fail(f"{f}: {steps} time steps for {listed} data sets listed")
            polydata = data.IsA("vtkPolyData")
        else:
            polydata = f.endswith(".vtp")
        if polydata:
            if data.GetNumberOfPoints() == 0:
                fail(f"{f}: no points")
            check_arrays(f, data, "point", point)
        else:
            if data.GetNumberOfCells() == 0:
                fail(f"{f}: no cells")
            check_arrays(f, data, "cell", cell)
    print(f"check_paraview: {len(files)} files opened by ParaView's readers, arrays present and finite")


main()
