#!/usr/bin/env bash
# Interleaved A/B of the whole bench (dam break, default scheme): another checkout against this
# one, alternating run by run so that the host's drift (up to 2x here) hits both alike. One
# JSON line per run, with "code" (old or new) and "src" added.
#   git worktree add /tmp/base <commit>
#   OLD=/tmp/base/src ROUNDS=3 THREADS="2 1" benchmarks/ab_bench.sh > benchmarks/results/ab.jsonl
set -euo pipefail
cd "$(dirname "$0")/.."
: "${OLD:?set OLD to the src folder of the other checkout}"
ROUNDS=${ROUNDS:-3}
STEPS=${STEPS:-40}
TAG='import json, sys; d = json.load(sys.stdin); d["code"], d["src"] = sys.argv[1], sys.argv[2]; print(json.dumps(d))'
for t in ${THREADS:-2 1}; do
  for r in $(seq "$ROUNDS"); do
    for code in old new; do
      if [ "$code" = old ]; then src=$OLD; else src=$PWD/src; fi
      PYTHONPATH=$src python -m slamsph.cli bench --case "${CASE:-dam-break}" --steps "$STEPS" \
          --threads "$t" --json | python -c "$TAG" "$code" "$src"
    done
  done
done
