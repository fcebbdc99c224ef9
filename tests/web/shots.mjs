// Not a test: makes the screenshots of docs/viewer/ and measures the HUD's numbers in the
// circling-instances mode (docs/viewer.md), in the same headless chromium as the browser test.
//   node tests/web/shots.mjs --cli build/release/boundlod --web web --glb FILE.glb --out docs/viewer/NAME
//        [--near 1] [--far 6] [--hud 1]
// writes NAME_near.png and NAME_far.png (wireframe, coloured by level; distances as multiples
// of the distance that frames the model) and, with --hud 1, prints the circling-mode numbers at
// P = 1 and P = 6 and with LOD off (eight instances, animated, sampled every 250 ms for 6 s).
import { launchChromium, parseArgs, startView } from "./harness.mjs";

const args = parseArgs(process.argv.slice(2));
const browser = await launchChromium(args.web);
const server = await startView(args.cli, args.glb, { ...process.env, BOUNDLOD_WEB_DIR: args.web });
const page = await browser.newPage({ viewport: { width: 1100, height: 640 } });
page.on("console", (m) => m.type() === "error" && console.log(`console error: ${m.text()}`));
await page.goto(server.url);
await page.waitForFunction(() => window.viewerState?.ready || window.viewerState?.error, null, { timeout: 120000 });
const state = (fn, ...a) => page.evaluate(({ fn, a }) => window.viewerState[fn](...a), { fn, a });

const framed = (await state("frameAll")).distance;
await state("setAnimate", false);
await state("setWireframe", true);
for (const [name, factor] of [["near", Number(args.near ?? 1)], ["far", Number(args.far ?? 6)]]) {
  const s = await state("setCameraDistance", framed * factor);
  await page.waitForTimeout(600);  // let the HUD's 4 Hz refresh show this view
  await page.screenshot({ path: `${args.out}_${name}.png` });
  console.log(`${name}: distance ${s.distance.toPrecision(4)}, levels ${s.levels}, ` +
              `${s.triangles.drawn} of ${s.triangles.full} triangles`);
}

if (args.hud === "1") {
  await state("setWireframe", false);
  for (const pixels of [0, 1, 6]) {
    await state("setLodOff", pixels === 0);
    await state("setPixels", Math.max(pixels, 1));
    await state("setCircling", true, 8);
    await state("setAnimate", true);
    await page.waitForTimeout(3000);  // every level drawn once (uploaded) before timing
    const samples = [];
    for (let i = 0; i <= 40; ++i) {
      if (i) await page.waitForTimeout(250);
      samples.push(await page.evaluate(() => window.viewerState.snapshot()));
    }
    const first = samples[0], last = samples[samples.length - 1];
    const fps = ((last.frames - first.frames) * 1000) / (last.now - first.now);
    const drawn = samples.map((s) => s.triangles.drawn), hud = samples.map((s) => s.fps);
    const mean = (a) => a.reduce((x, y) => x + y, 0) / a.length;
    console.log(`circling x8, ${pixels ? `P = ${pixels}` : "LOD off"}: drawn ${Math.min(...drawn)}–${Math.max(...drawn)} (mean ` +
                `${Math.round(mean(drawn))}) of ${first.triangles.full}; in view mean ` +
                `${Math.round(mean(samples.map((s) => s.triangles.inView)))}; ${fps.toFixed(1)} fps over ` +
                `${((last.now - first.now) / 1000).toFixed(1)} s (HUD's 1 s figure ${Math.min(...hud).toFixed(1)}–` +
                `${Math.max(...hud).toFixed(1)}); levels ${JSON.stringify(first.allLevels)}`);
    await state("setAnimate", false);
    if (pixels === 0) continue;
    await state("setWireframe", true);
    await page.waitForTimeout(600);
    await page.screenshot({ path: `${args.out}_circling_p${pixels}.png` });
    await state("setWireframe", false);
  }
}
await browser.close();
server.proc.kill();
