// The viewer on a scene whose small parts vanish (issue 26): a ball with four studs on its
// surface, each stud a part of its own → `boundlod lod` → GLB whose studs end in a level without a
// mesh → `boundlod view` in headless chromium. Far away the studs' vanished level is chosen and
// nothing of them is in the scene graph's visible meshes while the ball still draws; near, they
// are back; the HUD's numbers match the rule evaluated here from the file; nothing is logged as
// an error or a warning (a level with no triangles must not reach the log-scale plot).
// Usage: node viewer_vanish_test.mjs --cli BOUNDLOD --web WEB_DIR
import assert from "node:assert/strict";
import fs from "node:fs";
import path from "node:path";
import test from "node:test";

import { countForegroundPixels, launchChromium, lodPartsOfGlb, parseArgs, readGlbJson, runLod, sphere, startView,
         tempDir, watchPage, writePartsObj } from "./harness.mjs";
import { checkHud, loadRule } from "./rule_check.mjs";

const args = parseArgs(process.argv.slice(2));
const kBackground = [0x1e, 0x22, 0x28];  // main.js kBackground

const dir = tempDir();
const glb = path.join(dir, "studs.glb");
// Studs centred on the ball's surface: each within its own radius of the ball.
const studs = [[1, 0, 0], [0, 1, 0], [0, 0, 1], [-0.6, 0, 0.8]].map((at, k) => [`stud${k}`, sphere(12, 6, 0.03, 1, at)]);
writePartsObj(path.join(dir, "studs.obj"), [["ball", sphere(40, 20, 1, 1, [0, 0, 0])], ...studs]);
runLod(args.cli, path.join(dir, "studs.obj"), glb);
const glbParts = lodPartsOfGlb(glb);
const rule = await loadRule(args.web);
const browser = await launchChromium(args.web);
const server = await startView(args.cli, glb, { ...process.env, BOUNDLOD_WEB_DIR: args.web });
const page = await browser.newPage({ viewport: { width: 900, height: 600 } });
const problems = watchPage(page);
test.after(async () => {
  await browser.close();
  server.proc.kill();
  fs.rmSync(dir, { recursive: true, force: true });
});
const state = (fn, ...a) => page.evaluate(({ fn, a }) => window.viewerState[fn](...a), { fn, a });
const vanishedLevel = (p) => p.levels.findIndex((l) => l.vanished);

test("the GLB: every stud's chain ends in a vanished level, a node without a mesh", () => {
  const json = readGlbJson(glb);
  const vanished = glbParts.filter((p) => vanishedLevel(p) >= 0);
  assert.deepEqual(vanished.map((p) => p.name).sort(), studs.map(([name]) => name));
  for (const p of vanished) {
    const i = vanishedLevel(p);
    assert.equal(i, p.levels.length - 1, `${p.name}: the vanished level is the last`);
    assert.equal(p.levels[i].triangles, 0);
    assert.ok(p.levels[i].bound >= p.levels[i - 1].bound, `${p.name}: bounds never fall`);
    const root = json.scenes[0].nodes.find((n) => json.nodes[n].name === `${p.name}_lod0`);
    const node = json.nodes[json.nodes[root].extensions.MSFT_lod.ids[i - 1]];
    assert.equal(node.mesh, undefined, `${p.name}: the vanished level's node has no mesh`);
  }
});

test("far away the studs draw nothing and the ball still draws; near, they are back", async () => {
  await page.goto(server.url, { timeout: 120000 });
  await page.waitForFunction(() => window.viewerState?.ready || window.viewerState?.error, null, { timeout: 60000 });
  assert.equal(await page.evaluate(() => window.viewerState.error), null);
  await state("setAnimate", false);
  const near = await state("frameAll");
  const names = near.parts.map((p) => p.name);
  assert.equal(names.length, 5);
  const ball = names.indexOf("ball");
  near.visibleTriangles.forEach((t, i) => assert.ok(t > 0, `${names[i]} draws near`));

  // Far enough for every stud's vanished level by the rule (its switch distance, plus the offset
  // of the stud from the orbit's centre).
  const box = await page.locator("#view").boundingBox();
  let distance = 0;
  for (const p of glbParts) {
    const i = vanishedLevel(p);
    if (i < 0) continue;
    const view = { radius: p.radius, heightPixels: box.height, fovDegrees: near.fovDegrees, pixels: near.pixels };
    distance = Math.max(distance, rule.switchDistance(p.levels[i].bound, view) + Math.hypot(...p.center) + 1);
  }
  const far = await state("setCameraDistance", distance);
  for (let i = 0; i < names.length; ++i) {
    const p = glbParts.find((g) => g.name === names[i]);
    if (i === ball) {
      assert.ok(far.visibleTriangles[i] > 0, "the ball draws");
      assert.equal(far.visibleTriangles[i], p.levels[far.levels[i]].triangles, "the ball draws its level's triangles");
      continue;
    }
    assert.equal(far.levels[i], vanishedLevel(p), `${names[i]}: the vanished level is chosen`);
    assert.equal(far.visibleTriangles[i], 0, `${names[i]}: nothing drawn for it`);
  }
  assert.equal(far.triangles.drawn, far.visibleTriangles[ball]);
  await checkHud(page, rule, glbParts, { pixels: far.pixels });
  assert.match(await page.textContent(`.part[data-part="${names.indexOf("stud0")}"] .part-head`),
               /vanished onto the other parts/);
  // Wireframe over a level with no mesh, and the plot of a vanished stud.
  await state("setWireframe", true);
  await page.selectOption("#plot-part", String(names.indexOf("stud0")));
  await state("setWireframe", false);
  const px = await countForegroundPixels(page, await page.screenshot({ clip: box }), kBackground);
  assert.ok(px.foreground > 0, "the ball is still on screen");

  const back = await state("setCameraDistance", near.distance);
  assert.deepEqual(back.levels, near.levels);
  back.visibleTriangles.forEach((t, i) => assert.ok(t > 0, `${names[i]} draws again`));
});

test("nothing was logged as an error or a warning", () => {
  assert.deepEqual(problems, []);
});
