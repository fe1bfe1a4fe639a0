// bench.mjs SITE_URL — the page's budgets in headless Chromium (docs/web.md), measured, not asserted:
//   first frame: navigation start to the explorer's first drawn frame (performance.now() then);
//   frame time:  the default scene at 1280x720 with the panel, while the mouse moves over the
//                viewport (each move asks for frames), frames drawn over the time taken.
import { launchBrowser } from './page_helpers.mjs';

const site = process.argv[2];
const browser = await launchBrowser(['--force-device-scale-factor=1', '--window-size=1280,720']);
const firsts = [];
let frameMs = 0;
for (let run = 0; run < 3; ++run) {
  const page = await browser.newPage();
  await page.setViewport({ width: 1280, height: 720 });
  // ui=1: the explorer itself (the bare address is the start page).
  await page.goto(`${site}/?ui=1`);
  await page.waitForFunction(() => window.shadelabPage && shadelabPage.framesDrawn >= 1, { polling: 'raf', timeout: 60000 });
  firsts.push(await page.evaluate(() => performance.now()));
  if (run === 2) {
    await page.waitForFunction(() => shadelabPage.framesDrawn >= 3, { timeout: 60000 });
    const start = await page.evaluate(() => [performance.now(), shadelabPage.framesDrawn]);
    for (let i = 0; i < 60; ++i) await page.mouse.move(200 + (i % 20) * 10, 300 + (i % 7) * 10);
    const end = await page.evaluate(() => [performance.now(), shadelabPage.framesDrawn]);
    frameMs = (end[0] - start[0]) / Math.max(1, end[1] - start[1]);
  }
  await page.close();
}
await browser.close();
firsts.sort((a, b) => a - b);
console.log(`first frame: ${firsts.map((t) => (t / 1000).toFixed(2)).join(' s, ')} s (median ${(firsts[1] / 1000).toFixed(2)} s)`);
console.log(`page frame: ${frameMs.toFixed(1)} ms`);
