#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Writes a small test bed for duct_cavity --bed (ctest example_duct_cavity_bed): 1.4 mm beads on a
simple cubic lattice (spacing 1.01 d, no overlaps) in the cavity up to a top line that is flat at
-0.4 Dh upstream and under the block and rises behind it from -0.4 Dh at z = 2.6 Dh to -0.1 Dh at
z = 3.4 Dh (a flank of about 20 degrees), flat again to the cavity end.
Usage: make_test_bed.py OUT.csv [DIAMETER_M]   (default 1.4e-3 m, the study's mean diameter)
"""
import sys

dh = 0.02
d = float(sys.argv[2]) if len(sys.argv) > 2 else 1.4e-3
r, a = d / 2, 1.01 * d


def top(z):  # [Dh]
    if z < 2.6:
        return -0.4
    if z < 3.4:
        return -0.4 + 0.3 * (z - 2.6) / 0.8
    return -0.1


rows = []
nx = int((dh - d) / a) + 1
z = r + 1e-4
while z <= 4 * dh - r - 1e-4:
    y = -0.5 * dh + r + 1e-4
    while y + r <= top(z / dh) * dh:
        for i in range(nx):
            x = -0.5 * dh + r + 1e-4 + i * a
            rows.append((len(rows) + 1, x, y, z, r))
        y += a
    z += a
with open(sys.argv[1], "w") as f:
    f.write("id,x,y,z,radius\n")
    for row in rows:
        f.write("%d,%.17g,%.17g,%.17g,%.17g\n" % row)
print(f"make_test_bed: {len(rows)} beads -> {sys.argv[1]}")
