#!/usr/bin/env python3
"""Two near-bed changes tried on the one-column model, not in the solver: do they make the
flume model's bulk velocity independent of the lattice? (REPORT.md, "Two near-bed changes,
tried on the column only".)

    compat/flume/column_variants.py [--cd 0.53] [--datum-scale F]

A replica of `solver::column`'s steady solve (layers j = 1..N at z = j dx, U_0 = 0 at the
datum, stress (nu + l^2 |G|) G at the interfaces with l = kappa z sqrt(1 - z/H), the layer drag
1/2 C_d a_f(z_j) U_j |U_j| with a_f averaged over the layer as `Roughness::particle_density`
does, the top layer's speed found by bisection so that U_0 = 0). Its "model" column equals
`column_resolution.py`'s Rust column to the printed digits (the check: compare the two tables).
Per condition and lattice it prints the steady U_bulk of
  model    the column as the solver has it;
  datum    the datum stress from the log law, (kappa U_1 / ln(dx / z0))^2, with z0 fixed at the
           value the model's one-dx difference implies on the paper's lattice,
           z0 = dx_p exp(-2 / sqrt(1 - dx_p / 2H)), so the paper's lattice is unchanged but
           for the laminar part of that stress;
  drag     the drag of each layer from the velocity at the cap's own heights, u(s) linear
           between (0, 0) and the layers (z_j, U_j), integrated against the cap's chord over
           the layer's cell (fixed-point iteration on the weights);
  both     the two together.
With --datum-scale F the datum stress of every column is F times the model's (F = 0.2 puts
the datum's share of the drive near the 0.20 the DBC bed carries in the 3D runs; REPORT.md,
"Condition 4 in 3D at H/dx = 14").
The case parameters are read from legacy_inputs/flume/FlumeN_coarse_bc3_shift_c10.txt and
FlumeN_paper.txt. No third-party modules."""
import math
import os
import sys

from validation_table import pct

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
G = 9.810000419616699  # SPHysics' g = 9.81 in single precision, as the generator tilts it

LATTICES = {1: ["coarse", 16, 24, "paper"], 2: ["coarse", 16, 24, "paper"],
            3: ["coarse", 16, 24, "paper"], 4: ["coarse", 14, 16, 20, 24, 32, "paper"]}


def answer(path, label):
    """The comma-separated first field of the case-file line whose comment has `label`."""
    for line in open(path):
        if label in line:
            return [float(x) for x in line.split()[0].split(",")]
    sys.exit("no '%s' line in %s" % (label, path))


def chord_integral(r, h_d, a, b):
    """The exposed cap's chord (sphere radius r, crest h_d above the datum) integrated over
    a <= s <= b, clipped to the cap (`Roughness::chord_integral`)."""
    a, b = max(a, 0.0), min(b, h_d)
    if b <= a:
        return 0.0
    sc = h_d - r

    def f(s):
        t = min(max(s - sc, -r), r)
        return t * math.sqrt(max(r * r - t * t, 0.0)) + r * r * math.asin(t / r)
    return f(b) - f(a)


def layer_cell(dx, s):
    """The drag cell of a particle at height s: s +- dx/2, the first one reaching down to the
    datum (`Roughness::particle_density`, sampling 1)."""
    return (0.0 if s < 1.5 * dx else s - 0.5 * dx), s + 0.5 * dx


class Column:
    """The steady column of one condition on one lattice (see the module text)."""

    def __init__(self, case, dx, c_d, z0=None, cap_velocity=False, datum_scale=1.0):
        self.depth = case["depth"]
        self.dx = dx
        self.n = int(round(self.depth / dx))
        self.drive = G * math.sin(math.atan(case["slope"]))
        self.nu, self.kappa, self.c_d = case["nu"], case["kappa"], c_d
        self.r = 0.5 * case["diameter"]
        self.h_d = case["h_d"]
        self.planar = 0.5 * math.sqrt(3.0) * case["diameter"] ** 2
        self.z0 = z0
        self.cap_velocity = cap_velocity
        self.datum_scale = datum_scale
        self.weights = None

    def chord_integral(self, a, b):
        return chord_integral(self.r, self.h_d, a, b)

    def cell(self, j):
        return layer_cell(self.dx, j * self.dx)

    def density(self, j):
        lo, hi = self.cell(j)
        return self.chord_integral(lo, hi) / (self.planar * self.dx)

    def drag(self, j, u):
        a = self.weights[j - 1] if self.weights else self.density(j)
        return 0.5 * self.c_d * a * u * abs(u)

    def gradient(self, j, tau):
        if j == 0:
            tau /= self.datum_scale
        a = abs(tau)
        if j == 0 and self.z0 is not None:
            g = math.sqrt(a) * math.log(self.dx / self.z0) / (self.kappa * self.dx)
        else:
            z = (j + 0.5) * self.dx
            l = self.kappa * z * math.sqrt(1.0 - z / self.depth) if 0 < z < self.depth else 0.0
            g = 2 * a / (self.nu + math.sqrt(self.nu ** 2 + 4 * l * l * a)) if l > 0 else a / self.nu
        return math.copysign(g, tau)

    def shoot(self, top):
        u = [0.0] * self.n
        u[-1] = top
        tau, below = 0.0, top
        for j in range(self.n, 0, -1):
            tau += self.dx * (self.drive - self.drag(j, u[j - 1]))
            below = u[j - 1] - self.dx * self.gradient(j - 1, tau)
            if j >= 2:
                u[j - 2] = below
        return below, u

    def solve(self):
        lo, hi = 0.0, 1.0
        while self.shoot(hi)[0] < 0.0:
            hi *= 2.0
        for _ in range(200):
            mid = 0.5 * (lo + hi)
            if self.shoot(mid)[0] < 0.0:
                lo = mid
            else:
                hi = mid
        return self.shoot(0.5 * (lo + hi))[1]

    def cap_weights(self, u):
        """a_eff of each layer: the cap's chord times u(s)^2 over the cell, divided by U_j^2."""
        def speed(s):
            k = min(int(s // self.dx), self.n)
            if k >= self.n:
                return u[-1]
            lo = 0.0 if k == 0 else u[k - 1]
            return lo + (u[k] - lo) * (s - k * self.dx) / self.dx
        out = []
        for j in range(1, self.n + 1):
            lo, hi = self.cell(j)
            hi = min(hi, self.h_d)
            if hi <= lo or u[j - 1] == 0.0:
                out.append(0.0)
                continue
            m = 200
            total = 0.0
            for i in range(m):
                a, b = lo + (hi - lo) * i / m, lo + (hi - lo) * (i + 1) / m
                total += self.chord_integral(a, b) * speed(0.5 * (a + b)) ** 2
            out.append(total / (self.planar * self.dx) / u[j - 1] ** 2)
        return out

    def steady(self):
        """(U_bulk, drag share) of the steady profile."""
        u = self.solve()
        if self.cap_velocity:
            for _ in range(100):
                w = self.cap_weights(u)
                done = self.weights and max(abs(a - b) for a, b in zip(w, self.weights)) < 1e-10
                self.weights = w
                u = self.solve()
                if done:
                    break
        drag = sum(self.drag(j, u[j - 1]) for j in range(1, self.n + 1))
        return sum(u) / self.n, drag / (self.drive * self.n)


def main():
    args = sys.argv[1:]
    c_d, scale = 0.53, 1.0
    while args:
        flag = args.pop(0)
        if flag == "--cd" and args:
            c_d = float(args.pop(0))
        elif flag == "--datum-scale" and args:
            scale = float(args.pop(0))
        else:
            sys.exit(__doc__)
    print("| condition | H/dx | model Ū (vs Table 1) | datum: log-law datum stress | drag: drag at the"
          " cap's own velocity | both |")
    print("|---|---|---|---|---|---|")
    for n, lattices in LATTICES.items():
        path = os.path.join(ROOT, "legacy_inputs", "flume", "Flume%d_coarse_bc3_shift_c10.txt" % n)
        paper = os.path.join(ROOT, "legacy_inputs", "flume", "Flume%d_paper.txt" % n)
        diameter, h_d = answer(path, "Flume: roughness sphere")
        case = {"depth": answer(path, "Flume: periodic length")[2],
                "slope": answer(path, "Flume: bed slope")[0],
                "nu": answer(path, "kinematic viscosity")[0],
                "kappa": answer(path, "mixing-length distribution")[1],
                "diameter": diameter, "h_d": h_d}
        measured = answer(path, "Flume: measured datum")[1]
        dx_p = answer(paper, "Flume: particle spacing dx")[0]
        z0 = dx_p * math.exp(-2.0 / math.sqrt(1.0 - dx_p / (2.0 * case["depth"])))

        def cell(u):
            return "%.4f (%s)" % (u, pct(u / measured - 1))
        for lat in lattices:
            dx = (answer(path, "Flume: particle spacing dx")[0] if lat == "coarse"
                  else dx_p if lat == "paper" else case["depth"] / lat)
            row = [Column(case, dx, c_d, datum_scale=scale).steady()[0],
                   Column(case, dx, c_d, z0=z0, datum_scale=scale).steady()[0],
                   Column(case, dx, c_d, cap_velocity=True, datum_scale=scale).steady()[0],
                   Column(case, dx, c_d, z0=z0, cap_velocity=True,
                          datum_scale=scale).steady()[0]]
            print("| %d | %.1f | %s |" % (n, case["depth"] / dx, " | ".join(cell(u) for u in row)))


if __name__ == "__main__":
    main()
