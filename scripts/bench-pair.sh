#!/usr/bin/env bash
# Compares two sadr binaries on a shared, noisy host: both run
# `bench free-region --n N --json` at the same moment, one per core, for R
# rounds (alternating which starts first); prints each round's per-node
# times and the median of the per-round ratios B / A. A busy host slows
# both members of a pair alike, so the ratio is far steadier than either
# time (docs/benchmarks.md, "Free region, tenth session"). With REPEAT > 1
# each run is the fastest of REPEAT sweeps (`--repeat`), which steadies the
# ratio further ("Free region, seventeenth session").
#
#   scripts/bench-pair.sh OLD_BINARY NEW_BINARY [N] [ROUNDS] [REPEAT]
set -euo pipefail
if [ $# -lt 2 ]; then
  echo "usage: $0 BINARY_A BINARY_B [N=100000] [ROUNDS=10] [REPEAT=1]" >&2
  exit 2
fi
a=$1 b=$2 n=${3:-100000} rounds=${4:-10} repeat=${5:-1}
for bin in "$a" "$b"; do
  [ -x "$bin" ] || { echo "$0: not an executable: $bin" >&2; exit 2; }
done
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
per_node() { grep -o '"per_node_us": [0-9.]*' "$1" | head -1 | awk '{print $2}'; }
for r in $(seq 1 "$rounds"); do
  if [ $((r % 2)) -eq 1 ]; then
    "$a" bench free-region --n "$n" --repeat "$repeat" --json >"$tmp/a" &
    "$b" bench free-region --n "$n" --repeat "$repeat" --json >"$tmp/b" &
  else
    "$b" bench free-region --n "$n" --repeat "$repeat" --json >"$tmp/b" &
    "$a" bench free-region --n "$n" --repeat "$repeat" --json >"$tmp/a" &
  fi
  wait
  echo "$(per_node "$tmp/a") $(per_node "$tmp/b")"
done | tee "$tmp/pairs"
awk '{print $2 / $1}' "$tmp/pairs" | sort -n | awk '{r[NR] = $1} END {
  printf "median ratio B/A %.3f (min %.3f, max %.3f, %d rounds)\n", r[int((NR + 1) / 2)], r[1], r[NR], NR }'
