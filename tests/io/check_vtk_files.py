#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Decodes the frames io_coupled_output_test wrote (ctest io_vtk_decode_check) with python's own XML,
base64 and struct modules, independently of the C++ writer: every array of every .vtp / .vtr file
in the ASCII, base64 and appended-raw encodings; the three encodings hold the same numbers bit for
bit; the CSV tables hold the same numbers as the VTK frame; every .pvd lists files that exist.
Usage: check_vtk_files.py DIR
"""
import base64
import csv
import os
import struct
import sys
import xml.etree.ElementTree as ET

FMT = {"Float64": "d", "Int64": "q", "Int32": "i", "UInt8": "B"}


def fail(msg):
    print("check_vtk_files: FAILED: " + msg)
    sys.exit(1)


def read_vtk(path):
    """{array name: list of numbers} of a VTK XML file in any of the three encodings."""
    data = open(path, "rb").read()
    raw = b""
    at = data.find(b"<AppendedData")
    if at >= 0:
        start = data.index(b"_", data.index(b">", at)) + 1
        end = data.rindex(b"</AppendedData>")
        raw = data[start:end].rstrip(b"\n")
        data = data[:at] + b"</VTKFile>"
    root = ET.fromstring(data)
    if root.get("header_type") != "UInt64" or root.get("byte_order") != "LittleEndian":
        fail(f"{path}: header_type / byte_order")
    out = {}
    for k, a in enumerate(root.iter("DataArray")):
        name = a.get("Name") or f"#{k}"
        t = FMT[a.get("type")]
        fmt = a.get("format")
        if fmt == "ascii":
            vals = [float(x) if t == "d" else int(x) for x in a.text.split()]
        elif fmt == "binary":
            b = base64.b64decode("".join(a.text.split()))
            (nbytes,) = struct.unpack("<Q", b[:8])
            if nbytes != len(b) - 8:
                fail(f"{path}: array {name}: header says {nbytes} bytes, {len(b) - 8} follow")
            vals = list(struct.unpack("<" + t * (nbytes // struct.calcsize(t)), b[8:]))
        elif fmt == "appended":
            off = int(a.get("offset"))
            (nbytes,) = struct.unpack("<Q", raw[off:off + 8])
            vals = list(struct.unpack("<" + t * (nbytes // struct.calcsize(t)), raw[off + 8:off + 8 + nbytes]))
        else:
            fail(f"{path}: array {name}: format {fmt}")
        comps = int(a.get("NumberOfComponents", "1"))
        if len(vals) % comps:
            fail(f"{path}: array {name}: {len(vals)} values for {comps} components")
        out[name] = vals
    return out


def main():
    d = sys.argv[1]
    files = sorted(f for f in os.listdir(d) if f.endswith((".vtp", ".vtr")))
    if len(files) != 12:
        fail(f"expected 12 frames (2 x beads, fluid x 3 encodings), found {len(files)}")
    frames = {f: read_vtk(os.path.join(d, f)) for f in files}
    for kind in ("beads", "fluid"):
        for k in (0, 1):
            ref = frames[f"{kind}_ascii_{k}." + ("vtp" if kind == "beads" else "vtr")]
            for enc in ("base64", "appended"):
                other = frames[f"{kind}_{enc}_{k}." + ("vtp" if kind == "beads" else "vtr")]
                if other.keys() != ref.keys():
                    fail(f"{kind} {enc} {k}: arrays {sorted(other)} differ from ascii {sorted(ref)}")
                for name in ref:
                    if other[name] != ref[name]:
                        fail(f"{kind} {enc} {k}: array {name} differs from the ASCII file")
    beads = frames["beads_ascii_0.vtp"]
    for name in ("radius", "velocity", "omega", "id", "type", "force_drag", "force_pressure_gradient",
                 "force_virtual_mass", "force_lift", "force_total", "u_f", "eps_f", "beta", "Points"):
        if name not in beads:
            fail(f"beads: no array {name}")
    fluid = frames["fluid_ascii_0.vtr"]
    for name in ("solid", "p", "eps_f", "Ksl", "U", "U_s", "f_particles", "TimeValue"):
        if name not in fluid:
            fail(f"fluid: no array {name}")
    # CSV against the VTK frame
    rows = list(csv.DictReader(open(os.path.join(d, "beads.csv"))))
    n = len(beads["radius"])
    if len(rows) != n:
        fail(f"beads.csv: {len(rows)} rows for {n} particles")
    for i, r in enumerate(rows):
        if float(r["radius"]) != beads["radius"][i] or int(r["id"]) != beads["id"][i]:
            fail(f"beads.csv row {i}: radius or id differ from the .vtp")
        for c, ax in enumerate("xyz"):
            if float(r[ax]) != beads["Points"][3 * i + c] or float(r["force_total_" + ax]) != beads["force_total"][3 * i + c]:
                fail(f"beads.csv row {i}: {ax} or force_total_{ax} differ from the .vtp")
    cells = list(csv.DictReader(open(os.path.join(d, "fluid.csv"))))
    if len(cells) != len(fluid["p"]):
        fail(f"fluid.csv: {len(cells)} rows for {len(fluid['p'])} cells")
    for r in cells:
        c = int(r["cell"])
        if float(r["p"]) != fluid["p"][c] or float(r["U_s_y"]) != fluid["U_s"][3 * c + 1]:
            fail(f"fluid.csv cell {c}: p or U_s_y differ from the .vtr")
    for f in os.listdir(d):
        if f.endswith(".pvd"):
            for ds in ET.parse(os.path.join(d, f)).getroot().iter("DataSet"):
                if not os.path.exists(os.path.join(d, ds.get("file"))):
                    fail(f"{f} lists a missing file {ds.get('file')}")
    print(f"check_vtk_files: {len(files)} frames decoded in 3 encodings, identical; {n} beads and {len(cells)} "
          f"cells in CSV equal to the VTK data; .pvd series complete")


if __name__ == "__main__":
    main()
