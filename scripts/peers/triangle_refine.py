"""Triangle (PyPI `triangle`) on a refinement benchmark domain (the unit
square with the hole [0.4, 0.6]^2, or the L-shape), `pq<ANGLE>a<AREA>`; prints
{"peer", "seconds", "vertices", "triangles"} (triangulation and refinement
timed, not the input construction)."""
import json, sys, time
import numpy as np
import triangle

area = float(sys.argv[1]) if len(sys.argv) > 1 else 1.5e-6
angle = float(sys.argv[2]) if len(sys.argv) > 2 else 30.0
name = sys.argv[3] if len(sys.argv) > 3 else "square-hole"
if name == "l-shape":
    v = np.array([[0, 0], [2, 0], [2, 1], [1, 1], [1, 2], [0, 2]], dtype=float)
    s = np.array([[k, (k + 1) % 6] for k in range(6)])
    domain = {"vertices": v, "segments": s}
else:
    v = np.array([[0, 0], [1, 0], [1, 1], [0, 1], [0.4, 0.4], [0.6, 0.4], [0.6, 0.6], [0.4, 0.6]], dtype=float)
    s = np.array([[0, 1], [1, 2], [2, 3], [3, 0], [4, 5], [5, 6], [6, 7], [7, 4]])
    domain = {"vertices": v, "segments": s, "holes": np.array([[0.5, 0.5]])}
start = time.perf_counter()
mesh = triangle.triangulate(domain, f"pq{angle:g}a" + f"{area:.12f}".rstrip("0"))
secs = time.perf_counter() - start
print(json.dumps({"peer": "triangle", "seconds": round(secs, 4), "vertices": len(mesh["vertices"]), "triangles": len(mesh["triangles"])}))
