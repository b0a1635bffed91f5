"""Self-contained single-file HTML replay of a recorded episode.

One file, no server, no network: inline CSS and JavaScript, the episode as compact JSON with
base64 typed arrays (ground truth, the frame at which each cell became known, robot cells per
frame, per-plan skeleton cells and prior weights) and model-call images as ``data:`` PNG URLs.
The page has a timeline slider, play/pause, a speed choice, layer toggles (ground truth, known
map, frontiers, skeleton, paths, plans, prior weight map) and, for COMRES, the exact image,
prompt and answer of every model call of the current coordination step.

Test hook: opening the file with ``#selftest`` moves the slider programmatically and writes a
JSON report into ``<pre id="selftest-report">`` (frames before/after, canvas checksums, errors
seen), so a headless browser's ``--dump-dom`` can check the page without a driver.
"""

from __future__ import annotations

import base64
import json
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    from comres.viz.replay import EpisodeRecorder

__all__ = ["episode_payload", "write_html"]


def _b64(arr: np.ndarray, dtype: str) -> str:
    return base64.b64encode(np.ascontiguousarray(arr, dtype=dtype).tobytes()).decode("ascii")


def episode_payload(rec: EpisodeRecorder) -> dict[str, Any]:
    """The JSON document embedded in the page (arrays little-endian, base64)."""
    if rec.ground_truth is None or rec.first_known is None or rec.n_frames == 0:
        raise ValueError("nothing to replay: the recorder saw no episode")
    h, w = rec.ground_truth.shape
    pos = rec.positions_array()
    plans = []
    for p in rec.plans:
        plans.append(
            {
                "step": p.step,
                "waypoints": {str(k): [list(x) for x in v] for k, v in p.waypoints.items()},
                "frontiers": [list(f) for f in p.frontiers],
                "skeleton": _b64(p.skeleton, "<i4"),
                "prior": None if p.prior_weights is None else _b64(p.prior_weights, "u1"),
                "diagnostics": p.diagnostics,
                "calls": [c.to_json() for c in p.calls],
            }
        )
    cov = [None if not np.isfinite(c) else round(c, 5) for c in rec.coverage]
    return {
        "meta": {**rec.meta, "H": h, "W": w, "frames": rec.n_frames, "n": int(pos.shape[1])},
        "gt": _b64(rec.ground_truth == 100, "u1"),
        "firstKnown": _b64(rec.first_known, "<i4"),
        "positions": _b64(pos, "<i2"),
        "coverage": cov,
        "target": list(rec.target) if rec.target is not None else None,
        "starts": [list(s) for s in rec.starts],
        "prior": None if rec.prior_weights is None else _b64(rec.prior_weights, "u1"),
        "plans": plans,
    }


def write_html(rec: EpisodeRecorder, path: str | Path, *, title: str | None = None) -> Path:
    """Write the replay page to ``path`` and return it."""
    import html

    payload = json.dumps(episode_payload(rec), separators=(",", ":"))
    payload = payload.replace("</", "<\\/")  # never close the script element early
    name = title or f"comres replay: {rec.meta.get('world', 'world')}"
    page = (
        _TEMPLATE.replace("%%TITLE%%", html.escape(name))
        .replace("%%CSS%%", _CSS)
        .replace("%%JS%%", _JS)
        .replace("%%DATA%%", payload)
    )
    p = Path(path)
    p.write_text(page, encoding="utf-8")
    return p


_TEMPLATE = """<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8">
<title>%%TITLE%%</title>
<script>
window.__errors = [];
window.addEventListener("error", function (e) { window.__errors.push(String(e.message)); });
(function () { var orig = console.error; console.error = function () {
  window.__errors.push(Array.prototype.join.call(arguments, " ")); orig.apply(console, arguments);
}; })();
</script>
<style>%%CSS%%</style></head>
<body>
<header><h1>%%TITLE%%</h1><div id="summary"></div></header>
<div id="controls">
  <button id="play" type="button">Play</button>
  <input id="slider" type="range" min="0" max="0" value="0" step="1" aria-label="frame">
  <span id="frameLabel"></span>
  <label>speed <select id="speed"><option value="4">4/s</option>
    <option value="10" selected>10/s</option><option value="30">30/s</option>
    <option value="100">100/s</option></select></label>
</div>
<div id="layers"></div>
<main>
  <div id="mapBox"><canvas id="map"></canvas>
    <p class="note">Cells are (row, col); row 0 is the top row. White unknown, grey free,
    black walls, blue frontiers, yellow skeleton, rings = plan waypoints.</p></div>
  <aside id="side"><h2>Coordination step</h2><div id="planInfo"></div>
    <div id="calls"></div></aside>
</main>
<pre id="selftest-report" hidden></pre>
<script id="episode" type="application/json">%%DATA%%</script>
<script>%%JS%%</script>
</body></html>
"""

_CSS = """
body{font-family:system-ui,Segoe UI,Helvetica,Arial,sans-serif;margin:12px;color:#222}
h1{font-size:18px;margin:0 0 4px}h2{font-size:15px;margin:4px 0}
#controls{display:flex;gap:10px;align-items:center;margin:6px 0}
#slider{flex:1;min-width:200px}
#layers label{margin-right:12px;font-size:13px}
main{display:flex;gap:16px;align-items:flex-start;flex-wrap:wrap}
#map{border:1px solid #888;image-rendering:pixelated;max-width:100%}
aside{flex:1;min-width:320px;max-width:720px}
pre{white-space:pre-wrap;word-break:break-word;background:#f4f4f4;padding:6px;font-size:12px;
max-height:320px;overflow:auto}
.call{border-top:1px solid #ccc;margin-top:8px;padding-top:6px}
.call img{max-width:100%;border:1px solid #aaa}
.note{font-size:12px;color:#555}
#summary{font-size:13px;color:#444}
"""

_JS = r"""
(function () {
"use strict";
var D = JSON.parse(document.getElementById("episode").textContent);
var M = D.meta, H = M.H, W = M.W, N = M.n, T = M.frames;
function bytes(b64) {
  var s = atob(b64), out = new Uint8Array(s.length);
  for (var i = 0; i < s.length; i++) out[i] = s.charCodeAt(i);
  return out;
}
function i32(b64) { var b = bytes(b64); return new Int32Array(b.buffer, 0, b.length >> 2); }
function i16(b64) { var b = bytes(b64); return new Int16Array(b.buffer, 0, b.length >> 1); }
var gt = bytes(D.gt), firstKnown = i32(D.firstKnown), pos = i16(D.positions);
var plans = D.plans.map(function (p) {
  return {step: p.step, waypoints: p.waypoints, frontiers: p.frontiers,
          skeleton: i32(p.skeleton), prior: p.prior ? bytes(p.prior) : null,
          diagnostics: p.diagnostics, calls: p.calls};
});
var globalPrior = D.prior ? bytes(D.prior) : null;
var COLOURS = ["#dc2828", "#286ee6", "#1ea03c", "#e68c14", "#963cc8", "#14aaaa", "#c83c8c",
               "#787814"];
var LAYERS = [["gt", "ground truth", true], ["known", "known map", true],
  ["frontiers", "frontiers", true], ["skeleton", "skeleton", true], ["paths", "paths", true],
  ["plans", "plans", true], ["prior", "prior weight map", false]];
var on = {};
var layerBox = document.getElementById("layers");
LAYERS.forEach(function (l) {
  var lab = document.createElement("label"), cb = document.createElement("input");
  cb.type = "checkbox"; cb.checked = l[2]; cb.id = "layer-" + l[0]; on[l[0]] = l[2];
  cb.addEventListener("change", function () { on[l[0]] = cb.checked; draw(); });
  lab.appendChild(cb); lab.appendChild(document.createTextNode(" " + l[1]));
  layerBox.appendChild(lab);
});
var scale = Math.max(1, Math.min(12, Math.floor(720 / Math.max(H, W))));
var canvas = document.getElementById("map"), ctx = canvas.getContext("2d");
canvas.width = W * scale; canvas.height = H * scale;
var off = document.createElement("canvas"); off.width = W; off.height = H;
var octx = off.getContext("2d"), img = octx.createImageData(W, H);
var slider = document.getElementById("slider"), label = document.getElementById("frameLabel");
slider.max = String(T - 1);
var frame = 0, timer = null, shownPlan = -2;
document.getElementById("summary").textContent = "map " + M.world + " (" + H + "x" + W +
  " cells, " + M.resolution + " m/cell), planner " + M.planner + ", task " + M.task + ", " + N +
  " robots, " + (T - 1) + " steps" + (M.prior ? ", prior: " + M.prior : "");
function planIndex(f) {
  var best = -1;
  for (var i = 0; i < plans.length; i++) if (plans[i].step <= f) best = i;
  return best;
}
function isFrontier(k, f) {
  var r = (k / W) | 0, c = k - r * W;
  function unk(j) { return firstKnown[j] < 0 || firstKnown[j] > f; }
  return (r > 0 && unk(k - W)) || (r < H - 1 && unk(k + W)) || (c > 0 && unk(k - 1)) ||
         (c < W - 1 && unk(k + 1));
}
function P(f, i) { var o = (f * N + i) * 2; return [pos[o], pos[o + 1]]; }
function cx(rc) { return (rc[1] + 0.5) * scale; }
function cy(rc) { return (rc[0] + 0.5) * scale; }
function draw() {
  var f = frame, d = img.data, pi = planIndex(f), plan = pi >= 0 ? plans[pi] : null;
  var prior = (plan && plan.prior) || globalPrior;
  for (var k = 0; k < H * W; k++) {
    var known = on.known && firstKnown[k] >= 0 && firstKnown[k] <= f, r = 255, g = 255, b = 255;
    if (known) {
      if (gt[k]) { r = g = b = 0; }
      else if (on.frontiers && isFrontier(k, f)) { r = 40; g = 90; b = 255; }
      else { r = g = b = 190; }
    } else if (on.gt) {
      if (gt[k]) { r = 222; g = 226; b = 240; } else if (!on.known) { r = g = b = 245; }
    }
    if (on.prior && prior && !(known && gt[k])) {
      var a = 0.45 * prior[k] / 255;
      r = r * (1 - a) + 255 * a; g = g * (1 - a) + 120 * a; b = b * (1 - a);
    }
    d[4 * k] = r; d[4 * k + 1] = g; d[4 * k + 2] = b; d[4 * k + 3] = 255;
  }
  if (on.skeleton && plan) {
    for (var s = 0; s < plan.skeleton.length; s++) {
      var q = plan.skeleton[s]; d[4 * q] = 240; d[4 * q + 1] = 200; d[4 * q + 2] = 0;
    }
  }
  octx.putImageData(img, 0, 0);
  ctx.imageSmoothingEnabled = false;
  ctx.clearRect(0, 0, canvas.width, canvas.height);
  ctx.drawImage(off, 0, 0, W * scale, H * scale);
  var i, t;
  if (on.paths) {
    ctx.lineWidth = Math.max(1, scale / 3);
    for (i = 0; i < N; i++) {
      ctx.strokeStyle = COLOURS[i % COLOURS.length]; ctx.beginPath();
      for (t = 0; t <= f; t++) { var p = P(t, i); if (t === 0) ctx.moveTo(cx(p), cy(p));
        else ctx.lineTo(cx(p), cy(p)); }
      ctx.stroke();
    }
  }
  if (on.plans && plan) {
    ctx.lineWidth = 1;
    Object.keys(plan.waypoints).forEach(function (rid) {
      var wps = plan.waypoints[rid], ri = parseInt(rid, 10);
      if (!wps.length || ri >= N) return;
      ctx.strokeStyle = COLOURS[ri % COLOURS.length]; ctx.setLineDash([4, 3]); ctx.beginPath();
      var p0 = P(f, ri); ctx.moveTo(cx(p0), cy(p0));
      wps.forEach(function (w) { ctx.lineTo(cx(w), cy(w)); }); ctx.stroke(); ctx.setLineDash([]);
      wps.forEach(function (w) { ctx.beginPath(); ctx.arc(cx(w), cy(w), Math.max(3, scale), 0,
        6.2832); ctx.stroke(); });
    });
  }
  if (D.target) {
    ctx.strokeStyle = "#00aa00"; ctx.lineWidth = 2; ctx.beginPath();
    ctx.arc(cx(D.target), cy(D.target), Math.max(4, 1.5 * scale), 0, 6.2832); ctx.stroke();
  }
  ctx.font = Math.max(9, Math.round(1.4 * scale)) + "px sans-serif";
  for (i = 0; i < N; i++) {
    var pp = P(f, i); ctx.fillStyle = COLOURS[i % COLOURS.length]; ctx.strokeStyle = "#000";
    ctx.lineWidth = 1; ctx.beginPath(); ctx.arc(cx(pp), cy(pp), Math.max(2.5, 0.8 * scale), 0,
      6.2832); ctx.fill(); ctx.stroke();
    ctx.fillStyle = "#000"; ctx.fillText("R" + i, cx(pp) + Math.max(3, scale), cy(pp) - 2);
  }
  var cov = D.coverage[f];
  label.textContent = "step " + f + " / " + (T - 1) +
    (cov === null || cov === undefined ? "" : ", coverage " + (100 * cov).toFixed(1) + "%");
  if (pi !== shownPlan) { showPlan(plan); shownPlan = pi; }
  document.body.setAttribute("data-frame", String(f));
}
function el(tag, text) { var e = document.createElement(tag); if (text !== undefined)
  e.textContent = text; return e; }
function showPlan(plan) {
  var info = document.getElementById("planInfo"), calls = document.getElementById("calls");
  info.innerHTML = ""; calls.innerHTML = "";
  if (!plan) { info.appendChild(el("p", "no plan yet")); return; }
  info.appendChild(el("p", "plan made at step " + plan.step + "; waypoints (row, col):"));
  info.appendChild(el("pre", JSON.stringify(plan.waypoints)));
  var dg = plan.diagnostics || {}, keys = Object.keys(dg).filter(function (k) {
    return k !== "answer" && k !== "notes"; });
  info.appendChild(el("p", keys.map(function (k) { var v = dg[k];
    return k + "=" + (typeof v === "number" && !Number.isInteger(v) ? v.toFixed(3) : v);
  }).join(", ")));
  if (dg.notes && dg.notes.length) info.appendChild(el("pre", dg.notes.join("\n")));
  plan.calls.forEach(function (c, j) {
    var box = el("div"); box.className = "call";
    box.appendChild(el("h2", "model call " + (j + 1) + " (attempt " + c.attempt + ")"));
    if (c.image) { var im = el("img"); im.src = c.image; im.alt = "image sent to the model";
      box.appendChild(im); }
    box.appendChild(el("p", "prompt")); box.appendChild(el("pre", c.prompt));
    box.appendChild(el("p", "answer")); box.appendChild(el("pre", c.answer));
    calls.appendChild(box);
  });
}
function setFrame(f) { frame = Math.max(0, Math.min(T - 1, f | 0)); slider.value = String(frame);
  draw(); }
slider.addEventListener("input", function () { setFrame(parseInt(slider.value, 10)); });
var btn = document.getElementById("play");
function stop() { if (timer) { clearInterval(timer); timer = null; } btn.textContent = "Play"; }
btn.addEventListener("click", function () {
  if (timer) { stop(); return; }
  if (frame >= T - 1) setFrame(0);
  btn.textContent = "Pause";
  timer = setInterval(function () { if (frame >= T - 1) { stop(); return; }
    setFrame(frame + 1); }, 1000 / parseFloat(document.getElementById("speed").value));
});
function checksum() {
  var px = ctx.getImageData(0, 0, canvas.width, canvas.height).data, s = 0, nonWhite = 0;
  for (var k = 0; k < px.length; k += 4) { s = (s * 31 + px[k] + 7 * px[k + 1] + 13 * px[k + 2])
    % 1000000007; if (px[k] < 250 || px[k + 1] < 250 || px[k + 2] < 250) nonWhite++; }
  return {sum: s, nonWhite: nonWhite};
}
window.comresReplay = {setFrame: setFrame, frame: function () { return frame; }, frames: T};
setFrame(0);
if (location.hash.indexOf("selftest") >= 0) {
  var before = checksum(), f0 = frame, target = Math.max(0, T - 1);
  slider.value = String(target);
  slider.dispatchEvent(new Event("input", {bubbles: true}));
  var after = checksum(), toggled = {};
  LAYERS.forEach(function (l) {
    var cb = document.getElementById("layer-" + l[0]);
    cb.click(); var changed = checksum().sum !== after.sum; cb.click();
    toggled[l[0]] = changed && checksum().sum === after.sum;
  });
  var out = document.getElementById("selftest-report");
  out.textContent = JSON.stringify({ready: true, frameBefore: f0, frameAfter: frame,
    sliderMax: parseInt(slider.max, 10), dataFrame: document.body.getAttribute("data-frame"),
    before: before, after: after, layersToggle: toggled,
    calls: document.querySelectorAll(".call").length,
    images: document.querySelectorAll(".call img").length, errors: window.__errors});
  out.hidden = false;
}
})();
"""
