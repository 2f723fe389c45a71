#!/usr/bin/env bash
# Compares two sadr binaries on a shared, noisy host, R rounds of
# `bench free-region --n N --repeat REPEAT --json` each (every run the
# fastest of its REPEAT sweeps), alternating which goes first; prints each
# round's per-node times, the median of the per-round ratios B / A with
# their quartiles, and each binary's fastest run.
#
# By default the two run at the same moment, one per core: a busy host
# slows both members of a pair alike, so the ratio is far steadier than
# either time. With --alternate they run one after the other, so that
# neither shares the machine with the other (with REPEAT > 1 that steadies
# the comparisons on the busiest host).
#
#   scripts/bench-pair.sh [--alternate] OLD_BINARY NEW_BINARY [N] [ROUNDS] [REPEAT]
set -euo pipefail
alternate=0
if [ "${1:-}" = "--alternate" ]; then
  alternate=1
  shift
fi
if [ $# -lt 2 ]; then
  echo "usage: $0 [--alternate] BINARY_A BINARY_B [N=100000] [ROUNDS=10] [REPEAT=1]" >&2
  exit 2
fi
a=$1 b=$2 n=${3:-100000} rounds=${4:-10} repeat=${5:-1}
for bin in "$a" "$b"; do
  [ -x "$bin" ] || { echo "$0: not an executable: $bin" >&2; exit 2; }
done
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
run() { "$1" bench free-region --n "$n" --repeat "$repeat" --json >"$2"; }
per_node() { grep -o '"per_node_us": [0-9.]*' "$1" | head -1 | awk '{print $2}'; }
for r in $(seq 1 "$rounds"); do
  first=("$a" "$tmp/a") second=("$b" "$tmp/b")
  if [ $((r % 2)) -eq 0 ]; then
    first=("$b" "$tmp/b") second=("$a" "$tmp/a")
  fi
  if [ "$alternate" -eq 1 ]; then
    run "${first[@]}"
    run "${second[@]}"
  else
    run "${first[@]}" &
    run "${second[@]}" &
    wait
  fi
  echo "$(per_node "$tmp/a") $(per_node "$tmp/b")"
done | tee "$tmp/pairs"
awk '{print $2 / $1}' "$tmp/pairs" | sort -n | awk '{r[NR] = $1} END {
  printf "median ratio B/A %.3f (quartiles %.3f, %.3f; min %.3f, max %.3f; %d rounds)\n",
    r[int((NR + 1) / 2)], r[int((NR + 3) / 4)], r[int((3 * NR + 1) / 4)], r[1], r[NR], NR }'
awk 'NR == 1 {a = $1; b = $2} {if ($1 < a) a = $1; if ($2 < b) b = $2}
  END {printf "fastest run: A %.3f us, B %.3f us per node\n", a, b}' "$tmp/pairs"
