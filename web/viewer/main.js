// The boundlod viewer (docs/viewer.md): a GLB from `boundlod lod`, each part switching between its
// levels by the paper's rule (§7.2, lod_select.js), orbit controls, the circling-instances mode
// (§8: eight circling Broncos) and a HUD. `window.viewerState` is the hook the browser test drives.
import * as THREE from "three";
import { OrbitControls } from "three/addons/controls/OrbitControls.js";

import { buildInstance, levelColour, loadLodParts, sceneSphere, setWireframe, updateInstance } from "./lod_scene.js";
import { allowedBound } from "./lod_select.js";
import { drawPlot } from "./plot.js";

const $ = (id) => document.getElementById(id);
const params = new URLSearchParams(location.search);
const modelUrl = params.get("model") ?? "/model.glb";

const kBackground = 0x1e2228;
const kLapSeconds = 20;          // one turn of the circling instances
const kHudIntervalMs = 250;      // the HUD's text and plot are redrawn 4 times a second

const settings = { pixels: 1, wireframe: false, circling: false, count: 8, animate: true, lodOff: false };
const stats = { drawn: 0, full: 0, inView: 0, fps: 0, frames: 0 };
let parts = [], sphere = null, instances = [], time = 0, lastNow = null, lastHud = -Infinity;
const frameTimes = [];

const renderer = new THREE.WebGLRenderer({ canvas: $("view"), antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio);
const scene = new THREE.Scene();
scene.background = new THREE.Color(kBackground);
const camera = new THREE.PerspectiveCamera(45, 1, 0.01, 100);
scene.add(camera);
// A headlight (the light follows the camera) plus a sky/ground fill, so no side is black.
const headlight = new THREE.DirectionalLight(0xffffff, 2.2);
headlight.position.set(0.3, 0.6, 0);
headlight.target.position.set(0, 0, -1);
camera.add(headlight, headlight.target);
scene.add(new THREE.HemisphereLight(0xffffff, 0x404050, 0.9));
const controls = new OrbitControls(camera, renderer.domElement);
const heightScratch = new THREE.Vector2();
const frustum = new THREE.Frustum(), frustumMatrix = new THREE.Matrix4();

function resize() {
  const canvas = renderer.domElement;
  renderer.setSize(canvas.clientWidth, canvas.clientHeight, false);
  camera.aspect = canvas.clientWidth / Math.max(1, canvas.clientHeight);
  camera.updateProjectionMatrix();
}

const ringRadius = () => Math.max(2.5 * sphere.radius, (1.3 * instances.length * sphere.radius) / Math.PI);

// Instance k's centre on a horizontal ring around the orbit target, facing along the ring.
function placeInstances() {
  instances.forEach((inst, k) => {
    if (!settings.circling) {
      inst.root.position.set(0, 0, 0);
      inst.root.rotation.set(0, 0, 0);
      return;
    }
    const a = (2 * Math.PI * k) / instances.length + (2 * Math.PI * time) / kLapSeconds;
    const r = ringRadius();
    inst.root.rotation.set(0, -a, 0);
    const at = sphere.center.clone().add(new THREE.Vector3(r * Math.cos(a), 0, r * Math.sin(a)));
    inst.root.position.copy(at.sub(sphere.center.clone().applyEuler(inst.root.rotation)));
  });
}

function rebuildInstances() {
  for (const inst of instances) scene.remove(inst.root);
  const n = settings.circling ? settings.count : 1;
  instances = Array.from({ length: n }, (_, k) => buildInstance(parts, k));
  for (const inst of instances) {
    scene.add(inst.root);
    setWireframe(inst, settings.wireframe);
  }
  placeInstances();
}

// Puts the camera `distance` from the target along its current direction (or a default one).
function setCameraDistance(distance) {
  const dir = camera.position.clone().sub(controls.target);
  if (dir.lengthSq() === 0) dir.set(0, 0.35, 1);
  camera.position.copy(controls.target).addScaledVector(dir.normalize(), distance);
  controls.update();
}

// The whole model (or ring) in view: the distance at which its sphere fits the vertical FOV.
function frameAll() {
  const r = settings.circling ? ringRadius() + sphere.radius : sphere.radius;
  controls.target.copy(sphere.center);
  camera.position.copy(sphere.center).add(new THREE.Vector3(0, settings.circling ? 0.7 : 0.35, 1));
  setCameraDistance((1.15 * r) / Math.sin((camera.fov * Math.PI) / 360));
}

// Near and far planes around what is visible: precision for a depth buffer far or near.
function updateClipPlanes() {
  const extent = settings.circling ? ringRadius() + sphere.radius : sphere.radius;
  const d = camera.position.distanceTo(controls.target);
  camera.near = Math.max(1e-3 * sphere.radius, (d - extent) * 0.5);
  camera.far = d + 2 * extent;
  camera.updateProjectionMatrix();
}

function tick(now) {
  if (lastNow !== null && settings.animate && settings.circling) time += (now - lastNow) / 1000;
  lastNow = now;
  placeInstances();
  updateClipPlanes();
  scene.updateMatrixWorld();
  const height = renderer.getDrawingBufferSize(heightScratch).y;
  frustum.setFromProjectionMatrix(frustumMatrix.multiplyMatrices(camera.projectionMatrix, camera.matrixWorldInverse));
  stats.drawn = stats.inView = 0;
  for (const inst of instances) {
    // LOD off: P = 0 px, which only the input meets (for the speed-up's reference frame rate).
    const c = updateInstance(inst, camera, frustum, height, settings.lodOff ? 0 : settings.pixels);
    stats.drawn += c.triangles;
    stats.inView += c.inView;
  }
  stats.full = instances.length * parts.reduce((s, p) => s + p.levels[0].triangles, 0);
  renderer.render(scene, camera);
  ++stats.frames;
  frameTimes.push(now);
  while (frameTimes.length > 2 && now - frameTimes[0] > 1000) frameTimes.shift();
  const span = frameTimes[frameTimes.length - 1] - frameTimes[0];
  stats.fps = span > 0 ? ((frameTimes.length - 1) * 1000) / span : 0;
  if (now - lastHud >= kHudIntervalMs) {
    lastHud = now;
    updateHud(height);
  }
}

const num = (v) => Math.round(v).toLocaleString("en-US");
// Part names come from the file: never markup.
const text = (s) => String(s).replace(/[&<>"']/g, (c) => `&#${c.charCodeAt(0)};`);

function updateHud(height) {
  $("tri-drawn").textContent = `${num(stats.drawn)} (${((100 * stats.drawn) / stats.full).toFixed(1)}%)`;
  $("tri-full").textContent = num(stats.full);
  $("tri-view").textContent = num(stats.inView);
  $("fps").textContent = stats.fps.toFixed(1);
  const rows = parts.slice(0, 24).map((p, i) => {
    const levels = instances.map((inst) => inst.switches[i].current);
    // One copy: a swatch and the level; several: one digit per copy in its level's colour.
    const tags = levels.length === 1
      ? `<span class="swatch" style="background:${levelColour(levels[0])}"></span>${levels[0]}`
      : levels.map((l) => `<b style="color:${levelColour(l)}">${l}</b>`).join(" ");
    return `<tr><td>${text(p.name)}</td><td>${tags}</td><td class="num">${num(p.levels[levels[0]].triangles)}</td></tr>`;
  });
  if (parts.length > 24) rows.push(`<tr><td colspan="3">… ${parts.length - 24} more parts</td></tr>`);
  $("parts").innerHTML = `<tr><td>part</td><td>level${instances.length > 1 ? "s" : ""}</td><td class="num">tris</td></tr>` +
                         rows.join("");
  const i = Number($("plot-part").value) || 0;
  const sw = instances[0].switches[i];
  const view = { distance: sw.distance, radius: sw.radius, heightPixels: height, fovDegrees: camera.fov,
                 pixels: settings.pixels };
  drawPlot($("plot"), parts[i], sw.current, allowedBound(view));
}

function snapshot() {
  return {
    ready: true,
    model: modelUrl,
    pixels: settings.pixels,
    lodOff: settings.lodOff,
    wireframe: settings.wireframe,
    circling: settings.circling,
    instances: instances.length,
    distance: camera.position.distanceTo(controls.target),
    camera: camera.position.toArray(),
    sceneRadius: sphere.radius,
    heightPixels: renderer.getDrawingBufferSize(heightScratch).y,
    fps: stats.fps,
    frames: stats.frames,
    now: performance.now(),
    triangles: { drawn: stats.drawn, full: stats.full, inView: stats.inView },
    levels: instances[0].switches.map((s) => s.current),
    allLevels: instances.map((inst) => inst.switches.map((s) => s.current)),
    parts: parts.map((p) => ({ name: p.name, triangles: p.levels.map((l) => l.triangles),
                               bounds: p.levels.map((l) => l.bound), radius: p.radius })),
  };
}

// Each setter applies at once, renders one frame and returns the state, so a test needs no waits.
function applyAndRender() {
  tick(performance.now());
  lastHud = -Infinity;
  updateHud(renderer.getDrawingBufferSize(heightScratch).y);
  return snapshot();
}

function setPixels(p) {
  settings.pixels = Math.min(20, Math.max(0.5, Number(p)));
  $("pixels").value = String(settings.pixels);
  $("pixels-value").textContent = String(settings.pixels);
}

function setCircling(on, count = settings.count) {
  settings.circling = Boolean(on);
  settings.count = Math.min(16, Math.max(1, Math.round(count)));
  $("circling").checked = settings.circling;
  $("instances").value = String(settings.count);
  $("instances-value").textContent = String(settings.count);
  rebuildInstances();
  frameAll();
}

function setWireframeMode(on) {
  settings.wireframe = Boolean(on);
  $("wireframe").checked = settings.wireframe;
  for (const inst of instances) setWireframe(inst, settings.wireframe);
}

function wireControls() {
  $("pixels").addEventListener("input", (e) => setPixels(e.target.value));
  $("wireframe").addEventListener("change", (e) => setWireframeMode(e.target.checked));
  $("circling").addEventListener("change", (e) => setCircling(e.target.checked));
  $("lod-off").addEventListener("change", (e) => (settings.lodOff = e.target.checked));
  $("instances").addEventListener("input", (e) => settings.circling && setCircling(true, Number(e.target.value)));
  $("plot-part").innerHTML = parts.map((p, i) => `<option value="${i}">${text(p.name)}</option>`).join("");
  window.addEventListener("resize", resize);
}

function exposeTestHook() {
  window.viewerState = {
    ready: true,
    error: null,
    snapshot,
    setCameraDistance: (d) => (setCameraDistance(d), applyAndRender()),
    setPixels: (p) => (setPixels(p), applyAndRender()),
    setWireframe: (on) => (setWireframeMode(on), applyAndRender()),
    setCircling: (on, n) => (setCircling(on, n), applyAndRender()),
    setAnimate: (on) => ((settings.animate = Boolean(on)), applyAndRender()),
    setLodOff: (on) => ((settings.lodOff = $("lod-off").checked = Boolean(on)), applyAndRender()),
    frameAll: () => (frameAll(), applyAndRender()),
  };
}

async function start() {
  window.viewerState = { ready: false, error: null };
  $("file").textContent = modelUrl;
  resize();
  try {
    parts = await loadLodParts(modelUrl);
    if (!parts.length) throw new Error(`${modelUrl}: the scene has no parts`);
  } catch (e) {
    $("status").textContent = `cannot load ${modelUrl}: ${e.message ?? e}`;
    $("status").className = "error";
    window.viewerState.error = String(e.message ?? e);
    console.error("viewer:", e);
    return;
  }
  sphere = sceneSphere(parts);
  const levels = parts.reduce((s, p) => s + p.levels.length, 0);
  $("status").textContent = `${parts.length} part${parts.length > 1 ? "s" : ""}, ${levels} levels` +
    (parts.every((p) => p.hasBounds) ? "" : " (no boundlod bounds in some parts: they stay at level 0)");
  wireControls();
  rebuildInstances();
  frameAll();
  exposeTestHook();
  renderer.setAnimationLoop(tick);
}

start();
