#!/usr/bin/env bash
# One Table-1 condition of Gabreil et al. (2022) end to end: generate, run to t = 6 s,
# post-process the 3–6 s window, for the mixing-length model and (coarse only) the stock SPS.
#
#   compat/flume/run_condition.sh N [coarse|paper] [RUNS_DIR] [VARIANT]
#
# N = 1..4. VARIANT picks the case files' suffix: at the coarse dx the default `bc3_shift`
# (Boundary Conditions 3 and particle shifting, REPORT.md "Particle shifting: the remedy": the cases
# FlumeN_coarse_bc3_shift.txt and FlumeN_coarse_stockSPS_bc3_shift.txt), `plain` for the
# original FlumeN_coarse.txt and its stock twin, `bc3_shift_c10` for the shifting cases at
# c0 = 10 m/s (half the steps, about 1.2 h per case; the first layer settles on the bed and D1
# is +6.7 % instead of +3.9 % on condition 1: REPORT.md "Cost of the shifting cases"),
# `bc3_shift_c10_dev` for those with the developed start (the one-column model's steady profile
# instead of the power law: REPORT.md "The developed start on condition 4"); the paper's dx has
# only `plain`.
# Results: RUNS_DIR/<case name in lower case>/stats/summary.md (and the CSV/SVG beside it) for
# each case, the stock-SPS twin too at the coarse dx. At the coarse dx a run takes about
# 2.1 h on 2 cores (bc3_shift), 1.2 h (bc3_shift_c10), 1.3-1.6 h (plain); at the paper's dx
# about 200 h (see REPORT.md).
#
# CD=0.53 compat/flume/run_condition.sh N ... runs the cases with the drag coefficient C_d
# replaced (the shipped cases have 0.45; REPORT.md "C_d calibration": 0.53 holds condition 1's
# Ū in a restart, but from t = 0 moves it by 2 % only, REPORT.md "Condition 1 from t = 0 with
# C_d = 0.53 and the pairwise correction"): the edited case is
# written beside the run as <case>_cd<CD>.txt and the run goes to <case>_cd<CD>/.
#
# DX=0.0072857142857 compat/flume/run_condition.sh 4 ... replaces the particle spacing answer
# the same way (here H/dx = 14 instead of the coarse 12: REPORT.md "Condition 4 in 3D at H/dx = 14";
# the cost grows as dx^-4, about 1.85 x the coarse case's there); with CD too, both are
# replaced and the case is <case>_cd<CD>_dx<DX>.txt.
#
# SAMPLING=2 compat/flume/run_condition.sh N ... replaces the drag sampling answer (the
# fourth item of the C_d line; the shipped cases have 1, the layer average) the same way:
# 2 charges the first layer's drag at the cap's own velocity (REPORT.md "The first layer's
# drag at the cap's own velocity, in 3D"); the case is <case>[_cd<CD>][_dx<DX>]_s<SAMPLING>.txt.
#
# FILTER=22 compat/flume/run_condition.sh N ... replaces the density filter answer (the case's
# fourth line; the shipped shifting cases have 12, shifting with the Taylor correction; 22 is
# the pairwise, momentum-conserving correction: REPORT.md "C_d calibration, the stock SPS run
# and the momentum-conserving shift"); the case gets the
# suffix _f<FILTER>. BEDMASS=2 multiplies the masses of the dynamic boundary particles (bed and
# side walls) in the generated IPART by 2 (compat/flume/full_mass_bed.py; the generator gives
# them half the fluid's mass: REPORT.md "A bed that receives the first layer's stress" and
# "The full-mass experiment with the pairwise correction"), so the case
# is generated and run in two steps (`sphysics gen`, the IPART edit, `sphysics run`) instead
# of `sphysics case`; the run folder gets the suffix _m<BEDMASS>. BC=13 replaces the Boundary
# Conditions answer instead (13: Boundary Conditions 3 with the boundary particles at the
# fluid's mass, the generator's own answer for what BEDMASS=2 does to IPART; README), suffix
# _bc<BC>. STOCK=0 skips the stock twin.
set -euo pipefail
n=${1:?condition 1-4}
res=${2:-coarse}
runs=${3:-runs}
root=$(cd "$(dirname "$0")/../.." && pwd)
bin=${SPHYSICS:-$root/target/release/sphysics}
[ -x "$bin" ] || (cd "$root" && cargo build --release)
mkdir -p "$runs"
variant=${4:-$([ "$res" = coarse ] && echo bc3_shift || echo plain)}
suffix=$([ "$variant" = plain ] && echo "" || echo "_$variant")
variants=("Flume${n}_${res}${suffix}")
[ "$res" = coarse ] && [ "${STOCK:-1}" != 0 ] && variants+=("Flume${n}_${res}_stockSPS${suffix}")
# derive SUFFIX SED_SCRIPT: the case so far with SED_SCRIPT applied becomes the case, written
# as $runs/<case name><SUFFIX>.txt. need PATTERN WHAT: stop unless the case has such a line.
derive() {
    v="$v$1"
    sed -E "$2" "$case_file" > "$runs/$v.txt"
    case_file="$runs/$v.txt"
}
need() {
    grep -q "$1" "$case_file" || { echo "no $2 line in $case_file" >&2; exit 1; }
}
for v in "${variants[@]}"; do
    case_file="$root/legacy_inputs/flume/$v.txt"
    if [ -n "${CD:-}" ]; then
        need "Flume: Cd" "C_d"
        derive "_cd$CD" "s/^[^,[:space:]]+(,[^[:space:]]*[[:space:]]+Flume: Cd)/$CD\1/"
    fi
    if [ -n "${DX:-}" ]; then
        need "Flume: particle spacing dx" "dx"
        line=$(grep "Flume: particle spacing dx" "$case_file")
        depth=$(grep "Flume: periodic length" "$case_file" | awk '{print $1}' | cut -d, -f3)
        was=$(echo "$line" | awk '{print $1}')
        new=$(awk -v h="$depth" -v d="$DX" 'BEGIN { printf "%.1f", h / d }')
        old=$(awk -v h="$depth" -v d="$was" 'BEGIN { printf "%.1f", h / d }')
        how=$(awk -v a="$DX" -v b="$was" 'BEGIN { print (a < b ? "finer" : "coarser") }')
        derive "_dx$DX" "s/^[^[:space:]]+( +Flume: particle spacing dx).*/$DX\1 (H\/dx = $new, $how than the coarse $old)/"
    fi
    if [ -n "${SAMPLING:-}" ]; then
        need "Flume: Cd" "C_d"
        derive "_s$SAMPLING" "s/^([^,]+,[^,]+,[^,]+,)[^[:space:]]+([[:space:]]+Flume: Cd)/\1$SAMPLING\2/; s/sampling \(1 = layer average\)/sampling (SAMPLING=$SAMPLING)/"
    fi
    if [ -n "${FILTER:-}" ]; then
        sed -n 4p "$case_file" | grep -q "Density Filter" \
            || { echo "no density filter line 4 in $case_file" >&2; exit 1; }
        derive "_f$FILTER" "4s/^[^[:space:]]+/$FILTER/"
    fi
    if [ -n "${BC:-}" ]; then
        need "Boundary Conditions" "Boundary Conditions"
        derive "_bc$BC" "s/^[^[:space:]]+( +Boundary Conditions)/$BC\1/"
    fi
    dir="$runs/$(echo "$v" | tr '[:upper:]' '[:lower:]')"
    if [ -n "${BEDMASS:-}" ]; then
        dir="${dir}_m$BEDMASS"
        mkdir -p "$dir"
        cp "$case_file" "$dir/"
        { "$bin" gen --dim 3 -o "$dir" "$case_file"
          SPHYSICS="$bin" python3 "$root/compat/flume/full_mass_bed.py" "$dir" "$BEDMASS"
          "$bin" run "$dir"; } > "$dir.log"
    else
        "$bin" case --dim 3 -o "$dir" "$case_file" > "$dir.log"
    fi
    "$bin" stats "$dir" --from 3 --to 6 | tee "$dir.summary.md"
done
