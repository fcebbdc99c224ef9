// The HUD's text (docs/viewer.md "HUD"): the view the rule is evaluated for, the triangle counts,
// and per part the guarantee as it stands now — the drawn level's bound, the pixels it spans at
// this distance, and where the next finer and coarser levels take over — plus the plot.
import { fmtLength, fmtPercent, fmtPixels, num, text } from "./format.js";
import { levelColour } from "./lod_scene.js";
import { allowedBound, handovers, projectedPixels } from "./lod_select.js";
import { drawPlot } from "./plot.js";

const $ = (id) => document.getElementById(id);
const kMaxParts = 24;  // parts listed; the rest are counted

// `view`: {cssWidth, cssHeight, pixelRatio, fovDegrees, pixels (0 with LOD off)}.
export function viewLine(view) {
  const nb = (s) => s.replaceAll(" ", "\u00a0");  // keep "760 × 640 px" on one line
  return `P and spans in CSS px: ${nb(`pixel ratio ${view.pixelRatio}`)} (${nb(`1 px = ${view.pixelRatio} device px`)}), ` +
    `${nb(`view ${Math.round(view.cssWidth)} × ${+view.cssHeight.toFixed(1)} px`)}, ${nb(`${view.fovDegrees}° vertical FOV`)}`;
}

// One part's block: the level drawn in copy 0 and its guarantee at this distance. sw: copy 0's
// switch (current level, distance and radius of its sphere); copies: every copy's level.
function partBlock(i, part, sw, view, copies) {
  const level = part.levels[sw.current];
  const v = { distance: sw.distance, radius: sw.radius, heightPixels: view.cssHeight, fovDegrees: view.fovDegrees,
              pixels: view.pixels };
  const span = projectedPixels(level.bound, sw.distance, sw.radius, view.cssHeight, view.fovDegrees);
  const relative = level.boundRelative === null ? "" :
    ` (<span class="bound-rel">${fmtPercent(100 * level.boundRelative)}</span>% diag.)`;
  const h = handovers(part.levels, v);
  // "level 1 below 0.18 · level 3 from 0.30": the next finer level nearer, the next coarser farther.
  const at = (e, end) => (e ? `level ${e.level} ${end === "finer" ? "below" : "from"} ` +
                              `<span class="${end}">${fmtLength(e.distance)}</span>` : end === "finer" ? "finest" : "coarsest");
  const inside = sw.distance <= sw.radius;
  const rows = [
    ["bound", `<span class="bound">${fmtLength(level.bound)}</span>${relative} → ` +
              `<span class="span">${fmtPixels(span)}</span> px now`],
    ["distance", `<span class="distance">${fmtLength(sw.distance)}</span>${inside ? ": eye inside the bounding sphere" : ""}`],
    ["switch", view.pixels === 0 ? "LOD off: the input at every distance" : `${at(h.finer, "finer")} · ${at(h.coarser, "coarser")}`],
  ];
  if (copies.length > 1) rows.push(["copies", copies.map((l) => `<b style="color:${levelColour(l)}">${l}</b>`).join(" ")]);
  return `<div class="part" data-part="${i}"><div class="part-head"><span class="swatch" style="background:` +
    `${levelColour(sw.current)}"></span><b>${text(part.name)}</b> · level <span class="level">${sw.current}</span> of ` +
    `${part.levels.length - 1} · ${level.vanished ? "vanished onto the other parts" : `${num(level.triangles)} tris`}` +
    "</div><table>" +
    rows.map(([k, val]) => `<tr><td>${k}</td><td>${val}</td></tr>`).join("") + "</table></div>";
}

// model: {parts}; instances: the copies' switches; stats: triangle counts and fps.
export function updateHud(model, instances, stats, view) {
  $("view-info").textContent = viewLine(view);
  $("tri-drawn").textContent = `${num(stats.drawn)} (${((100 * stats.drawn) / stats.full).toFixed(1)}%)`;
  $("tri-full").textContent = num(stats.full);
  $("tri-view").textContent = num(stats.inView);
  $("fps").textContent = stats.fps.toFixed(1);
  const blocks = model.parts.slice(0, kMaxParts).map((p, i) =>
    partBlock(i, p, instances[0].switches[i], view, instances.map((inst) => inst.switches[i].current)));
  if (model.parts.length > kMaxParts) blocks.push(`<div class="part">… ${model.parts.length - kMaxParts} more parts</div>`);
  $("parts").innerHTML = blocks.join("");
  const i = Number($("plot-part").value) || 0;
  const sw = instances[0].switches[i];
  const allowed = allowedBound({ distance: sw.distance, radius: sw.radius, heightPixels: view.cssHeight,
                                 fovDegrees: view.fovDegrees, pixels: view.pixels });
  drawPlot($("plot"), model.parts[i], sw.current, allowed);
}
