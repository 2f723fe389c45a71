#!/usr/bin/env python3
"""Independent consumer of the sadr reference corpus ("sadr-corpus/1").

Standard library only; never imports or runs sadr.  From the points alone, for
every case in corpus/manifest.json it checks:
1. the SHA-256 of the case file matches the manifest;
2. "error" cases: < 3 distinct points or all collinear; constrained cases
   ("segments"): triangles strictly ccw; all others, exactly (integers after
   scaling by the common denominator): "triangles" is a Delaunay triangulation
   (ccw, duplicates mapped to their first index, directed edges used once, the
   boundary one cycle equal to "hull" with no point strictly right of it, every
   distinct point used, interior edges locally Delaunay), and "duplicates",
   "cocircular_edges", "delaunay_unique" are as recomputed;
3. every node: rho = min distance from P to the lateral, radial (hull-edge) and
   orientation curves (DESIGN.md sec. 2), and for a hull node (an open link from
   its next hull vertex b to its previous one a) the convexity lines (b, a),
   (a', a), (b, b') that keep the hull convex,
   exact (A, B) per curve, |sqrt A - sqrt B| = |A - B| / (sqrt A + sqrt B) with
   80-digit decimals, lies in "stability_radius_decimal", and the closed form is
   the (A, B) of a minimising curve.

Usage: python3 tests/consumers/corpus_check.py corpus   (exit 0 ok, 1 on failures)
"""
import argparse
import decimal
import hashlib
import json
import math
import os
import sys
from fractions import Fraction

CTX = decimal.Context(prec=80, Emax=10**9, Emin=-10**9)
decimal.setcontext(CTX)  # every Decimal operation below rounds to 80 digits
TOL = decimal.Decimal("1e-70")  # relative slack for the 80-digit rounding only


def orient(a, b, c):
    """Twice the signed area of (a, b, c): > 0 when a, b, c turn left."""
    return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])


def incircle(a, b, c, d):
    """det of rows (x, y, x^2+y^2, 1); > 0 when d is inside the circle of ccw a, b, c."""
    (ax, ay), (bx, by), (cx, cy) = ((p[0] - d[0], p[1] - d[1]) for p in (a, b, c))
    az, bz, cz = ax * ax + ay * ay, bx * bx + by * by, cx * cx + cy * cy
    return ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx)


def scaled_points(raw):
    """Parse exact coordinate strings; return (L, integer points = L * points)."""
    pts = [(Fraction(x), Fraction(y)) for x, y in raw]
    den = 1
    for p in pts:
        for v in p:
            den = den * v.denominator // math.gcd(den, v.denominator)
    return den, [(int(x * den), int(y * den)) for x, y in pts]


def float_filter(pts):
    """Float copies of the points scaled to |coord| <= 1, absolute error < 2^-52."""
    s = max(max(abs(x), abs(y)) for x, y in pts).bit_length()
    sh = max(s - 60, 0)  # keep 60 bits, so float() never overflows
    return [(math.ldexp(x >> sh, sh - s), math.ldexp(y >> sh, sh - s)) for x, y in pts]


def line_curve(p, u, v):
    """(A, B, den, root) of the line through u, v: A/den = dist(p)^2, B = 0."""
    g = orient(u, v, p)
    return g * g, 0, (v[0] - u[0]) ** 2 + (v[1] - u[1]) ** 2, None


def circle_curve(p, a, b, c):
    """(A, B, den, root) of the circle through a, b, c: A/den = |p-c|^2, B/den = r^2.

    Collinear a, b, c give the line through them (the incircle has alpha = 0)."""
    bx, by, cx, cy = b[0] - a[0], b[1] - a[1], c[0] - a[0], c[1] - a[1]
    d = 2 * (bx * cy - by * cx)
    if d == 0:
        return line_curve(p, a, c if c != a else b)
    b2, c2 = bx * bx + by * by, cx * cx + cy * cy
    ux, uy = cy * b2 - by * c2, bx * c2 - cx * b2  # centre - a, times d
    px, py = d * (p[0] - a[0]) - ux, d * (p[1] - a[1]) - uy
    return px * px + py * py, ux * ux + uy * uy, d * d, abs(d)


def dec(n):
    """A non-negative int as a Decimal, relative error < 2^-300 (huge ints are
    truncated to 320 bits first: converting them whole is quadratic and slow)."""
    e = n.bit_length() - 320
    if e <= 0:
        return decimal.Decimal(n)
    return decimal.Decimal(n >> e) * decimal.Decimal(2) ** e


def distance(curve, scale):
    """|sqrt(A) - sqrt(B)| = |A - B| / (sqrt(A) + sqrt(B)) in original coordinates,
    as an 80-digit Decimal (A - B is exact: no cancellation)."""
    na, nb, den, root = curve
    if na == nb:
        return decimal.Decimal(0)
    r = dec(root) if root is not None else dec(den).sqrt()
    return dec(abs(na - nb)) / ((dec(na).sqrt() + dec(nb).sqrt()) * r * dec(scale))


class Checker:
    """Runs the checks of one corpus directory and collects failures and counts."""

    def __init__(self, root):
        self.root, self.failures = root, []
        self.cases = self.tris = self.nodes = self.other = 0

    def fail(self, case, msg):
        self.failures.append(f"{case}: {msg}")

    def run(self):
        """Check the manifest and every case it lists."""
        try:
            with open(os.path.join(self.root, "manifest.json"), "rb") as fh:
                manifest = json.load(fh)
        except (OSError, ValueError) as err:
            self.fail("manifest.json", f"cannot read: {err}")
            return
        if manifest.get("format") != "sadr-corpus/1":
            self.fail("manifest.json", f"format is {manifest.get('format')!r}")
        for entry in manifest.get("cases", []):
            self.cases += 1
            cid = entry.get("id", entry.get("file"))
            try:
                with open(os.path.join(self.root, entry["file"]), "rb") as fh:
                    blob = fh.read()
                data = json.loads(blob)
            except (OSError, ValueError, KeyError) as err:
                self.fail(cid, f"cannot read case file: {err}")
                continue
            digest = hashlib.sha256(blob).hexdigest()
            if digest != entry.get("sha256"):
                self.fail(cid, f"SHA-256 {digest} != manifest {entry.get('sha256')}")
            if data.get("id") != entry.get("id") or data.get("family") != entry.get("family"):
                self.fail(cid, "id/family differ between manifest and case file")
            try:
                self.check_case(cid, data)
            except (KeyError, ValueError, TypeError, IndexError, ZeroDivisionError) as err:
                self.fail(cid, f"malformed case file: {err!r}")

    def check_case(self, cid, data):
        """Dispatch on the kind of case: rejected input, constrained, or Delaunay."""
        scale, pts = scaled_points(data["points"])
        if "error" in data:
            self.other += 1
            distinct = sorted(set(pts))
            if len(distinct) >= 3 and any(orient(distinct[0], distinct[1], q) != 0
                                          for q in distinct[2:]):
                self.fail(cid, "has 'error' but the points admit a triangulation")
            return
        if "segments" in data:  # constrained: only orientation is re-checked here
            self.other += 1
            for t in data["triangles"]:
                if orient(*(pts[i] for i in t)) <= 0:
                    self.fail(cid, f"triangle {t} is not strictly ccw")
            return
        self.tris += 1
        topo = self.check_delaunay(cid, data, pts)
        # Cases without "nodes" (the cgal-fixtures family) answer the
        # triangulation only.
        if topo is not None and "nodes" in data:
            self.check_nodes(cid, data, pts, scale, *topo)

    def check_delaunay(self, cid, data, pts):
        """Exact Delaunay checks; returns (apex map, boundary vertex set) or None."""
        first, rep, dups = {}, [], []
        for i, p in enumerate(pts):
            rep.append(first.setdefault(p, i))
            if rep[i] != i:
                dups.append([rep[i], i])
        if sorted(map(list, data["duplicates"])) != sorted(dups):
            self.fail(cid, f"duplicates {data['duplicates']} != recomputed {dups}")
        apex, bad = {}, 0
        for t in data["triangles"]:
            a, b, c = (rep[i] for i in t)
            if orient(pts[a], pts[b], pts[c]) <= 0:
                self.fail(cid, f"triangle {t} is not strictly ccw")
                bad += 1
            for e, w in (((a, b), c), ((b, c), a), ((c, a), b)):
                if e in apex:
                    self.fail(cid, f"directed edge {e} used twice")
                    bad += 1
                apex[e] = w
        if bad:
            return None
        used = {v for e in apex for v in e}
        if used != set(rep):
            self.fail(cid, f"distinct points not used: {sorted(set(rep) - used)[:10]}")
        nxt = {}
        for a, b in apex:
            if (b, a) not in apex:
                if a in nxt:
                    self.fail(cid, f"boundary is not one cycle (vertex {a} twice)")
                    return None
                nxt[a] = b
        cycle = [next(iter(nxt))] if nxt else []
        while nxt.get(cycle[-1]) not in (None, cycle[0]) and len(cycle) <= len(nxt):
            cycle.append(nxt[cycle[-1]])
        if len(cycle) != len(nxt) or nxt.get(cycle[-1]) != cycle[0]:
            self.fail(cid, "boundary edges do not form one cycle")
            return None
        hull = data["hull"]
        if len(hull) != len(cycle) or any(nxt.get(hull[i - 1]) != hull[i]
                                          for i in range(len(hull))):
            self.fail(cid, f"'hull' is not the boundary cycle {cycle}")
        self.check_boundary(cid, pts, sorted(set(rep)), nxt)
        cocirc = []
        for (a, b), c in apex.items():
            if a < b and (b, a) in apex:
                s = incircle(pts[a], pts[b], pts[c], pts[apex[(b, a)]])
                if s > 0:
                    self.fail(cid, f"edge {[a, b]} is not locally Delaunay")
                elif s == 0:
                    cocirc.append([a, b])
        if sorted(map(list, data["cocircular_edges"])) != sorted(cocirc):
            self.fail(cid, f"cocircular_edges differ from recomputed {sorted(cocirc)[:10]}")
        if data["delaunay_unique"] != (not cocirc):
            self.fail(cid, f"delaunay_unique is {data['delaunay_unique']} with "
                           f"{len(cocirc)} cocircular edges")
        return apex, nxt

    def check_boundary(self, cid, pts, keep, nxt):
        """No point strictly right of a boundary edge (float filter, exact fallback)."""
        fl = float_filter(pts)
        for a, b in nxt.items():
            (ax, ay), (bx, by) = fl[a], fl[b]
            ex, ey = bx - ax, by - ay
            for i in keep:
                px, py = fl[i]
                if ex * (py - ay) - ey * (px - ax) > 1e-9:
                    continue  # certainly left: the float error is < 1e-13
                if orient(pts[a], pts[b], pts[i]) < 0:
                    self.fail(cid, f"point {i} is strictly right of boundary edge {[a, b]}")

    def check_nodes(self, cid, data, pts, scale, apex, nxt):
        """Recompute rho of every node (nxt: the hull's next vertex, ccw)."""
        on_hull = set(nxt)
        prv = {b: a for a, b in nxt.items()}
        link = {}
        for (a, b), c in apex.items():
            link.setdefault(c, {})[a] = b  # around c, ccw: a is followed by b
        seen = set()
        for node in data["nodes"]:
            p = node["node"]
            if p in seen or p not in link:
                self.fail(cid, f"node {p} repeated or not a vertex")
                continue
            seen.add(p)
            nb = link[p]
            if p in on_hull:
                kind = "hull"
                # The open link, ccw from the next hull vertex b to the
                # previous one a.
                ring = [nxt[p]]
                while ring[-1] in nb:
                    ring.append(nb[ring[-1]])
                if len(ring) != len(nb) + 1 or ring[-1] != prv[p]:
                    self.fail(cid, f"node {p}: hull link is not one chain from b to a")
                    continue
            else:
                ring = [next(iter(nb))]
                while nb[ring[-1]] != ring[0]:
                    ring.append(nb[ring[-1]])
                if len(ring) != len(nb):
                    self.fail(cid, f"node {p}: link is not a single cycle")
                    continue
                # sadr's definition: P not on the hull but some neighbour is.
                kind = "hull_adjacent" if on_hull.intersection(ring) else "interior"
            if kind != node["kind"]:
                self.fail(cid, f"node {p}: kind {node['kind']!r}, recomputed {kind!r}")
            self.nodes += 1
            hull = (prv[prv[p]], prv[p], nxt[p], nxt[nxt[p]]) if kind == "hull" else None
            self.check_radius(cid, node, pts, scale, apex, ring, hull)
        if seen != set(link):
            self.fail(cid, f"nodes missing: {sorted(set(link) - seen)[:10]}")

    def check_radius(self, cid, node, pts, scale, apex, ring, hull):
        """Compare one node's recomputed rho with its interval and closed form.

        ring: the link ccw (closed, or for a hull node open from b to a);
        hull: for a hull node (a', a, b, b'), its hull neighbours and theirs.
        """
        p, k, P = node["node"], len(ring), pts[node["node"]]
        curves = []
        # Closed: every spoke and limit edge; open: the inner spokes 1..k-2
        # and the limit edges between consecutive link vertices.
        spokes = range(k) if hull is None else range(1, k - 1)
        for j in spokes:
            u, v, w = ring[j - 1], ring[j], ring[(j + 1) % k]
            curves.append((("lateral", u, v, w), circle_curve(P, pts[u], pts[v], pts[w])))
        for j in range(k if hull is None else k - 1):
            v, w = ring[j], ring[(j + 1) % k]
            far = apex.get((w, v))
            if far is None:
                curves.append((("hull_edge", v, w), line_curve(P, pts[v], pts[w])))
            else:
                curves.append((("radial", w, v, far),
                               circle_curve(P, pts[w], pts[v], pts[far])))
            curves.append((("orientation", v, w), line_curve(P, pts[v], pts[w])))
        if hull is not None:
            # A hull node keeps its hull convex at a, P and b: the lines
            # (b, a), (a', a) and (b, b').
            a1, a, b, b1 = hull
            for x, y in ((b, a), (a1, a), (b, b1)):
                curves.append((("convexity", x, y), line_curve(P, pts[x], pts[y])))
        dist = [distance(c, scale) for _, c in curves]
        rho = min(dist)
        lo, hi = (decimal.Decimal(s) for s in node["stability_radius_decimal"])
        if not lo * (1 - TOL) <= rho <= hi * (1 + TOL):
            self.fail(cid, f"node {p}: recomputed rho {rho:.45e} outside [{lo}, {hi}]")
        if bool(node["p_on_boundary"]) != (rho == 0):
            self.fail(cid, f"node {p}: p_on_boundary {node['p_on_boundary']} but rho {rho:.5e}")
        cf = node["stability_radius_closed_form"]
        want = sorted((Fraction(cf["A"]), Fraction(cf["B"])))
        s2 = scale * scale
        best = [(lab, c) for (lab, c), d in zip(curves, dist)
                if (d == 0 if rho == 0 else d <= rho * (1 + TOL))]
        if not any(sorted((Fraction(c[0], c[2] * s2), Fraction(c[1], c[2] * s2))) == want
                   for _, c in best):
            self.fail(cid, f"node {p}: closed form {cf['type']} {cf['through']} "
                           f"(A, B) = ({cf['A']}, {cf['B']}) is not a minimising curve; "
                           f"minimisers: {[lab for lab, _ in best]}")


def main():
    """Parse arguments, run the checks, print failures and a summary."""
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("corpus", help="corpus directory (holds manifest.json)")
    args = ap.parse_args()
    chk = Checker(args.corpus)
    chk.run()
    for msg in chk.failures:
        print("FAIL", msg)
    print(f"corpus_check: {chk.cases} cases, {chk.tris} triangulations checked "
          f"({chk.other} constrained/rejected cases checked for ccw/degeneracy only), "
          f"{chk.nodes} node radii re-checked (hull nodes with their convexity "
          f"constraints), {len(chk.failures)} failures")
    return 1 if chk.failures else 0


if __name__ == "__main__":
    sys.exit(main())
