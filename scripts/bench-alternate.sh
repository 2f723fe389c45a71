#!/usr/bin/env bash
# Compares two sadr binaries one after the other instead of side by side
# (scripts/bench-pair.sh runs them at once, one per core, and so shares the
# machine between them): for R rounds, A then B (B then A on even rounds),
# each `bench free-region --n N --repeat REPEAT --json`, its time the
# fastest of its REPEAT sweeps. Prints each round's per-node times, the
# median of the per-round ratios B / A with its quartiles, and each
# binary's fastest run (docs/benchmarks.md, "Free region, seventeenth
# session").
#
#   scripts/bench-alternate.sh BINARY_A BINARY_B [N] [ROUNDS] [REPEAT]
set -euo pipefail
if [ $# -lt 2 ]; then
  echo "usage: $0 BINARY_A BINARY_B [N=100000] [ROUNDS=16] [REPEAT=3]" >&2
  exit 2
fi
a=$1 b=$2 n=${3:-100000} rounds=${4:-16} repeat=${5:-3}
for bin in "$a" "$b"; do
  [ -x "$bin" ] || { echo "$0: not an executable: $bin" >&2; exit 2; }
done
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
per_node() {
  "$1" bench free-region --n "$n" --repeat "$repeat" --json |
    grep -o '"per_node_us": [0-9.]*' | head -1 | awk '{print $2}'
}
for r in $(seq 1 "$rounds"); do
  if [ $((r % 2)) -eq 1 ]; then
    x=$(per_node "$a"); y=$(per_node "$b")
  else
    y=$(per_node "$b"); x=$(per_node "$a")
  fi
  echo "$x $y"
done | tee "$tmp/pairs"
awk '{print $2 / $1}' "$tmp/pairs" | sort -n | awk '{r[NR] = $1} END {
  printf "median ratio B/A %.3f (quartiles %.3f, %.3f; %d rounds)\n",
    r[int((NR + 1) / 2)], r[int((NR + 3) / 4)], r[int((3 * NR + 1) / 4)], NR }'
awk 'NR == 1 {a = $1; b = $2} {if ($1 < a) a = $1; if ($2 < b) b = $2}
  END {printf "fastest run: A %.3f us, B %.3f us per node\n", a, b}' "$tmp/pairs"
