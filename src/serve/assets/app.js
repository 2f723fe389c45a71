// sadr explorer. Every geometric answer comes from the kernel (the JSON API);
// this page keeps the scene (exact coordinates as strings), draws in f64
// relative to the view's exact origin, and sends clicks as origin + offset.
'use strict';

const $ = (id) => document.getElementById(id);
const SVGNS = 'http://www.w3.org/2000/svg';
// Above this many triangles (nodes) the mesh (its nodes) is painted on a
// canvas, not as SVG elements: at 1000 points SVG elements took 11 ms for
// the triangles and 5 ms for the nodes of each redraw, the canvas 2 ms for
// both (`cargo test --release --test explorer -- --ignored bench`).
const SVG_TRIANGLES = 1000;
const SVG_NODES = 500;

const S = {
  scene: { points: [], segments: [], holes: [] },
  origin: null,            // exact [x, y] strings, or null (0, 0)
  view: { cx: 0.5, cy: 0.5, scale: 400 },
  scaleAtOrigin: 400,
  mesh: null,
  layers: {},
  mode: 'draw',
  selected: null,
  nodeView: null,
  stability: null,
  undo: [], redo: [],
  player: null,
  dragging: null,
  name: 'sadr',
};
window.sadr = S;
window.sadrTimings = { drag: [], paint: [], preview: [] };

// ---------- API ----------
let pending = 0;
async function api(name, body) {
  pending++;
  try {
    const t0 = performance.now();
    const r = await fetch('/api/' + name, { method: 'POST', body: JSON.stringify(body) });
    const st = r.headers.get('Server-Timing') || '';
    const m = /dur=([0-9.]+)/.exec(st);
    const v = await r.json();
    v._server_ms = m ? parseFloat(m[1]) : null;
    v._fetch_ms = performance.now() - t0;
    if (!r.ok) throw new Error(v.error || ('HTTP ' + r.status));
    return v;
  } finally { pending--; }
}
window.sadrIdle = () => pending === 0;

function message(text, error) {
  const m = $('message');
  m.textContent = text || '';
  m.className = error ? 'error' : '';
}
async function guarded(f) {
  try { await f(); } catch (e) { message(e.message, true); }
}

// ---------- numbers and coordinates ----------
function num(s) {
  if (typeof s === 'number') return s;
  const k = s.indexOf('/');
  return k < 0 ? Number(s) : Number(s.slice(0, k)) / Number(s.slice(k + 1));
}
// The stage's size, read once per drawing: a layout query per point would
// make drawing quadratic while elements are being added.
let stageSize = null;
function stage() {
  if (!stageSize) { const r = $('stage').getBoundingClientRect(); stageSize = { w: r.width, h: r.height }; }
  return stageSize;
}
function toScreen(p) {
  const { w, h } = stage();
  return [w / 2 + (p[0] - S.view.cx) * S.view.scale, h / 2 - (p[1] - S.view.cy) * S.view.scale];
}
function toView(ev) {
  const r = $('stage').getBoundingClientRect();
  const x = ev.clientX - r.left, y = ev.clientY - r.top;
  return [S.view.cx + (x - r.width / 2) / S.view.scale, S.view.cy - (y - r.height / 2) / S.view.scale];
}
// A position for the kernel: the view's exact origin plus the f64 offset.
function exactAt(p) {
  return { origin: S.origin || ['0', '0'], offset: [String(p[0]), String(p[1])] };
}
function fmt(x) { return Number.isFinite(x) ? x.toPrecision(17).replace(/\.?0+(e|$)/, '$1') : String(x); }

// ---------- scene, undo, URL ----------
function setScene(scene, opts = {}) {
  if (!opts.noUndo) { S.undo.push(JSON.stringify(S.scene)); S.redo = []; }
  S.scene = { points: scene.points || [], segments: scene.segments || [], holes: scene.holes || [] };
  if (!opts.keepSelection) { S.selected = null; S.nodeView = null; }
  S.stability = null;
  saveHash();
  return refresh(opts.fit);
}
function saveHash() {
  if (S.scene.points.length > 3000) { history.replaceState(null, '', '#'); return; }
  const state = { s: S.scene, v: { o: S.origin, cx: S.view.cx, cy: S.view.cy, k: S.view.scale } };
  history.replaceState(null, '', '#state=' + encodeURIComponent(JSON.stringify(state)));
}
function loadHash() {
  const m = /#state=(.*)$/.exec(location.hash);
  if (!m) return null;
  try { return JSON.parse(decodeURIComponent(m[1])); } catch (e) { return null; }
}
function undo() { if (!S.undo.length) return; S.redo.push(JSON.stringify(S.scene)); setScene(JSON.parse(S.undo.pop()), { noUndo: true }); }
function redo() { if (!S.redo.length) return; S.undo.push(JSON.stringify(S.scene)); setScene(JSON.parse(S.redo.pop()), { noUndo: true }); }

// ---------- requests for what is drawn ----------
function layerRequest() {
  const L = S.layers;
  return {
    circumcircles: !!L.circumcircles, encroached: !!L.encroached, voronoi: !!L.voronoi, quad: !!L.quad,
    skinny: L.skinny ? Number($('skinny-angle').value) : null,
  };
}
// Asks the kernel for the mesh and its layers and draws them; with
// `fitView`, the view is fitted to the points first (one drawing, not two).
async function refresh(fitView) {
  if (S.scene.points.length < 3) { S.mesh = null; if (fitView) fit(true); draw(); counts(); return; }
  const t0 = performance.now();
  try {
    const m = await api('mesh', { scene: S.scene, origin: S.origin, layers: layerRequest() });
    S.mesh = m;
    S.origin = m.origin;
    message('');
  } catch (e) { S.mesh = null; message(e.message, true); }
  if (fitView) fit(true);
  if (S.selected !== null && !S.nodeView) await selectNode(S.selected, true);
  if (S.layers.stability && !S.stability) await loadStability();
  draw();
  counts();
  requestAnimationFrame(() => window.sadrTimings.paint.push({ points: S.scene.points.length, ms: performance.now() - t0, server_ms: S.mesh ? S.mesh._server_ms : null }));
}
function counts() {
  const c = S.mesh ? S.mesh.counts : { points: S.scene.points.length };
  const parts = [c.points + ' points'];
  if (c.triangles !== undefined) parts.push(c.triangles + ' triangles');
  for (const k of ['encroached', 'skinny', 'circumcircles', 'voronoi_vertices', 'quads']) if (c[k] !== undefined) parts.push(c[k] + ' ' + k.replace('_', ' '));
  $('counts').textContent = parts.join(', ');
  $('counts').dataset.counts = JSON.stringify(c);
}

// ---------- drawing ----------
function el(name, attrs, parent) {
  const e = document.createElementNS(SVGNS, name);
  for (const k in attrs) e.setAttribute(k, attrs[k]);
  if (parent) parent.appendChild(e);
  return e;
}
function pts() {
  if (S.mesh) return S.mesh.xy;
  const o = S.origin ? S.origin.map(num) : [0, 0];
  return S.scene.points.map(p => [num(p[0]) - o[0], num(p[1]) - o[1]]);
}
function triPath(xy, tr) {
  const a = toScreen(xy[tr[0]]), b = toScreen(xy[tr[1]]), c = toScreen(xy[tr[2]]);
  return `M${a[0].toFixed(2)} ${a[1].toFixed(2)}L${b[0].toFixed(2)} ${b[1].toFixed(2)}L${c[0].toFixed(2)} ${c[1].toFixed(2)}Z`;
}
function stabilityColour(v) {
  // ρ/ℓ from 0 (red) to 0.5 and above (green).
  const stops = [[215, 25, 28], [253, 174, 97], [255, 255, 191], [166, 217, 106], [26, 150, 65]];
  const t = Math.max(0, Math.min(1, v / 0.5)) * (stops.length - 1);
  const i = Math.min(stops.length - 2, Math.floor(t)), f = t - i;
  const c = stops[i].map((x, k) => Math.round(x + f * (stops[i + 1][k] - x)));
  return `rgb(${c[0]},${c[1]},${c[2]})`;
}

function draw() {
  const svg = $('canvas');
  stageSize = null;
  const { w, h } = stage();
  svg.setAttribute('viewBox', `0 0 ${w} ${h}`);
  svg.textContent = '';
  const canvas = $('bulk');
  canvas.width = w; canvas.height = h;
  const ctx = canvas.getContext('2d');
  ctx.clearRect(0, 0, w, h);
  const L = S.layers, xy = pts(), m = S.mesh;
  if (L.grid) drawGrid(svg, w, h);
  const skinnySet = new Set(m && m.skinny ? m.skinny : []);
  if (m && L.triangles !== false) {
    if (m.triangles.length <= SVG_TRIANGLES) {
      // One string parsed once: a few times faster than an element each.
      const g = el('g', { id: 'triangles' }, svg);
      g.innerHTML = m.triangles.map((tr, k) => `<path d="${triPath(xy, tr)}" class="tri${skinnySet.has(k) ? ' skinny' : ''}" data-k="${k}"/>`).join('');
    } else {
      paintTriangles(ctx, m, xy, null);
      el('g', { id: 'triangles', 'data-count': m.triangles.length, 'data-canvas': 'yes' }, svg);
    }
  }
  if (m && L.skinny && m.triangles.length > SVG_TRIANGLES) {
    const g = el('g', { id: 'skinny' }, svg);
    for (const k of m.skinny) el('path', { d: triPath(xy, m.triangles[k]), class: 'tri skinny' }, g);
  }
  if (m && L.quad && m.quads) {
    const g = el('g', { id: 'quads' }, svg);
    for (const q of m.quads) el('path', { class: 'quad', d: 'M' + q.map(p => toScreen(p).map(x => x.toFixed(2)).join(' ')).join('L') + 'Z' }, g);
  }
  if (m && L.circumcircles && m.circumcircles) {
    const g = el('g', { id: 'circumcircles' }, svg);
    for (const [x, y, r] of m.circumcircles) { const c = toScreen([x, y]); el('circle', { class: 'cc', cx: c[0], cy: c[1], r: r * S.view.scale }, g); }
  }
  if (m && L.voronoi && m.voronoi) {
    const g = el('g', { id: 'voronoi' }, svg);
    for (const [x1, y1, x2, y2] of m.voronoi.edges) { const a = toScreen([x1, y1]), b = toScreen([x2, y2]); el('line', { class: 'vor', x1: a[0], y1: a[1], x2: b[0], y2: b[1] }, g); }
  }
  if (m) {
    const g = el('g', { id: 'segments' }, svg);
    if (S.scene.segments.length) for (const [a, b] of m.segments) line(g, xy[a], xy[b], 'seg');
    if (L.encroached && m.encroached) {
      const ge = el('g', { id: 'encroached' }, svg);
      for (const [a, b] of m.encroached) line(ge, xy[a], xy[b], 'enc');
    }
  }
  drawNodeView(svg);
  drawPlayer(svg, xy);
  drawNodes(svg, ctx, xy);
  drawLegend();
}
// The triangles on the canvas (all but `skip`, a set of indices): the
// hull filled once, the edges stroked in chunks (one path of 10^5
// overlapping triangles is slow to fill and to stroke).
function paintTriangles(ctx, m, xy, skip) {
  if (!S.scene.segments.length && !skip) {
    ctx.beginPath();
    m.hull.forEach((v, k) => { const p = toScreen(xy[v]); if (k) ctx.lineTo(p[0], p[1]); else ctx.moveTo(p[0], p[1]); });
    ctx.fillStyle = '#eef3fb'; ctx.fill();
  }
  ctx.strokeStyle = '#3a5a8c'; ctx.lineWidth = 0.5;
  // Each interior edge once (from its smaller end: the triangle on its
  // other side has it the other way round); the hull and the segments
  // are stroked on their own. With triangles skipped, every edge of the
  // others is stroked.
  const T = m.triangles;
  const P = xy.map(toScreen);
  let path = 0;
  ctx.beginPath();
  for (let k = 0; k < T.length; k++) {
    if (skip && skip.has(k)) continue;
    const t = T[k];
    for (let i = 0; i < 3; i++) {
      const a = t[i], b = t[(i + 1) % 3];
      if (!skip && a > b) continue;
      ctx.moveTo(P[a][0], P[a][1]); ctx.lineTo(P[b][0], P[b][1]);
      if (++path === 4000) { ctx.stroke(); ctx.beginPath(); path = 0; }
    }
  }
  if (!skip) {
    const ring = (vs) => vs.forEach((v, k) => { const w = vs[(k + 1) % vs.length]; ctx.moveTo(P[v][0], P[v][1]); ctx.lineTo(P[w][0], P[w][1]); });
    ring(m.hull);
    for (const [a, b] of m.segments || []) { ctx.moveTo(P[a][0], P[a][1]); ctx.lineTo(P[b][0], P[b][1]); }
  }
  ctx.stroke();
}
function paintNodes(ctx, xy, skip) {
  const colours = S.layers.stability && S.stability ? S.stability.colour : null;
  for (let i = 0; i < xy.length; i++) {
    if (i === skip) continue;
    const p = toScreen(xy[i]);
    ctx.fillStyle = colours && colours[i] ? colours[i] : '#1b2a41';
    ctx.fillRect(p[0] - 1, p[1] - 1, 2, 2);
  }
}
function line(g, p, q, cls) {
  const a = toScreen(p), b = toScreen(q);
  return el('line', { class: cls, x1: a[0], y1: a[1], x2: b[0], y2: b[1] }, g);
}
function drawGrid(svg, w, h) {
  const g = el('g', { id: 'grid' }, svg);
  const span = w / S.view.scale;
  const step = Math.pow(10, Math.floor(Math.log10(span / 4)));
  const x0 = S.view.cx - w / 2 / S.view.scale, y0 = S.view.cy - h / 2 / S.view.scale;
  for (let x = Math.ceil(x0 / step) * step; x < x0 + span; x += step) { const a = toScreen([x, 0]); el('line', { class: 'grid', x1: a[0], y1: 0, x2: a[0], y2: h }, g); }
  for (let y = Math.ceil(y0 / step) * step; y < y0 + h / S.view.scale; y += step) { const a = toScreen([0, y]); el('line', { class: 'grid', x1: 0, y1: a[1], x2: w, y2: a[1] }, g); }
}
function drawNodes(svg, ctx, xy) {
  const n = xy.length;
  const colours = S.layers.stability && S.stability ? S.stability.colour : null;
  if (n > SVG_NODES) {
    paintNodes(ctx, xy, null);
    el('g', { id: 'nodes', 'data-count': n, 'data-canvas': 'yes' }, svg);
  } else {
    const g = el('g', { id: 'nodes' }, svg);
    const r = n > 1000 ? 2 : 3.5;
    const parts = new Array(n);
    for (let i = 0; i < n; i++) {
      const p = toScreen(xy[i]), sel = i === S.selected;
      const fill = colours && colours[i] && !sel ? ` style="fill:${colours[i]}"` : '';
      parts[i] = `<circle class="node${sel ? ' selected' : ''}" cx="${p[0]}" cy="${p[1]}" r="${sel ? r + 1.5 : r}" data-node="${i}"${fill}/>`;
    }
    g.innerHTML = parts.join('');
  }
}
function drawLegend() {
  const lg = $('legend');
  lg.hidden = !(S.layers.stability && S.stability);
  if (!lg.hidden) lg.innerHTML = '<div>ρ/ℓ (certified ρ over the shortest edge)</div><div class="bar"></div><div style="display:flex;justify-content:space-between"><span>0</span><span>0.25</span><span>≥ 0.5</span></div>';
}

// A region's cycles as one SVG path; each piece has the region on its left.
function cyclePath(cycle) {
  const far = 8 * (stage().w + stage().h) / S.view.scale;
  let d = '', started = false;
  const P = (q) => toScreen(q).map(x => x.toFixed(2)).join(' ');
  for (const p of cycle.pieces) {
    if (p.circle) {
      const [cx, cy, r] = p.circle;
      let start = p.from, end = p.to;
      if (!start || !end) { start = [cx + r, cy]; end = start; }
      if (!started) { d += 'M' + P(start); started = true; }
      const ang = (q) => Math.atan2(q[1] - cy, q[0] - cx);
      let sweep = ang(end) - ang(start);
      if (p.ccw && sweep <= 0) sweep += 2 * Math.PI;
      if (!p.ccw && sweep >= 0) sweep -= 2 * Math.PI;
      const rs = (r * S.view.scale).toFixed(2), flag = p.ccw ? 0 : 1;
      if (Math.abs(sweep) >= 2 * Math.PI - 1e-12) {
        const mid = [2 * cx - start[0], 2 * cy - start[1]];
        d += `A${rs} ${rs} 0 0 ${flag} ${P(mid)}A${rs} ${rs} 0 0 ${flag} ${P(end)}`;
      } else {
        d += `A${rs} ${rs} 0 ${Math.abs(sweep) > Math.PI ? 1 : 0} ${flag} ${P(end)}`;
      }
    } else {
      const [px, py, dx, dy] = p.line;
      const n = Math.hypot(dx, dy) || 1, u = [dx / n, dy / n];
      const start = p.from || [(p.to || [px, py])[0] - far * u[0], (p.to || [px, py])[1] - far * u[1]];
      const end = p.to || [start[0] + 2 * far * u[0], start[1] + 2 * far * u[1]];
      if (!started || !p.from) { d += (started ? 'L' : 'M') + P(start); started = true; }
      d += 'L' + P(end);
    }
  }
  return started ? d + 'Z' : '';
}
function regionPaths(g, cycles, cls, id) {
  const all = cycles.map(cyclePath).join('');
  if (all) el('path', { d: all, class: cls, id }, g);
}
function drawNodeView(svg) {
  const nv = S.nodeView;
  if (!nv || nv.on_segment || S.selected === null) return;
  const g = el('g', { id: 'node-view' }, svg);
  const L = S.layers;
  if ((L.roaming || L.radial) && nv.regions.radial) regionPaths(g, nv.regions.radial.cycles, 'region-rr', 'rr');
  if ((L.roaming || L.lateral) && nv.regions.lateral) regionPaths(g, nv.regions.lateral.cycles, 'region-lr', 'lr');
  if (L.radial) for (const [x, y, r] of nv.radial_discs || []) { const c = toScreen([x, y]); el('circle', { class: 'disc-radial', cx: c[0], cy: c[1], r: r * S.view.scale }, g); }
  if (L.lateral) for (const [x, y, r] of nv.lateral_discs || []) { const c = toScreen([x, y]); el('circle', { class: 'disc-lateral', cx: c[0], cy: c[1], r: r * S.view.scale }, g); }
  regionPaths(g, nv.cycles, 'region-all', 'region');
  const own = nv.cycles.filter(c => c.of_p);
  if (own.length) el('path', { d: own.map(cyclePath).join(''), class: 'region-p', id: 'region-p', 'data-vertices': nv.vertices.length }, g);
  if (nv.thesis && nv.thesis.differs && nv.regions['thesis-lateral']) regionPaths(g, nv.regions['thesis-lateral'].cycles, 'region-thesis', 'thesis-lr');
  if (nv.thesis) for (const v of nv.thesis.reflex_link_vertices) { const c = toScreen(pts()[v]); el('circle', { class: 'reflex', cx: c[0], cy: c[1], r: 9 }, g); }
  if (nv.stability_radius) {
    const c = toScreen(pts()[S.selected]);
    el('circle', { class: 'rho', id: 'rho', cx: c[0], cy: c[1], r: Math.max(0.5, nv.stability_radius[0] * S.view.scale) }, g);
  }
}

// ---------- a node ----------
async function selectNode(v, quiet) {
  S.selected = v;
  try {
    S.nodeView = await api('node', { scene: S.scene, node: v, origin: S.origin });
  } catch (e) { S.nodeView = null; message(e.message, true); }
  showNode();
  if (!quiet) draw();
}
function showNode(broken) {
  const nv = S.nodeView, box = $('node-info');
  if (!nv) { box.textContent = 'click a node (edit vertex mode, or with Shift)'; return; }
  const r = nv.stability_radius ? `[${fmt(nv.stability_radius[0])}, ${fmt(nv.stability_radius[1])}]` : '—';
  if (nv.on_segment) {
    box.innerHTML = `<div>node <b id="node-id">${nv.node}</b>: ${nv.kind}${nv.segment ? ' on segment ' + nv.segment.join('–') : ''}</div><div>stability radius <span id="node-rho">${r}</span></div>`;
    return;
  }
  const b = new Set((broken || []).map(c => c.index));
  const rows = nv.constraints.map((c, k) => `<tr class="${b.has(k) ? 'broken' : ''}"><td>${k}</td><td>${c.type}</td><td>${c.through.join(', ')}</td><td>${c.shape}</td><td>${c.in_region ? '✓' : ''}</td></tr>`).join('');
  const th = nv.thesis;
  const thesis = th ? (th.differs ? `<div>thesis LR <b>differs</b> from the true LR${th.reflex ? ' (reflex link vertex ' + th.reflex_link_vertices.join(', ') + ', circled)' : ''}${th.empty ? '; it is <b>empty</b>' : (th.excludes_p ? '; it excludes P' : '')}${th.empty ? '' : ' — dashed'}</div>` : '<div>thesis LR = true LR</div>') : '';
  box.innerHTML = `<div>node <b id="node-id">${nv.node}</b> (${nv.kind}), ${nv.components} component(s)${nv.bounded ? '' : ', unbounded'}${nv.p_on_boundary ? ', <b>P on the boundary</b>' : ''}</div>
<div>stability radius <span id="node-rho">${r}</span></div>
<div>area ${nv.area ? '[' + fmt(nv.area[0]) + ', ' + fmt(nv.area[1]) + ']' : '∞'}; <span id="node-vertices">${nv.vertices.length}</span> region vertices</div>${thesis}
<table id="constraints"><tr><th>#</th><th>type</th><th>through</th><th>shape</th><th>in R</th></tr>${rows}</table>`;
}

// ---------- stability colours ----------
async function loadStability() {
  try {
    const s = await api('stability', { scene: S.scene });
    const colour = [];
    for (const r of s.nodes) colour[r.node] = stabilityColour(r.rho_over_l);
    S.stability = { colour, least: s.least };
    $('least').innerHTML = '<div>least stable (ρ/ℓ):</div>' + s.least.map(r => `<a href="#" data-node="${r.node}">${r.node}</a> ${r.rho_over_l.toFixed(4)}`).join('<br>');
  } catch (e) { message(e.message, true); }
}

// ---------- the player ----------
function drawPlayer(svg, xy) {
  const p = S.player;
  if (!p || !p.next) return;
  const g = el('g', { id: 'player' }, svg);
  const n = p.next;
  if (n.triangle) el('path', { d: triPath(xy, n.triangle), class: 'next-target' }, g);
  if (n.segment) line(g, xy[n.segment[0]], xy[n.segment[1]], 'enc');
  if (!n.point) return; // the next stage of the stable refinement moves many
  const o = S.origin ? S.origin.map(num) : [0, 0];
  const c = toScreen([n.point[0] - o[0], n.point[1] - o[1]]);
  el('circle', { class: 'next', id: 'next-point', cx: c[0], cy: c[1], r: 5 }, g);
}
function histogram(h) {
  const svg = $('histogram');
  svg.textContent = '';
  const max = Math.max(1, ...h);
  h.forEach((v, k) => {
    const bh = 50 * v / max;
    el('rect', { x: 10 + k * 34, y: 55 - bh, width: 28, height: bh, fill: '#3a5a8c', 'data-count': v }, svg);
    const t = el('text', { x: 12 + k * 34, y: 67, 'font-size': 9 }, svg);
    t.textContent = `${k * 10}°`;
  });
}
function playerRequest(extra) {
  const area = $('player-area').value.trim();
  return Object.assign({ algorithm: $('player-algorithm').value, min_angle: Number($('player-angle').value), max_area: area ? Number(area) : null }, extra);
}
async function playerStep(k) {
  const p = S.player || (S.player = { input: S.scene, k: 0 });
  const alg = $('player-algorithm').value;
  const r = await api('refine', Object.assign(playerRequest({ step: k }), { scene: p.input }));
  p.k = r.step; p.next = r.next; p.done = r.done;
  S.scene = r.scene; S.selected = null; S.nodeView = null;
  await refresh();
  histogram(r.quality.min_angle_histogram);
  const why = r.next ? `next: ${r.next.why}` : 'done';
  const status = $('player-status');
  if (r.stability) {
    // A later stage of the stability-aware refinement: what it did, and
    // how stable its mesh is (certified rho/l of the nodes off the boundary).
    const st = r.stability;
    status.innerHTML = `step <span id="player-k">${r.step}</span>, stage <b id="player-stage"></b> (<span id="player-steiner">${r.steiner_points}</span> Steiner points): <span id="player-what"></span>. rho/l off the boundary: min <span id="player-min">${st.min.toPrecision(3)}</span>, median <span id="player-median">${st.median.toPrecision(3)}</span>, <span id="player-zero">${st.zero}</span> of ${st.nodes} at rho = 0; ${why}`;
    $('player-stage').textContent = r.stage; $('player-what').textContent = r.what;
  } else {
    status.innerHTML = `<span id="player-k">${r.step}</span> Steiner points; ${why}`;
  }
  return r;
}
let playing = null;
async function playerEnd() {
  const p = S.player || (S.player = { input: S.scene, k: 0 });
  const r = await api('refine', Object.assign(playerRequest({}), { scene: p.input }));
  p.next = null; p.done = true;
  await setScene(r.scene);
  histogram(r.quality.min_angle_histogram);
  $('player-status').innerHTML = `<span id="player-k">${r.steiner_points}</span> Steiner points; ${r.stopped || 'done'}${r.relocated !== undefined ? ', ' + r.relocated + ' certified relocations' : ''}`;
}

// ---------- interaction ----------
// The node under the pointer: its circle, or (nodes painted on the
// canvas) the nearest within 6 px.
function nodeAt(ev) {
  const t = ev.target;
  if (t && t.dataset && t.dataset.node !== undefined) return Number(t.dataset.node);
  const xy = pts();
  if (xy.length <= SVG_NODES) return null;
  const r = $('stage').getBoundingClientRect();
  const x = ev.clientX - r.left, y = ev.clientY - r.top;
  let best = null, bd = 36;
  for (let i = 0; i < xy.length; i++) {
    const p = toScreen(xy[i]);
    const d = (p[0] - x) * (p[0] - x) + (p[1] - y) * (p[1] - y);
    if (d < bd) { bd = d; best = i; }
  }
  return best;
}
let down = null, dragBusy = false, dragQueued = null;
function onDown(ev) {
  down = { x: ev.clientX, y: ev.clientY, view: Object.assign({}, S.view), node: nodeAt(ev), moved: false };
  if (down.node !== null && S.mode === 'edit' && !ev.altKey && S.mesh) {
    const v = down.node, m = S.mesh;
    const star = new Set();
    m.triangles.forEach((tr, k) => { if (tr[0] === v || tr[1] === v || tr[2] === v) star.add(k); });
    S.dragging = {
      node: v, start: JSON.stringify(S.scene), mesh0: m, xy0: m.xy[v], star, changed: false,
      ready: api('drag_start', { scene: S.scene, node: v, origin: S.origin }),
    };
    const d = S.dragging;
    d.ready.then(r => { d.rho = r.rho; }, () => {});
  }
}
// Whether q is certainly within the certified stability radius of the
// dragged node's press position (then the triangulation is the press's:
// the frame is drawn at once, before the kernel's answer, which still
// decides). The lower end ρ_lo is certified; the f64 distance is within a
// few ulps of |q − P| in the view's frame (offsets from the exact origin),
// which the margins 10⁻³ρ_lo and 10⁻¹²(|P| + |q|) cover many times over.
function surelyInside(d, q) {
  if (!d.rho || !(d.rho[0] > 0)) return false;
  const p = d.xy0, dist = Math.hypot(q[0] - p[0], q[1] - p[1]);
  const slack = 1e-12 * (Math.abs(p[0]) + Math.abs(p[1]) + Math.abs(q[0]) + Math.abs(q[1]));
  return dist + slack < 0.999 * d.rho[0];
}
// A move drawn before its answer (see `surelyInside`).
function previewDrag(d, q, t0) {
  if (d.changed) return false; // the mesh on the page is another: wait
  if (S.mesh === d.mesh0) S.mesh = Object.assign({}, d.mesh0, { xy: d.mesh0.xy.slice() });
  dragFrame(d, q);
  d.previewed = t0;
  const drawn = performance.now() - t0;
  requestAnimationFrame(() => window.sadrTimings.preview.push({ points: S.scene.points.length, drawn_ms: drawn, total_ms: performance.now() - t0 }));
  return true;
}
// A frame of a drag inside R: the triangles are those at the press; only
// the node's star moves. SVG elements are updated in place; what is on the
// canvas is the rest of the mesh, painted once, and the star over it.
function dragFrame(d, q) {
  const m = S.mesh, xy = m.xy, v = d.node;
  xy[v] = q;
  const svgTris = m.triangles.length <= SVG_TRIANGLES, svgNodes = xy.length <= SVG_NODES;
  if (svgTris) for (const k of d.star) { const e = document.querySelector(`#triangles [data-k="${k}"]`); if (e) e.setAttribute('d', triPath(xy, m.triangles[k])); }
  if (svgNodes) { const c = document.querySelector(`#nodes [data-node="${v}"]`); if (c) { const p = toScreen(q); c.setAttribute('cx', p[0]); c.setAttribute('cy', p[1]); } }
  if (svgTris && svgNodes) return;
  const canvas = $('bulk'), ctx = canvas.getContext('2d');
  if (!d.bg) {
    d.bg = document.createElement('canvas');
    d.bg.width = canvas.width; d.bg.height = canvas.height;
    const b = d.bg.getContext('2d');
    if (!svgTris) paintTriangles(b, m, xy, d.star);
    if (!svgNodes) paintNodes(b, xy, v);
  }
  ctx.clearRect(0, 0, canvas.width, canvas.height);
  ctx.drawImage(d.bg, 0, 0);
  if (!svgTris) {
    ctx.strokeStyle = '#3a5a8c'; ctx.lineWidth = 0.5; ctx.beginPath();
    for (const k of d.star) { const t = m.triangles[k]; const a = toScreen(xy[t[0]]), b = toScreen(xy[t[1]]), c = toScreen(xy[t[2]]); ctx.moveTo(a[0], a[1]); ctx.lineTo(b[0], b[1]); ctx.lineTo(c[0], c[1]); ctx.closePath(); }
    ctx.stroke();
  }
  if (!svgNodes) { const p = toScreen(q); ctx.fillStyle = '#e74c3c'; ctx.fillRect(p[0] - 2, p[1] - 2, 4, 4); }
}
async function sendDrag(pos, t0) {
  if (dragBusy) { dragQueued = [pos, t0]; return; }
  dragBusy = true;
  try {
    const d = S.dragging;
    const { token } = await d.ready;
    const r = await api('drag', { token, to: exactAt(pos), origin: S.origin });
    if (!S.dragging) return;
    // The press's scene with the node at r.moved (parsed once a drag).
    const start = d.startScene || (d.startScene = JSON.parse(d.start));
    const moved = Object.assign({}, start, { points: start.points.slice() });
    moved.points[d.node] = r.moved;
    if (r.same && !r.mesh) {
      if (d.changed) { S.mesh = Object.assign({}, d.mesh0, { xy: d.mesh0.xy.slice() }); d.changed = false; d.bg = null; draw(); }
      else if (S.mesh === d.mesh0) S.mesh = Object.assign({}, d.mesh0, { xy: d.mesh0.xy.slice() });
      // A later move drawn already (`previewDrag`) stays.
      if (!(d.previewed > t0)) dragFrame(d, pos);
    } else if (!(d.previewed > t0)) {
      // (an answer older than a move drawn already is not drawn over it)
      S.mesh = r.mesh; d.changed = true; d.bg = null;
      draw();
    }
    d.last = { scene: moved };
    S.scene = moved;
    if (S.nodeView && S.selected === d.node) showNode(r.broken);
    const status = r.same ? 'inside R: the triangulation does not change' : `left R: ${(r.broken || []).map(c => c.type + ' constraint through ' + c.through.join(', ')).join('; ') || 'the triangulation changed'}`;
    message(status, !r.same);
    $('message').dataset.same = r.same;
    counts();
    const drawn = performance.now() - t0;
    requestAnimationFrame(() => window.sadrTimings.drag.push({ points: S.scene.points.length, server_ms: r._server_ms, fetch_ms: r._fetch_ms, drawn_ms: drawn, total_ms: performance.now() - t0, fast: !r.mesh }));
  } catch (e) { message(e.message, true); }
  finally {
    dragBusy = false;
    if (dragQueued) { const q = dragQueued; dragQueued = null; sendDrag(q[0], q[1]); }
  }
}
function onMove(ev) {
  const p = toView(ev);
  const o = S.origin ? S.origin.map(num) : [0, 0];
  $('cursor').textContent = `x ≈ ${fmt(o[0] + p[0])}, y ≈ ${fmt(o[1] + p[1])}`;
  if (!down) return;
  if (Math.hypot(ev.clientX - down.x, ev.clientY - down.y) > 3) down.moved = true;
  if (!down.moved) return;
  if (S.dragging) {
    const t0 = performance.now();
    if (surelyInside(S.dragging, p)) previewDrag(S.dragging, p, t0);
    sendDrag(p, t0);
    return;
  }
  S.view.cx = down.view.cx - (ev.clientX - down.x) / S.view.scale;
  S.view.cy = down.view.cy + (ev.clientY - down.y) / S.view.scale;
  draw();
}
async function onUp(ev) {
  const d = down; down = null;
  if (!d) return;
  if (S.dragging) {
    const drag = S.dragging; S.dragging = null;
    while (dragBusy) await new Promise(r => setTimeout(r, 5));
    if (d.moved && drag.last) {
      S.undo.push(drag.start); S.redo = [];
      S.nodeView = null;
      await setScene(drag.last.scene, { noUndo: true, keepSelection: true });
      if (S.selected !== null) await selectNode(S.selected);
      return;
    }
  }
  if (d.moved) { saveHash(); return refresh(); }
  await guarded(() => click(ev, d.node));
}
async function click(ev, node) {
  const p = toView(ev);
  if (node !== null && (ev.shiftKey || S.mode === 'edit' || S.mode === 'draw')) {
    if (ev.altKey && S.mode === 'edit') return edit({ op: 'delete', node });
    return selectNode(node);
  }
  if (S.mode === 'draw') return edit({ op: 'add', at: exactAt(p) });
  if (['split_segment', 'split_triangle', 'split_triangle_cg', 'refine_triangle'].includes(S.mode)) return edit({ op: S.mode, at: exactAt(p) });
}
async function edit(req) {
  const r = await api('edit', Object.assign({ scene: S.scene }, req));
  await setScene(r.scene);
}
function onWheel(ev) {
  ev.preventDefault();
  const before = toView(ev);
  S.view.scale *= Math.exp(-ev.deltaY * 0.0015);
  const after = toView(ev);
  S.view.cx += before[0] - after[0];
  S.view.cy += before[1] - after[1];
  // Far in, move the exact origin to the view's centre (exactly, by the
  // kernel) so that f64 offsets stay small.
  if (S.view.scale > 1024 * S.scaleAtOrigin || S.view.scale < S.scaleAtOrigin / 1024) recentre();
  else draw();
}
async function recentre() {
  const shift = { origin: S.origin || ['0', '0'], offset: [String(S.view.cx), String(S.view.cy)] };
  S.scaleAtOrigin = S.view.scale;
  try {
    const m = await api('mesh', { scene: S.scene, origin: shift, layers: layerRequest() });
    S.mesh = m; S.origin = m.origin; S.view.cx = 0; S.view.cy = 0;
    if (S.selected !== null) await selectNode(S.selected, true);
  } catch (e) { message(e.message, true); }
  draw();
}
function fit(noDraw) {
  const xy = pts();
  if (!xy.length) { S.view = { cx: 0.5, cy: 0.5, scale: 400 }; if (!noDraw) draw(); return; }
  let lo = [Infinity, Infinity], hi = [-Infinity, -Infinity];
  for (const p of xy) { lo = [Math.min(lo[0], p[0]), Math.min(lo[1], p[1])]; hi = [Math.max(hi[0], p[0]), Math.max(hi[1], p[1])]; }
  const { w, h } = stage();
  const span = Math.max(hi[0] - lo[0], hi[1] - lo[1]) || 1;
  S.view = { cx: (lo[0] + hi[0]) / 2, cy: (lo[1] + hi[1]) / 2, scale: 0.85 * Math.min(w, h) / span };
  S.scaleAtOrigin = S.view.scale;
  if (!noDraw) draw();
}

// ---------- files ----------
function download(name, text, type) {
  const a = document.createElement('a');
  a.href = URL.createObjectURL(new Blob([text], { type: type || 'text/plain' }));
  a.download = name;
  document.body.appendChild(a); a.click(); a.remove();
  window.sadrLastDownload = { name, text };
}
async function openFiles(files) {
  const list = [];
  for (const f of files) list.push({ name: f.name, text: await f.text() });
  const r = await api('parse', { files: list });
  S.name = (list[0].name || 'sadr').replace(/\.[^.]*$/, '');
  const v = r.view;
  if (v && Number.isFinite(v.scale)) {
    // A saved state: its scene in its view.
    S.origin = v.origin; S.view = { cx: v.cx, cy: v.cy, scale: v.scale }; S.scaleAtOrigin = v.scale;
    await setScene(r.scene);
  } else {
    S.origin = null;
    await setScene(r.scene, { fit: true });
  }
  if (r.notes && r.notes.length) message(r.notes.join('; '));
}

// ---------- wiring ----------
function wire() {
  const svg = $('canvas');
  svg.addEventListener('mousedown', onDown);
  window.addEventListener('mousemove', onMove);
  window.addEventListener('mouseup', onUp);
  svg.addEventListener('wheel', onWheel, { passive: false });
  window.addEventListener('resize', () => { stageSize = null; draw(); });
  svg.addEventListener('contextmenu', (ev) => { const n = nodeAt(ev); if (n !== null && S.mode === 'edit') { ev.preventDefault(); guarded(() => edit({ op: 'delete', node: n })); } });
  window.addEventListener('keydown', (ev) => {
    if (ev.target.tagName === 'INPUT') return;
    if (ev.ctrlKey && ev.key === 'z') { ev.preventDefault(); undo(); }
    if (ev.ctrlKey && ev.key === 'y') { ev.preventDefault(); redo(); }
    if (ev.key === 'Delete' && S.selected !== null) guarded(() => edit({ op: 'delete', node: S.selected }));
  });
  for (const b of document.querySelectorAll('.mode')) b.addEventListener('change', () => {
    for (const o of document.querySelectorAll('.mode')) if (o !== b) o.checked = false;
    S.mode = b.checked ? b.dataset.mode : 'none';
  });
  for (const b of document.querySelectorAll('.layer')) {
    S.layers[b.dataset.layer] = b.checked;
    b.addEventListener('change', () => {
      S.layers[b.dataset.layer] = b.checked;
      if (b.dataset.layer === 'stability') { S.stability = null; }
      refresh();
    });
  }
  $('skinny-angle').addEventListener('change', () => S.layers.skinny && refresh());
  $('refine-quad').addEventListener('change', (ev) => guarded(async () => {
    if (ev.target.checked) { const r = await api('refine', { scene: S.scene, algorithm: 'quad', iterations: 1 }); await setScene(r.scene); }
    else undo();
  }));
  $('undo').onclick = undo; $('redo').onclick = redo; $('fit').onclick = fit;
  $('clear').onclick = () => { S.player = null; S.origin = null; setScene({ points: [] }); };
  for (const b of document.querySelectorAll('.preset')) b.onclick = () => guarded(() => preset(b.dataset.preset));
  $('preset').onchange = (ev) => ev.target.value && guarded(() => preset(ev.target.value));
  $('random').onclick = () => guarded(() => preset('random', { n: Number($('random-n').value), seed: Math.floor(Math.random() * 1e9) }));
  $('ruppert').onclick = () => $('ruppert-dialog').showModal();
  $('ruppert-dialog').addEventListener('close', () => {
    if ($('ruppert-dialog').returnValue !== 'run') return;
    const area = $('ruppert-area').value.trim();
    guarded(async () => {
      const r = await api('refine', { scene: S.scene, algorithm: 'ruppert', min_angle: Number($('ruppert-angle').value), max_area: area ? Number(area) : null });
      await setScene(r.scene);
      histogram(r.quality.min_angle_histogram);
      message(`Ruppert: ${r.steiner_points} Steiner points, ${r.quality.skinny} triangles below the bound`);
    });
  });
  $('cg-refine').onclick = () => guarded(async () => { const r = await api('refine', { scene: S.scene, algorithm: 'cg', iterations: 1 }); await setScene(r.scene); });
  $('cc-refine').onclick = () => guarded(async () => { const r = await api('refine', { scene: S.scene, algorithm: 'cc', iterations: 1, cc_variant: $('cc-variant').value, min_angle: Number($('skinny-angle').value) }); await setScene(r.scene); });
  for (const b of document.querySelectorAll('[data-save]')) b.onclick = () => guarded(async () => {
    const r = await api('export', { scene: S.scene, format: b.dataset.save, name: S.name, view: { origin: S.origin, cx: S.view.cx, cy: S.view.cy, scale: S.view.scale } });
    download(r.name, r.text, b.dataset.save.endsWith('svg') ? 'image/svg+xml' : 'text/plain');
  });
  $('open').onchange = (ev) => guarded(() => openFiles(ev.target.files));
  $('certificate').onchange = (ev) => guarded(() => checkCertificate(ev.target.files[0]));
  $('stage').addEventListener('dragover', (ev) => ev.preventDefault());
  $('stage').addEventListener('drop', (ev) => {
    ev.preventDefault();
    const f = [...ev.dataTransfer.files];
    if (f.length === 1 && /cert/i.test(f[0].name)) guarded(() => checkCertificate(f[0]));
    else guarded(() => openFiles(f));
  });
  $('relocate-cg').onclick = () => guarded(() => relocateNodes({ node: S.selected, method: 'cg' }));
  $('relocate-lec').onclick = () => guarded(() => relocateNodes({ node: S.selected, method: 'lec' }));
  $('relocate-all').onclick = () => guarded(() => relocateNodes({ nodes: 'all', method: 'cg' }));
  $('relocate-least').onclick = () => guarded(() => relocateNodes({ least: Number($('least-k').value), method: 'cg' }));
  $('least').onclick = (ev) => { const n = ev.target.dataset && ev.target.dataset.node; if (n !== undefined) { ev.preventDefault(); guarded(() => selectNode(Number(n))); } };
  $('player-reset').onclick = () => guarded(async () => { if (S.player) { const input = S.player.input; S.player = null; await setScene(input); } });
  $('player-step').onclick = () => guarded(() => playerStep(S.player ? S.player.k + 1 : 1));
  $('player-end').onclick = () => guarded(playerEnd);
  $('player-play').onclick = () => {
    if (playing) { clearTimeout(playing); playing = null; $('player-play').textContent = '▶'; return; }
    $('player-play').textContent = '⏸';
    const tick = async () => {
      try {
        const r = await playerStep(S.player ? S.player.k + 1 : 1);
        if (r.done) { playing = null; $('player-play').textContent = '▶'; return; }
        playing = setTimeout(tick, 150);
      } catch (e) { message(e.message, true); playing = null; $('player-play').textContent = '▶'; }
    };
    tick();
  };
}
async function preset(name, extra) {
  const r = await api('preset', Object.assign({ name }, extra || {}));
  S.player = null; S.origin = null;
  await setScene(r.scene, { fit: true });
  if (r.select !== null && r.select !== undefined) await selectNode(r.select);
}
async function relocateNodes(req) {
  if (req.node === null) throw new Error('select a node first');
  const r = await api('relocate', Object.assign({ scene: S.scene }, req));
  const moved = r.moves.filter(m => m.moved).length;
  const rows = r.moves.slice(0, 12).map(m => `<tr><td>${m.node}</td><td>${fmt(m.before[0])}</td><td>${m.after ? fmt(m.after[0]) : '—'}</td><td>${m.moved ? 'moved' : (m.reason || 'kept')}</td></tr>`).join('');
  $('relocate-info').innerHTML = `<div id="relocated">${moved}</div> of ${r.moves.length} moved (${r.method}):<table><tr><th>node</th><th>ρ before</th><th>ρ after</th><th></th></tr>${rows}</table>` + (r.certificate ? '<button id="certificate-download">download certificate</button>' : '');
  if (r.certificate) $('certificate-download').onclick = () => download(`node-${req.node}.cert.json`, JSON.stringify(r.certificate, null, 1), 'application/json');
  S.lastCertificate = r.certificate;
  await setScene(r.scene, { keepSelection: true });
  if (req.node !== undefined) await selectNode(req.node);
}
async function checkCertificate(file) {
  const text = typeof file === 'string' ? file : await file.text();
  const r = await api('check', { certificate: text });
  $('check-info').innerHTML = `<div id="check-holds">${r.holds ? 'certificate holds' : 'certificate FAILS'}</div>` + r.checks.map(c => `<div>${c.holds ? '✓' : '✗'} ${c.name}</div>`).join('');
  return r;
}
window.sadrCheckCertificate = checkCertificate;

async function start() {
  wire();
  const h = loadHash();
  if (h && h.s) {
    S.scene = h.s;
    if (h.v) { S.origin = h.v.o; S.view = { cx: h.v.cx, cy: h.v.cy, scale: h.v.k }; S.scaleAtOrigin = h.v.k; }
    await refresh();
    return;
  }
  try {
    const r = await fetch('/api/initial').then(r => r.json());
    if (r.scene) { S.name = (r.name || 'sadr').replace(/\.[^.]*$/, ''); S.scene = r.scene; await refresh(true); if (r.notes && r.notes.length) message(r.notes.join('; ')); return; }
  } catch (e) { message(e.message, true); }
  draw();
}
window.sadrReady = start();
