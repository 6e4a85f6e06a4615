#!/usr/bin/env python3
"""The first fluid layer of flume runs from their PART frames: its speed and the bed drag in the
middle half of the width (REPORT.md, "Condition 4 in 3D at H/dx = 14").

    compat/flume/first_layer.py RUN_DIR [RUN_DIR ...] [--every 3] [--to T]

For each run folder (INDAT and PART_nnnn, as `sphysics case` leaves them) it reads the case
through `sphysics info` (nb, dx, the width, C_d, D, h_d) and every `--every`-th PART frame, and
averages over those frames up to time T (default: all; the times `sphysics info` lists), for
the fluid in the middle half of the width (|y - B/2| < B/4, all of it in the bed subregion):
the first layer's mean streamwise speed U_1 (particles with
round(z/dx) = 1), the share of those within the drag's reach (z < h_d + dx/2), and the bed
drag per bed area, the sum of m 1/2 C_d a_f(z) |u_t| u over the particles within reach with
a_f the layer-cell average the solver uses (`Roughness::particle_density`, sampling 1; with
the run's sampling 2, the first cell's chord weighted by min(s/z, 1)^2, here by quadrature),
divided by the middle half's bed area and by rho0 g S0 H (the drive per bed area). The datum
is z = 0, the DBC bed's top layer. Needs target/release/sphysics; no third-party modules."""
import glob
import math
import os
import re
import subprocess
import sys

from column_variants import chord_integral, layer_cell

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
BIN = os.environ.get("SPHYSICS", os.path.join(ROOT, "target", "release", "sphysics"))


def case_of(folder):
    """nb, dx, the periodic length, the width, g_x, H, D, h_d, C_d from `sphysics info`."""
    out = subprocess.run([BIN, "info", folder], check=True, capture_output=True,
                         text=True).stdout

    def num(pattern):
        m = re.search(pattern, out)
        if not m:
            sys.exit("%s: no '%s' in `sphysics info`" % (folder, pattern))
        return float(m.group(1))
    times = {name: float(t) for name, t in
             re.findall(r"^\s*(PART_\d+)\s+rows = \d+\s+time = (\S+)", out, re.M)}
    return {"times": times, "nb": int(num(r"\bnb = (\d+)")), "dx": num(r"\bdx = (\S+)"),
            "length": num(r"vlx = (\S+)"), "width": num(r"rough channel: .*?\bB = (\S+)"),
            "gx": num(r"rough channel: g = \((\S+),"), "depth": num(r"rough channel: .*?\bH = (\S+)"),
            "diameter": num(r"rough channel: .*?\bD = (\S+)"),
            "h_d": num(r"rough channel: .*?\bh_d = (\S+)"),
            "c_d": num(r"rough channel: .*?\bCd = (\S+)"),
            "sampling": int(num(r"rough channel: .*?\bsampling = (\d+)"))}


def density(c, s):
    """a_f averaged over the particle's layer cell (the first cell reaches down to the datum);
    with sampling 2 the first cell's chord weighted by (u(s)/u_p)^2 = min(s/z_p, 1)^2."""
    lo, hi = layer_cell(c["dx"], s)
    r, h_d = 0.5 * c["diameter"], c["h_d"]
    if c["sampling"] == 2 and lo == 0.0:
        n = 64
        top = min(s, h_d)
        step = top / n
        below = sum(chord_integral(r, h_d, k * step, (k + 1) * step) * (((k + 0.5) * step) / s) ** 2
                    for k in range(n))
        total = below + chord_integral(r, h_d, top, hi)
    else:
        total = chord_integral(r, h_d, lo, hi)
    return total / (0.5 * math.sqrt(3.0) * c["diameter"] ** 2 * c["dx"])


def main():
    args = sys.argv[1:]
    every, t_end = 3, math.inf
    for flag in ("--every", "--to"):
        if flag in args:
            i = args.index(flag)
            if i + 1 >= len(args):
                sys.exit(__doc__)
            value = args[i + 1]
            del args[i:i + 2]
            if flag == "--every":
                every = int(value)
            else:
                t_end = float(value)
    if not args:
        sys.exit(__doc__)
    print("| run | dx (mm) | frames | U_1, middle half (m/s) | first layer within the drag's reach"
          " | bed drag per bed area / (ρ0 g S0 H), middle half |")
    print("|---|---|---|---|---|---|")
    for folder in args:
        c = case_of(folder)
        dx, width = c["dx"], c["width"]
        reach = c["h_d"] + 0.5 * dx
        frames = [f for f in sorted(glob.glob(os.path.join(folder, "PART_*")))
                  if c["times"].get(os.path.basename(f), math.inf) <= t_end][every - 1::every]
        u1_sum = u1_n = inside = 0.0
        drag = 0.0
        for f in frames:
            with open(f) as fh:
                for i, line in enumerate(fh):
                    if i < c["nb"]:
                        continue
                    p = line.split()
                    z = float(p[2])
                    if z >= max(reach, 1.5 * dx) or z <= 0.0:
                        continue
                    y = float(p[1])
                    if abs(y - 0.5 * width) >= 0.25 * width:
                        continue
                    u, v, m = float(p[3]), float(p[4]), float(p[8])
                    if round(z / dx) == 1:
                        u1_sum += u
                        u1_n += 1
                        if z < reach:
                            inside += 1
                    if z < reach:
                        drag += m * 0.5 * c["c_d"] * density(c, z) * math.hypot(u, v) * u
        area = c["length"] * 0.5 * width
        drive = 1000.0 * c["gx"] * c["depth"]
        print("| %s | %.3f | %d | %.4f | %.3f | %.3f |" % (
            os.path.basename(os.path.normpath(folder)), dx * 1e3, len(frames), u1_sum / u1_n,
            inside / u1_n, drag / len(frames) / area / drive))


if __name__ == "__main__":
    main()
