#!/usr/bin/env bash
# Stability at the extremes: builds the release binary and writes compat/STABILITY.md and
# compat/STABILITY.svg (about an hour on 2 cores, most of it the tank's long run and the
# case-1 runs at coefficient 100 and CFL 0.05).
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release
./target/release/sphysics stability --long "${LONG:-1000000}" -o compat/STABILITY.md "$@"
