#!/usr/bin/env bash
# Regenerates docs/benchmarks.md and its charts (docs/benchmarks/*.svg)
# from one run of every benchmark, sadr and its peers in the same run:
#
#   - Delaunay, 10^4 .. 10^6 uniform points: sadr, spade, delaunator, cdt,
#     and when installed CGAL (Epick, Epeck) and Triangle (bench-peers.sh);
#   - free regions and stability radii of every node at 10^6 points, with
#     the tightening of the printed radii (bench free-region);
#   - CG and LEC relocation with certificates at 10^5 (bench relocate);
#   - Ruppert against spade, Triangle and CGAL Mesh_2 (bench-refine.sh);
#   - the stable refinement against sadr's Ruppert (bench refine).
#
# Usage: scripts/bench-report.sh [ROUNDS=3]   (about 6 minutes on 2 cores;
# run it on an otherwise idle machine: only the ratios mean anything).
set -euo pipefail
cd "$(dirname "$0")/.."
rounds=${1:-3}
# The peers a fresh machine lacks: CGAL (its programs are built on first
# use) and Triangle.
scripts/ensure-deps.sh --cgal --triangle
cargo build --release --quiet
sadr=target/release/sadr
# The raw outputs stay beside the page: `python3 scripts/bench_report.py
# docs/benchmarks/raw CORES DATE > docs/benchmarks.md` redraws it from them.
out=docs/benchmarks/raw
rm -rf "$out"
mkdir -p "$out"
for n in 10000 100000 1000000; do
  echo "bench-report: Delaunay, n = $n" >&2
  scripts/bench-peers.sh "$n" "$rounds" > "$out/peers-$n.txt"
done
echo "bench-report: free regions" >&2
$sadr bench free-region --n 1000000 --repeat "$rounds" --json > "$out/free-region.json"
for m in cg lec; do
  echo "bench-report: relocation ($m)" >&2
  $sadr bench relocate --n 100000 --method "$m" --json > "$out/relocate-$m.json"
done
echo "bench-report: refinement peers" >&2
scripts/bench-refine.sh 1.5e-6 "$rounds" 2> /dev/null > "$out/refine.md"
echo "bench-report: stable refinement" >&2
for d in square-hole docs/domains/key.poly; do
  $sadr bench refine --algorithm stable --domain "$d" --repeat "$rounds" --json --quiet > "$out/stable-$(basename "$d" .poly).json"
done
python3 scripts/bench_report.py "$out" "$(nproc)" "$(date -u +%F)" > docs/benchmarks.md
echo "bench-report: wrote docs/benchmarks.md and docs/benchmarks/*.svg" >&2
