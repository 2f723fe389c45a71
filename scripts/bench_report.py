#!/usr/bin/env python3
"""Writes docs/benchmarks.md (stdout) and docs/benchmarks/*.svg from the
outputs scripts/bench-report.sh collected in DIR. Standard library only.

Usage: bench_report.py DIR CORES DATE
"""
import json
import math
import os
import sys

src, cores, date = sys.argv[1], sys.argv[2], sys.argv[3]
charts = os.path.join(os.path.dirname(__file__), "..", "docs", "benchmarks")


def read_peers(n):
    rows = []
    for line in open(os.path.join(src, f"peers-{n}.txt")):
        f = line.split()
        if len(f) == 4 and f[0] != "peer":
            rows.append((f[0], float(f[1]), float(f[2]), float(f[3])))
    return rows


def load(name):
    return json.load(open(os.path.join(src, name)))


def line_chart(path, title, xlabel, ylabel, series):
    """A log-log line chart: series = {name: [(x, y), ...]}."""
    w, h, left, bottom, top, right = 640, 400, 70, 50, 40, 150
    xs = [x for pts in series.values() for x, _ in pts]
    ys = [y for pts in series.values() for _, y in pts]
    lx = (math.log10(min(xs)), math.log10(max(xs)))
    ly = (math.log10(min(ys)) - 0.05, math.log10(max(ys)) + 0.05)
    ticks = [m * 10 ** e for e in range(-3, 10) for m in (1, 2, 5) if ly[0] <= math.log10(m * 10 ** e) <= ly[1]]
    px = lambda x: left + (math.log10(x) - lx[0]) / (lx[1] - lx[0] or 1) * (w - left - right)
    py = lambda y: h - bottom - (math.log10(y) - ly[0]) / (ly[1] - ly[0] or 1) * (h - top - bottom)
    colours = ["#d62728", "#1f77b4", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2"]
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" font-family="sans-serif" font-size="12">',
           f'<rect width="{w}" height="{h}" fill="white"/>',
           f'<text x="{w / 2}" y="20" text-anchor="middle" font-size="14">{title}</text>']
    for v in ticks:
        y = py(v)
        out.append(f'<line x1="{left}" y1="{y:.1f}" x2="{w - right}" y2="{y:.1f}" stroke="#ddd"/>')
        out.append(f'<text x="{left - 6}" y="{y + 4:.1f}" text-anchor="end">{v:g}</text>')
    for x in sorted(set(xs)):
        out.append(f'<text x="{px(x):.1f}" y="{h - bottom + 16}" text-anchor="middle">{x:.0e}</text>')
    out.append(f'<text x="{(left + w - right) / 2}" y="{h - 10}" text-anchor="middle">{xlabel}</text>')
    out.append(f'<text x="16" y="{h / 2}" text-anchor="middle" transform="rotate(-90 16 {h / 2})">{ylabel}</text>')
    for k, (name, pts) in enumerate(series.items()):
        c = colours[k % len(colours)]
        d = " ".join(f"{px(x):.1f},{py(y):.1f}" for x, y in pts)
        width = 3 if name == "sadr" else 1.5
        out.append(f'<polyline points="{d}" fill="none" stroke="{c}" stroke-width="{width}"/>')
        for x, y in pts:
            out.append(f'<circle cx="{px(x):.1f}" cy="{py(y):.1f}" r="3" fill="{c}"/>')
        out.append(f'<text x="{w - right + 10}" y="{top + 16 * k + 10}" fill="{c}">{name}</text>')
    out.append("</svg>")
    open(path, "w").write("\n".join(out) + "\n")


def bar_chart(path, title, bars):
    """Horizontal bars: [(name, value)], value a ratio to sadr (1 = sadr)."""
    w, row, left = 640, 26, 130
    h = 50 + row * len(bars)
    top = max(v for _, v in bars) * 1.1
    px = lambda v: left + v / top * (w - left - 60)
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" font-family="sans-serif" font-size="12">',
           f'<rect width="{w}" height="{h}" fill="white"/>',
           f'<text x="{w / 2}" y="20" text-anchor="middle" font-size="14">{title}</text>']
    for k, (name, v) in enumerate(bars):
        y = 36 + k * row
        c = "#d62728" if name == "sadr" else "#1f77b4"
        out.append(f'<text x="{left - 6}" y="{y + 14}" text-anchor="end">{name}</text>')
        out.append(f'<rect x="{left}" y="{y}" width="{px(v) - left:.1f}" height="{row - 8}" fill="{c}"/>')
        out.append(f'<text x="{px(v) + 4:.1f}" y="{y + 14}">{v:.2f}</text>')
    x1 = px(1.0)
    out.append(f'<line x1="{x1:.1f}" y1="30" x2="{x1:.1f}" y2="{h - 8}" stroke="black" stroke-dasharray="3,3"/>')
    out.append("</svg>")
    open(path, "w").write("\n".join(out) + "\n")


sizes = [10000, 100000, 1000000]
peers = {n: read_peers(n) for n in sizes}
big = peers[1000000]
series = {}
for n in sizes:
    for name, secs, _, _ in peers[n]:
        series.setdefault(name, []).append((n, secs * 1e9 / n))
line_chart(os.path.join(charts, "delaunay.svg"), "Delaunay: time per point against N",
           "points", "ns per point", series)

fr = load("free-region.json")
cg, lec = load("relocate-cg.json"), load("relocate-lec.json")
refine_md = open(os.path.join(src, "refine.md")).read().strip()
refine_rows = [l.split("|")[1:-1] for l in refine_md.splitlines()[2:]]
bar_chart(os.path.join(charts, "refine.svg"),
          "Ruppert-type refinement, 30°, area 1.5e-6: time / sadr",
          [(r[0].strip(), float(r[4])) for r in refine_rows])
stable = {d: load(f"stable-{d}.json") for d in ["square-hole", "key"]}

p = print
p("# Benchmarks")
p()
p(f"One run of `scripts/bench-report.sh` ({date}, {cores} cores; every peer in the same run, its")
p("own process where it has one). Hosts differ by up to 2× in absolute speed, so the ratios are")
p("what carries over; `scripts/bench-report.sh` regenerates this page and its charts.")
p()
p("## Delaunay triangulation")
p()
p("Uniform points in the unit square, the median of the runs of each peer, the triangulation")
p("alone, peak resident memory of its process (`scripts/bench-peers.sh N R`; sadr's predicates")
p("exact, CGAL Epick's filtered, Epeck's exact constructions):")
p()
p("| peer | s at 10⁶ | peak MB | time / sadr |")
p("|---|---|---|---|")
for name, secs, mb, ratio in big:
    p(f"| {'**sadr**' if name == 'sadr' else name} | {secs:.3f} | {mb:.1f} | {ratio:.2f} |")
p()
p("![time per point against N](benchmarks/delaunay.svg)")
p()
p("## Free regions and stability radii")
p()
tri = fr["triangulation"]["per_node_us"]
rho = fr["stability_radius"]["per_node_us"]
p(f"`sadr bench free-region --n {fr['n']} --repeat R --json`, one thread, every node of the Delaunay")
p("triangulation: its free region as an ordered boundary with exact symbolic vertices, its")
p("certified stability radius, and the triangulation beside them:")
p()
p("| per node | µs | / triangulation |")
p("|---|---|---|")
p(f"| triangulation | {tri:.3f} | 1.00 |")
p(f"| free region (fastest of {len(fr['runs_per_node_us'])} runs) | {fr['per_node_us']:.3f} | {fr['per_node_us'] / tri:.2f} |")
p(f"| stability radius (every node in one pass) | {rho:.3f} | {rho / tri:.2f} |")
t = fr["tightening"]
p(f"| tightening a printed radius to 2⁻⁵⁰ (`stability::precision`) | {t['per_node_us']:.3f} | {t['per_node_us'] / tri:.2f} |")
p()
p(f"{100 * fr['float_first_share']:.3f} % of the regions are built by the float-first path, the rest (hull")
p("nodes) by the exact construction. The tightening is paid only for what is printed")
p(f"(`stability`, `free-region`, `relocate`): {100 * t['share']:.0f} % of the time of a free region and its")
p("tightened radius together. Cost per node against its degree: `docs/free-region-cost.md`.")
p()
p("## Relocation and certificates")
p()
p("`sadr bench relocate --n 100000 --method M --json`: every interior node relocated, its")
p("claim made, the radii tightened to 2⁻⁵⁰ as `relocate` prints them, then every claim")
p("re-checked by the exact checker:")
p()
p("| method | nodes | µs per node | of it tightening | targets | checker µs per certificate | hold |")
p("|---|---|---|---|---|---|---|")
for name, r in [("CG", cg), ("LEC", lec)]:
    c = r["check"]
    p(f"| {name} | {r['nodes']} | {r['per_node_us']:.1f} | {100 * r['tightening']['share']:.0f} % | {r['targets']} | {c['per_node_us']:.1f} | {c['holds']} |")
p()
p("## Refinement")
p()
p("The unit square with the hole [0.4, 0.6]², 30°, area 1.5·10⁻⁶, each peer in its own")
p("process (`scripts/bench-refine.sh 1.5e-6 R`):")
p()
p(refine_md)
p()
p("![time / sadr](benchmarks/refine.svg)")
p()
p("The quality of the meshes (ρ/ℓ per node against CGAL Mesh_2 + Lloyd and Triangle) is in")
p("`docs/refinement.md` (`sadr study refinement`).")
p()
p("## Stability-aware refinement")
p()
p("`sadr bench refine --algorithm stable --domain D --repeat R --json`: R runs of the stable")
p("refinement, each after a run of sadr's Ruppert on the same domain (30°, area 1.5·10⁻⁶), and")
p("one Ruppert run after the last; the fastest of each (the host's speed drifts by tens of")
p("percent between runs, the other runs are listed):")
p()
p("| domain | vertices | stable s | Ruppert s | ratio | stable runs | Ruppert runs |")
p("|---|---|---|---|---|---|---|")
for d, r in stable.items():
    runs = ", ".join(f"{x:.2f}" for x in r.get("runs", [r["seconds"]]))
    rr = ", ".join(f"{x:.2f}" for x in r["ruppert_runs"])
    p(f"| {d} | {r['vertices']} | {r['seconds']:.2f} | {r['ruppert_seconds']:.3f} | {r['ratio']:.1f} | {runs} | {rr} |")
p()
p("Where the fastest stable run spent its time, in seconds per stage:")
p()
names = list(dict.fromkeys(n for r in stable.values() for n, _ in r.get("stages", [])))
p("| domain | " + " | ".join(names) + " |")
p("|---|" + "---|" * len(names))
for d, r in stable.items():
    per = {}
    for n, x in r.get("stages", []):
        per[n] = per.get(n, 0.0) + x
    p(f"| {d} | " + " | ".join(f"{per.get(n, 0.0):.2f}" for n in names) + " |")
p()
over = [d for d, r in stable.items() if r["ratio"] > 10]
verdict = "**met**" if not over else "**not met** on " + ", ".join(over)
p(f"The target of issue 22 is a ratio of at most 10 at this size: {verdict}. At about 10⁴")
p("vertices the stable refinement takes less time than CGAL's 100 Lloyd iterations on the same")
p("domain (`docs/refinement.md`, the time column of `sadr study refinement`).")
p()
p("## Elsewhere")
p()
p("- The explorer's latencies (drag, first paint): `docs/explorer.md`.")
p("- The corpus's generation and verification times: `docs/corpus.md`.")
p("- Criterion benches of the triangulation against spade and delaunator:")
p("  `cargo bench --bench delaunay`.")
