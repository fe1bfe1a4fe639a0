// compare_png.mjs A.png B.png — the two pictures within web_test.mjs's bound (2/255 on 99.9 % of the
// pixels), decoded in headless Chromium; prints the figures and exits non-zero outside the bound.
import puppeteer from 'puppeteer-core';
import fs from 'node:fs';

const [a, b] = process.argv.slice(2).map((f) => 'data:image/png;base64,' + fs.readFileSync(f).toString('base64'));
const browser = await puppeteer.launch({ executablePath: process.env.CHROMIUM || '/usr/lib/chromium/chromium',
                                         headless: true, args: ['--no-sandbox'] });
const page = await browser.newPage();
const result = await page.evaluate(async (a, b) => {
  const read = async (src) => {
    const image = new Image();
    image.src = src;
    await image.decode();
    const c = document.createElement('canvas');
    c.width = image.width; c.height = image.height;
    const g = c.getContext('2d');
    g.drawImage(image, 0, 0);
    return { w: image.width, h: image.height, d: g.getImageData(0, 0, image.width, image.height).data };
  };
  const x = await read(a), y = await read(b);
  if (x.w !== y.w || x.h !== y.h) return { error: `${x.w}x${x.h} against ${y.w}x${y.h}` };
  let within = 0, worst = 0;
  for (let i = 0; i < x.w * x.h; ++i) {
    let d = 0;
    for (let c = 0; c < 3; ++c) d = Math.max(d, Math.abs(x.d[4 * i + c] - y.d[4 * i + c]));
    worst = Math.max(worst, d);
    if (d <= 2) within += 1;
  }
  return { fraction: within / (x.w * x.h), worst };
}, a, b);
await browser.close();
if (result.error) { console.log(`FAIL round trip: ${result.error}`); process.exit(1); }
const ok = result.fraction >= 0.999;
console.log(`${ok ? 'ok  ' : 'FAIL'} round trip: the downloaded preset on the desktop against the page: ` +
            `${(100 * result.fraction).toFixed(3)}% of pixels within 2/255, largest difference ${result.worst}/255`);
process.exit(ok ? 0 : 1);
