#!/usr/bin/env python3
"""Where a flume run's bulk velocity is heading, from its FLUME_FORCES (REPORT.md, "Conditions 2
and 4 at C_d 0.80 to 9.8 s").

    compat/flume/settle.py FLUME_FORCES U_TABLE1 [--from 3] [--to T] [--step 1]

FLUME_FORCES has one row per output interval: time, interval, fluid mass, drive, bed drag, wall
drag, DBC-bed reaction, side-wall reaction, streamwise momentum px (README, "Rough-bed flume").
A run continued from its RESTART (INDAT restart answer 3) appends rows from the RESTART's time,
which is a little before the first run's last row; the continuation's rows replace the first
run's from there on, so a file of a run and its continuation reads as one run.

For each --step-long stretch from --from to --to it prints the interval-weighted mean of the
bulk velocity px / mass (and its deviation from U_TABLE1, Table 1's value), the four
resistances as shares of the drive, D1 = resistance / drive - 1 and the momentum's rate of
change over the stretch as a share of the drive (the two add up to zero when the budget
closes). Then the least-squares fit U(t) = U_inf + A exp(-(t - from) / tau) over the whole
span (tau on a 0.1 s grid up to 40 s, U_inf and A linear for each tau): an extrapolation, only
as good as the exponential form, which it states with the fit's rms.
No third-party modules."""
import argparse
import math


def read_rows(path):
    """FLUME_FORCES rows as float lists, a continuation's rows replacing the earlier ones."""
    rows = []
    with open(path) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            r = [float(x) for x in line.split()]
            start = r[0] - r[1]
            while rows and rows[-1][0] > start + 0.5 * r[1]:
                rows.pop()
            rows.append(r)
    return rows


def stretch(rows, t0, t1):
    """Interval-weighted means over the rows ending in (t0, t1]."""
    w = [r for r in rows if t0 < r[0] <= t1 + 1e-9]
    if len(w) < 2:
        return None
    total = sum(r[1] for r in w)

    def avg(i):
        return sum(r[i] * r[1] for r in w) / total

    drive = avg(3)
    shares = [avg(i) / drive for i in (4, 5, 6, 7)]
    dpdt = (w[-1][8] - w[0][8]) / (w[-1][0] - w[0][0])
    return {
        "from": w[0][0] - w[0][1],
        "to": w[-1][0],
        "u": avg(8) / avg(2),
        "shares": shares,
        "d1": sum(shares) - 1.0,
        "dpdt": dpdt / drive,
    }


def fit(rows, t0, t1):
    """U_inf, A, tau and rms of U = U_inf + A exp(-(t - t0)/tau) over (t0, t1]."""
    pts = [(r[0], r[8] / r[2]) for r in rows if t0 < r[0] <= t1 + 1e-9]
    best = None
    for i in range(1, 401):
        tau = 0.1 * i
        xs = [math.exp(-(t - t0) / tau) for t, _ in pts]
        ys = [u for _, u in pts]
        n = len(xs)
        sx, sy = sum(xs), sum(ys)
        sxx = sum(x * x for x in xs)
        sxy = sum(x * y for x, y in zip(xs, ys))
        den = n * sxx - sx * sx
        if den <= 0.0:
            continue
        a = (n * sxy - sx * sy) / den
        u = (sy - a * sx) / n
        res = sum((u + a * x - y) ** 2 for x, y in zip(xs, ys))
        if best is None or res < best[0]:
            best = (res, tau, u, a)
    res, tau, u, a = best
    return u, a, tau, math.sqrt(res / len(pts)), pts[-1]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("forces")
    ap.add_argument("u_table1", type=float)
    ap.add_argument("--from", dest="t0", type=float, default=3.0)
    ap.add_argument("--to", dest="t1", type=float, default=1e9)
    ap.add_argument("--step", type=float, default=1.0)
    a = ap.parse_args()
    rows = read_rows(a.forces)
    t1 = min(a.t1, rows[-1][0])
    ref = a.u_table1
    print("| stretch (s) | Ū (m/s), vs Table 1 | bed drag | wall drag | DBC bed | side walls "
          "| D1 | dP/dt / drive |")
    print("|---|---|---|---|---|---|---|---|")
    t = a.t0
    while t < t1 - 1e-9:
        s = stretch(rows, t, min(t + a.step, t1))
        if s is None:
            break
        sh = " | ".join(f"{x:.3f}" for x in s["shares"])
        print(f"| {s['from']:.2f}–{s['to']:.2f} | {s['u']:.4f} ({(s['u'] / ref - 1) * 100:+.1f} %) "
              f"| {sh} | {s['d1'] * 100:+.1f} % | {s['dpdt'] * 100:+.1f} % |")
        t += a.step
    u, amp, tau, rms, last = fit(rows, a.t0, t1)
    print()
    print(f"fit over {a.t0:g}–{last[0]:.2f} s: U_inf {u:.4f} m/s ({(u / ref - 1) * 100:+.1f} %), "
          f"A {amp:+.4f} m/s, tau {tau:.1f} s, rms {rms:.5f} m/s; "
          f"Ū at {last[0]:.2f} s {last[1]:.4f} m/s ({(last[1] / ref - 1) * 100:+.1f} %)")


if __name__ == "__main__":
    main()
