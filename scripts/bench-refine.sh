#!/usr/bin/env bash
# Refinement of the unit square with the hole [0.4, 0.6]^2 at 30 degrees:
# sadr, spade and, when installed, Triangle (PyPI `triangle`) and CGAL
# Mesh_2 (libcgal-dev), each in its own process, interleaved R times;
# prints each run and the medians.
# Usage: scripts/bench-refine.sh [AREA=1.5e-6] [R=5] [DOMAIN=square-hole|l-shape]
set -euo pipefail
cd "$(dirname "$0")/.."
area=${1:-1.5e-6}
r=${2:-5}
domain=${3:-square-hole}
bin=$(scripts/tool-path.sh refine_peers)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
peers=(sadr spade)
if python3 -c 'import triangle, numpy' 2>/dev/null; then peers+=(triangle); fi
if [ -f /usr/include/CGAL/Delaunay_mesher_2.h ]; then
  g++ -O3 -DNDEBUG -std=c++17 scripts/peers/cgal_mesh2.cpp -o "$tmp/cgal_mesh2" -lgmp -lmpfr && peers+=(cgal-mesh2)
fi
for _ in $(seq "$r"); do
  for p in "${peers[@]}"; do
    case "$p" in
      triangle) python3 scripts/peers/triangle_refine.py "$area" 30 "$domain" ;;
      cgal-mesh2) "$tmp/cgal_mesh2" "$area" 30 "$domain" ;;
      *) "$bin" "$p" "$area" 30 "$domain" ;;
    esac
  done
done | tee "$tmp/runs" >&2
python3 - "$tmp/runs" <<'PY'
import json, statistics, sys
runs = {}
for line in open(sys.argv[1]):
    d = json.loads(line)
    runs.setdefault(d["peer"], []).append(d)
base = statistics.median(x["seconds"] for x in runs["sadr"])
print("| peer | median s | vertices | triangles | time / sadr |\n|---|---|---|---|---|")
for p, xs in runs.items():
    m = statistics.median(x["seconds"] for x in xs)
    print(f"| {p} | {m:.3f} | {xs[0]['vertices']} | {xs[0]['triangles']} | {m / base:.2f} |")
PY
