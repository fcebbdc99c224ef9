// The HUD's plot: one part's guaranteed bound against triangles on log–log axes (like the SVG of
// `boundlod lod --report`), its current level ringed, and the largest bound allowed at the
// current distance as a dashed line: the level drawn is the leftmost dot under that line.
import { levelColour } from "./lod_scene.js";

const kSvg = "http://www.w3.org/2000/svg";
const W = 280, H = 170, M = { left: 44, right: 10, top: 10, bottom: 30 };

function el(name, attrs, parent) {
  const e = document.createElementNS(kSvg, name);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  parent?.appendChild(e);
  return e;
}

function logScale(lo, hi, a, b) {
  const l0 = Math.log10(lo), l1 = Math.log10(hi);
  const span = l1 - l0 || 1;
  return (v) => a + ((Math.log10(v) - l0) / span) * (b - a);
}

const fmt = (v) => (v >= 1e4 || v < 1e-2 ? v.toExponential(0) : String(+v.toPrecision(2)));

// Draws into `svg` (an <svg> element). part: {levels: [{triangles, bound}]}; current: level index;
// allowed: the largest bound that fits P pixels now (0 when the eye is inside the sphere).
export function drawPlot(svg, fullPart, current, allowed) {
  svg.replaceChildren();
  // Levels without a known bound (not from boundlod) cannot be placed.
  const part = { levels: fullPart.levels.filter((l) => Number.isFinite(l.bound)) };
  svg.setAttribute("viewBox", `0 0 ${W} ${H}`);
  const positive = part.levels.map((l) => l.bound).filter((b) => b > 0);
  const minBound = positive.length ? Math.min(...positive) : 1e-9;
  // A bound of 0 (an exactly representable input) is drawn on the bottom axis.
  const bounds = part.levels.map((l) => Math.max(l.bound, minBound / 10));
  const tris = part.levels.map((l) => l.triangles);
  const yLo = Math.min(...bounds, allowed > 0 ? allowed : Infinity) / 2;
  const yHi = Math.max(...bounds, allowed > 0 ? allowed : 0) * 2;
  const x = logScale(Math.min(...tris) / 1.5, Math.max(...tris) * 1.5, M.left, W - M.right);
  const y = logScale(yLo, yHi, H - M.bottom, M.top);
  el("rect", { x: M.left, y: M.top, width: W - M.left - M.right, height: H - M.top - M.bottom, class: "frame" }, svg);
  for (const [v, label] of [[yLo * 2, fmt(yLo * 2)], [yHi / 2, fmt(yHi / 2)]]) {
    el("text", { x: M.left - 4, y: y(v) + 3, "text-anchor": "end", class: "tick" }, svg).textContent = label;
  }
  for (const v of [Math.min(...tris), Math.max(...tris)]) {
    el("text", { x: x(v), y: H - M.bottom + 12, "text-anchor": "middle", class: "tick" }, svg).textContent = fmt(v);
  }
  el("text", { x: (M.left + W) / 2, y: H - 4, "text-anchor": "middle", class: "axis" }, svg).textContent =
    "triangles (log)";
  el("text", { x: 10, y: H / 2, transform: `rotate(-90 10 ${H / 2})`, "text-anchor": "middle", class: "axis" }, svg)
    .textContent = "bound (log)";
  el("polyline", { points: bounds.map((b, i) => `${x(tris[i])},${y(b)}`).join(" "), class: "curve" }, svg);
  if (allowed > 0 && allowed < yHi)
    el("line", { x1: M.left, x2: W - M.right, y1: y(allowed), y2: y(allowed), class: "allowed" }, svg);
  bounds.forEach((b, i) => {
    el("circle", { cx: x(tris[i]), cy: y(b), r: i === current ? 6 : 3, fill: levelColour(i),
                   class: i === current ? "current" : "level" }, svg);
  });
}
