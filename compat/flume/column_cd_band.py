#!/usr/bin/env python3
"""Which C_d puts the one-column model's steady bulk velocity within 5 % of Table 1, condition
by condition and lattice by lattice (REPORT.md, subsection "The C_d each condition needs, on
the column and on four lattices").

    compat/flume/column_cd_band.py [--sampling 1|2] [--lattice coarse|paper|H/dx ...]
                                   [--cd 0.1,0.2,...]

For every condition and lattice it writes the shipped case
legacy_inputs/flume/FlumeN_coarse_bc3_shift_c10.txt with the C_d answer, the drag sampling
(default 2, the combination's) and the dx answer replaced (as column_resolution.py does),
generates it with `sphysics gen --dim 3`, takes the column's steady U_bulk from
`examples/flume_column` for each C_d of the grid, and prints the deviation from Table 1 at
every grid C_d and the C_d range whose deviation lies within ±5 % (edges by linear
interpolation between grid points; "below"/"above" when the band reaches past the grid; none
when no grid point is inside). The steady column is what the combination's 3D runs approach
(condition 3 at C_d 0.80 within 0.1 % of it, condition 4 heading to it), so the overlap of
the four ranges is where one C_d can serve all four conditions on that lattice. Default
lattices: coarse, 16, 24. The paper's dx (1.5 / 2.5 mm) generates up to about 1 GB per case;
the folders go to a temporary directory and are removed case by case. No third-party modules.
"""
import os
import shutil
import sys
import tempfile

from column_resolution import column, condition, ensure_binaries, generate, lattice_dx

GRID = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.2, 1.5, 2.0]


def band(grid, dev, tol=5.0):
    """The C_d range where |dev| <= tol, dev decreasing with C_d; edges interpolated."""
    inside = [abs(d) <= tol for d in dev]
    if not any(inside):
        return None
    lo = hi = None
    for i in range(1, len(grid)):
        if not inside[i - 1] and inside[i]:
            lo = grid[i - 1] + (grid[i] - grid[i - 1]) * (dev[i - 1] - tol) / (dev[i - 1] - dev[i])
        if inside[i - 1] and not inside[i]:
            hi = grid[i - 1] + (grid[i] - grid[i - 1]) * (dev[i - 1] + tol) / (dev[i - 1] - dev[i])
    lo_s = "below %.1f" % grid[0] if inside[0] else "%.2f" % lo
    hi_s = "above %.1f" % grid[-1] if inside[-1] else "%.2f" % hi
    return lo_s, hi_s


def main():
    args = sys.argv[1:]
    sampling = "2"
    lattices = []
    grid = GRID
    while args:
        a = args.pop(0)
        if a == "--sampling":
            sampling = args.pop(0)
        elif a == "--lattice":
            lattices.append(args.pop(0))
        elif a == "--cd":
            grid = [float(x) for x in args.pop(0).split(",")]
        else:
            sys.exit(__doc__)
    lattices = lattices or ["coarse", "16", "24"]
    ensure_binaries()
    work = tempfile.mkdtemp(prefix="column_cd_band_")
    print("| condition | H/dx | dx (mm) | column steady Ū vs Table 1 at C_d "
          + " / ".join("%g" % c for c in grid) + " | C_d for ±5 % |")
    print("|---|---|---|---|---|")
    for lat in lattices:
        for n in (1, 2, 3, 4):
            base, depth, measured = condition(n)
            dx = lattice_dx(n, base, depth, lat)
            dev = []
            for cd in grid:
                folder = os.path.join(work, "c%d" % n)
                generate(base, repr(cd), dx, sampling, os.path.join(work, "c%d.txt" % n), folder)
                steady = column(folder)[0]
                shutil.rmtree(folder)
                dev.append((steady / measured - 1.0) * 100.0)
            b = band(grid, dev)
            print("| %d | %.1f | %.2f | %s | %s |" % (
                n, depth / dx, dx * 1e3, " / ".join("%+.1f" % d for d in dev),
                "none" if b is None else "%s – %s" % b), flush=True)
    shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
