// The boundlod viewer (docs/viewer.md): a GLB from `boundlod lod`, each part switching between its
// levels by the paper's rule (§7.2, lod_select.js) with P in CSS pixels, orbit controls, the
// circling-instances mode (§8: eight circling Broncos) and a HUD (hud.js). The model comes from
// ?model=URL (`boundlod view` passes /model.glb and ?name=), a file picker or a dropped file.
// `window.viewerState` is the hook the browser tests drive.
import * as THREE from "three";
import { OrbitControls } from "three/addons/controls/OrbitControls.js";
import { RoomEnvironment } from "three/addons/environments/RoomEnvironment.js";

import { wireFileInputs } from "./file_input.js";
import { text } from "./format.js";
import { fitDistance } from "./framing.js";
import { updateHud } from "./hud.js";
import { buildInstance, disposeParts, partsFromGlb, sceneBox, sceneSphere, setLook, updateInstance,
         visibleTriangles } from "./lod_scene.js";

const $ = (id) => document.getElementById(id);

const kBackground = 0x1e2228;
const kLapSeconds = 20;          // one turn of the circling instances
const kHudIntervalMs = 250;      // the HUD's text and plot are redrawn 4 times a second
// The default view: from the model's front (+Z, glTF's forward direction), 15° above it.
const kFront = new THREE.Vector3(0, Math.sin(Math.PI / 12), Math.cos(Math.PI / 12));
const kFrameMargin = 0.9;        // the model's box fills 90% of the view's width or height

const settings = { pixels: 1, look: "solid", circling: false, count: 8, animate: true, lodOff: false };
const stats = { drawn: 0, full: 0, inView: 0, fps: 0, frames: 0 };
// The canvas as the rule sees it: its CSS box (H = cssHeight) and the drawing buffer behind it.
const view = { cssWidth: 1, cssHeight: 1, pixelRatio: 1, bufferWidth: 1, bufferHeight: 1 };
let model = null;  // {name, parts, sphere, box}
let instances = [], time = 0, lastNow = null, lastHud = -Infinity, loads = 0;
const frameTimes = [];

const renderer = new THREE.WebGLRenderer({ canvas: $("view"), antialias: true, preserveDrawingBuffer: true });
renderer.toneMapping = THREE.ACESFilmicToneMapping;
renderer.outputColorSpace = THREE.SRGBColorSpace;
const scene = new THREE.Scene();
scene.background = new THREE.Color(kBackground);
// Image-based lighting: three.js's neutral room, prefiltered for the materials' roughness, at half
// strength, plus a key light above left of the eye for relief (the room alone lights a matte
// model almost evenly: the bunny's folds vanish). Exposure 0.7 keeps `lod`'s light grey default
// material (base colour 0.8) from burning out under ACES; chosen by eye from six pairs of values.
const pmrem = new THREE.PMREMGenerator(renderer);
scene.environment = pmrem.fromScene(new RoomEnvironment(), 0.04).texture;
scene.environmentIntensity = 0.5;
renderer.toneMappingExposure = 0.7;
pmrem.dispose();
const camera = new THREE.PerspectiveCamera(45, 1, 0.01, 100);
const keyLight = new THREE.DirectionalLight(0xffffff, 1.5);
keyLight.position.set(-0.5, 1, 0.6);  // in the camera's frame: it follows the view
keyLight.target.position.set(0, 0, -1);
camera.add(keyLight, keyLight.target);
scene.add(camera);
const controls = new OrbitControls(camera, renderer.domElement);
const frustum = new THREE.Frustum(), frustumMatrix = new THREE.Matrix4();
const sizeScratch = new THREE.Vector2();

// P is in CSS pixels, so H is the canvas's height in CSS pixels: the drawing buffer (device
// pixels) is stretched over that box, whatever the pixel ratio (docs/viewer.md).
function resize() {
  const canvas = renderer.domElement;
  const box = canvas.getBoundingClientRect();
  renderer.setPixelRatio(window.devicePixelRatio);
  renderer.setSize(canvas.clientWidth, canvas.clientHeight, false);
  renderer.getDrawingBufferSize(sizeScratch);
  Object.assign(view, { cssWidth: box.width, cssHeight: box.height, pixelRatio: renderer.getPixelRatio(),
                        bufferWidth: sizeScratch.x, bufferHeight: sizeScratch.y });
  camera.aspect = box.width / Math.max(1, box.height);
  camera.updateProjectionMatrix();
}

const ringRadius = () => Math.max(2.5 * model.sphere.radius, (1.3 * instances.length * model.sphere.radius) / Math.PI);

// Instance k's centre on a horizontal ring around the orbit target, facing along the ring.
function placeInstances() {
  const c = model.sphere.center;
  instances.forEach((inst, k) => {
    if (!settings.circling) {
      inst.root.position.set(0, 0, 0);
      inst.root.rotation.set(0, 0, 0);
      return;
    }
    const a = (2 * Math.PI * k) / instances.length + (2 * Math.PI * time) / kLapSeconds;
    const r = ringRadius();
    inst.root.rotation.set(0, -a, 0);
    const at = c.clone().add(new THREE.Vector3(r * Math.cos(a), 0, r * Math.sin(a)));
    inst.root.position.copy(at.sub(c.clone().applyEuler(inst.root.rotation)));
  });
}

function rebuildInstances() {
  for (const inst of instances) scene.remove(inst.root);
  const n = settings.circling ? settings.count : 1;
  instances = Array.from({ length: n }, (_, k) => buildInstance(model.parts, k));
  for (const inst of instances) {
    scene.add(inst.root);
    setLook(inst, settings.look);
  }
  placeInstances();
}

// Puts the camera `distance` from the target along its current direction (or the front).
function setCameraDistance(distance) {
  const dir = camera.position.clone().sub(controls.target);
  if (dir.lengthSq() === 0) dir.copy(kFront);
  camera.position.copy(controls.target).addScaledVector(dir.normalize(), distance);
  controls.update();
}

// The default view (the reset button): the model from its front, its box filling the view; in
// the circling mode, the whole ring from above.
function frameAll() {
  if (settings.circling) {
    const r = ringRadius() + model.sphere.radius;
    controls.target.copy(model.sphere.center);
    camera.position.copy(model.sphere.center).add(new THREE.Vector3(0, 0.7, 1));
    setCameraDistance((1.15 * r) / Math.sin((camera.fov * Math.PI) / 360));
    return;
  }
  controls.target.copy(model.box.getCenter(new THREE.Vector3()));
  camera.position.copy(controls.target).add(kFront);
  setCameraDistance(fitDistance(model.box, kFront, camera, kFrameMargin));
}

// Near and far planes around what is visible: precision for a depth buffer far or near.
function updateClipPlanes() {
  const extent = settings.circling ? ringRadius() + model.sphere.radius : model.sphere.radius;
  const d = camera.position.distanceTo(model.sphere.center);
  camera.near = Math.max(1e-3 * model.sphere.radius, (d - extent) * 0.5);
  camera.far = d + 2 * extent;
  camera.updateProjectionMatrix();
}

// The rule's P: 0 with LOD off, which only the input meets (the speed-up's reference frame rate).
const livePixels = () => (settings.lodOff ? 0 : settings.pixels);
const hudView = () => ({ ...view, fovDegrees: camera.fov, pixels: livePixels() });

function tick(now) {
  if (!model) return;
  if (lastNow !== null && settings.animate && settings.circling) time += (now - lastNow) / 1000;
  lastNow = now;
  placeInstances();
  updateClipPlanes();
  scene.updateMatrixWorld();
  frustum.setFromProjectionMatrix(frustumMatrix.multiplyMatrices(camera.projectionMatrix, camera.matrixWorldInverse));
  stats.drawn = stats.inView = 0;
  for (const inst of instances) {
    const c = updateInstance(inst, camera, frustum, view.cssHeight, livePixels());
    stats.drawn += c.triangles;
    stats.inView += c.inView;
  }
  stats.full = instances.length * model.parts.reduce((s, p) => s + p.levels[0].triangles, 0);
  renderer.render(scene, camera);
  ++stats.frames;
  frameTimes.push(now);
  while (frameTimes.length > 2 && now - frameTimes[0] > 1000) frameTimes.shift();
  const span = frameTimes[frameTimes.length - 1] - frameTimes[0];
  stats.fps = span > 0 ? ((frameTimes.length - 1) * 1000) / span : 0;
  if (now - lastHud >= kHudIntervalMs) {
    lastHud = now;
    updateHud(model, instances, stats, hudView());
  }
}

function snapshot() {
  return {
    ready: true,
    model: model.name,
    loads,
    pixels: settings.pixels,
    lodOff: settings.lodOff,
    look: settings.look,
    wireframe: settings.look === "wire",
    circling: settings.circling,
    instances: instances.length,
    distance: camera.position.distanceTo(controls.target),
    camera: camera.position.toArray(),
    target: controls.target.toArray(),
    fovDegrees: camera.fov,
    sceneRadius: model.sphere.radius,
    view: { ...view },
    heightPixels: view.cssHeight,
    fps: stats.fps,
    frames: stats.frames,
    now: performance.now(),
    triangles: { drawn: stats.drawn, full: stats.full, inView: stats.inView },
    levels: instances[0].switches.map((s) => s.current),
    allLevels: instances.map((inst) => inst.switches.map((s) => s.current)),
    visibleTriangles: visibleTriangles(instances[0]),
    parts: model.parts.map((p, i) => ({ name: p.name, triangles: p.levels.map((l) => l.triangles),
                                        bounds: p.levels.map((l) => l.bound), radius: p.radius,
                                        distance: instances[0].switches[i].distance })),
  };
}

// Each setter applies at once, renders one frame and returns the state, so a test needs no waits.
function applyAndRender() {
  tick(performance.now());
  lastHud = -Infinity;
  updateHud(model, instances, stats, hudView());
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

function setLookMode(look) {
  settings.look = look;
  $("wireframe").checked = look === "wire";
  // The mask (silhouette test) is white on black; the other looks on the page's background.
  scene.background.set(look === "mask" ? 0x000000 : kBackground);
  for (const inst of instances) setLook(inst, look);
}

// A model's bytes → the scene. The previous model stays when the new one cannot be read.
async function showModel(name, bytes) {
  $("status").className = "";
  $("status").textContent = `loading ${name}…`;
  let parts;
  try {
    parts = await partsFromGlb(await bytes());
    if (!parts.length) throw new Error("the scene has no parts");
  } catch (e) {
    $("status").textContent = `cannot load ${name}: ${e.message ?? e}`;
    $("status").className = "error";
    window.viewerState.error = `${name}: ${e.message ?? e}`;
    console.error("viewer:", name, e);
    return;
  }
  if (model) disposeParts(model.parts);
  model = { name, parts, sphere: sceneSphere(parts), box: sceneBox(parts) };
  ++loads;
  $("file").textContent = name;
  document.title = `${name} · boundlod viewer`;
  const levels = parts.reduce((s, p) => s + p.levels.length, 0);
  $("status").textContent = `${parts.length} part${parts.length > 1 ? "s" : ""}, ${levels} levels` +
    (parts.every((p) => p.hasBounds) ? "" : " (no boundlod bounds in some parts: they stay at level 0)");
  $("plot-part").innerHTML = parts.map((p, i) => `<option value="${i}">${text(p.name)}</option>`).join("");
  $("reset-view").disabled = false;
  rebuildInstances();
  frameAll();
  window.viewerState = testHook();
  applyAndRender();
}

async function fetchBytes(url) {
  const response = await fetch(url);
  if (!response.ok) throw new Error(`HTTP ${response.status}`);
  return response.arrayBuffer();
}

function wireControls() {
  $("pixels").addEventListener("input", (e) => setPixels(e.target.value));
  $("wireframe").addEventListener("change", (e) => setLookMode(e.target.checked ? "wire" : "solid"));
  $("circling").addEventListener("change", (e) => model && setCircling(e.target.checked));
  $("lod-off").addEventListener("change", (e) => (settings.lodOff = e.target.checked));
  $("instances").addEventListener("input", (e) => model && settings.circling && setCircling(true, Number(e.target.value)));
  $("reset-view").addEventListener("click", () => model && frameAll());
  new ResizeObserver(resize).observe(renderer.domElement);
  window.addEventListener("resize", resize);  // a new pixel ratio (zoom, another screen)
}

function testHook() {
  return {
    ready: true,
    error: null,
    snapshot,
    setCameraDistance: (d) => (setCameraDistance(d), applyAndRender()),
    setPixels: (p) => (setPixels(p), applyAndRender()),
    setWireframe: (on) => (setLookMode(on ? "wire" : "solid"), applyAndRender()),
    setMask: (on) => (setLookMode(on ? "mask" : "solid"), applyAndRender()),
    setCircling: (on, n) => (setCircling(on, n), applyAndRender()),
    setAnimate: (on) => ((settings.animate = Boolean(on)), applyAndRender()),
    setLodOff: (on) => ((settings.lodOff = $("lod-off").checked = Boolean(on)), applyAndRender()),
    frameAll: () => (frameAll(), applyAndRender()),
  };
}

// "models/bunny%20v2.glb" → "bunny v2.glb", the name shown when the URL does not give one.
function lastSegment(url) {
  const segment = new URL(url, location.href).pathname.split("/").pop() || url;
  try {
    return decodeURIComponent(segment);
  } catch {
    return segment;  // a malformed escape: shown as written
  }
}

function start() {
  window.viewerState = { ready: false, error: null };
  resize();
  wireControls();
  wireFileInputs((file) => showModel(file.name, () => file.arrayBuffer()));
  renderer.setAnimationLoop(tick);
  const params = new URLSearchParams(location.search);
  const url = params.get("model");
  if (!url) {
    $("status").textContent = "no model: open a GLB made by `boundlod lod`, or drop one on the page";
    return;
  }
  showModel(params.get("name") || lastSegment(url), () => fetchBytes(url));
}

start();
