// The HTML page's style and script (no network, no fonts beyond the system's): included by viewer.cpp.
// Canvas layout, which the browser tests recompute on their own: a canvas of kW x kH pixels; a side panel of
// kPanel pixels at its right; the arena fitted into the rest with a margin of kMargin and a title band of kTitle
// at the top, at scale s = min((kW - kPanel - 2 kMargin) / width, (kH - kTitle - 2 kMargin) / height), centred;
// world (x, y) lands at canvas (left + x s, kH - 1 - (bottom + y s)), y up. The robot disc is filled rgb(180, 205, 245).
R"EVONAV(
<style>
body{font:14px/1.45 system-ui,-apple-system,"Segoe UI",sans-serif;margin:0;color:#1c1c20;background:#fafafa}
main{max-width:1100px;margin:0 auto;padding:16px 24px 64px}
h1{font-size:1.6em}h2{margin-top:2em;border-bottom:1px solid #ddd}
table{border-collapse:collapse;margin:12px 0;font-size:13px;background:#fff}
th,td{border:1px solid #d4d4d8;padding:3px 8px;text-align:left;vertical-align:top}
th{background:#f0f0f3;cursor:pointer;user-select:none;white-space:nowrap}
th[aria-sort=ascending]::after{content:" \25B2"}th[aria-sort=descending]::after{content:" \25BC"}
code{background:#eee;padding:0 3px;border-radius:3px}
figure{margin:12px 0}figure img{max-width:100%;border:1px solid #ddd}figcaption{font-size:12px;color:#555}
#viewer{background:#fff;border:1px solid #ccc;padding:8px;margin:16px 0;z-index:2}
#viewer canvas{display:block;border:1px solid #ddd;image-rendering:pixelated}
#viewer .controls{display:flex;gap:6px;align-items:center;flex-wrap:wrap;margin:6px 0}
#viewer select{max-width:520px}#viewer-scrub{flex:1;min-width:200px}
button.replay{font-size:11px;margin-left:6px;padding:0 5px}
.note{color:#666;font-size:12px}
</style>
)EVONAV",
R"EVONAV(
<script>
"use strict";
(function () {
  const kW = 720, kH = 400, kPanel = 210, kTitle = 24, kMargin = 12, kRecord = 46;
  const kCategorical = ["#1f78b5", "#d62728", "#2ca12c", "#9467bd", "#ff7f0d", "#8c564a", "#e377c2", "#7f7f7f",
                        "#bdbd21", "#17bfcf", "#000080", "#800000"];
  // The figures' time palette (viridis, stopping at light green), as render/figure.cpp samples it.
  const kViridis = [[68, 1, 84], [72, 36, 117], [65, 68, 135], [53, 95, 141], [42, 120, 142], [33, 145, 140],
                    [34, 168, 132], [68, 191, 112], [122, 209, 81]];
  function viridis(t) {
    const x = Math.min(1, Math.max(0, t)) * 8, i = Math.min(7, Math.floor(x)), f = x - i;
    const c = kViridis[i].map((v, k) => Math.round(v + (kViridis[i + 1][k] - v) * f));
    return `rgb(${c[0]},${c[1]},${c[2]})`;
  }
  const $ = (id) => document.getElementById(id);

  // Sortable tables: a click on a header sorts by that column (numbers as numbers), again for the other way.
  function cellValue(td) {
    const t = td.textContent.trim();
    const m = t.match(/^[-+]?(\d+\.?\d*|\.\d+)(e[-+]?\d+)?/i);
    return m ? { num: parseFloat(m[0]), text: t } : { num: null, text: t };
  }
  function sortTable(table, col, th) {
    const body = table.tBodies[0];
    const rows = Array.from(body.rows);
    const dir = th.getAttribute("aria-sort") === "ascending" ? -1 : 1;
    const values = rows.map((r) => cellValue(r.cells[col] || r.cells[0]));
    const numeric = values.every((v) => v.num !== null || v.text === "-" || v.text === "");
    const order = rows.map((r, i) => i).sort((a, b) => {
      const x = values[a], y = values[b];
      let c = 0;
      if (numeric) c = (x.num === null ? -Infinity : x.num) - (y.num === null ? -Infinity : y.num);
      else c = x.text.localeCompare(y.text);
      return c !== 0 ? dir * c : a - b;
    });
    for (const h of table.tHead.rows[0].cells) h.removeAttribute("aria-sort");
    th.setAttribute("aria-sort", dir === 1 ? "ascending" : "descending");
    for (const i of order) body.appendChild(rows[i]);
  }
  for (const table of document.querySelectorAll("main table")) {
    Array.from(table.tHead.rows[0].cells).forEach((th, col) => th.addEventListener("click", () => sortTable(table, col, th)));
  }

  const data = window.EVONAV_DATA;
  if (!data || !data.episodes.length) { window.evonavReadyAt = performance.now(); window.evonavReady = true; return; }

  function decode(e) {
    if (e.steps_view) return e.steps_view;
    const bin = atob(e.data);
    const bytes = new Uint8Array(bin.length);
    for (let i = 0; i < bin.length; ++i) bytes[i] = bin.charCodeAt(i);
    const v = new DataView(bytes.buffer);
    const steps = [];
    for (let k = 0; k < e.n; ++k) {
      const o = k * kRecord;
      const inputs = [];
      for (let j = 0; j < 16; ++j) inputs.push(v.getUint8(o + 30 + j) / 255);
      steps.push({ x: v.getFloat32(o, true), y: v.getFloat32(o + 4, true), h: v.getFloat32(o + 8, true),
                   wl: v.getFloat32(o + 12, true), wr: v.getFloat32(o + 16, true), f1: v.getFloat32(o + 20, true),
                   f2: v.getFloat32(o + 24, true), cls: v.getInt8(o + 28), flags: v.getUint8(o + 29), inputs });
    }
    e.steps_view = steps;
    return steps;
  }

  const select = $("viewer-episode"), scrub = $("viewer-scrub"), canvas = $("viewer-canvas");
  const ctx = canvas.getContext("2d");
  const groups = new Map();
  data.episodes.forEach((e, i) => {
    if (!groups.has(e.group)) {
      const g = document.createElement("optgroup");
      g.label = e.group;
      select.appendChild(g);
      groups.set(e.group, { node: g, first: i });
    }
    const o = document.createElement("option");
    o.value = String(i);
    o.textContent = e.label;
    groups.get(e.group).node.appendChild(o);
  });

  let current = 0, step = 0, timer = null;
  function geometry(m) {
    const aw = kW - kPanel - 2 * kMargin, ah = kH - kTitle - 2 * kMargin;
    const s = Math.min(aw / m.width, ah / m.height);
    const left = kMargin + (aw - m.width * s) / 2, bottom = kMargin + (ah - m.height * s) / 2;
    return { s, px: (x) => left + x * s, py: (y) => kH - 1 - (bottom + y * s) };
  }
  function consumedAt(e, steps, k) {
    const consumed = new Set();
    for (let i = 1; i <= k; ++i) {
      if (steps[i].flags & 2) consumed.clear();
      else for (const t of e.touches) if (t[0] === i) consumed.add(t[1]);
    }
    return consumed;
  }
  function wedge(cx, cy, r, a0, a1) {
    ctx.beginPath(); ctx.moveTo(cx, cy); ctx.arc(cx, cy, r, -a1, -a0); ctx.closePath(); ctx.fill();
  }
  function drawArena(e, m, g, steps, k) {
    ctx.fillStyle = "#fbfbf9";
    ctx.fillRect(g.px(0), g.py(m.height), m.width * g.s, m.height * g.s);
    ctx.fillStyle = "#61616b";
    for (const b of m.boxes) ctx.fillRect(g.px(b[0]), g.py(b[3]), (b[2] - b[0]) * g.s, (b[3] - b[1]) * g.s);
    for (const c of m.circles) { ctx.beginPath(); ctx.arc(g.px(c[0]), g.py(c[1]), c[2] * g.s, 0, 2 * Math.PI); ctx.fill(); }
    ctx.strokeStyle = "#141419"; ctx.lineWidth = Math.max(2, 0.45 * g.s); ctx.lineCap = "round";
    for (const w of m.segments) { ctx.beginPath(); ctx.moveTo(g.px(w[0]), g.py(w[1])); ctx.lineTo(g.px(w[2]), g.py(w[3])); ctx.stroke(); }
    const consumed = consumedAt(e, steps, k);
    m.targets.forEach((t, i) => {
      ctx.beginPath(); ctx.arc(g.px(t[0]), g.py(t[1]), Math.max(2, g.s), 0, 2 * Math.PI);
      if (consumed.has(i)) { ctx.strokeStyle = "#9e9e9e"; ctx.lineWidth = 1.5; ctx.stroke(); }
      else { ctx.fillStyle = "#d9541a"; ctx.fill(); }
    });
  }
  function drawSenses(e, g, p, x, rays) {
    const r = e.robot;
    for (let k = 0; k < 8; ++k) {
      const phi = p.h + r.places[k][0] * Math.PI / 180, psi = p.h + r.places[k][1] * Math.PI / 180;
      const ox = p.x + r.radius * Math.cos(phi), oy = p.y + r.radius * Math.sin(phi);
      if (!rays) {
        const v = x[8 + k], span = r.target_span * Math.PI / 180;
        const reach = v > 0 ? (1 - v) * r.target_range : 1.2 * r.radius;
        ctx.fillStyle = `rgba(217,84,26,${v > 0 ? 0.08 + 0.3 * v : 0.08})`;
        wedge(g.px(ox), g.py(oy), reach * g.s, psi - span / 2, psi + span / 2);
      } else {
        const v = x[k], d = (1 - v) * r.ir_range;
        ctx.strokeStyle = v > 0 ? "#d61a1c" : "#e57373"; ctx.lineWidth = v > 0 ? 2.2 : 1;
        ctx.beginPath(); ctx.moveTo(g.px(ox), g.py(oy));
        ctx.lineTo(g.px(ox + d * Math.cos(psi)), g.py(oy + d * Math.sin(psi))); ctx.stroke();
      }
    }
  }
  function bars(x0, y0, w, h, values, colour, label) {
    ctx.fillStyle = "#141419"; ctx.font = "11px sans-serif"; ctx.fillText(label, x0, y0 - 4);
    for (let k = 0; k < 8; ++k) {
      const bx = x0 + k * w / 8;
      ctx.fillStyle = "#ededed"; ctx.fillRect(bx, y0, w / 8 - 3, h);
      const v = values ? Math.min(1, Math.max(0, values[k])) : 0;
      ctx.fillStyle = colour; ctx.fillRect(bx, y0 + h * (1 - v), w / 8 - 3, h * v);
      ctx.fillStyle = "#737373"; ctx.font = "9px sans-serif"; ctx.fillText(String(k), bx + 4, y0 + h + 10);
    }
  }
  function wheel(x0, y0, w, name, v, max) {
    ctx.fillStyle = "#141419"; ctx.font = "11px sans-serif"; ctx.fillText(name, x0, y0 + 9);
    const lo = x0 + 14, half = (w - 14) / 2, t = Math.max(-1, Math.min(1, v / max));
    ctx.fillStyle = "#ededed"; ctx.fillRect(lo, y0, 2 * half, 10);
    ctx.fillStyle = "#1f78b5";
    ctx.fillRect(t >= 0 ? lo + half : lo + half + t * half, y0, Math.abs(t) * half, 10);
  }
  function drawPanel(e, steps, k) {
    const next = k + 1 < steps.length ? steps[k + 1] : null;
    const x0 = kW - kPanel + 6, w = kPanel - 18, bh = 60;
    ctx.fillStyle = "#141419"; ctx.font = "13px sans-serif";
    ctx.fillText(`step ${k} / ${steps.length - 1}`, x0, 20);
    bars(x0, 46, w, bh, next && next.inputs.slice(0, 8), "#1f78b5", "IR inputs x0..x7");
    bars(x0, 146, w, bh, next && next.inputs.slice(8), "#d9541a", "target inputs x8..x15");
    ctx.fillStyle = "#141419"; ctx.font = "11px sans-serif"; ctx.fillText("wheels (rad/s)", x0, 238);
    wheel(x0, 246, w, "L", next ? next.wl : 0, e.robot.max_wheel);
    wheel(x0, 262, w, "R", next ? next.wr : 0, e.robot.max_wheel);
    const cls = next ? next.cls : -1;
    if (cls >= 0) { ctx.fillStyle = kCategorical[cls % 12]; ctx.fillRect(x0, 284, 12, 12); }
    ctx.fillStyle = "#141419"; ctx.font = "12px sans-serif";
    ctx.fillText(cls >= 0 ? `class ${cls}` : "class -", x0 + (cls >= 0 ? 18 : 0), 295);
    let f1 = 0, f2 = 0;
    for (let i = 1; i <= k; ++i) { f1 += steps[i].f1; f2 += steps[i].f2; }
    ctx.fillText(`F1 ${(f1 / e.max_steps).toFixed(3)}   F2 ${(f2 / e.max_steps).toFixed(3)}`, x0, 318);
    if (!next) ctx.fillText(`end: ${e.end}`, x0, 338);
    return { f1: f1 / e.max_steps, f2: f2 / e.max_steps, cls };
  }
  function draw() {
    const e = data.episodes[current], m = data.mazes[e.maze], steps = decode(e);
    const g = geometry(m);
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.fillStyle = "#ffffff"; ctx.fillRect(0, 0, kW, kH);
    drawArena(e, m, g, steps, step);
    const p = steps[step], next = step + 1 < steps.length ? steps[step + 1] : null;
    ctx.save();
    ctx.beginPath(); ctx.rect(g.px(0), g.py(m.height), m.width * g.s, m.height * g.s); ctx.clip();
    if (next) drawSenses(e, g, p, next.inputs, false);
    ctx.restore();
    ctx.lineWidth = Math.max(2, 0.3 * g.s); ctx.lineCap = "round";
    for (let i = 0; i < step; ++i) {
      const c = steps[i + 1].cls;
      ctx.strokeStyle = c >= 0 ? kCategorical[c % 12] : viridis((i + 1) / Math.max(1, steps.length - 1));
      ctx.beginPath(); ctx.moveTo(g.px(steps[i].x), g.py(steps[i].y)); ctx.lineTo(g.px(steps[i + 1].x), g.py(steps[i + 1].y)); ctx.stroke();
    }
    if (next) drawSenses(e, g, p, next.inputs, true);
    const cx = g.px(p.x), cy = g.py(p.y), r = e.robot.radius * g.s;
    ctx.beginPath(); ctx.arc(cx, cy, r, 0, 2 * Math.PI); ctx.fillStyle = "rgb(180,205,245)"; ctx.fill();
    ctx.lineWidth = 1.5; ctx.strokeStyle = "#141419"; ctx.stroke();
    ctx.beginPath(); ctx.moveTo(cx, cy); ctx.lineTo(cx + r * Math.cos(p.h), cy - r * Math.sin(p.h)); ctx.lineWidth = 2; ctx.stroke();
    ctx.save(); ctx.beginPath(); ctx.rect(0, 0, kW - kPanel - 4, kTitle); ctx.clip();  // the title stops at the panel
    ctx.fillStyle = "#141419"; ctx.font = "13px sans-serif"; ctx.fillText(e.label, kMargin, 17);
    ctx.restore();
    const now = drawPanel(e, steps, step);
    scrub.max = String(steps.length - 1); scrub.value = String(step);
    $("viewer-readout").textContent = `${e.group} | ${e.label} | step ${step} of ${steps.length - 1} | ` +
      `pose (${p.x.toFixed(2)}, ${p.y.toFixed(2)}) cm, ${(p.h * 180 / Math.PI).toFixed(1)} deg | class ${now.cls >= 0 ? now.cls : "-"} | ` +
      `F1 ${now.f1.toFixed(3)}, F2 ${now.f2.toFixed(3)} | episode: F1 ${e.f1.toFixed(3)}, F2 ${e.f2.toFixed(3)}, ${e.steps} steps, end ${e.end}`;
    canvas.dataset.episode = String(current); canvas.dataset.step = String(step);
  }
  function choose(i) { pause(); current = i; step = 0; select.value = String(i); draw(); }
  function last() { return decode(data.episodes[current]).length - 1; }
  function play() {
    if (timer) return;
    if (step >= last()) step = 0;
    timer = setInterval(() => { if (step >= last()) pause(); else { ++step; draw(); } }, 1000 / Number($("viewer-speed").value));
  }
  function pause() { if (timer) clearInterval(timer); timer = null; }
  select.addEventListener("change", () => choose(Number(select.value)));
  $("viewer-play").addEventListener("click", play);
  $("viewer-pause").addEventListener("click", pause);
  $("viewer-step").addEventListener("click", () => { pause(); step = Math.min(last(), step + 1); draw(); });
  $("viewer-back").addEventListener("click", () => { pause(); step = Math.max(0, step - 1); draw(); });
  scrub.addEventListener("input", () => { pause(); step = Number(scrub.value); draw(); });
  $("viewer-speed").addEventListener("change", () => { if (timer) { pause(); play(); } });

  // Replay buttons: on table rows whose first cell names a group, and under figures that replay an episode.
  for (const row of document.querySelectorAll("main table tbody tr")) {
    const name = row.cells[0].textContent.trim();
    if (!groups.has(name)) continue;
    const b = document.createElement("button");
    b.className = "replay"; b.textContent = "replay"; b.title = `replay the episodes of ${name}`;
    b.addEventListener("click", (ev) => { ev.stopPropagation(); choose(groups.get(name).first); $("viewer").scrollIntoView(); });
    row.cells[0].appendChild(b);
  }
  data.episodes.forEach((e, i) => {
    if (!e.figure) return;
    const img = document.querySelector(`main img[src="${e.figure}"]`);
    if (!img) return;
    const b = document.createElement("button");
    b.className = "replay"; b.textContent = "replay this episode";
    b.addEventListener("click", () => { choose(i); $("viewer").scrollIntoView(); });
    img.parentNode.appendChild(b);
  });
  choose(0);
  window.evonavReadyAt = performance.now();  // ms since navigation began
  window.evonavReady = true;
})();
</script>
)EVONAV"
