#!/usr/bin/env bash
# The speed/accuracy trade (issue 6): 2D test case 1 and 3D test case 5, one family at a time
# (resolution, kernel, integrator, density-filter cadence, kernel correction), each run's CPU
# seconds against its error from the finest run. Writes compat/TRADEOFF.md and the Pareto plots
# compat/TRADEOFF_case1.svg, compat/TRADEOFF_case5.svg. About 30 minutes on 2 cores.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release --quiet
bin=target/release/sphysics
$bin tradeoff --tmax 0.6 --out 0.05 --dx 0.06,0.03,0.015 --probe 0.5,0,0.1 \
  -o compat/TRADEOFF_case1.md
$bin tradeoff --case legacy_inputs/Case5_3D.txt --dim 3 --tmax 0.2 --out 0.025 \
  --dx 0.045,0.03,0.0225 --probe 0.2,0.335,0.05 --front-from 0.45 \
  -o compat/TRADEOFF_case5.md
{
  cat <<'HEAD'
# The speed/accuracy trade

Produced by `compat/tradeoff.sh` (the commands are quoted in each section). Each family varies
one thing around the case as shipped; errors are against the finest-resolution run with the
shipped options (the best estimate of the converged answer): the fluid front (99.5th
percentile of x; case 5: of the particles that start in the reservoir, x < 0.45 m), the fluid
kinetic energy (relative to its peak), the pressure and density at a probe near the bed
(Shepard interpolation; pressure relative to ρ0 g h_SWL, density to ρ0), each the largest over
the PART times. CPU seconds are the solver's process CPU time on this 2-core machine (noisy:
±10% between repeats). The solver state is f64 only, so there is no f32/f64 family.

HEAD
  cat compat/TRADEOFF_case1.md
  echo
  cat compat/TRADEOFF_case5.md
} > compat/TRADEOFF.md
rm compat/TRADEOFF_case1.md compat/TRADEOFF_case5.md
echo "written: compat/TRADEOFF.md"
