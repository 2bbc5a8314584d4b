"""The interactive HTML viewer: one self-contained file, no network request of any kind.

What it shows, per mission (a comparison shows two side by side, scrubbed together):

* the site: goal, debris, moving obstacles; each part with its name beside it, coloured by its
  priority on one scale for the whole mission (the key shows it), crossed once delivered; the task
  graph's edges between the parts still to deliver; each robot (colour by state) with a line to
  its target part;
* the messages of the last few steps as they were sent (calls by kind, bids, claims, lost
  messages), and the decisions (conflicts, drops, give-ups, failures), fading out;
* for the selected robot: its communication range (or "global") with a line to each robot in range
  (with relay, the links of every robot its messages reach), its detection range, the parts
  it knows of (found, heard of, gone for, kept in mind) ringed, its debris map (the debris it
  does not know yet pale: its own map with ``knowledge: own``, else the team's pooled one), where
  it believes each part it has in mind lies (a diamond, dashed to where the part is), and in the
  detail pane its state, target, capacity, what it believes of each part (in mind, target, taken
  by another, delivered; where; the priority it believes against the true one) and its last
  events and messages heard; clicking the failure mark on the timeline selects the robot the
  failure involves;
* under the map, a timeline strip: each robot's state over time (one row per robot), deliveries,
  conflict decisions, aid calls, give-ups, the failure cause of a failed mission and, in a
  comparison, the first step at which the two missions differ; clicking it (or a mark on it) moves
  the scrubber there.

Controls: play/pause, step, a scrub bar, a speed choice; hovering or clicking a robot or a part
shows its details. The page exposes ``window.viewer`` for scripting (the tests drive it):
``frame()``, ``show(k)``, ``nframes()``, ``step()``, ``steps()``, ``paneStep(p)``,
``screenPos(kind, index, pane)``, ``select(kind, index, pane)``, ``selected()``, ``belief(robot, part, pane)``, ``drawn(pane)``
(what the last draw put on the map), ``timeline(pane)`` (the strip's marks),
``stripPos(step, pane)`` and ``markerPos(kind, n, pane)`` (client coordinates on the strip),
``divergence``, ``fade`` (steps a message takes to fade out), ``scale(pane)`` (pixels per unit) and
``panes()``.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

#: Frames at most in a viewer file (long missions are sampled).
MAX_FRAMES = 2000
#: The priority colour scale (matplotlib's viridis at nine even stops, low to high).
VIRIDIS = ("#440154", "#472d7b", "#3b528b", "#2c728e", "#21918c", "#28ae80", "#5ec962", "#addc30", "#fde725")

TEMPLATE = r"""<!doctype html>
<html lang="en"><head><meta charset="utf-8"><meta name="generator" content="__GENERATOR__"><title>rescuebots: __TITLE__</title>
<style>
body { font: 13px sans-serif; margin: 10px; color: #222; }
#bar { display: flex; gap: 8px; align-items: center; margin-bottom: 6px; flex-wrap: wrap; }
#scrub { width: 420px; }
#main { display: flex; gap: 12px; align-items: flex-start; flex-wrap: wrap; }
#panes { display: flex; gap: 12px; align-items: flex-start; }
.pane .head { font-size: 12px; margin: 2px 0 3px 0; }
.pane .head b { font-weight: 600; }
canvas.map { border: 1px solid #999; background: #fafaf7; display: block; }
canvas.strip { border: 1px solid #bbb; border-top: none; background: #fff; display: block; cursor: pointer; }
.failtext { color: #b00; font-size: 12px; margin-top: 2px; }
#details { min-width: 260px; max-width: 360px; white-space: pre-wrap; font-family: monospace; font-size: 12px;
           border: 1px solid #ccc; padding: 8px; background: #fff; }
.legend { margin-bottom: 6px; line-height: 1.7; }
.legend span { display: inline-block; margin-right: 10px; white-space: nowrap; }
.sw { display: inline-block; width: 10px; height: 10px; margin-right: 3px; vertical-align: middle; }
.ln { display: inline-block; width: 16px; height: 0; margin-right: 3px; vertical-align: middle; border-top: 2px solid #888; }
.ring { display: inline-block; width: 9px; height: 9px; margin-right: 3px; vertical-align: middle; border-radius: 50%; }
#pscale { display: inline-block; width: 120px; height: 10px; vertical-align: middle; margin: 0 4px; border: 1px solid #888;
          background: linear-gradient(to right, __GRADIENT__); }
</style></head><body>
<div id="bar">
  <button id="play">play</button><button id="stepbtn">step</button>
  <input id="scrub" type="range" min="0" value="0">
  <label>speed <select id="speed"><option value="1">1x</option><option value="2">2x</option>
  <option value="5" selected>5x</option><option value="20">20x</option></select></label>
  <span id="stepnum">step 0</span><span id="delivered"></span><span id="score"></span>
</div>
<div class="legend" id="legend"></div>
<div class="legend" id="legend2"></div>
<div id="main"><div id="panes"></div><div id="details">hover or click a robot or a part</div></div>
<script>
"use strict";
const DATA = __DATA__;
const VIRIDIS = __VIRIDIS__;
const PANES = DATA.panes, STEPS = DATA.steps, COMPARE = PANES.length > 1;
const CALL_COLOURS = {found: "#ff7f0e", wait: "#e6ab02", aid: "#d62728", drop: "#8c564b", inbound: "#17becf"};
const MSG_COLOURS = {bid: "#9467bd", claim: "#e377c2", lost: "#7f7f7f"};
const MAXSTEP = Math.max(...PANES.map(p => p.steps));
const GAP = STEPS.length > 1 ? Math.max(1, Math.ceil(MAXSTEP / (STEPS.length - 1))) : 1;
const FADE = Math.max(8, 3 * GAP);  // steps over which a message fades out
let k = 0, timer = null, selected = null;
const scrub = document.getElementById("scrub");
scrub.max = STEPS.length - 1;

function hex(c) { return [1, 3, 5].map(i => parseInt(c.slice(i, i + 2), 16)); }
const VIR = VIRIDIS.map(hex);
function viridis(u) {
  u = Math.max(0, Math.min(1, u)) * (VIR.length - 1);
  const i = Math.min(VIR.length - 2, Math.floor(u)), f = u - i;
  const c = VIR[i].map((v, n) => Math.round(v + f * (VIR[i + 1][n] - v)));
  return `rgb(${c[0]},${c[1]},${c[2]})`;
}
function rgba(c, a) { const v = hex(c); return `rgba(${v[0]},${v[1]},${v[2]},${a.toFixed(3)})`; }
function fmt(v) { return typeof v === "number" ? (Number.isInteger(v) ? String(v) : v.toFixed(2)) : String(v); }
function lowerStep(arr, s) { let lo = 0, hi = arr.length; while (lo < hi) { const m = (lo + hi) >> 1; if (arr[m] < s) lo = m + 1; else hi = m; } return lo; }

// ---- panes ----------------------------------------------------------------------------------
const panesEl = document.getElementById("panes");
const MAPW = COMPARE ? 520 : 640;
const panes = PANES.map((sc, p) => {
  const el = document.createElement("div"); el.className = "pane"; el.id = "pane" + p; el.style.width = (MAPW + 2) + "px";
  const head = document.createElement("div"); head.className = "head";
  const cv = document.createElement("canvas"); cv.className = "map"; cv.id = p ? "view" + p : "view"; cv.width = MAPW;
  const W = sc.world[0], H = sc.world[1];
  cv.height = Math.round(cv.width * H / W);
  const strip = document.createElement("canvas"); strip.className = "strip"; strip.id = p ? "strip" + p : "strip"; strip.width = MAPW;
  const fail = document.createElement("div"); fail.className = "failtext"; fail.id = p ? "failure" + p : "failure";
  el.append(head, cv, strip, fail); panesEl.append(el);
  const S = cv.width / W;
  const pane = {p, sc, el, head, cv, ctx: cv.getContext("2d"), strip, sctx: strip.getContext("2d"), fail, W, H, S,
    X: x => x * S, Y: y => (H - y) * S, fsteps: sc.frames.map(f => f.step), evsteps: sc.events.map(e => e.step),
    rindex: Object.fromEntries(sc.robots.map((r, i) => [r.id, i])), pindex: Object.fromEntries(sc.parts.map((q, i) => [q.id, i])),
    fi: 0, drawn: {}, markers: [], bel: indexBeliefs(sc)};
  if (sc.label) { const b = document.createElement("b"); b.textContent = sc.label + ": "; head.append(b); }
  head.append(`${sc.scenario}, seed ${sc.seed}, trial ${sc.trial}, ${sc.allocator}, ` +
    `${sc.completed ? "completed" : "not completed"} in ${sc.steps} steps, score ${sc.score} `);
  const nowEl = document.createElement("span"); nowEl.className = "now"; head.append(nowEl);
  fail.textContent = sc.failure ? sc.failure.text : "";
  buildStrip(pane);
  strip.addEventListener("click", ev => stripClick(pane, ev));
  cv.addEventListener("click", ev => { selected = pick(pane, ev); draw(); });
  cv.addEventListener("mousemove", ev => { const q = pick(pane, ev); if (q && (!selected || q.kind !== selected.kind || q.i !== selected.i)) { selected = q; draw(); } });
  return pane;
});
function indexBeliefs(sc) {
  // by robot and part: the steps of its belief changes and the rows ([step, part, code, x, y, priority])
  return sc.beliefs.map(rows => { const byPart = sc.parts.map(() => ({steps: [], rows: []}));
    for (const row of rows) { byPart[row[1]].steps.push(row[0]); byPart[row[1]].rows.push(row); } return byPart; });
}
function beliefOf(pane, r, j, step) {  // robot r's belief of part j at step: [step, part, code, x, y, priority] or null (nothing)
  const b = pane.bel[r][j], i = lowerStep(b.steps, step + 1) - 1;
  return i >= 0 && b.rows[i][2] !== 0 ? b.rows[i] : null;
}
function mapOf(sc, r) { return sc.map_known.length > 1 ? r : 0; }  // the debris map robot r acts on: its own, or the team's
function knowsObstacle(sc, r, o, step) { const t = sc.map_known[mapOf(sc, r)][o]; return t >= 0 && t <= step; }
const HAS_PLACE = new Set([1, 2]);  // beliefs with a place in mind: in mind, target
function muted(sc, r, step) { const m = sc.mute_runs[r]; for (let q = 0; q < m.length; q += 2) if (m[q] <= step && step < m[q + 1]) return true; return false; }
function reach(sc, fr, sender, step) {
  // whom a message sent now by `sender` reaches before loss, as the engine addresses it (within range;
  // with relay, its component: breadth first from the lowest id, a mute robot a leaf of the first that reaches it)
  const R = fr.robots.length, rr = sc.comm.range, ok = fr.robots.map(r => r[3] !== 5);
  const near = (a, b) => Math.hypot(fr.robots[a][0] - fr.robots[b][0], fr.robots[a][1] - fr.robots[b][1]) <= rr;
  if (rr === null) return [...Array(R).keys()].filter(q => q !== sender && ok[q]);
  if (!sc.comm.relay) return [...Array(R).keys()].filter(q => q !== sender && ok[q] && near(q, sender));
  const comp = new Array(R).fill(-1), sil = [...Array(R).keys()].map(q => muted(sc, q, step));
  for (let r0 = 0; r0 < R; r0++) {
    if (comp[r0] >= 0 || !ok[r0] || sil[r0]) continue;
    comp[r0] = r0; const queue = [r0];
    while (queue.length) { const q = queue.shift();
      for (let r = 0; r < R; r++) if (comp[r] < 0 && ok[r] && near(r, q)) { comp[r] = r0; if (!sil[r]) queue.push(r); } }
  }
  for (let r = 0; r < R; r++) if (comp[r] < 0 && ok[r]) comp[r] = r;
  return [...Array(R).keys()].filter(q => q !== sender && comp[q] === comp[sender] && comp[q] >= 0);
}
function frameOf(pane, step) { const i = lowerStep(pane.fsteps, step + 1) - 1; return Math.max(0, i); }

// ---- legend ---------------------------------------------------------------------------------
function commText(sc) {
  const c = sc.comm, loss = `loss ${(100 * c.loss).toFixed(c.loss < 0.01 ? 1 : 0)}%`;
  if (c.range === null) return `communication: global (every working robot hears every message; ${loss})`;
  return `communication range ${fmt(c.range)} units${c.relay ? " with relay" : ""} (dashed ring round the selected robot; ${loss})`;
}
(function legend() {
  const sc = PANES[0];
  const states = sc.states.map((s, i) => `<span><i class="sw" style="background:${sc.state_colours[i]}"></i>${s}</span>`).join("");
  const pmax = Math.max(...PANES.map(p => p.priority_max));
  const comm = [...new Set(PANES.map(commText))].map(t => `<span id="commkey">${t}</span>`).join("");
  document.getElementById("legend").innerHTML = `<span><b>robot states:</b></span>${states}` +
    `<span id="prioritykey"><b>part priority:</b> 0<i id="pscale"></i>${fmt(pmax)}</span>` +
    `<span><i class="ring" style="background:#ccc;border:1px solid #000"></i>delivered (crossed)</span>` + comm;
  const calls = Object.entries(CALL_COLOURS).map(([k, c]) => `<span><i class="ring" style="border:2px dashed ${c}"></i>call: ${k}</span>`).join("");
  document.getElementById("legend2").innerHTML =
    `<span><i class="ln" style="border-top-color:#9a9a9a"></i>task graph edge</span>` +
    `<span><i class="ln" style="border-top-style:dotted;border-top-color:#333"></i>robot to its target</span>` +
    `<span><i class="ring" style="background:rgba(80,80,80,0.6)"></i>moving obstacle</span>` +
    `<span><i class="sw" style="background:#8c6d46"></i>debris</span><span><i class="ring" style="background:#b8e6b8"></i>goal</span>` +
    `<span><i class="ring" style="border:3px double #000"></i>part the selected robot knows of</span>` +
    `<span id="beliefkey"><i class="sw" style="border:1.5px solid #1f5fbf;background:none;transform:rotate(45deg);width:7px;height:7px"></i>` +
    `where it believes a part lies (dashed to where it is)</span>` +
    `<span><i class="sw" style="background:rgba(140,109,70,0.22);border:1px dashed #8c6d46"></i>debris its map lacks</span>` + calls +
    `<span><i class="ln" style="border-top-color:${MSG_COLOURS.bid}"></i>bid</span><span><i class="ln" style="border-top-color:${MSG_COLOURS.claim}"></i>claim</span>` +
    `<span style="color:#555">× lost message; messages fade over ${FADE} steps</span>`;
})();

// ---- labels without overlap -----------------------------------------------------------------
const PLACES = [[4, -4, "left", "bottom"], [-4, -4, "right", "bottom"], [4, 4, "left", "top"], [-4, 4, "right", "top"],
                [0, -7, "center", "bottom"], [0, 7, "center", "top"], [7, 0, "left", "middle"], [-7, 0, "right", "middle"]];
function placer(ctx, w, h) {
  const taken = [];
  return {
    taken,
    avoid(x, y, r) { taken.push({x0: x - r, y0: y - r, x1: x + r, y1: y + r, mark: true}); },
    place(x, y, text, font, colour, dist) {
      ctx.font = font;
      const tw = ctx.measureText(text).width, th = parseInt(font.replace(/^\D+/, ""), 10) + 1, d = dist || 1;
      for (const pass of [true, false]) {
        for (const [dx, dy, ha, va] of PLACES) {
          const left = x + dx * d - (ha === "left" ? 0 : ha === "center" ? tw / 2 : tw);
          const top = y + dy * d - (va === "top" ? 0 : va === "middle" ? th / 2 : th);
          const b = {x0: left - 1, y0: top - 1, x1: left + tw + 1, y1: top + th + 1};
          if (b.x0 < 0 || b.y0 < 0 || b.x1 > w || b.y1 > h) continue;
          if (taken.some(o => (pass || !o.mark) && b.x0 < o.x1 && o.x0 < b.x1 && b.y0 < o.y1 && o.y0 < b.y1)) continue;
          taken.push(b);
          if (!pass) { ctx.fillStyle = "rgba(255,255,255,0.75)"; ctx.fillRect(b.x0, b.y0, b.x1 - b.x0, b.y1 - b.y0); }
          ctx.fillStyle = colour; ctx.textBaseline = "top"; ctx.fillText(text, left, top);
          return {text, x0: b.x0, y0: b.y0, x1: b.x1, y1: b.y1};
        }
      }
      return null;
    }
  };
}

// ---- what a robot knows and did -------------------------------------------------------------
function knownAt(sc, r, step) { return sc.knows[r].filter(row => row[1] <= step); }
function evText(sc, e) {
  const p = e.part ? e.part : "";
  switch (e.event) {
    case "found": return `found ${p}`;
    case "call": return `call (${e.call}) for ${p}, needs ${fmt(e.needed_capacity)}`;
    case "bid": return `bid on ${p}` + (e.cost !== undefined ? ` (cost ${fmt(e.cost)})` : "");
    case "claim": return `claim ${p}`;
    case "drop": return `drop ${p}`;
    case "join": return `join ${p} (capacity ${fmt(e.capacity)})`;
    case "push": return `push ${p} (capacity ${fmt(e.capacity)})`;
    case "deliver": return `deliver ${p}`;
    case "priority": return `priority of ${p} now ${fmt(e.priority)} (${e.delivered} delivered)`;
    case "conflict": return `conflict (${e.decision}): goes for ${p}, drops ${e.dropped}`;
    case "suppress": return `bid on ${p} beaten`;
    case "leave": return `leaves ${p} (${e.reason})`;
    case "lost": return `lost a ${e.message} from ${e.from} about ${e.part || e.obstacle}`;
    case "fail": return "fails"; case "recover": return "recovers";
    default: return JSON.stringify(e);
  }
}
function robotLog(pane, r, step, n) {
  // the robot's own events and the messages it heard (the step after they were sent), newest first
  const sc = pane.sc, id = sc.robots[r].id, out = [];
  const hi = lowerStep(pane.evsteps, step + 1);
  for (let i = hi - 1; i >= 0 && out.length < 2 * n; i--) {
    const e = sc.events[i];
    if (e.robot === id) out.push([e.step, i, `${evText(sc, e)}`]);
    else if (e.heard_by && e.heard_by.includes(r) && e.step + 1 <= step)
      out.push([e.step + 1, i, `heard ${e.event}${e.call ? " (" + e.call + ")" : ""} from ${e.robot} about ${e.part}`]);
  }
  out.sort((a, b) => b[0] - a[0] || b[1] - a[1]);
  return out.slice(0, n).map(([s, , text]) => `${s}: ${text}`);
}
function mapText(sc, r, step) {
  const n = sc.map_known[mapOf(sc, r)].filter(t => t >= 0 && t <= step).length;
  return `${sc.map_known.length > 1 ? "its own map" : "the team's map (pooled)"}: ${n}/${sc.obstacles.length} debris known`;
}
function beliefLines(pane, r, step, fr) {
  const sc = pane.sc, out = [];
  sc.parts.forEach((q, j) => {
    const b = beliefOf(pane, r, j, step); if (!b) return;
    const p = fr.parts[j];
    let t = `${q.id}: ${sc.belief_names[b[2]]}`;
    if (HAS_PLACE.has(b[2])) { const off = Math.hypot(b[3] - p[0], b[4] - p[1]);
      t += ` at ${b[3].toFixed(1)}, ${b[4].toFixed(1)}` + (off > 0.05 ? ` (${off.toFixed(1)} from where it is)` : " (where it is)"); }
    if (b[2] === 4 && p[2] !== 2) t += " (it is not)";
    if (b[5] >= 0 && b[2] !== 4) t += `; priority ${fmt(b[5])}` + (Math.abs(b[5] - p[3]) > 1e-9 && p[2] !== 2 ? ` (true ${fmt(p[3])})` : "");
    out.push(t);
  });
  return out;
}
function lastEvent(sc, kind, id, step) {
  for (let i = sc.events.length - 1; i >= 0; i--) {
    const e = sc.events[i];
    if (e.step > step) continue;
    if ((kind === "robot" && e.robot === id) || (kind === "part" && e.part === id)) return e;
  }
  return null;
}
function details() {
  const el = document.getElementById("details");
  if (!selected) { el.textContent = "hover or click a robot or a part"; return; }
  const pane = panes[selected.pane], sc = pane.sc, fr = sc.frames[pane.fi], step = fr.step;
  const other = COMPARE ? panes[1 - selected.pane] : null;
  const lastE = e => e ? `step ${e.step}, ${e.robot !== undefined && selected.kind === "part" ? e.robot + ": " : ""}${evText(sc, e)}` : "none yet";
  let t;
  if (selected.kind === "robot") {
    const m = sc.robots[selected.i], r = fr.robots[selected.i];
    const known = knownAt(sc, selected.i, step);
    const how = row => { const e = row[3] >= 0 ? sc.events[row[3]] : null;
      return `${sc.parts[row[0]].id} (${row[2]}${row[2] === "heard" && e ? " " + e.event + " from " + e.robot : ""}, step ${row[1]})`; };
    t = `robot ${m.id}` + (COMPARE ? `  [${sc.label || "pane " + (selected.pane + 1)}]` : "") +
      `\nstate: ${sc.states[r[3]]}\ntarget: ${r[4] >= 0 ? sc.parts[r[4]].id : "none"}\ncapacity: ${m.capacity}\n` +
      `capabilities: ${m.capabilities.join(", ")}\nspeed: ${m.speed}\nposition: ${r[0].toFixed(1)}, ${r[1].toFixed(1)}\n` +
      `communication: ${sc.comm.range === null ? "global" : "range " + fmt(sc.comm.range)}; detection range ${fmt(m.detection_range)}\n` +
      (sc.comm.range === null ? "" : `its messages reach now: ${reach(sc, fr, selected.i, step).map(q => sc.robots[q].id).join(", ") || "nobody"}` +
        `${sc.comm.relay ? " (with relay)" : ""}\n`) +
      `knows of ${known.length}/${sc.parts.length} parts: ${known.map(how).join(", ") || "none yet"}\n` +
      `${mapText(sc, selected.i, step)}\n` +
      `beliefs (part: what, where; priority):\n  ${beliefLines(pane, selected.i, step, fr).join("\n  ") || "none"}\n` +
      `recent (step: what):\n  ${robotLog(pane, selected.i, step, 8).join("\n  ") || "nothing yet"}\n` +
      `last event: ${lastE(lastEvent(sc, "robot", m.id, step))}`;
    if (other) { const o = other.sc.frames[other.fi].robots[selected.i];
      t += `\nin ${other.sc.label || "the other mission"}: ${other.sc.states[o[3]]}, target ${o[4] >= 0 ? other.sc.parts[o[4]].id : "none"}, ` +
        `at ${o[0].toFixed(1)}, ${o[1].toFixed(1)}`; }
  } else {
    const m = sc.parts[selected.i], p = fr.parts[selected.i];
    const nb = sc.edges.filter(e => e.includes(selected.i)).map(e => sc.parts[e[0] === selected.i ? e[1] : e[0]].id);
    const who = sc.robots.filter((_, r) => sc.knows[r].some(row => row[0] === selected.i && row[1] <= step)).map(r => r.id);
    const believed = sc.robots.map((q, r) => [q.id, beliefOf(pane, r, selected.i, step)]).filter(([, b]) => b)
      .map(([id, b]) => `${id} (${sc.belief_names[b[2]]}` + (HAS_PLACE.has(b[2]) ? `, ${Math.hypot(b[3] - p[0], b[4] - p[1]).toFixed(1)} off` : "") + ")");
    t = `part ${m.id}\nstatus: ${["lying", "moving", "delivered"][p[2]]}\npriority: ${p[3]}\nweight: ${m.weight}\n` +
      `effort: ${m.effort}\nneeds: ${m.capability}\nposition: ${p[0].toFixed(1)}, ${p[1].toFixed(1)}\n` +
      `connects to: ${nb.join(", ") || "nothing"}\nknown to: ${who.join(", ") || "no robot yet"}\n` +
      `believed by: ${believed.join(", ") || "no robot now"}\n` +
      `last event: ${lastE(lastEvent(sc, "part", m.id, step))}`;
  }
  el.textContent = t;
}

// ---- the map --------------------------------------------------------------------------------
function drawPane(pane, step) {
  const sc = pane.sc, ctx = pane.ctx, cv = pane.cv, S = pane.S, X = pane.X, Y = pane.Y;
  pane.fi = frameOf(pane, step);
  const fr = sc.frames[pane.fi], now = fr.step;
  const drawn = {step: now, edges: [], partLabels: [], robotLabels: [], words: [], messages: [], targets: [], known: [],
                 range: null, dynamic: [], partColours: [], beliefs: [], map: null, links: null};
  ctx.clearRect(0, 0, cv.width, cv.height);
  ctx.fillStyle = "#b8e6b8"; ctx.beginPath(); ctx.arc(X(sc.goal[0]), Y(sc.goal[1]), sc.goal[2] * S, 0, 7); ctx.fill();
  const sel = selected && selected.kind === "robot" ? selected.i : -1;  // (in both panes of a comparison)
  const unknown = [];
  sc.obstacles.forEach((o, n) => {
    const known = sel < 0 || knowsObstacle(sc, sel, n, now);  // with a robot selected: the debris its map holds, solid
    if (!known) unknown.push(o.id);
    ctx.fillStyle = known ? "#8c6d46" : "rgba(140,109,70,0.22)";
    ctx.beginPath();
    if (o.shape === "circle") ctx.arc(X(o.x), Y(o.y), o.r * S, 0, 7); else ctx.rect(X(o.x0), Y(o.y1), (o.x1 - o.x0) * S, (o.y1 - o.y0) * S);
    ctx.fill();
    if (!known) { ctx.strokeStyle = "#8c6d46"; ctx.lineWidth = 0.8; ctx.setLineDash([3, 2]); ctx.stroke(); ctx.setLineDash([]); }
  });
  if (sel >= 0) drawn.map = {robot: sc.robots[sel].id, own: sc.map_known.length > 1, known: sc.obstacles.length - unknown.length,
                             of: sc.obstacles.length, unknown};
  // the task graph: edges between parts still to deliver
  ctx.strokeStyle = "#9a9a9a"; ctx.lineWidth = 1.2;
  for (const [a, b] of sc.edges) {
    const pa = fr.parts[a], pb = fr.parts[b];
    if (pa[2] === 2 || pb[2] === 2) continue;
    ctx.beginPath(); ctx.moveTo(X(pa[0]), Y(pa[1])); ctx.lineTo(X(pb[0]), Y(pb[1])); ctx.stroke();
    drawn.edges.push([sc.parts[a].id, sc.parts[b].id]);
  }
  ctx.fillStyle = "rgba(80,80,80,0.6)";
  fr.dynamic.forEach((d, i) => { ctx.beginPath(); ctx.arc(X(d[0]), Y(d[1]), sc.dynamic_radius[i] * S, 0, 7); ctx.fill();
    drawn.dynamic.push([d[0], d[1]]); });
  const L = placer(ctx, cv.width, cv.height);
  if (sel >= 0) {  // the selected robot's communication and detection ranges
    const r = fr.robots[sel], m = sc.robots[sel];
    if (sc.comm.range !== null) {
      ctx.strokeStyle = "#1f5fbf"; ctx.fillStyle = "rgba(31,95,191,0.06)"; ctx.setLineDash([6, 4]); ctx.lineWidth = 1.2;
      ctx.beginPath(); ctx.arc(X(r[0]), Y(r[1]), sc.comm.range * S, 0, 7); ctx.fill(); ctx.stroke(); ctx.setLineDash([]);
      drawn.range = {robot: m.id, range: sc.comm.range, radius_px: sc.comm.range * S};
      // its links: a line to each robot in range; with relay, the in-range links of everyone its messages reach
      const to = reach(sc, fr, sel, now), group = [sel, ...to];
      ctx.strokeStyle = "rgba(31,95,191,0.45)"; ctx.lineWidth = 1;
      for (let a = 0; a < group.length; a++) for (let b = a + 1; b < group.length; b++) {
        const p = fr.robots[group[a]], q = fr.robots[group[b]];
        if ((a === 0 || sc.comm.relay) && Math.hypot(p[0] - q[0], p[1] - q[1]) <= sc.comm.range) {
          ctx.beginPath(); ctx.moveTo(X(p[0]), Y(p[1])); ctx.lineTo(X(q[0]), Y(q[1])); ctx.stroke(); } }
      drawn.links = {robot: m.id, reaches: to.map(q => sc.robots[q].id)};
    } else drawn.range = {robot: m.id, range: null, global: true};
    ctx.strokeStyle = "rgba(0,0,0,0.35)"; ctx.setLineDash([1, 3]); ctx.lineWidth = 1;
    ctx.beginPath(); ctx.arc(X(r[0]), Y(r[1]), m.detection_range * S, 0, 7); ctx.stroke(); ctx.setLineDash([]);
  }
  const known = new Set(sel >= 0 ? knownAt(sc, sel, now).map(row => row[0]) : []);
  const pmax = sc.priority_max > 0 ? sc.priority_max : 1;
  const prad = [];
  fr.parts.forEach((p, i) => {
    const m = sc.parts[i], r = Math.max(2.5, m.radius * (0.8 + 0.2 * Math.min(m.weight, 8)) * S);
    prad.push(r);
    const col = p[2] === 2 ? "#ccc" : viridis(p[3] / pmax);
    drawn.partColours.push(col);
    ctx.fillStyle = col;
    ctx.beginPath(); ctx.arc(X(p[0]), Y(p[1]), r, 0, 7); ctx.fill(); ctx.strokeStyle = "#000"; ctx.lineWidth = 0.6; ctx.stroke();
    if (p[2] === 2) { ctx.beginPath(); ctx.moveTo(X(p[0]) - r, Y(p[1]) - r); ctx.lineTo(X(p[0]) + r, Y(p[1]) + r);
      ctx.moveTo(X(p[0]) - r, Y(p[1]) + r); ctx.lineTo(X(p[0]) + r, Y(p[1]) - r); ctx.stroke(); }
    if (known.has(i)) {  // a double ring: white, then black
      ctx.strokeStyle = "#fff"; ctx.lineWidth = 3; ctx.beginPath(); ctx.arc(X(p[0]), Y(p[1]), r + 2.5, 0, 7); ctx.stroke();
      ctx.strokeStyle = "#000"; ctx.lineWidth = 1.6; ctx.beginPath(); ctx.arc(X(p[0]), Y(p[1]), r + 4.5, 0, 7); ctx.stroke();
      drawn.known.push(m.id); }
    if (selected && selected.kind === "part" && selected.i === i) { ctx.strokeStyle = "#000"; ctx.lineWidth = 1.5;
      ctx.beginPath(); ctx.arc(X(p[0]), Y(p[1]), r + 6, 0, 7); ctx.stroke(); }
    L.avoid(X(p[0]), Y(p[1]), r);
  });
  if (sel >= 0) {  // where the selected robot believes the parts lie, dashed to where they are
    sc.parts.forEach((q, j) => {
      const b = beliefOf(pane, sel, j, now); if (!b) return;
      const p = fr.parts[j], rec = {part: q.id, belief: sc.belief_names[b[2]], at: null, truth: [p[0], p[1]], off: null, priority: b[5]};
      if (HAS_PLACE.has(b[2])) {
        const bx = X(b[3]), by = Y(b[4]), off = Math.hypot(b[3] - p[0], b[4] - p[1]);
        if (off > 0.05) { ctx.strokeStyle = "rgba(31,95,191,0.8)"; ctx.lineWidth = 1; ctx.setLineDash([3, 2]); ctx.beginPath();
          ctx.moveTo(bx, by); ctx.lineTo(X(p[0]), Y(p[1])); ctx.stroke(); ctx.setLineDash([]); }
        ctx.strokeStyle = b[2] === 2 ? "#0b3d91" : "#1f5fbf"; ctx.lineWidth = b[2] === 2 ? 2 : 1.4; ctx.beginPath();
        ctx.moveTo(bx, by - 6); ctx.lineTo(bx + 6, by); ctx.lineTo(bx, by + 6); ctx.lineTo(bx - 6, by); ctx.closePath(); ctx.stroke();
        rec.at = [b[3], b[4]]; rec.off = +off.toFixed(3);
      }
      drawn.beliefs.push(rec);
    });
  }
  fr.robots.forEach((r, i) => {
    const c = sc.state_colours[r[3]];
    if (r[4] >= 0) { const t = fr.parts[r[4]]; ctx.strokeStyle = c; ctx.lineWidth = 1; ctx.setLineDash([2, 3]); ctx.beginPath();
      ctx.moveTo(X(r[0]), Y(r[1])); ctx.lineTo(X(t[0]), Y(t[1])); ctx.stroke(); ctx.setLineDash([]);
      drawn.targets.push([sc.robots[i].id, sc.parts[r[4]].id]); }
  });
  fr.robots.forEach((r, i) => {
    const c = sc.state_colours[r[3]], m = sc.robots[i];
    const Lr = Math.max(1.5, 3 * m.radius) * S, h = r[2];
    ctx.save(); ctx.translate(X(r[0]), Y(r[1])); ctx.rotate(-h); ctx.fillStyle = c; ctx.beginPath();
    ctx.moveTo(Lr, 0); ctx.lineTo(-0.6 * Lr, 0.5 * Lr); ctx.lineTo(-0.6 * Lr, -0.5 * Lr); ctx.closePath(); ctx.fill(); ctx.restore();
    if (i === sel) { ctx.strokeStyle = "#000"; ctx.lineWidth = 1.5; ctx.beginPath(); ctx.arc(X(r[0]), Y(r[1]), Lr + 4, 0, 7); ctx.stroke(); }
    L.avoid(X(r[0]), Y(r[1]), 0.6 * Lr);
  });
  // messages and decisions of the last FADE steps, fading
  const lo = lowerStep(pane.evsteps, now - FADE + 1), hi = lowerStep(pane.evsteps, now + 1);
  const words = [];
  for (let i = lo; i < hi; i++) {
    const e = sc.events[i], ri = e.robot !== undefined ? pane.rindex[e.robot] : -1;
    if (ri === undefined || ri < 0) continue;
    const a = 1 - (now - e.step) / FADE, r = fr.robots[ri], x = X(r[0]), y = Y(r[1]);
    const pj = e.part !== undefined ? pane.pindex[e.part] : undefined, pp = pj !== undefined ? fr.parts[pj] : null;
    let colour = null, word = null;
    if (e.event === "call") {
      colour = CALL_COLOURS[e.call] || "#ff7f0e"; word = "call " + e.call;
      ctx.strokeStyle = rgba(colour, a); ctx.lineWidth = 1.6; ctx.setLineDash([4, 3]);
      const rad = sc.comm.range !== null ? sc.comm.range * S : (4 + 8 * (1 - a)) * S;
      ctx.beginPath(); ctx.arc(x, y, Math.max(6, rad), 0, 7); ctx.stroke(); ctx.setLineDash([]);
    } else if (e.event === "bid" || e.event === "claim") { colour = MSG_COLOURS[e.event]; word = e.event; }
    else if (e.event === "lost") { colour = MSG_COLOURS.lost; word = "×lost";
      ctx.strokeStyle = rgba(colour, a); ctx.lineWidth = 1.5; ctx.beginPath(); ctx.moveTo(x - 4, y - 4); ctx.lineTo(x + 4, y + 4);
      ctx.moveTo(x - 4, y + 4); ctx.lineTo(x + 4, y - 4); ctx.stroke(); }
    else if (e.event === "conflict") { colour = "#b8860b"; word = "conflict: " + e.decision; }
    else if (e.event === "drop") { colour = "#8c564b"; word = "drop"; }
    else if (e.event === "leave" && (e.reason === "gave up" || e.reason === "out of patience")) { colour = "#000000"; word = e.reason; }
    else if (e.event === "fail") { colour = "#7f7f7f"; word = "fails"; }
    else if (e.event === "recover") { colour = "#7f7f7f"; word = "recovers"; }
    else if (e.event === "deliver") { colour = "#2e7d32"; word = "delivered " + e.part; }
    if (colour === null) continue;
    if (pp && e.event !== "lost" && e.event !== "deliver") {  // the message's line to the part it is about
      ctx.strokeStyle = rgba(colour, a); ctx.lineWidth = 1.4; ctx.beginPath(); ctx.moveTo(x, y); ctx.lineTo(X(pp[0]), Y(pp[1])); ctx.stroke();
    }
    if (e.heard_by && sel >= 0 && (ri === sel || e.heard_by.includes(sel))) {  // who heard it, for the selected robot's messages
      ctx.strokeStyle = rgba(colour, 0.35 * a); ctx.lineWidth = 0.8; ctx.setLineDash([1, 2]);
      for (const q of e.heard_by) { const o = fr.robots[q]; ctx.beginPath(); ctx.moveTo(x, y); ctx.lineTo(X(o[0]), Y(o[1])); ctx.stroke(); }
      ctx.setLineDash([]);
    }
    drawn.messages.push({i, event: e.event, call: e.call || null, robot: e.robot, part: e.part || null, step: e.step, alpha: +a.toFixed(3)});
    words.push([x, y, word, rgba(colour, Math.max(0.35, a))]);
  }
  fr.parts.forEach((p, i) => { const b = L.place(X(p[0]), Y(p[1]), sc.parts[i].id, "10px sans-serif", "#333", 1 + prad[i] / 6);
    if (b) drawn.partLabels.push(Object.assign({id: sc.parts[i].id}, b)); });
  fr.robots.forEach((r, i) => { const b = L.place(X(r[0]), Y(r[1]), sc.robots[i].id, "bold 10px sans-serif", "#111", 1.2);
    if (b) drawn.robotLabels.push(Object.assign({id: sc.robots[i].id}, b)); });
  for (const [x, y, w, c] of words) { const b = L.place(x, y, w, "9px sans-serif", c, 2.2); if (b) drawn.words.push(b); }
  pane.drawn = drawn;
  pane.head.querySelector(".now").textContent = `| step ${now}, delivered ${fr.delivered}/${sc.parts.length}`;
  drawCursor(pane, now);
}

// ---- the timeline strip ---------------------------------------------------------------------
function stripGeom(pane) {
  const R = pane.sc.robots.length, rh = Math.max(5, Math.min(14, Math.floor(150 / R)));
  return {x0: 64, x1: pane.strip.width - 8, top: 16, rh, R, bottom: 16 + R * rh};
}
function sx(pane, step) { const g = pane.geom; return g.x0 + (g.x1 - g.x0) * step / Math.max(1, MAXSTEP); }
function buildStrip(pane) {
  const sc = pane.sc, g = stripGeom(pane); pane.geom = g;
  pane.strip.height = g.bottom + 26;
  const off = document.createElement("canvas"); off.width = pane.strip.width; off.height = pane.strip.height; pane.stripBase = off;
  const c = off.getContext("2d");
  c.fillStyle = "#fff"; c.fillRect(0, 0, off.width, off.height);
  c.font = "9px sans-serif"; c.textBaseline = "middle";
  sc.state_runs.forEach((runs, r) => {
    const y = g.top + r * g.rh;
    for (let q = 0; q < runs.length; q += 2) {
      const a = runs[q], b = q + 2 < runs.length ? runs[q + 2] : sc.steps + 1;
      c.fillStyle = sc.state_colours[runs[q + 1]]; c.fillRect(sx(pane, a), y, Math.max(0.6, sx(pane, b) - sx(pane, a)), g.rh - 1);
    }
    c.fillStyle = "#222"; c.textAlign = "right"; if (g.rh >= 7) c.fillText(sc.robots[r].id.slice(0, 11), g.x0 - 4, y + g.rh / 2);
  });
  if (sc.steps < MAXSTEP) { c.fillStyle = "#eee"; c.fillRect(sx(pane, sc.steps + 1), g.top, g.x1 - sx(pane, sc.steps + 1), g.R * g.rh);
    c.fillStyle = "#777"; c.textAlign = "left"; c.fillText("ended", sx(pane, sc.steps) + 4, g.top + g.R * g.rh / 2); }
  const M = pane.markers = [];
  const labels = [];
  for (const e of sc.events) {
    const r = e.robot !== undefined ? pane.rindex[e.robot] : -1, x = sx(pane, e.step), y = r >= 0 ? g.top + r * g.rh + g.rh / 2 : g.top;
    if (e.event === "deliver") {
      c.strokeStyle = "rgba(0,0,0,0.7)"; c.lineWidth = 1; c.beginPath(); c.moveTo(x, g.top - 4); c.lineTo(x, g.bottom); c.stroke();
      M.push({kind: "deliver", step: e.step, x, y: g.top - 4, label: e.part});
      if (!labels.some(l => Math.abs(l - x) < 22)) { labels.push(x); c.fillStyle = "#000"; c.textAlign = "center"; c.fillText(e.part.slice(0, 6), x, g.top - 9); }
    } else if (e.event === "conflict") {
      c.fillStyle = "#f5c400"; c.strokeStyle = "#000"; c.lineWidth = 0.6; c.beginPath();
      c.moveTo(x, y - 5); c.lineTo(x + 4, y); c.lineTo(x, y + 5); c.lineTo(x - 4, y); c.closePath(); c.fill(); c.stroke();
      M.push({kind: "conflict", step: e.step, x, y, label: `${e.robot}: ${e.decision}`});
    } else if (e.event === "call" && e.call === "aid") {
      c.fillStyle = "#d62728"; c.strokeStyle = "#000"; c.lineWidth = 0.5; c.beginPath();
      c.moveTo(x, y - 5); c.lineTo(x + 4, y + 4); c.lineTo(x - 4, y + 4); c.closePath(); c.fill(); c.stroke();
      M.push({kind: "aid", step: e.step, x, y, label: `${e.robot}: aid for ${e.part}`});
    } else if ((e.event === "leave" && (e.reason === "gave up" || e.reason === "out of patience")) || e.event === "drop") {
      c.strokeStyle = "#000"; c.lineWidth = 1.6; c.beginPath(); c.moveTo(x - 3, y - 3); c.lineTo(x + 3, y + 3); c.moveTo(x - 3, y + 3); c.lineTo(x + 3, y - 3); c.stroke();
      M.push({kind: "giveup", step: e.step, x, y, label: `${e.robot}: ${e.event === "drop" ? "drops" : e.reason} ${e.part}`});
    } else if (e.event === "fail") {
      c.fillStyle = "#000"; c.fillRect(x - 1, y - g.rh / 2, 2, g.rh);
      M.push({kind: "fault", step: e.step, x, y, label: `${e.robot} fails`});
    }
  }
  const f = sc.failure;
  if (f) {
    const xs = sx(pane, f.since !== null ? f.since : f.step), xe = sx(pane, f.step);
    c.save(); c.beginPath(); c.rect(xs, g.top, Math.max(3, xe - xs), g.R * g.rh); c.clip();  // hatched from when it held
    c.strokeStyle = "rgba(214,39,40,0.75)"; c.lineWidth = 1;
    for (let hx = xs - g.R * g.rh; hx < xe; hx += 6) { c.beginPath(); c.moveTo(hx, g.bottom); c.lineTo(hx + g.R * g.rh, g.top); c.stroke(); }
    c.restore();
    c.fillStyle = "#d62728"; c.fillRect(xe - 2, g.top - 6, 4, g.R * g.rh + 6);
    c.font = "bold 10px sans-serif"; c.textAlign = "right"; c.fillText(`failed: ${f.cause}`, xe - 5, g.bottom + 22);
    M.push({kind: "failure", step: f.since !== null ? f.since : f.step, x: xe, y: g.top + g.R * g.rh / 2, label: f.text, cause: f.cause});
  }
  if (DATA.divergence !== null && COMPARE) {
    const x = sx(pane, DATA.divergence);
    c.strokeStyle = "#e0007a"; c.lineWidth = 2; c.setLineDash([4, 2]); c.beginPath(); c.moveTo(x, 2); c.lineTo(x, g.bottom + 4); c.stroke(); c.setLineDash([]);
    c.fillStyle = "#e0007a"; c.font = "bold 10px sans-serif"; c.textAlign = x > off.width / 2 ? "right" : "left";
    c.fillText(`first difference: step ${DATA.divergence}`, x + (x > off.width / 2 ? -4 : 4), g.bottom + 10);
    M.push({kind: "divergence", step: DATA.divergence, x, y: g.bottom, label: `the missions differ from step ${DATA.divergence}`});
  }
  c.fillStyle = "#555"; c.font = "9px sans-serif"; c.textAlign = "left"; c.fillText("0", g.x0, g.bottom + 10);
  c.textAlign = "right"; c.fillText(`step ${MAXSTEP}`, g.x1, g.bottom + 10);
}
function drawCursor(pane, step) {
  const c = pane.sctx, g = pane.geom;
  c.clearRect(0, 0, pane.strip.width, pane.strip.height); c.drawImage(pane.stripBase, 0, 0);
  const x = sx(pane, STEPS[k]);
  c.strokeStyle = "#000"; c.lineWidth = 2; c.beginPath(); c.moveTo(x, 0); c.lineTo(x, g.bottom + 2); c.stroke();
  pane.cursor = {step: STEPS[k], x};
}
function stripClick(pane, ev) {
  const b = pane.strip.getBoundingClientRect(), mx = ev.clientX - b.left, my = ev.clientY - b.top, g = pane.geom;
  let best = null, bd = 7;
  for (const m of pane.markers) { const d = Math.max(Math.abs(m.x - mx), m.kind === "deliver" || m.kind === "divergence" ? 0 : Math.abs(m.y - my) / 2);
    if (d < bd) { bd = d; best = m; } }
  const step = best ? best.step : Math.round(Math.max(0, Math.min(1, (mx - g.x0) / (g.x1 - g.x0))) * MAXSTEP);
  if (best && best.kind === "failure" && pane.sc.failure.robots.length) selected = {kind: "robot", i: pane.sc.failure.robots[0], pane: pane.p};
  stop(); showStep(step, !!best);
}
function showStep(step, atOrAfter) {
  let i = lowerStep(STEPS, step);  // the first drawn step at or after it
  if (i >= STEPS.length) i = STEPS.length - 1;
  if (!atOrAfter && i > 0 && STEPS[i] !== step && step - STEPS[i - 1] < STEPS[i] - step) i -= 1;
  show(i);
}

// ---- the whole page -------------------------------------------------------------------------
function draw() {
  const step = STEPS[k];
  panes.forEach(p => drawPane(p, step));
  const p0 = panes[0], fr = p0.sc.frames[p0.fi];
  document.getElementById("stepnum").textContent = `step ${step}`;
  document.getElementById("delivered").textContent = COMPARE ? "" : `delivered ${fr.delivered}/${p0.sc.parts.length}`;
  document.getElementById("score").textContent = COMPARE ? (DATA.divergence === null ? "the two missions are the same" :
    `the missions differ from step ${DATA.divergence}`) : `score so far ${fr.step}` + (k === STEPS.length - 1 ? ` (final ${p0.sc.score})` : "");
  scrub.value = k;
  details();
}
function show(i) { k = Math.max(0, Math.min(STEPS.length - 1, i)); draw(); }
function stop() { if (timer) { clearInterval(timer); timer = null; } document.getElementById("play").textContent = "play"; }
function play() {
  if (timer) { stop(); return; }
  if (k >= STEPS.length - 1) k = 0;
  document.getElementById("play").textContent = "pause";
  timer = setInterval(() => { const sp = +document.getElementById("speed").value;
    if (k >= STEPS.length - 1) { stop(); return; } show(Math.min(STEPS.length - 1, k + sp)); }, 60);
}
function pick(pane, ev) {
  const b = pane.cv.getBoundingClientRect(), mx = (ev.clientX - b.left) / pane.S, my = pane.H - (ev.clientY - b.top) / pane.S;
  const fr = pane.sc.frames[pane.fi];
  let best = null, bd = 1e9;
  fr.robots.forEach((r, i) => { const d = Math.hypot(r[0] - mx, r[1] - my); if (d < bd && d < Math.max(3, 8 / pane.S)) { bd = d; best = {kind: "robot", i, pane: pane.p}; } });
  fr.parts.forEach((p, i) => { const d = Math.hypot(p[0] - mx, p[1] - my); if (d < bd && d < pane.sc.parts[i].radius + 2) { bd = d; best = {kind: "part", i, pane: pane.p}; } });
  return best;
}
document.getElementById("play").onclick = play;
document.getElementById("stepbtn").onclick = () => { stop(); show(k + 1); };
scrub.oninput = () => { stop(); show(+scrub.value); };
const clone = o => JSON.parse(JSON.stringify(o));
window.viewer = {
  frame: () => k, show, play, stop, nframes: () => STEPS.length, step: () => STEPS[k], steps: () => STEPS.slice(),
  panes: () => panes.length, divergence: DATA.divergence, fade: FADE, scale: (p = 0) => panes[p].S,
  paneStep: (p = 0) => panes[p].sc.frames[panes[p].fi].step,
  screenPos(kind, i, p = 0) { const pane = panes[p], b = pane.cv.getBoundingClientRect(), fr = pane.sc.frames[pane.fi];
    const v = kind === "robot" ? fr.robots[i] : fr.parts[i]; return [b.left + pane.X(v[0]), b.top + pane.Y(v[1])]; },
  select(kind, i, p = 0) {
    const n = kind === "robot" ? panes[p].sc.robots.length : kind === "part" ? panes[p].sc.parts.length : 0;
    if (kind && !(Number.isInteger(i) && i >= 0 && i < n)) throw new Error(`no ${kind} ${i} in pane ${p}`);
    selected = kind ? {kind, i, pane: p} : null; draw(); },
  selected: () => selected ? clone(selected) : null,
  drawn: (p = 0) => clone(panes[p].drawn),
  frameData: (p = 0) => clone(panes[p].sc.frames[panes[p].fi]),
  belief(r, j, p = 0) { const b = beliefOf(panes[p], r, j, panes[p].sc.frames[panes[p].fi].step); return b ? clone(b) : null; },
  timeline(p = 0) { const pane = panes[p]; return {rows: pane.geom.R, x0: pane.geom.x0, x1: pane.geom.x1, maxStep: MAXSTEP,
    cursor: clone(pane.cursor), markers: clone(pane.markers), failure: pane.fail.textContent}; },
  stripPos(step, p = 0) { const pane = panes[p], b = pane.strip.getBoundingClientRect(), g = pane.geom;
    return [b.left + sx(pane, step), b.top + g.top + g.rh / 2]; },
  markerPos(kind, n = 0, p = 0) { const pane = panes[p], b = pane.strip.getBoundingClientRect(), m = pane.markers.filter(q => q.kind === kind)[n];
    return m ? [b.left + m.x, b.top + m.y] : null; },
};
draw();
</script></body></html>
"""


def page_data(scenes: list[dict[str, Any]], divergence: int | None = None) -> dict[str, Any]:
    """What the page holds: one mission's scene, or two of a comparison drawn at the same steps.

    Args:
        scenes: One or two scenes (:func:`rescuebots.viz.scene.scene`); a comparison's are drawn at
            the same steps (``scene(..., steps=...)``).
        divergence: A comparison's first step at which the missions differ (None: the same).

    Returns:
        ``{"panes": scenes, "steps": the scrubber's steps (ascending), "divergence": divergence}``.
    """
    steps = sorted({f["step"] for sc in scenes for f in sc["frames"]})
    return {"panes": scenes, "steps": steps, "divergence": divergence}


def viewer_html(sc: dict[str, Any]) -> str:
    """The viewer page for a scene (see :func:`rescuebots.viz.scene.scene`) or for the data of
    :func:`page_data` (one or two missions)."""
    page = sc if "panes" in sc else page_data([sc])
    data = json.dumps(page, separators=(",", ":")).replace("</", "<\\/")
    from rescuebots.fileio import signature

    title = " vs ".join(dict.fromkeys(p["scenario"] + (f" ({p['label']})" if p["label"] else "") for p in page["panes"]))
    stops = ", ".join(f"{c} {100 * i / (len(VIRIDIS) - 1):.1f}%" for i, c in enumerate(VIRIDIS))
    import html

    return (TEMPLATE.replace("__TITLE__", html.escape(title)).replace("__GRADIENT__", stops).replace("__VIRIDIS__", json.dumps(list(VIRIDIS)))
            .replace("__GENERATOR__", html.escape(signature())).replace("__DATA__", data))


def write_viewer(sc: dict[str, Any], out: Path) -> Path:
    """Write the viewer page (atomically) for a scene or for :func:`page_data` (see :func:`viewer_html`)."""
    from rescuebots.fileio import atomic_write

    html = viewer_html(sc)
    return atomic_write(out, lambda tmp: tmp.write_text(html, encoding="utf-8"), option="--out")
