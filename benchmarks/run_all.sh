#!/usr/bin/env bash
# Re-take every figure of issue 6 (speed) into benchmarks/results/. On a quiet machine, with
# the steps raised (STEPS=100), these are the report's figures; each JSON line holds the load.
#   STEPS=100 benchmarks/run_all.sh
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PY:-python}
STEPS=${STEPS:-20}
OUT=benchmarks/results
mkdir -p "$OUT"
uptime | tee "$OUT/load.txt"
$PY benchmarks/bare_loop.py --threads 1 2 --repeat 10 --json > "$OUT/bare_loop.json"
for sps in current lagged; do
  for t in 1 2; do
    $PY -m slamsph.cli bench --case dam-break --steps "$STEPS" --threads $t \
        --set scheme.sps_gradient=$sps --json
  done
done > "$OUT/dam_break.jsonl"
# the terms of the issue's DualSPHysics run: Wendland, artificial viscosity, density diffusion,
# symplectic (Verlet-like) integrator, no SPS, no XSPH
for t in 1 2; do
  $PY -m slamsph.cli bench --case dam-break --steps "$STEPS" --threads $t \
      --set scheme.kernel=wendland --set scheme.viscosity=artificial --set scheme.sps=false \
      --set scheme.xsph_eps=0 --set scheme.integrator=symplectic --json
done > "$OUT/dam_break_dualsphysics_terms.jsonl"
for c in still-water wedge; do
  $PY -m slamsph.cli bench --case $c --steps "$STEPS" --threads 2 --json
done > "$OUT/other_cases.jsonl"
$PY benchmarks/scaling.py --threads 2 --out "$OUT" ${LARGE:+--large}
uptime | tee -a "$OUT/load.txt"
