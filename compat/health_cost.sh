#!/usr/bin/env bash
# What the health check costs, on 2D test case 1 (300 steps) and 3D test case 5 (20 steps), one
# thread each: the share of the main loop's wall time spent inside the check (timed in the
# run, `sphysics bench` prints it), and whole runs with and without it in turn (A B A B ...),
# whose CPU µs per particle-step ratio also carries the machine's noise.
# Usage: compat/health_cost.sh [BIN] [PAIRS]
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${1:-target/release/sphysics}
PAIRS=${2:-9}
W=$(mktemp -d)
"$BIN" gen --dim 2 legacy_inputs/Case1.txt -o "$W/case1" > /dev/null
"$BIN" gen --dim 3 legacy_inputs/Case5_3D.txt -o "$W/case5" > /dev/null
us() { "$BIN" bench "$@" --threads 1 2>&1 | awk -F': ' '/CPU us per particle-step/ {u=$2} /health check/ {split($2, h, ", "); sub(/ %.*/, "", h[2]); s=h[2]} END {print u, (s == "" ? "-" : s)}'; }
for c in "case1 300" "case5 20"; do
  set -- $c
  ratios=(); shares=()
  for i in $(seq "$PAIRS"); do
    read -r a share < <(us "$W/$1" --steps "$2")
    read -r b _ < <(us "$W/$1" --steps "$2" --no-health)
    r=$(awk -v a="$a" -v b="$b" 'BEGIN {printf "%.4f", a / b}')
    ratios+=("$r"); shares+=("$share")
    echo "$1 pair $i: with $a, without $b µs per particle-step, ratio $r; inside the check $share % of the loop"
  done
  med() { sort -n | awk '{v[NR]=$1} END {printf "%.4f (min %.4f, max %.4f)", v[int((NR+1)/2)], v[1], v[NR]}'; }
  echo "$1: inside the check, median $(printf '%s\n' "${shares[@]}" | med) % of the main loop's wall time"
  echo "$1: whole runs, median ratio with/without $(printf '%s\n' "${ratios[@]}" | med), $PAIRS pairs"
done
rm -rf "$W"
