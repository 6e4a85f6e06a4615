#!/usr/bin/env python3
"""Mean streamwise velocity of the fluid in the centre half of the flume (|y - B/2| < B/4),
by height bands (k + 0.5 .. k + 1.5) dx, k = 0, 1, ..., for PART frames of a flume run.

    profile_bands.py NB DX B PART_file...

NB: boundary particle count (INDAT), DX: particle spacing (m), B: width (m). Needs numpy.
Used in REPORT.md (the centre-half bands of the c0 = 10 m/s runs, from section "Conditions 2
and 3 at c0 = 10 m/s from t = 0 to 6 s" on) to follow how the profile develops over 3-6 s."""
import sys
import numpy as np

nb, dx, width = int(sys.argv[1]), float(sys.argv[2]), float(sys.argv[3])
for f in sys.argv[4:]:
    a = np.loadtxt(f)[nb:]
    y, z, u = a[:, 1], a[:, 2], a[:, 3]
    centre = np.abs(y - width / 2) < width / 4
    cells = []
    for k in range(0, 12):
        m = centre & (z >= (k + 0.5) * dx) & (z < (k + 1.5) * dx)
        cells.append("%.3f" % u[m].mean() if m.sum() > 20 else "-")
    print(f, " ".join(cells))
