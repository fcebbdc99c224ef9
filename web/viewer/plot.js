// The HUD's plot: one part's guaranteed bound against triangles on log–log axes (like the SVG of
// `boundlod lod --report`), the level drawn ringed and labelled, and the largest bound allowed at
// the current distance as a dashed line: the level drawn is the leftmost dot under that line.
// The legend is HTML under the plot (index.html), in the same CSS classes.
import { fmtLength } from "./format.js";
import { levelColour } from "./lod_scene.js";

const kSvg = "http://www.w3.org/2000/svg";
const W = 320, H = 170, M = { left: 46, right: 10, top: 10, bottom: 30 };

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

// Tick values on a log axis from lo to hi: the powers of ten, with 2 and 5 between them when the
// axis spans fewer than three decades (so there are always at least two ticks).
export function logTicks(lo, hi) {
  const decades = Math.log10(hi / lo);
  const steps = decades < 3 ? [1, 2, 5] : [1];
  const ticks = [];
  for (let e = Math.floor(Math.log10(lo)); e <= Math.ceil(Math.log10(hi)); ++e)
    for (const m of steps) {
      const v = m * 10 ** e;
      if (v >= lo && v <= hi) ticks.push(v);
    }
  return ticks;
}

// 1e-4, 2e-3, 0.05, 0.5, 3: short labels for the bound axis.
const fmtBound = (v) => (v < 0.01 || v >= 1e4 ? v.toExponential(0).replace("e+", "e") : String(+v.toPrecision(2)));
// 500, 2k, 10k, 1M for the triangle axis.
const fmtCount = (v) => (v >= 1e6 ? `${+(v / 1e6).toPrecision(2)}M` : v >= 1e3 ? `${+(v / 1e3).toPrecision(2)}k` : String(+v.toPrecision(2)));

function axes(svg, x, y, [xLo, xHi], [yLo, yHi]) {
  const bottom = H - M.bottom;
  el("rect", { x: M.left, y: M.top, width: W - M.left - M.right, height: bottom - M.top, class: "frame" }, svg);
  for (const v of logTicks(yLo, yHi)) {
    el("line", { x1: M.left - 3, x2: M.left, y1: y(v), y2: y(v), class: "tickmark" }, svg);
    el("text", { x: M.left - 5, y: y(v) + 3, "text-anchor": "end", class: "tick" }, svg).textContent = fmtBound(v);
  }
  for (const v of logTicks(xLo, xHi)) {
    el("line", { x1: x(v), x2: x(v), y1: bottom, y2: bottom + 3, class: "tickmark" }, svg);
    el("text", { x: x(v), y: bottom + 12, "text-anchor": "middle", class: "tick" }, svg).textContent = fmtCount(v);
  }
  el("text", { x: (M.left + W) / 2, y: H - 4, "text-anchor": "middle", class: "axis" }, svg).textContent =
    "triangles";
  el("text", { x: 9, y: H / 2 - 10, transform: `rotate(-90 9 ${H / 2 - 10})`, "text-anchor": "middle", class: "axis" }, svg)
    .textContent = "bound (model units)";
}

// The ringed dot's label: centred under the dot (the curve rises to the left of it), above it when
// the dot is near the bottom, and kept inside the frame (5.3 px per character at 9.5 px).
function label(svg, cx, cy, text) {
  const width = 5.3 * text.length;
  const x = Math.min(Math.max(cx - width / 2, M.left + 3), W - M.right - 3 - width);
  const y = cy > H - M.bottom - 18 ? cy - 10 : cy + 17;
  el("text", { x, y, "text-anchor": "start", class: "label" }, svg).textContent = text;
}

// Draws into `svg` (an <svg> element). part: {levels: [{triangles, bound}]}; current: level index;
// allowed: the largest bound that fits P pixels now (0 when the eye is inside the sphere).
export function drawPlot(svg, fullPart, current, allowed) {
  svg.replaceChildren();
  svg.setAttribute("viewBox", `0 0 ${W} ${H}`);
  // Levels without a known bound (not from boundlod) cannot be placed.
  // A vanished part's level (no triangles) has no place on a log axis either.
  const shown = fullPart.levels.map((l, i) => ({ ...l, i })).filter((l) => Number.isFinite(l.bound) && l.triangles > 0);
  const positive = shown.map((l) => l.bound).filter((b) => b > 0);
  const minBound = positive.length ? Math.min(...positive) : 1e-9;
  // A bound of 0 (an exactly representable input) is drawn a decade under the smallest one.
  const bounds = shown.map((l) => Math.max(l.bound, minBound / 10));
  const tris = shown.map((l) => l.triangles);
  const yRange = [Math.min(...bounds, allowed > 0 ? allowed : Infinity) / 2, Math.max(...bounds, allowed > 0 ? allowed : 0) * 2];
  const xRange = [Math.min(...tris) / 1.5, Math.max(...tris) * 1.5];
  const x = logScale(...xRange, M.left, W - M.right);
  const y = logScale(...yRange, H - M.bottom, M.top);
  axes(svg, x, y, xRange, yRange);
  el("polyline", { points: bounds.map((b, k) => `${x(tris[k])},${y(b)}`).join(" "), class: "curve" }, svg);
  if (allowed > 0 && allowed < yRange[1])
    el("line", { x1: M.left, x2: W - M.right, y1: y(allowed), y2: y(allowed), class: "allowed" }, svg);
  shown.forEach((l, k) => {
    el("circle", { cx: x(tris[k]), cy: y(bounds[k]), r: l.i === current ? 6 : 3, fill: levelColour(l.i),
                   class: l.i === current ? "current" : "level" }, svg);
  });
  const drawn = shown.findIndex((l) => l.i === current);
  if (drawn >= 0) {
    const b = shown[drawn].bound;
    label(svg, x(tris[drawn]), y(bounds[drawn]),
          `level ${current}: ${tris[drawn].toLocaleString("en-US")} tris, ${b === 0 ? "exact" : `bound ${fmtLength(b)}`}`);
  }
}
