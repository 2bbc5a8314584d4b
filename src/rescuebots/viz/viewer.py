"""The interactive HTML viewer: one self-contained file, no network request of any kind.

Controls: play/pause, step, a scrub bar, a speed choice; hovering or clicking a robot or a part
shows its details (state, target, capacity, priority, the event that last changed it). The page
exposes ``window.viewer`` (``frame()``, ``show(k)``, ``screenPos(kind, index)``) for scripting.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any


#: Frames at most in a viewer file (long missions are sampled).
MAX_FRAMES = 2000

TEMPLATE = r"""<!doctype html>
<html lang="en"><head><meta charset="utf-8"><meta name="generator" content="__GENERATOR__"><title>rescuebots: __TITLE__</title>
<style>
body { font: 13px sans-serif; margin: 10px; color: #222; }
#bar { display: flex; gap: 8px; align-items: center; margin-bottom: 6px; flex-wrap: wrap; }
#scrub { width: 320px; }
#main { display: flex; gap: 12px; align-items: flex-start; }
canvas { border: 1px solid #999; background: #fafaf7; }
#details { min-width: 260px; max-width: 320px; white-space: pre-wrap; font-family: monospace; font-size: 12px;
           border: 1px solid #ccc; padding: 8px; background: #fff; }
.legend span { display: inline-block; margin-right: 8px; }
.sw { display: inline-block; width: 10px; height: 10px; margin-right: 3px; vertical-align: middle; }
</style></head><body>
<div id="bar">
  <button id="play">play</button><button id="stepbtn">step</button>
  <input id="scrub" type="range" min="0" value="0">
  <label>speed <select id="speed"><option value="1">1x</option><option value="2">2x</option>
  <option value="5" selected>5x</option><option value="20">20x</option></select></label>
  <span id="stepnum">step 0</span><span id="delivered"></span><span id="score"></span>
</div>
<div class="legend" id="legend"></div>
<div id="main"><canvas id="view" width="640" height="640"></canvas><div id="details">hover or click a robot or a part</div></div>
<script>
"use strict";
const DATA = __DATA__;
const cv = document.getElementById("view"), ctx = cv.getContext("2d");
const W = DATA.world[0], H = DATA.world[1];
cv.height = Math.round(cv.width * H / W);
const S = cv.width / W;
const X = x => x * S, Y = y => (H - y) * S;
let k = 0, timer = null, selected = null;
const scrub = document.getElementById("scrub");
scrub.max = DATA.frames.length - 1;
document.getElementById("legend").innerHTML = DATA.states.map((s, i) =>
  `<span><i class="sw" style="background:${DATA.state_colours[i]}"></i>${s}</span>`).join("");

function lastEvent(kind, id, step) {
  for (let i = DATA.events.length - 1; i >= 0; i--) {
    const e = DATA.events[i];
    if (e.step > step) continue;
    if ((kind === "robot" && e.robot === id) || (kind === "part" && e.part === id)) return e;
  }
  return null;
}
function describe(e) { return e ? JSON.stringify(e) : "none yet"; }
function details() {
  const el = document.getElementById("details"), fr = DATA.frames[k];
  if (!selected) { el.textContent = "hover or click a robot or a part"; return; }
  if (selected.kind === "robot") {
    const m = DATA.robots[selected.i], r = fr.robots[selected.i];
    el.textContent = `robot ${m.id}\nstate: ${DATA.states[r[3]]}\ntarget: ${r[4] >= 0 ? DATA.parts[r[4]].id : "none"}\n` +
      `capacity: ${m.capacity}\ncapabilities: ${m.capabilities.join(", ")}\nspeed: ${m.speed}\nposition: ${r[0].toFixed(1)}, ${r[1].toFixed(1)}\n` +
      `last event: ${describe(lastEvent("robot", m.id, fr.step))}`;
  } else {
    const m = DATA.parts[selected.i], p = fr.parts[selected.i];
    el.textContent = `part ${m.id}\nstatus: ${["lying", "moving", "delivered"][p[2]]}\npriority: ${p[3]}\nweight: ${m.weight}\n` +
      `effort: ${m.effort}\nneeds: ${m.capability}\nposition: ${p[0].toFixed(1)}, ${p[1].toFixed(1)}\n` +
      `last event: ${describe(lastEvent("part", m.id, fr.step))}`;
  }
}
function draw() {
  const fr = DATA.frames[k];
  ctx.clearRect(0, 0, cv.width, cv.height);
  ctx.fillStyle = "#b8e6b8"; ctx.beginPath(); ctx.arc(X(DATA.goal[0]), Y(DATA.goal[1]), DATA.goal[2] * S, 0, 7); ctx.fill();
  ctx.fillStyle = "#8c6d46";
  for (const o of DATA.obstacles) {
    if (o.shape === "circle") { ctx.beginPath(); ctx.arc(X(o.x), Y(o.y), o.r * S, 0, 7); ctx.fill(); }
    else ctx.fillRect(X(o.x0), Y(o.y1), (o.x1 - o.x0) * S, (o.y1 - o.y0) * S);
  }
  ctx.fillStyle = "rgba(80,80,80,0.6)";
  fr.dynamic.forEach((d, i) => { ctx.beginPath(); ctx.arc(X(d[0]), Y(d[1]), DATA.dynamic_radius[i] * S, 0, 7); ctx.fill(); });
  const pmax = Math.max(DATA.initial_priority, ...fr.parts.map(p => p[3]));
  fr.parts.forEach((p, i) => {
    const m = DATA.parts[i], r = m.radius * (0.8 + 0.2 * Math.min(m.weight, 8)) * S;
    const hue = 240 - 200 * Math.min(1, p[3] / (2 * pmax));
    ctx.fillStyle = p[2] === 2 ? "#ccc" : `hsl(${hue},70%,50%)`;
    ctx.beginPath(); ctx.arc(X(p[0]), Y(p[1]), r, 0, 7); ctx.fill(); ctx.strokeStyle = "#000"; ctx.lineWidth = 0.6; ctx.stroke();
    if (p[2] === 2) { ctx.beginPath(); ctx.moveTo(X(p[0]) - r, Y(p[1]) - r); ctx.lineTo(X(p[0]) + r, Y(p[1]) + r);
      ctx.moveTo(X(p[0]) - r, Y(p[1]) + r); ctx.lineTo(X(p[0]) + r, Y(p[1]) - r); ctx.stroke(); }
  });
  fr.robots.forEach((r, i) => {
    const c = DATA.state_colours[r[3]], m = DATA.robots[i];
    if (r[4] >= 0) { const t = fr.parts[r[4]]; ctx.strokeStyle = c; ctx.setLineDash([2, 3]); ctx.beginPath();
      ctx.moveTo(X(r[0]), Y(r[1])); ctx.lineTo(X(t[0]), Y(t[1])); ctx.stroke(); ctx.setLineDash([]); }
    const L = Math.max(1.5, 3 * m.radius) * S, h = r[2];
    ctx.save(); ctx.translate(X(r[0]), Y(r[1])); ctx.rotate(-h); ctx.fillStyle = c; ctx.beginPath();
    ctx.moveTo(L, 0); ctx.lineTo(-0.6 * L, 0.5 * L); ctx.lineTo(-0.6 * L, -0.5 * L); ctx.closePath(); ctx.fill(); ctx.restore();
    ctx.fillStyle = "#222"; ctx.font = "10px sans-serif"; ctx.fillText(m.id, X(r[0]) + 6, Y(r[1]) - 6);
    if (selected && selected.kind === "robot" && selected.i === i) { ctx.strokeStyle = "#000"; ctx.beginPath(); ctx.arc(X(r[0]), Y(r[1]), L + 4, 0, 7); ctx.stroke(); }
  });
  for (const ei of fr.events) {
    const e = DATA.events[ei], ri = DATA.robots.findIndex(m => m.id === e.robot);
    if (ri < 0) continue;
    const r = fr.robots[ri];
    if (e.event === "call") { ctx.strokeStyle = e.call === "aid" ? "#d62728" : "#ff7f0e"; ctx.setLineDash([4, 3]);
      ctx.beginPath(); ctx.arc(X(r[0]), Y(r[1]), 4 * S, 0, 7); ctx.stroke(); ctx.setLineDash([]); }
    else if (e.event === "bid" || e.event === "claim") { ctx.fillStyle = "#9467bd"; ctx.fillText(e.event, X(r[0]) - 8, Y(r[1]) + 16); }
  }
  document.getElementById("stepnum").textContent = `step ${fr.step}`;
  document.getElementById("delivered").textContent = `delivered ${fr.delivered}/${DATA.parts.length}`;
  document.getElementById("score").textContent = `score so far ${fr.step}` + (k === DATA.frames.length - 1 ? ` (final ${DATA.score})` : "");
  scrub.value = k;
  details();
}
function show(i) { k = Math.max(0, Math.min(DATA.frames.length - 1, i)); draw(); }
function stop() { if (timer) { clearInterval(timer); timer = null; } document.getElementById("play").textContent = "play"; }
function play() {
  if (timer) { stop(); return; }
  if (k >= DATA.frames.length - 1) k = 0;
  document.getElementById("play").textContent = "pause";
  timer = setInterval(() => { const sp = +document.getElementById("speed").value;
    if (k >= DATA.frames.length - 1) { stop(); return; } show(k + sp > DATA.frames.length - 1 ? DATA.frames.length - 1 : k + sp); }, 60);
}
function pick(ev) {
  const b = cv.getBoundingClientRect(), mx = (ev.clientX - b.left) / S, my = H - (ev.clientY - b.top) / S, fr = DATA.frames[k];
  let best = null, bd = 1e9;
  fr.robots.forEach((r, i) => { const d = Math.hypot(r[0] - mx, r[1] - my); if (d < bd && d < 3) { bd = d; best = {kind: "robot", i}; } });
  fr.parts.forEach((p, i) => { const d = Math.hypot(p[0] - mx, p[1] - my); if (d < bd && d < DATA.parts[i].radius + 2) { bd = d; best = {kind: "part", i}; } });
  return best;
}
document.getElementById("play").onclick = play;
document.getElementById("stepbtn").onclick = () => { stop(); show(k + 1); };
scrub.oninput = () => { stop(); show(+scrub.value); };
cv.addEventListener("click", ev => { selected = pick(ev); draw(); });
cv.addEventListener("mousemove", ev => { const p = pick(ev); if (p) { selected = p; details(); } });
window.viewer = { frame: () => k, show, play, stop,
  screenPos(kind, i) { const b = cv.getBoundingClientRect(), fr = DATA.frames[k], v = kind === "robot" ? fr.robots[i] : fr.parts[i];
    return [b.left + X(v[0]), b.top + Y(v[1])]; } };
draw();
</script></body></html>
"""


def viewer_html(sc: dict[str, Any]) -> str:
    """The viewer page for a scene (see :func:`rescuebots.viz.scene.scene`)."""
    data = json.dumps(sc, separators=(",", ":")).replace("</", "<\\/")
    from rescuebots.fileio import signature

    return TEMPLATE.replace("__TITLE__", sc["scenario"]).replace("__DATA__", data).replace("__GENERATOR__", signature())


def write_viewer(sc: dict[str, Any], out: Path) -> Path:
    """Write the viewer page (atomically)."""
    from rescuebots.fileio import atomic_write

    html = viewer_html(sc)
    return atomic_write(out, lambda tmp: tmp.write_text(html, encoding="utf-8"), option="--out")
