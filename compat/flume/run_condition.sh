#!/usr/bin/env bash
# One Table-1 condition of Gabreil et al. (2022) end to end: generate, run to t = 6 s,
# post-process the 3–6 s window, for the mixing-length model and (coarse only) the stock SPS.
#
#   compat/flume/run_condition.sh N [coarse|paper] [RUNS_DIR]
#
# N = 1..4. Results: RUNS_DIR/flumeN_RES/stats/summary.md (and the CSV/SVG beside it), and
# RUNS_DIR/flumeN_RES_stockSPS/stats for the stock-SPS run. At the coarse dx a run takes about
# 1.3-1.6 h on 2 cores; at the paper's dx about 100-300 h (see REPORT.md).
set -euo pipefail
n=${1:?condition 1-4}
res=${2:-coarse}
runs=${3:-runs}
root=$(cd "$(dirname "$0")/../.." && pwd)
bin=${SPHYSICS:-$root/target/release/sphysics}
[ -x "$bin" ] || (cd "$root" && cargo build --release)
mkdir -p "$runs"
variants=("Flume${n}_${res}")
[ "$res" = coarse ] && variants+=("Flume${n}_${res}_stockSPS")
for v in "${variants[@]}"; do
    dir="$runs/$(echo "$v" | tr '[:upper:]' '[:lower:]')"
    "$bin" case --dim 3 -o "$dir" "$root/legacy_inputs/flume/$v.txt" > "$dir.log"
    "$bin" stats "$dir" --from 3 --to 6 | tee "$dir.summary.md"
done
