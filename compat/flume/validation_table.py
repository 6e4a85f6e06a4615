#!/usr/bin/env python3
"""The validation table at the top of REPORT.md, read from the stored `sphysics stats` outputs.

    compat/flume/validation_table.py [--runs RUNS_DIR] [LABEL=STATS_DIR ...]

Without --runs it reads the validation set kept under compat/flume/: the four Table-1
conditions at the coarse dx (shifting, Boundary Conditions 3, c0 = 10 m/s, C_d 0.45), each
with its mixing-length run and its stock-SPS twin, both from t = 0 and averaged over the
window their summary.json names. With --runs it reads the same eight runs from the folders
`compat/flume/run_condition.sh N coarse RUNS_DIR bc3_shift_c10` writes
(RUNS_DIR/flumeN_coarse[_stocksps]_bc3_shift_c10/stats). LABEL=STATS_DIR pairs add columns
(LABEL starts with the condition number, e.g. `1cd0.53=runs/x/stats`); the run's
FLUME_FORCES is read from the stats folder's parent, only for summaries that lack the drift
and the thirds.
Every number printed comes from a summary.json that `sphysics stats` wrote; the paper's
numbers are docs/rough-channel.md §7's. No third-party modules."""
import json
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))

# (condition, model, stats folder relative to compat/flume)
DEFAULT = [
    ("1", "mixing", "cond1_coarse_bc3_shift/from_t0_c10/stats_3-6"),
    ("1", "stock", "cond1_coarse_bc3_shift/stock_from_t0_c10/stats_3-6"),
    ("2", "mixing", "cond2_coarse_bc3_shift_c10/stats_3-6"),
    ("2", "stock", "cond2_coarse_bc3_shift_c10/stock_from_t0/stats_3-6"),
    ("3", "mixing", "cond3_coarse_bc3_shift_c10/stats_3-6"),
    ("3", "stock", "cond3_coarse_bc3_shift_c10/stock_from_t0/stats_3-6"),
    ("4", "mixing", "cond4_coarse_bc3_shift_c10/stats_3-6"),
    ("4", "stock", "cond4_coarse_bc3_shift_c10/stock_from_t0/stats_3-6"),
]

# Gabreil et al. (2022) as quoted in docs/rough-channel.md §7 (conditions 1-4).
PAPER_U_ERR = {"1": 6.36, "2": 6.52, "3": 7.07, "4": 7.51}
PAPER_TAU_ERR = {"1": 16.50, "2": 14.67, "3": 21.55, "4": 10.76}
MEASURED_U = {"1": 0.28, "2": 0.35, "3": 0.36, "4": 0.43}


def forces_window(path, t0, t1):
    """Ū drift (linear fit × window / mean) and D1 over the window's thirds from a FLUME_FORCES
    file (columns: time interval mass drive drag_bed drag_wall react_bed react_wall px),
    weighting each row by its interval as `sphysics stats` does; None if the file is missing."""
    try:
        with open(path) as f:
            rows = [[float(x) for x in l.split()] for l in f if l.strip() and l[0] != "#"]
    except OSError:
        return None
    w = [v for v in rows if t0 + 1e-6 < v[0] <= t1 + 1e-6 and v[1] > 0]
    if len(w) < 6:
        return None
    t = [v[0] for v in w]
    u = [v[8] / v[2] for v in w]
    n = len(u)
    mt, mu = sum(t) / n, sum(u) / n
    slope = sum((a - mt) * (b - mu) for a, b in zip(t, u)) / sum((a - mt) ** 2 for a in t)
    # Per third: interval-weighted sums of Ū, resistance, drive, and the intervals themselves.
    thirds = [[0.0, 0.0, 0.0, 0.0] for _ in range(3)]
    for v in w:
        k = min(max(int(-(-3 * (v[0] - t0) // (t1 - t0))), 1), 3) - 1
        thirds[k][0] += v[1] * v[8] / v[2]
        thirds[k][1] += v[1] * (v[4] + v[5] + v[6] + v[7])
        thirds[k][2] += v[1] * v[3]
        thirds[k][3] += v[1]
    return {
        "drift": slope * (t1 - t0) / mu,
        "u_thirds": [th[0] / th[3] for th in thirds],
        "d1_thirds": [th[1] / th[2] - 1.0 for th in thirds],
    }


def pct(x, signed=True):
    """A percentage as the report writes it: one decimal, the minus sign U+2212."""
    return (("%+.1f %%" if signed else "%.1f %%") % (100.0 * x)).replace("-", "\u2212")


def rows(s, cond, ff):
    """(row label, cell) pairs of one run's summary.json (and of its FLUME_FORCES, ff)."""
    t0, t1 = s["window"]
    yl = s.get("wall_share_yang_lim")
    # Summaries written by an older `sphysics stats` lack these; then the run's FLUME_FORCES
    # gives the same numbers.
    drift = s.get("u_bulk_trend", ff["drift"] if ff else None)
    u_thirds = s.get("u_bulk_thirds", ff["u_thirds"] if ff else None)
    d1_thirds = s.get("d1_thirds", ff["d1_thirds"] if ff else None)
    return [
        ("window (s), frames", "%g–%g, %d" % (t0, t1, s["frames"])),
        ("bulk velocity Ū (m/s), vs Table 1 (target ±5 %)",
         "%.4f (%s)" % (s["u_bulk"], pct(s["u_bulk_error"]))),
        ("Ū drift over the window (linear fit)", pct(drift) if drift is not None else "—"),
        ("Ū (m/s) over the window's thirds (FLUME_FORCES)",
         " / ".join("%.4f" % x for x in u_thirds) if u_thirds else "—"),
        ("D1 over the window's thirds (FLUME_FORCES)",
         " / ".join(pct(x) for x in d1_thirds) if d1_thirds else "—"),
        ("centreline U error vs log law (paper %s)" % "/".join(
            "%.2f" % PAPER_U_ERR[c] for c in "1234"),
         "%s (%.2f %%)" % (pct(s["centreline_u_error"], False), PAPER_U_ERR[cond])),
        ("centreline τ error, SPS + viscous, % of τ_b (paper)",
         "%s (%.2f %%)" % (pct(s["centreline_tau_error"], False), PAPER_TAU_ERR[cond])),
        ("centreline τ error incl. resolved stress (D2)",
         pct(s["centreline_total_tau_error"], False)),
        ("SPS + viscous τ at the crest / τ_b", "%.3f" % s["crest_tau_over_tau_b"]),
        ("bed shear at the crest: peak / mean / walls × τ_b (paper peak 1.3–1.5)",
         "%.2f / %.2f / %.2f" % (s["bed_shear_peak"], s["bed_shear_mean"], s["bed_shear_wall"])),
        ("secondary flow: W sign changes, region width / H (paper 0.9–1.2)",
         "%d, %s" % (s["secondary_sign_changes"],
                     "—" if s["secondary_spacing_over_h"] is None
                     else "%.2f" % s["secondary_spacing_over_h"])),
        ("D1: resistance / drive − 1", pct(s["d1"])),
        ("D3: wall share (Yang–Lim)",
         "%s (%s)" % (pct(s["wall_share"], False), pct(yl, False) if yl is not None else "—")),
    ]


def main(argv):
    runs = [(c, m, os.path.join(HERE, d)) for c, m, d in DEFAULT]
    if argv[:1] == ["--runs"]:
        if len(argv) < 2:
            sys.exit("--runs needs a folder")
        base = argv[1]
        runs = [(c, m, os.path.join(base, "flume%s_coarse%s_bc3_shift_c10" % (
            c, "_stocksps" if m == "stock" else ""), "stats"))
            for c, m, _ in DEFAULT]
        argv = argv[2:]
    for a in argv:
        label, _, d = a.partition("=")
        if not d:
            sys.exit("expected LABEL=STATS_DIR, found %r" % a)
        cond = label[0] if label[:1] in "1234" else None
        if cond is None:
            sys.exit("LABEL must start with the condition number 1-4, found %r" % label)
        runs.append((cond, label[1:].strip(" _-") or "extra", d))
    cols = []
    for cond, model, d in runs:
        path = os.path.join(d, "summary.json")
        try:
            with open(path) as f:
                s = json.load(f)
        except (OSError, ValueError) as e:
            sys.exit("%s: %s" % (path, e))
        t0, t1 = s["window"]
        ff = None
        if any(k not in s for k in ("u_bulk_trend", "u_bulk_thirds", "d1_thirds")):
            ff = forces_window(os.path.join(os.path.dirname(os.path.normpath(d)), "FLUME_FORCES"),
                               t0, t1)
        cols.append(("%s %s" % (cond, model), rows(s, cond, ff)))
    labels = [r for r, _ in cols[0][1]]
    print("| condition, model | " + " | ".join(c for c, _ in cols) + " |")
    print("|---" * (len(cols) + 1) + "|")
    for i, lab in enumerate(labels):
        print("| %s | %s |" % (lab, " | ".join(r[i][1] for _, r in cols)))


if __name__ == "__main__":
    main(sys.argv[1:])
