"""Peer timing: Shewchuk's Triangle (PyPI package `triangle`) on the same N
points as sadr's generator, read from the raw little-endian f64 file that
`peers dump N FILE` writes. Only triangle.triangulate is timed.
Usage: python3 triangle_dt.py FILE N"""
import json, resource, sys, time
import numpy as np
import triangle

path, n = sys.argv[1], int(sys.argv[2])
pts = np.fromfile(path, dtype="<f8").reshape(n, 2)
t0 = time.perf_counter()
out = triangle.triangulate({"vertices": pts}, "Q")
s = time.perf_counter() - t0
rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024 / 1e6
print(json.dumps({"peer": "triangle", "n": n, "seconds": round(s, 4), "triangles": int(len(out["triangles"])), "peak_rss_mb": round(rss, 1)}))
