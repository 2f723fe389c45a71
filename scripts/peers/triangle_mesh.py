"""Triangle (PyPI `triangle`) as a peer of `sadr study refinement`: reads
{"vertices", "segments", "holes", "area", "angle"} as JSON on stdin, meshes
with `pq<ANGLE>a<AREA>`, prints {"seconds", "vertices" (exact rationals of
the doubles, as strings), "triangles", "segments"} as JSON."""
import json, sys, time
from fractions import Fraction

import numpy as np
import triangle

d = json.load(sys.stdin)
domain = {
    "vertices": np.array(d["vertices"], dtype=float),
    "segments": np.array(d["segments"], dtype=np.int32).reshape(-1, 2),
}
if d["holes"]:
    domain["holes"] = np.array(d["holes"], dtype=float)
switches = f"pq{d['angle']:g}a" + f"{d['area']:.17f}".rstrip("0")
start = time.perf_counter()
mesh = triangle.triangulate(domain, switches)
secs = time.perf_counter() - start
exact = lambda x: str(Fraction(float(x)))
print(json.dumps({
    "seconds": secs,
    "vertices": [[exact(x), exact(y)] for x, y in mesh["vertices"]],
    "triangles": mesh["triangles"].tolist(),
    "segments": mesh.get("segments", np.zeros((0, 2), dtype=int)).tolist(),
}))
