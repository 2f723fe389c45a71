#!/usr/bin/env bash
# The free region per node, sadr against CGAL's Boolean operations on circle
# polygons (tests/cgal/free_region.cpp: Gps_circle_segment_traits_2, exact;
# the lateral discs intersected, the radial ones subtracted, P's face
# located), on the same N uniform points (`bench free-region`'s generator,
# seed 1, written out exactly), taken in turn R times; prints each run's
# microseconds per node and the median ratio CGAL / sadr.
#
# CGAL's time is its whole process (reading, its Delaunay triangulation,
# writing: small beside about 2 ms per region) over the interior nodes it
# handles; sadr's is `bench free-region`'s per-node time over every node,
# the hull nodes (exact construction, the slowest) included.
#
#   scripts/bench-free-region-cgal.sh [N=2000] [R=3]
set -euo pipefail
cd "$(dirname "$0")/.."
n=${1:-2000}
r=${2:-3}
case "$n$r" in
  *[!0-9]*) echo "usage: $0 [N=2000] [R=3] (positive integers)" >&2; exit 2 ;;
esac
if [ "$n" -lt 100 ] || [ "$r" -lt 1 ]; then
  echo "$0: N must be at least 100 (so that some node is interior) and R at least 1" >&2
  exit 2
fi
if [ ! -f /usr/include/CGAL/Delaunay_triangulation_2.h ]; then
  echo "$0: CGAL is not installed (scripts/ensure-deps.sh --cgal)" >&2
  exit 2
fi
bin=$(scripts/tool-path.sh peers)
cargo build --release --quiet
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "building the CGAL program (about a minute)..." >&2
g++ -O2 -std=c++17 tests/cgal/free_region.cpp -o "$tmp/cgal_free_region" -lgmp -lmpfr
"$bin" dump "$n" "$tmp/points.f64"
# Every f64 as the exact fraction it is.
python3 - "$tmp/points.f64" "$tmp/points.txt" <<'EOF'
import struct, sys
from fractions import Fraction
data = open(sys.argv[1], "rb").read()
vals = struct.unpack("<%dd" % (len(data) // 8), data)
with open(sys.argv[2], "w") as out:
    out.write("%d\n" % (len(vals) // 2))
    for i in range(0, len(vals), 2):
        x, y = Fraction(vals[i]), Fraction(vals[i + 1])
        out.write("%d/%d %d/%d\n" % (x.numerator, x.denominator, y.numerator, y.denominator))
EOF
ratios=()
for i in $(seq 1 "$r"); do
  start=$(date +%s.%N)
  "$tmp/cgal_free_region" < "$tmp/points.txt" > "$tmp/cgal.json"
  end=$(date +%s.%N)
  nodes=$(grep -o '"node": ' "$tmp/cgal.json" | wc -l)
  if [ "$nodes" -eq 0 ]; then
    echo "$0: CGAL handled no node" >&2
    exit 1
  fi
  cgal_us=$(echo "($end - $start) * 1000000 / $nodes" | bc -l)
  sadr_us=$(target/release/sadr bench free-region --n "$n" --json | grep -o '"per_node_us": [0-9.]*' | head -1 | awk '{print $2}')
  ratio=$(echo "$cgal_us / $sadr_us" | bc -l)
  printf 'run %d: CGAL %.1f us per node (%d interior nodes), sadr %.3f us per node (%d nodes): ratio %.0f\n' \
    "$i" "$cgal_us" "$nodes" "$sadr_us" "$n" "$ratio"
  ratios+=("$ratio")
done
printf '%s\n' "${ratios[@]}" | sort -g | awk '{a[NR]=$1} END {printf "median ratio CGAL / sadr: %.0f\n", a[int((NR+1)/2)]}'
