// Shared by the viewer's node tests and tools: a generated multi-part input, `boundlod lod` and
// `boundlod view` run as child processes, and headless chromium through playwright-core.
import { spawn, spawnSync } from "node:child_process";
import http from "node:http";
import fs from "node:fs";
import os from "node:os";
import path from "node:path";
import { createRequire } from "node:module";

// Arguments "--name value" into {name: value}.
export function parseArgs(argv) {
  const out = {};
  for (let i = 0; i < argv.length; i += 2) {
    if (!argv[i].startsWith("--") || i + 1 >= argv.length) throw new Error(`bad argument ${argv[i]}`);
    out[argv[i].slice(2)] = argv[i + 1];
  }
  return out;
}

export const tempDir = () => fs.mkdtempSync(path.join(os.tmpdir(), "boundlod-viewer-"));

// The paper's test shape in small (a wrinkled torus), a sphere and a long box-like capsule as
// three OBJ groups: three parts of different sizes at different places, so they switch at
// different distances. Closed manifold meshes, no duplicate vertices.
function torus(n, m, R, r, at) {
  const v = [], f = [];
  for (let i = 0; i < n; ++i)
    for (let j = 0; j < m; ++j) {
      const u = (2 * Math.PI * i) / n, w = (2 * Math.PI * j) / m;
      const rr = r * (1 + 0.08 * Math.sin(7 * u) * Math.sin(5 * w));
      v.push([at[0] + (R + rr * Math.cos(w)) * Math.cos(u), at[1] + rr * Math.sin(w), at[2] + (R + rr * Math.cos(w)) * Math.sin(u)]);
    }
  const id = (i, j) => ((i + n) % n) * m + ((j + m) % m);
  for (let i = 0; i < n; ++i)
    for (let j = 0; j < m; ++j) {
      f.push([id(i, j), id(i, j + 1), id(i + 1, j + 1)]);
      f.push([id(i, j), id(i + 1, j + 1), id(i + 1, j)]);
    }
  return { v, f };
}

export function sphere(n, m, radius, stretch, at) {
  const v = [[at[0], at[1] + radius, at[2]]], f = [];
  for (let j = 1; j < m; ++j)
    for (let i = 0; i < n; ++i) {
      const t = (Math.PI * j) / m, p = (2 * Math.PI * i) / n;
      const bump = 1 + 0.05 * Math.sin(6 * p) * Math.sin(4 * t);
      v.push([at[0] + stretch * radius * bump * Math.sin(t) * Math.cos(p), at[1] + radius * bump * Math.cos(t),
              at[2] + radius * bump * Math.sin(t) * Math.sin(p)]);
    }
  v.push([at[0], at[1] - radius, at[2]]);
  const ring = (j, i) => 1 + (j - 1) * n + ((i + n) % n);
  const last = v.length - 1;
  for (let i = 0; i < n; ++i) {
    f.push([0, ring(1, i + 1), ring(1, i)]);
    f.push([last, ring(m - 1, i), ring(m - 1, i + 1)]);
    for (let j = 1; j < m - 1; ++j) {
      f.push([ring(j, i), ring(j, i + 1), ring(j + 1, i + 1)]);
      f.push([ring(j, i), ring(j + 1, i + 1), ring(j + 1, i)]);
    }
  }
  return { v, f };
}

export function writeMultiPartObj(file) {
  return writePartsObj(file, [
    ["torus", torus(48, 24, 1, 0.35, [0, 0, 0])],
    ["ball", sphere(40, 20, 0.55, 1, [2.4, 0.2, 0])],
    ["capsule", sphere(32, 16, 0.3, 3, [-0.6, 1.2, 0.4])],
  ]);
}

// [[name, {v, f}], …] as OBJ groups; returns the triangle count.
export function writePartsObj(file, parts) {
  const lines = [];
  let base = 1;
  for (const [name, mesh] of parts) {
    lines.push(`o ${name}`);
    for (const p of mesh.v) lines.push(`v ${p.map((x) => x.toFixed(6)).join(" ")}`);
    for (const t of mesh.f) lines.push(`f ${t.map((k) => k + base).join(" ")}`);
    base += mesh.v.length;
  }
  fs.writeFileSync(file, lines.join("\n") + "\n");
  return parts.reduce((s, [, m]) => s + m.f.length, 0);
}

export function runLod(cli, input, output, extra = []) {
  const r = spawnSync(cli, ["lod", input, "-o", output, "--quiet", ...extra], { encoding: "utf8" });
  if (r.status !== 0) throw new Error(`boundlod lod failed (${r.status}): ${r.stderr}`);
}

// Starts `boundlod view FILE --port 0` and resolves with {url, port, proc, output} once it has
// printed its URL.
export function startView(cli, file, env = process.env) {
  const proc = spawn(cli, ["view", file, "--port", "0"], { env, stdio: ["ignore", "pipe", "pipe"] });
  // The server runs until killed: never leave it behind, whatever way the test ends.
  process.on("exit", () => proc.kill());
  let output = "";
  return new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error(`no URL from boundlod view:\n${output}`)), 20000);
    const onData = (d) => {
      output += d;
      const m = output.match(/http:\/\/127\.0\.0\.1:(\d+)\/\?model=\S+/);
      if (m) {
        clearTimeout(timer);
        resolve({ url: m[0], port: Number(m[1]), proc, output: () => output });
      }
    };
    proc.stdout.on("data", onData);
    proc.stderr.on("data", (d) => (output += d));
    proc.on("exit", (code) => {
      clearTimeout(timer);
      reject(new Error(`boundlod view exited with ${code}:\n${output}`));
    });
  });
}

// Debian's chromium (scripts/setup installs it). A missing browser is a failure, never a skip:
// the test is what checks that the page works in one.
export const kChromium = process.env.BOUNDLOD_CHROMIUM ?? "/usr/bin/chromium";

// WebGL without a GPU: ANGLE on SwiftShader, Chromium's software Vulkan/GL implementation.
export const kChromiumArgs = ["--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
                              "--ignore-gpu-blocklist"];

export async function launchChromium(web) {
  if (!fs.existsSync(kChromium)) throw new Error(`${kChromium} not found: run scripts/setup (it installs Debian's chromium)`);
  const require = createRequire(path.resolve(web, "package.json"));
  const { chromium } = require("playwright-core");
  return chromium.launch({ executablePath: kChromium, headless: true, args: kChromiumArgs });
}

// Pixels of a PNG screenshot (inside `clip`) that differ from the background colour, counted in
// the page itself (the browser decodes the PNG).
export async function countForegroundPixels(page, png, background) {
  return page.evaluate(
    async ({ b64, bg }) => {
      const bytes = Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
      const bitmap = await createImageBitmap(new Blob([bytes], { type: "image/png" }));
      const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
      const ctx = canvas.getContext("2d");
      ctx.drawImage(bitmap, 0, 0);
      const data = ctx.getImageData(0, 0, bitmap.width, bitmap.height).data;
      let n = 0;
      for (let i = 0; i < data.length; i += 4)
        if (Math.abs(data[i] - bg[0]) + Math.abs(data[i + 1] - bg[1]) + Math.abs(data[i + 2] - bg[2]) > 24) ++n;
      return { foreground: n, total: bitmap.width * bitmap.height };
    },
    { b64: png.toString("base64"), bg: background },
  );
}

// Everything the page logs that a user's console would show as a problem: errors and warnings,
// uncaught exceptions, failed requests and HTTP errors. `expected` (regular expressions) are
// messages a test provokes on purpose; each must then appear.
export function watchPage(page, problems = []) {
  page.on("console", (m) => ["error", "warning"].includes(m.type()) && problems.push(`console ${m.type()}: ${m.text()}`));
  page.on("pageerror", (e) => problems.push(`page error: ${e.message}`));
  page.on("requestfailed", (r) => problems.push(`request failed: ${r.url()}`));
  page.on("response", (r) => r.status() >= 400 && problems.push(`HTTP ${r.status()}: ${r.url()}`));
  return problems;
}

// The JSON chunk of a GLB, read here without three.js (the tests' independent view of the file).
export function readGlbJson(file) {
  const b = fs.readFileSync(file);
  if (b.toString("latin1", 0, 4) !== "glTF") throw new Error(`${file}: not a GLB`);
  const length = b.readUInt32LE(12);
  if (b.toString("latin1", 16, 20) !== "JSON") throw new Error(`${file}: first chunk is not JSON`);
  return JSON.parse(b.toString("utf8", 20, 20 + length));
}

// Per part of a GLB from `boundlod lod` (identity node matrices): its name, bounding sphere and
// the levels' bounds, triangle counts and bounds relative to the diagonal, from the extras.
export function lodPartsOfGlb(file) {
  const json = readGlbJson(file);
  return json.scenes[json.scene ?? 0].nodes.map((n) => {
    const node = json.nodes[n];
    if (node.matrix) throw new Error(`${file}: node ${n} has a matrix (the tests' models have none)`);
    const levels = [n, ...(node.extensions?.MSFT_lod?.ids ?? [])].map((i) => json.nodes[i].extras);
    return {
      name: node.name.replace(/_lod0$/, ""),
      center: node.extras.sphere_center,
      radius: node.extras.sphere_radius,
      levels: levels.map((x) => ({ bound: x.bound, triangles: x.triangles, boundRelative: x.bound_relative,
                                   vanished: x.vanished === true })),
    };
  });
}

// A plain static server rooted at web/, as any other would be, serving only what the page needs
// (the page, three.js's build/ and examples/jsm/): the viewer without `boundlod view`. `extra`
// maps more URL prefixes to directories ({"/models/": dir}).
export function serveWebDir(web, extra = {}) {
  const roots = { "/viewer/": path.join(web, "viewer"), "/node_modules/three/build/": path.join(web, "node_modules/three/build"),
                  "/node_modules/three/examples/jsm/": path.join(web, "node_modules/three/examples/jsm"), ...extra };
  const types = { ".html": "text/html", ".js": "text/javascript", ".css": "text/css", ".glb": "model/gltf-binary" };
  const server = http.createServer((req, res) => {
    let p = decodeURIComponent(new URL(req.url, "http://x").pathname);
    if (p.endsWith("/")) p += "index.html";
    const prefix = Object.keys(roots).find((r) => p.startsWith(r));
    const file = prefix && path.join(roots[prefix], p.slice(prefix.length));
    if (!file || p.includes("..") || !fs.existsSync(file)) {
      res.writeHead(404).end();
      return;
    }
    res.writeHead(200, { "Content-Type": types[path.extname(file)] ?? "application/octet-stream" });
    res.end(fs.readFileSync(file));
  });
  return new Promise((resolve) => server.listen(0, "127.0.0.1", () => resolve({ server, port: server.address().port })));
}

// A PNG screenshot as a mask (1 byte per pixel: 1 where any channel is above `threshold`),
// decoded by the browser.
export async function maskOfPng(page, png, threshold = 127) {
  const { b64, width, height } = await page.evaluate(
    async ({ data, t }) => {
      const bytes = Uint8Array.from(atob(data), (c) => c.charCodeAt(0));
      const bitmap = await createImageBitmap(new Blob([bytes], { type: "image/png" }));
      const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
      const ctx = canvas.getContext("2d");
      ctx.drawImage(bitmap, 0, 0);
      const px = ctx.getImageData(0, 0, bitmap.width, bitmap.height).data;
      const mask = new Uint8Array(px.length / 4);
      for (let i = 0; i < mask.length; ++i) mask[i] = px[4 * i] > t || px[4 * i + 1] > t || px[4 * i + 2] > t ? 1 : 0;
      let s = "";
      for (let i = 0; i < mask.length; i += 0x8000) s += String.fromCharCode(...mask.subarray(i, i + 0x8000));
      return { b64: btoa(s), width: bitmap.width, height: bitmap.height };
    },
    { data: png.toString("base64"), t: threshold },
  );
  return { width, height, data: new Uint8Array(Buffer.from(b64, "base64")) };
}
