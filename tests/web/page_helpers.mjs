// page_helpers.mjs — what the browser tests share: Debian's chromium under puppeteer-core, waiting for
// the explorer to go idle, and the widget rectangles it writes (its --layout-file).
import puppeteer from 'puppeteer-core';

// Headless Chromium with WebGL2 on SwiftShader (docs/web.md). `args` adds to the common flags.
export function launchBrowser(args = []) {
  return puppeteer.launch({
    executablePath: process.env.CHROMIUM || '/usr/lib/chromium/chromium',
    headless: true,
    args: ['--no-sandbox', '--use-gl=angle', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
           '--hide-scrollbars', ...args],
  });
}

// Waits until the explorer has drawn its first frames and gone idle: no new frame for 400 ms of the
// page's own clock (it draws only while something changes).
export async function settle(page) {
  await page.waitForFunction(() => window.shadelabPage && shadelabPage.framesDrawn >= 3, { timeout: 60000 });
  await page.waitForFunction(() => {
    const now = performance.now();
    const s = window.__settle || (window.__settle = { frames: -1, since: now });
    if (s.frames !== shadelabPage.framesDrawn) { s.frames = shadelabPage.framesDrawn; s.since = now; }
    return now - s.since > 400;
  }, { timeout: 60000, polling: 50 });
}

// The layout file's lines by name: widget rectangles [x, y, w, h] in window units (canvas pixels),
// and single values (text_height) as [value].
export async function layout(page) {
  const text = await page.evaluate(() => new TextDecoder().decode(Module.FS.readFile('/tmp/shadelab-layout.txt')));
  const rects = {};
  for (const line of text.split('\n')) {
    const parts = line.trim().split(/\s+/);
    if (parts.length >= 2) rects[parts[0]] = parts.slice(1).map(Number);
  }
  return rects;
}
