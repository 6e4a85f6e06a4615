#!/usr/bin/env python3
"""The flume model's own resolution dependence: the one-column model (`solver::column`,
`examples/flume_column.rs`) of each Table-1 condition at C_d 0.53 on lattices from the coarse
dx to the paper's, beside the 3D runs' 3-6 s bulk velocity where one was run.

    compat/flume/column_resolution.py [--cd 0.53] [--sampling 1|2] [--keep DIR]

For every (condition, H/dx) it writes the shipped case
legacy_inputs/flume/FlumeN_coarse_bc3_shift_c10.txt with the C_d answer and the dx answer
replaced (dx = H / (H/dx); the paper's dx as in FlumeN_paper.txt), generates it with
`sphysics gen --dim 3` (INDAT and IPART only, no run) and marches the column from IPART's
power-law layers to t = 6 s. Printed per row: the column's steady U_bulk (vs Table 1), its
first layer's steady speed U_1, the 3-6 s mean of the transient from the power law (the
window `sphysics stats` averages), the C_d whose steady column gives Table 1's U_bulk, and
the 3D run's 3-6 s U_bulk from the stored summary.json named in RUNS_3D. Needs
target/release/sphysics and target/release/examples/flume_column (built when missing); the
generated folders go to a temporary directory (about 1 GB at the paper's dx of condition 2,
removed row by row) unless --keep names one. --sampling 2 sets the drag sampling answer (the
fourth item of the C_d line) to 2, the first layer's drag at the cap's own velocity
(REPORT.md, "The first layer's drag at the cap's own velocity, in 3D"), and takes the 3D runs
from RUNS_3D_S2. No third-party
modules."""
import json
import os
import re
import subprocess
import sys
import tempfile

from validation_table import pct

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
BIN = os.path.join(ROOT, "target", "release", "sphysics")
COLUMN = os.path.join(ROOT, "target", "release", "examples", "flume_column")

# H/dx per condition: the coarse dx's, 16, 24 and the paper's (None = the case file's dx);
# condition 4, the one outside the 5 % band, also at 14 (its 3D run at H/dx = 14, REPORT.md
# "Condition 4 in 3D at H/dx = 14"), 20 and 32.
LATTICES = {
    1: ["coarse", 16, 24, "paper"],
    2: ["coarse", 16, 24, "paper"],
    3: ["coarse", 16, 24, "paper"],
    4: ["coarse", 14, 16, 20, 24, 32, "paper"],
}

# 3D runs at C_d 0.53 (mixing length, shifting with the Taylor correction, Boundary
# Conditions 3, c0 = 10 m/s), from t = 0, averaged over 3-6 s: (condition, H/dx label) -> stats.
RUNS_3D = {
    (1, "coarse"): "cond1_coarse_bc3_shift/from_t0_c10_cd053/stats_3-6",
    (2, "coarse"): "cond2_coarse_bc3_shift_c10/from_t0_cd053/stats_3-6",
    (3, "coarse"): "cond3_coarse_bc3_shift_c10/from_t0_cd053/stats_3-6",
    (4, "coarse"): "cond4_coarse_bc3_shift_c10/from_t0_cd053/stats_3-6",
    (4, 14): "cond4_coarse_bc3_shift_c10/dx14_from_t0_cd053/stats_3-6",
}

# The same with the drag sampling answer 2 (the first layer's drag at the cap's own velocity).
RUNS_3D_S2 = {
    (4, "coarse"): "cond4_coarse_bc3_shift_c10/s2_from_t0_cd053/stats_3-6",
}


def answer(text, label):
    """The first field of the case-file line whose comment contains `label`."""
    for line in text.splitlines():
        if label in line:
            return line.split()[0]
    sys.exit("no '%s' line" % label)


def replace(text, label, value):
    """The case file with the first field of the `label` line's first comma group replaced."""
    pat = re.compile(r"^[^,\s]+(,\S*)?(\s+" + re.escape(label) + ")", re.M)
    out, n = pat.subn(lambda m: value + (m.group(1) or "") + m.group(2), text, count=1)
    if n != 1:
        sys.exit("no '%s' line to replace" % label)
    return out


def set_sampling(text, value):
    """The case file with the fourth item (the drag sampling) of the C_d line replaced."""
    pat = re.compile(r"^([^,\s]+,[^,\s]+,[^,\s]+,)[^,\s]+(\s+Flume: Cd)", re.M)
    out, n = pat.subn(lambda m: m.group(1) + value + m.group(2), text, count=1)
    if n != 1:
        sys.exit("no C_d line with four items to replace")
    return out


def ensure_binaries():
    """Builds target/release/sphysics and examples/flume_column when missing."""
    for exe, build in ((BIN, []), (COLUMN, ["--example", "flume_column"])):
        if not os.access(exe, os.X_OK):
            subprocess.run(["cargo", "build", "--release"] + build, cwd=ROOT, check=True)


def condition(n):
    """Condition n's shipped coarse case text (FlumeN_coarse_bc3_shift_c10.txt), its depth H
    and Table 1's bulk velocity."""
    base = open(os.path.join(ROOT, "legacy_inputs", "flume",
                             "Flume%d_coarse_bc3_shift_c10.txt" % n)).read()
    depth = float(answer(base, "Flume: periodic length").split(",")[2])
    measured = float(answer(base, "Flume: measured datum").split(",")[1])
    return base, depth, measured


def lattice_dx(n, base, depth, lat):
    """The dx of a lattice: "coarse" the case's, "paper" FlumeN_paper.txt's, else H / lat."""
    if lat == "coarse":
        return float(answer(base, "Flume: particle spacing dx"))
    if lat == "paper":
        paper = open(os.path.join(ROOT, "legacy_inputs", "flume",
                                  "Flume%d_paper.txt" % n)).read()
        return float(answer(paper, "Flume: particle spacing dx"))
    return depth / float(lat)


def generate(base, cd, dx, sampling, case, folder):
    """Writes `base` with the C_d (a string), dx and drag sampling answers replaced to `case`
    and generates it into `folder` (INDAT and IPART, no run)."""
    text = replace(base, "Flume: Cd", cd)
    text = replace(text, "Flume: particle spacing dx", repr(dx))
    text = set_sampling(text, sampling)
    os.makedirs(folder, exist_ok=True)
    with open(case, "w") as f:
        f.write(text)
    subprocess.run([BIN, "gen", "--dim", "3", "-o", folder, case], check=True,
                   stdout=subprocess.DEVNULL)


def column(folder):
    """Steady U_bulk, steady U_1, C_d for Table 1 (or None), 3-6 s mean of the transient."""
    out = subprocess.run([COLUMN, folder, "6", "0.1"], check=True, capture_output=True,
                         text=True).stdout
    steady = re.search(r"^steady at C_d \S+: U_bulk (\S+) m/s.*U by layer \[([^,\]]+)", out,
                       re.M)
    cd = re.search(r"^C_d for the measured U_bulk \S+: (\S+)", out, re.M)
    rows = [l.split() for l in out.splitlines() if re.match(r"^\d+\.\d+ ", l)]
    window = [float(r[1]) for r in rows if 3.0 - 1e-9 <= float(r[0]) <= 6.0 + 1e-9]
    return (float(steady.group(1)), float(steady.group(2)),
            float(cd.group(1)) if cd else None, sum(window) / len(window))


def main():
    args = sys.argv[1:]
    cd = "0.53"
    sampling = "1"
    keep = None
    while args:
        a = args.pop(0)
        if a == "--cd":
            cd = args.pop(0)
        elif a == "--sampling":
            sampling = args.pop(0)
        elif a == "--keep":
            keep = args.pop(0)
        else:
            sys.exit(__doc__)
    ensure_binaries()
    work = keep or tempfile.mkdtemp(prefix="flume_column_")
    print("| condition | H/dx | dx (mm) | column steady Ū (m/s), vs Table 1 | steady U_1 (m/s)"
          " | column 3–6 s mean from the power law (m/s) | C_d for Table 1's Ū"
          " | 3D run, 3–6 s Ū (m/s), vs Table 1 |")
    print("|---|---|---|---|---|---|---|---|")
    for n, lattices in LATTICES.items():
        base, depth, measured = condition(n)
        for lat in lattices:
            dx = lattice_dx(n, base, depth, lat)
            name = "cond%d_%s" % (n, lat)
            folder = os.path.join(work, name)
            case = os.path.join(work, name + ".txt")
            generate(base, cd, dx, sampling, case, folder)
            u, u1, cd_fit, mean = column(folder)
            if not keep:
                for f in os.listdir(folder):
                    os.remove(os.path.join(folder, f))
                os.rmdir(folder)
                os.remove(case)
            run = (RUNS_3D if sampling == "1" else RUNS_3D_S2 if sampling == "2" else {}).get(
                (n, lat))
            path = os.path.join(HERE, run, "summary.json") if run else None
            if path and os.path.exists(path):
                s = json.load(open(path))
                three_d = "%.4f (%s)" % (s["u_bulk"], pct(s["u_bulk"] / measured - 1))
            else:
                three_d = "–"
            print("| %d | %.1f | %.3f | %.4f (%s) | %.4f | %.4f | %s | %s |" % (
                n, depth / dx, dx * 1e3, u, pct(u / measured - 1), u1, mean,
                "%.3f" % cd_fit if cd_fit is not None else "none in 0.01–20", three_d))
    if not keep:
        os.rmdir(work)


if __name__ == "__main__":
    main()
