#!/usr/bin/env bash
# Delaunay of N uniform points: sadr against spade (bulk load), delaunator
# and cdt, and, when installed, CGAL 5.5 (Epick, Epeck; libcgal-dev) and
# Triangle (PyPI `triangle`), each run in its own process (so peak memory
# is its own), interleaved R times; prints medians and ratios to sadr.
# Usage: scripts/bench-peers.sh [N=1000000] [R=5]
set -euo pipefail
cd "$(dirname "$0")/.."
n=${1:-1000000}
r=${2:-5}
bin=$(scripts/tool-path.sh peers)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
peers=(sadr spade delaunator cdt)
if [ -f /usr/include/CGAL/Delaunay_triangulation_2.h ]; then
  g++ -O3 -DNDEBUG -std=c++17 scripts/peers/cgal_dt.cpp -o "$tmp/cgal_dt" -lgmp -lmpfr && peers+=(cgal-epick cgal-epeck)
fi
if python3 -c 'import triangle, numpy' 2>/dev/null; then
  $bin dump "$n" "$tmp/points.f64"
  peers+=(triangle)
fi
run_peer() {
  case "$1" in
    cgal-*) "$tmp/cgal_dt" "${1#cgal-}" "$n" 1 ;;
    triangle) python3 scripts/peers/triangle_dt.py "$tmp/points.f64" "$n" ;;
    *) $bin "$1" "$n" 1 ;;
  esac
}
declare -A secs mem
for ((i = 0; i < r; i++)); do
  for p in "${peers[@]}"; do
    out=$(run_peer "$p")
    secs[$p]+="$(echo "$out" | sed 's/.*"seconds": \([0-9.]*\).*/\1/') "
    mem[$p]+="$(echo "$out" | sed 's/.*"peak_rss_mb": \([0-9.]*\).*/\1/') "
  done
done
median() { tr ' ' '\n' | grep -v '^$' | sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
s0=$(echo "${secs[sadr]}" | median)
printf '%-11s %10s %12s %14s\n' peer "median s" "peak MB" "time / sadr"
for p in "${peers[@]}"; do
  s=$(echo "${secs[$p]}" | median)
  m=$(echo "${mem[$p]}" | median)
  printf '%-11s %10s %12s %14s\n' "$p" "$s" "$m" "$(awk -v a="$s" -v b="$s0" 'BEGIN {printf "%.2f", a / b}')"
done
echo "(n = $n, $r runs each, interleaved; $(nproc) cores; $(date -u +%F))"
