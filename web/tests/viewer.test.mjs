// The viewer in a real browser (docs/viewer.md): Debian's chromium, headless, driven by
// playwright-core. Run by ctest through framework/cli/tests/viewer_browser_test.sh, which writes
// the viewer folder (`fae view`, two weightings) and FAE's own picture of frame N (`fae decode`).
// Checks: the page loads with no console error; frame N as the page draws it covers the same
// pixels as FAE's picture (silhouette overlap, intersection over union, >= 0.98); moving a slider
// moves the mesh; the page's CPU skinning is three.js's; the two rigs play in sync; the
// difference view colours by a non-zero distance.
// Prints a JSON line of what it measured, the page's frame rate among it (not asserted).
// Usage: node viewer.test.mjs VIEW_DIR FAE_FRAME_PNG FRAME WIDTH HEIGHT
import { readFile } from 'node:fs/promises';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import { chromium } from 'playwright-core';

const [viewDir, faePng, frameArg, widthArg, heightArg] = process.argv.slice(2);
if (!heightArg) {
  console.error('usage: node viewer.test.mjs VIEW_DIR FAE_FRAME_PNG FRAME WIDTH HEIGHT');
  process.exit(2);
}
const frame = Number(frameArg), width = Number(widthArg), height = Number(heightArg);
const failures = [];
const check = (ok, what) => {
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
  if (!ok) failures.push(what);
};

const browser = await chromium.launch({
  executablePath: process.env.FAE_CHROMIUM || '/usr/bin/chromium',
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist'],
});
const measured = {};
try {
  const page = await browser.newPage({ viewport: { width: 1280, height: 720 } });
  const errors = [];
  page.on('console', (m) => {
    if (m.type() === 'error') errors.push(m.text());
  });
  page.on('pageerror', (e) => errors.push(e.message));
  const url = pathToFileURL(path.resolve(viewDir, 'index.html')).href + '?autoplay=0';
  await page.goto(url, { waitUntil: 'domcontentloaded' });
  await page.waitForFunction(() => window.fae && window.fae.ready, null, { timeout: 60000 });
  await page.evaluate(() => window.fae.ready);
  await page.waitForTimeout(300);
  const rigs = await page.evaluate(() => window.fae.rigs());
  check(rigs.length === 2, `two rigs loaded (${rigs.join(', ')})`);

  // Frame N as the page draws it, against FAE's picture of the same frame.
  const faeData = 'data:image/png;base64,' + (await readFile(faePng)).toString('base64');
  const overlap = await page.evaluate(
    async ({ frame, width, height, faeData }) => {
      window.fae.pause();
      window.fae.setTime(window.fae.frameTime(frame));
      const pageData = window.fae.renderAlone(0, width, height);
      const pixels = async (src) => {
        const img = new Image();
        img.src = src;
        await img.decode();
        const c = document.createElement('canvas');
        c.width = width;
        c.height = height;
        const g = c.getContext('2d');
        g.drawImage(img, 0, 0, width, height);
        return g.getImageData(0, 0, width, height).data;
      };
      const a = await pixels(faeData), b = await pixels(pageData);
      // FAE's background is (0.13, 0.14, 0.16); the page draws this one on black.
      const faeBg = [33, 36, 41];
      let both = 0, either = 0, inA = 0, inB = 0;
      for (let i = 0; i < a.length; i += 4) {
        const ma = Math.abs(a[i] - faeBg[0]) + Math.abs(a[i + 1] - faeBg[1]) + Math.abs(a[i + 2] - faeBg[2]) > 24;
        const mb = b[i] + b[i + 1] + b[i + 2] > 24;
        both += ma && mb;
        either += ma || mb;
        inA += ma;
        inB += mb;
      }
      return { iou: both / either, fae_pixels: inA, page_pixels: inB };
    },
    { frame, width, height, faeData },
  );
  measured.silhouette = overlap;
  check(overlap.iou >= 0.98, `frame ${frame}: silhouette overlap ${overlap.iou.toFixed(4)} >= 0.98 ` +
    `(FAE ${overlap.fae_pixels} px, page ${overlap.page_pixels} px)`);

  // A slider poses the rigs: open_jaw to its high end moves the chin.
  const moved = await page.evaluate(() => {
    const input = document.querySelector('#sliders input[data-fap="3"]');
    const before = [];
    const n = window.fae.vertexCount(0);
    for (let i = 0; i < n; i += 7) before.push(window.fae.vertex(0, i));
    input.value = input.max;
    input.dispatchEvent(new Event('input'));
    let count = 0, most = 0;
    for (let i = 0, k = 0; i < n; i += 7, ++k) {
      const p = window.fae.vertex(0, i), q = before[k];
      const d = Math.hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
      most = Math.max(most, d);
      count += d > 1e-6;
    }
    return { count, most, value: Number(input.value), head_height: window.FAE_DATA.head_height };
  });
  measured.slider = moved;
  check(moved.count > 20 && moved.most > 0.02 * moved.head_height,
    `open_jaw slider at ${moved.value}: ${moved.count} sampled vertices moved, the most by ` +
    `${(moved.most / moved.head_height).toFixed(3)} head heights`);
  // The page's skinning (on the CPU) is three.js's: head, jaw and eyes turned by the sliders.
  const skinning = await page.evaluate(() => {
    for (const f of [3, 23, 48, 49, 50]) {
      const input = document.querySelector(`#sliders input[data-fap="${f}"]`);
      input.value = input.max;
      input.dispatchEvent(new Event('input'));
    }
    return window.fae.skinningError(0) / window.FAE_DATA.head_height;
  });
  measured.skinning_error_head_heights = skinning;
  check(skinning < 1e-5, `CPU skinning against three.js's SkinnedMesh: largest distance ${skinning.toExponential(2)} head heights < 1e-5`);
  await page.click('#reset');

  // Playing: both rigs at the same time, and time advanced.
  await page.evaluate(() => window.fae.setTime(0));
  await page.evaluate(() => window.fae.play());
  const start = await page.evaluate(() => performance.now());
  const frames0 = await page.evaluate(() => window.fae.state.drawn);
  await page.waitForTimeout(3000);
  const sync = await page.evaluate(
    ({ start, frames0 }) => {
      window.fae.pause();
      const seconds = (performance.now() - start) / 1000;
      return { times: window.fae.times(), time: window.fae.state.time, fps: (window.fae.state.drawn - frames0) / seconds };
    },
    { start, frames0 },
  );
  measured.play = sync;
  check(sync.times.length === 2 && sync.times[0] > 0 && sync.times[0] === sync.times[1] &&
    Math.abs(sync.times[0] - sync.time) < 1e-6, `two rigs in sync while playing: ${sync.times.join(', ')} s`);

  // The difference view: the two weightings differ somewhere at frame N.
  await page.evaluate((frame) => {
    window.fae.setTime(window.fae.frameTime(frame));
    window.fae.setDifference(true);
  }, frame);
  await page.waitForTimeout(500);
  const diff = await page.evaluate(() => window.fae.state.lastDifference / window.FAE_DATA.head_height);
  measured.difference_head_heights = diff;
  check(diff > 0, `difference view: largest distance between the strategies ${diff.toExponential(2)} head heights`);
  await page.screenshot({ path: path.join(viewDir, 'screenshot.png') });

  check(errors.length === 0, `no console error${errors.length ? ': ' + errors.join(' | ') : ''}`);
} finally {
  await browser.close();
}
console.log(JSON.stringify(measured));
process.exit(failures.length ? 1 : 0);
