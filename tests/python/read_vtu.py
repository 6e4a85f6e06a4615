#!/usr/bin/env python3
"""Independent reader for the ParaView files `sphysics` writes (used by tests/vtu.rs).

Usage: read_vtu.py FILE [FILE ...]

Prints one JSON object keyed by each FILE as given:
  * a `.vtu` is read with meshio and gives
      {"points": A, "point_data": {name: A}, "field_data": {name: A},
       "cells": [{"type": str, "count": int, "connectivity": [int, ...]}]}
    where A = {"dtype": str, "shape": [int, ...], "values": [str, ...]} holds the flattened
    values as text: repr() of each float (which parses back to the same binary64 value) or
    the integer in decimal.
  * a `.pvd` is read with xml.etree and gives
      {"datasets": [{"timestep": str, "file": str, "exists": bool}]}
    with `exists` telling whether the file exists relative to the .pvd.
Exits non-zero with a message on stderr when a file cannot be read.
"""

import json
import os
import sys
import xml.etree.ElementTree as ET


def array(a):
    import numpy as np

    a = np.asarray(a)
    flat = a.ravel()
    if np.issubdtype(a.dtype, np.floating):
        values = [repr(float(x)) for x in flat]
    else:
        values = [str(int(x)) for x in flat]
    return {"dtype": str(a.dtype), "shape": list(a.shape), "values": values}


def read_vtu(path):
    import meshio

    m = meshio.read(path, file_format="vtu")
    return {
        "points": array(m.points),
        "point_data": {k: array(v) for k, v in m.point_data.items()},
        "field_data": {k: array(v) for k, v in m.field_data.items()},
        "cells": [
            {
                "type": c.type,
                "count": int(len(c.data)),
                "connectivity": [int(x) for x in c.data.ravel()],
            }
            for c in m.cells
        ],
    }


def read_pvd(path):
    root = ET.parse(path).getroot()
    if root.get("type") != "Collection":
        raise ValueError(f"{path}: VTKFile type is {root.get('type')!r}, not 'Collection'")
    base = os.path.dirname(path)
    out = []
    for d in root.iter("DataSet"):
        f = d.get("file")
        out.append(
            {
                "timestep": d.get("timestep"),
                "file": f,
                "exists": os.path.isfile(os.path.join(base, f)),
            }
        )
    return {"datasets": out}


def main(argv):
    if len(argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    result = {}
    for path in argv[1:]:
        try:
            result[path] = read_pvd(path) if path.endswith(".pvd") else read_vtu(path)
        except Exception as e:  # report which file failed, then fail
            print(f"read_vtu.py: {path}: {type(e).__name__}: {e}", file=sys.stderr)
            return 1
    json.dump(result, sys.stdout)
    sys.stdout.write("\n")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
