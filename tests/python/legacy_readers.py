#!/usr/bin/env python3
"""The numpy side of tests/legacy_readers_*.rs: reads SPHysics files the way a PySPH-style
SPHysics reader does and compares with what the Rust side's strict readers found.

Usage: python3 tests/python/legacy_readers.py SPEC.json

SPEC.json (written by the Rust test):
  "tables":   [{path, rows, cols, first, last, colsum, abssum, wsum}]  IPART / PART_nnnn / EPART
  "matlabin": [{path, values}]                                          7 values, in file order
  "indat":    [{path, dx, dy, dz, h, np, nb, nbf}]                       expected records 22-28

Checks:
  - numpy.loadtxt(path) of each table has shape (rows, cols) (7 in 2D, 9 in 3D); its first and
    last rows equal the Rust-parsed values exactly; its column sums, and the row-weighted sums
    sum_i (i+1)*x_ij, agree to rounding.
  - numpy.loadtxt(matlabin) is 7 values equal to the Rust-parsed ones.
  - INDAT read line by line (record k is line k), records 22-28 parsed with float(), equal
    dx, dy, dz, h (relative 1e-7: es13.7 and REAL(4) list-directed text) and np, nb, nbf
    (integers, exactly).
Exits 1 with a message on the first deviation, 0 after printing a one-line summary.
"""

import json
import math
import sys

import numpy


def fail(msg):
    print("legacy_readers.py: FAIL: " + msg, file=sys.stderr)
    sys.exit(1)


def close(a, b, abs_tol):
    return math.isclose(a, b, rel_tol=1e-12, abs_tol=abs_tol)


def check_table(t):
    path = t["path"]
    a = numpy.loadtxt(path)
    if a.shape != (t["rows"], t["cols"]):
        fail("%s: numpy.loadtxt shape %s, expected (%d, %d)" % (path, a.shape, t["rows"], t["cols"]))
    for name, row, want in (("first", a[0], t["first"]), ("last", a[-1], t["last"])):
        got = [float(x) for x in row]
        if got != want:
            fail("%s: %s row %r, the strict reader found %r" % (path, name, got, want))
    n = a.shape[0]
    colsum = a.sum(axis=0)
    wsum = (numpy.arange(1, n + 1, dtype=float)[:, None] * a).sum(axis=0)
    for j in range(t["cols"]):
        tol = 1e-12 * t["abssum"][j] + 1e-300
        if not close(float(colsum[j]), t["colsum"][j], tol):
            fail("%s: column %d sums to %r, expected %r" % (path, j + 1, float(colsum[j]), t["colsum"][j]))
        if not close(float(wsum[j]), t["wsum"][j], tol * n):
            fail("%s: column %d weighted sum %r, expected %r (rows reordered?)"
                 % (path, j + 1, float(wsum[j]), t["wsum"][j]))


def check_matlabin(m):
    path = m["path"]
    a = numpy.loadtxt(path)
    if a.shape != (7,):
        fail("%s: numpy.loadtxt shape %s, expected (7,)" % (path, a.shape))
    got = [float(x) for x in a]
    if got != m["values"]:
        fail("%s: values %r, expected %r" % (path, got, m["values"]))


INDAT_RECORDS = ((22, "dx"), (23, "dy"), (24, "dz"), (25, "h"), (26, "np"), (27, "nb"), (28, "nbf"))


def check_indat(d):
    path = d["path"]
    with open(path) as f:
        lines = f.readlines()
    if len(lines) < 47:
        fail("%s: %d records, expected at least 47" % (path, len(lines)))
    for k, name in INDAT_RECORDS:
        text = lines[k - 1]
        try:
            v = float(text)
        except ValueError:
            fail("%s: record %d (%s) %r is not a number" % (path, k, name, text))
        want = d[name]
        if name in ("np", "nb", "nbf"):
            if not v.is_integer() or int(v) != want:
                fail("%s: record %d (%s) = %r, expected %d" % (path, k, name, v, want))
        elif want == 0.0:
            if v != 0.0:
                fail("%s: record %d (%s) = %r, expected 0" % (path, k, name, v))
        elif not math.isclose(v, want, rel_tol=1e-7):
            fail("%s: record %d (%s) = %r, expected %r" % (path, k, name, v, want))


def main():
    if len(sys.argv) != 2:
        fail("usage: legacy_readers.py SPEC.json")
    with open(sys.argv[1]) as f:
        spec = json.load(f)
    if not spec["tables"] or not spec["indat"]:
        fail("empty spec")
    for t in spec["tables"]:
        check_table(t)
    for m in spec["matlabin"]:
        check_matlabin(m)
    for d in spec["indat"]:
        check_indat(d)
    print("numpy %s: %d tables, %d matlabin, %d INDAT ok"
          % (numpy.__version__, len(spec["tables"]), len(spec["matlabin"]), len(spec["indat"])))


if __name__ == "__main__":
    main()
