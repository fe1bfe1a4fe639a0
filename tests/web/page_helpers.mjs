// page_helpers.mjs — what the browser tests share: Debian's chromium under puppeteer-core, waiting for
// the explorer to go idle, the widget rectangles it writes (its --layout-file), and the canvas's pixels.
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

// The explorer's canvas as it shows now: { width, height, data }, data its RGBA bytes (a Buffer, rows
// from the top), read through a 2D canvas in the page and handed over as base64.
export async function canvasRgba(page) {
  const { width, height, base64 } = await page.evaluate(() => {
    const canvas = document.getElementById('canvas');
    const c = document.createElement('canvas');
    c.width = canvas.width; c.height = canvas.height;
    const g = c.getContext('2d');
    g.drawImage(canvas, 0, 0);
    const data = g.getImageData(0, 0, c.width, c.height).data;
    let binary = '';
    for (let i = 0; i < data.length; i += 0x8000) binary += String.fromCharCode.apply(null, data.subarray(i, i + 0x8000));
    return { width: c.width, height: c.height, base64: btoa(binary) };
  });
  return { width, height, data: Buffer.from(base64, 'base64') };
}
