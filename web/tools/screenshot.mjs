// A picture of the viewer for the docs (docs/images/viewer.png): the folder `fae view` wrote,
// opened in headless Chromium at 1280 x 720, paused at frame FRAME, the difference view on.
// Usage: node screenshot.mjs VIEW_DIR FRAME OUT.png
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import { chromium } from 'playwright-core';

const [viewDir, frameArg, out] = process.argv.slice(2);
if (!out) {
  console.error('usage: node screenshot.mjs VIEW_DIR FRAME OUT.png');
  process.exit(2);
}
const browser = await chromium.launch({
  executablePath: process.env.FAE_CHROMIUM || '/usr/bin/chromium',
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist'],
});
try {
  const page = await browser.newPage({ viewport: { width: 1280, height: 720 } });
  await page.goto(pathToFileURL(path.resolve(viewDir, 'index.html')).href + '?autoplay=0&aa=1');
  await page.waitForFunction(() => window.fae && window.fae.ready, null, { timeout: 60000 });
  await page.evaluate(() => window.fae.ready);
  await page.evaluate((frame) => {
    window.fae.pause();
    window.fae.setTime(window.fae.frameTime(frame));
    window.fae.setDifference(true);
  }, Number(frameArg));
  await page.waitForTimeout(1000);
  await page.screenshot({ path: out });
} finally {
  await browser.close();
}
