#!/usr/bin/env python3
"""Give a generated flume case's dynamic boundary particles (bed and side walls) the fluid's
mass instead of SPHysicsgen's half mass (REPORT.md, "A bed that receives the first layer's
stress"): an edit of the generator's output; the Boundary Conditions answers 12 and 13 give the
same masses from the generator itself (REPORT.md, "The full-mass bed as a case answer").

    compat/flume/full_mass_bed.py GEN_DIR [FACTOR]

GEN_DIR is a folder written by `sphysics gen` (INDAT, IPART); the mass column (the ninth) of
IPART's first nb rows, the boundary particles, is multiplied by FACTOR (default 2) and written
back in IPART's own format (16-character Fortran E fields, 0.dddddddd mantissa). Then
`sphysics run GEN_DIR` runs it. nb comes from `sphysics info` through
`first_layer.case_of` (SPHYSICS names the binary; default target/release/sphysics). No
third-party modules."""
import math
import os
import sys

from first_layer import case_of


def fortran_e(x):
    """x as Fortran's E15.8: 0.dddddddd mantissa, two-digit signed exponent."""
    if x == 0.0:
        return "0.00000000E+00"
    e = math.floor(math.log10(abs(x))) + 1
    m = "%.8f" % (x / 10.0 ** e)
    if m.lstrip("-").startswith("1."):
        e += 1
        m = "%.8f" % (x / 10.0 ** e)
    return "%sE%+03d" % (m, e)


def main():
    args = sys.argv[1:]
    if not args or len(args) > 2:
        sys.exit(__doc__)
    folder = args[0]
    factor = float(args[1]) if len(args) > 1 else 2.0
    nb = case_of(folder)["nb"]
    path = os.path.join(folder, "IPART")
    lines = open(path).read().splitlines()
    for i in range(nb):
        fields = lines[i].split()
        if len(fields) != 9:
            sys.exit("%s:%d: expected 9 fields, found %d" % (path, i + 1, len(fields)))
        fields[8] = fortran_e(factor * float(fields[8]))
        lines[i] = "".join("%16s" % f for f in fields)
    open(path, "w").write("\n".join(lines) + "\n")
    print("%s: the mass of %d boundary particles multiplied by %g" % (path, nb, factor))


if __name__ == "__main__":
    main()
