// web_test.mjs — the web site in headless Chromium (Debian's chromium, driven by puppeteer-core):
//   node tests/web/web_test.mjs SITE_URL REFERENCE_DIR DAMAGED_LINKS
// REFERENCE_DIR holds NAME.png for every example (NAME with '/' written as '__'), rendered by the
// desktop shadelab-render --backend egl at 320x240 (tests/web/run.sh makes them). Checks:
//   - every example loads in embed mode with no console error, and its canvas equals the desktop
//     render within the bound below (SwiftShader against llvmpipe), printed per example;
//   - the example's link (NAME.link, shadelab-render --link) draws exactly the same canvas as the
//     preset does (docs/links.md);
//   - embed mode gives a canvas of exactly the asked size; a bad parameter, an unknown preset and a
//     damaged or forged link are named in the page's message over a drawn default scene;
//   - every damaged or forged link of the link reader's own test (DAMAGED_LINKS: JSON lines {what,
//     link, fault} that tests/model/test_scene_link.cpp writes), pasted into the address bar of an
//     open page, gets the same fault in the page's message, and the scene on screen stays drawn.
import { launchBrowser, canvasRgba } from './page_helpers.mjs';
import crypto from 'node:crypto';
import fs from 'node:fs';
import path from 'node:path';

const [site, referenceDir, damagedLinksFile] = process.argv.slice(2);
const kWidth = 320, kHeight = 240;
// The bound: a pixel matches when no channel differs by more than kChannelTolerance (of 255), and
// at least kMatchingFraction of the pixels must match (docs/web.md gives the measured figures). The
// pixels that differ more lie on silhouettes, where SwiftShader and llvmpipe decide differently
// which pixel centres a triangle edge covers. Texture maps are sampled trilinearly and anisotropically,
// whose footprints GL leaves to the implementation: there the bound is kTexturedFraction.
// The explorer's own captions over the viewport (layout names *.caption) are left out and its light
// markers switched off (L): the desktop render has neither.
const kChannelTolerance = 2;
const kMatchingFraction = 0.999;
const kTexturedFraction = 0.85;

const browser = await launchBrowser(['--force-device-scale-factor=1', `--window-size=${kWidth + 100},${kHeight + 100}`]);
let failures = 0;
function fail(message) { failures += 1; console.log(`FAIL ${message}`); }

async function openPage(query) {
  const page = await browser.newPage();
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(`${site}/?${query}`);
  // The explorer draws kFramesAfterInput (3) frames after start-up, then idles: wait for them.
  await page.waitForFunction(() => window.shadelabPage && shadelabPage.framesDrawn >= 3, { timeout: 60000 });
  return { page, errors };
}

// The canvas's RGBA bytes, and the reference PNG's, decoded by the browser (no colour management:
// the PNGs carry no colour profile).
async function compare(page, pngPath) {
  const png = 'data:image/png;base64,' + fs.readFileSync(pngPath).toString('base64');
  return page.evaluate(async (png, tolerance) => {
    const masks = new TextDecoder().decode(Module.FS.readFile('/tmp/shadelab-layout.txt')).split('\n')
      .map((l) => l.trim().split(/\s+/)).filter((p) => p.length === 5 && p[0].endsWith('.caption'))
      .map((p) => p.slice(1).map(Number));
    const masked = (x, y) => masks.some((r) => x >= r[0] - 1 && y >= r[1] - 1 && x <= r[0] + r[2] + 1 && y <= r[1] + r[3] + 1);
    const read = (source, w, h) => {
      const c = document.createElement('canvas');
      c.width = w; c.height = h;
      const g = c.getContext('2d');
      g.drawImage(source, 0, 0);
      return g.getImageData(0, 0, w, h).data;
    };
    const canvas = document.getElementById('canvas');
    const image = new Image();
    image.src = png;
    await image.decode();
    if (image.width !== canvas.width || image.height !== canvas.height)
      return { error: `canvas ${canvas.width}x${canvas.height}, reference ${image.width}x${image.height}` };
    const a = read(canvas, canvas.width, canvas.height), b = read(image, image.width, image.height);
    let worst = 0, within = 0, pixels = 0;
    for (let i = 0; i < a.length / 4; ++i) {
      if (masked(i % canvas.width, Math.floor(i / canvas.width))) continue;
      pixels += 1;
      let d = 0;
      for (let c = 0; c < 3; ++c) d = Math.max(d, Math.abs(a[4 * i + c] - b[4 * i + c]));
      worst = Math.max(worst, d);
      if (d <= tolerance) within += 1;
    }
    return { worst, fraction: within / pixels, masked: a.length / 4 - pixels };
  }, png, kChannelTolerance);
}

// The canvas's pixels as a digest, and how many colours it holds (a blank canvas holds one).
async function canvasPixels(page) {
  const { data } = await canvasRgba(page);
  const colours = new Set();
  for (let i = 0; i < data.length && colours.size < 64; i += 4 * 97) colours.add(data[i] << 16 | data[i + 1] << 8 | data[i + 2]);
  return { digest: crypto.createHash('sha256').update(data).digest('hex'), colours: colours.size };
}

// Opens QUERY (with a fragment, if any) in embed mode with the light markers off (L, a real key press,
// as the desktop render has none; a key asks for 3 frames).
async function openEmbedded(query) {
  const opened = await openPage(query);
  const drawn = await opened.page.evaluate(() => shadelabPage.framesDrawn);
  await opened.page.keyboard.press('KeyL');
  await opened.page.waitForFunction((n) => shadelabPage.framesDrawn >= n + 3, { timeout: 60000 }, drawn);
  return opened;
}

const names = fs.readdirSync(referenceDir).filter((f) => f.endsWith('.png')).map((f) => f.slice(0, -4)).sort();
let minFraction = 1, maxWorst = 0;
for (const file of names) {
  const name = file.replaceAll('__', '/');
  const { page, errors } = await openEmbedded(`preset=${encodeURIComponent(name)}&ui=0&size=${kWidth}x${kHeight}`);
  const result = await compare(page, path.join(referenceDir, file + '.png'));
  const messages = await page.evaluate(() => shadelabPage.messages.concat(shadelabPage.errors));
  if (result.error) {
    fail(`${name}: ${result.error}`);
  } else {
    minFraction = Math.min(minFraction, result.fraction);
    maxWorst = Math.max(maxWorst, result.worst);
    const textured =
                     /"(diffuse|specular)_map"/.test(fs.readFileSync(`examples/${name}.json`, 'utf8'));
    const ok = result.fraction >= (textured ? kTexturedFraction : kMatchingFraction);
    console.log(`${ok ? 'ok  ' : 'FAIL'} ${name}: ${(100 * result.fraction).toFixed(3)}% of pixels within ` +
                `${kChannelTolerance}/255, largest difference ${result.worst}/255` +
                `${textured ? ' (texture maps)' : ''}${result.masked ? `, ${result.masked} caption pixels left out` : ''}`);
    if (!ok) failures += 1;
  }
  if (errors.length || messages.length) fail(`${name}: console errors or page messages: ${errors.concat(messages).join(' | ')}`);
  const fromPreset = await canvasPixels(page);
  await page.close();
  const link = fs.readFileSync(path.join(referenceDir, file + '.link'), 'utf8').trim();
  const linked = await openEmbedded(`ui=0&size=${kWidth}x${kHeight}${link.slice(link.indexOf('#'))}`);
  const fromLink = await canvasPixels(linked.page);
  const linkMessages = await linked.page.evaluate(() => shadelabPage.messages.concat(shadelabPage.errors));
  if (fromLink.digest !== fromPreset.digest || linkMessages.length || linked.errors.length)
    fail(`${name}: its link (${link.length} characters) draws another picture than the preset` +
         ` ${linkMessages.concat(linked.errors).join(' | ')}`);
  else console.log(`ok   ${name}: its link (${link.length} characters) draws the same pixels`);
  await linked.page.close();
}
console.log(`examples: ${names.length}, least matching ${(100 * minFraction).toFixed(3)}%, largest difference ${maxWorst}/255`);

{  // embed mode: the canvas is exactly the asked size
  const { page } = await openPage('preset=gold-sphere&ui=0&size=320x240');
  const size = await page.evaluate(() => [canvas.width, canvas.height]);
  if (size[0] !== 320 || size[1] !== 240) fail(`embed: canvas ${size[0]}x${size[1]}, expected 320x240`);
  else console.log('ok   embed: canvas 320x240');
  await page.close();
}
// Damaged and forged links, beside bad page parameters (tests/model/test_scene_link.cpp has the
// codec's whole list; these check that the page shows the loader's words over a drawn scene).
const goldLink = fs.readFileSync(path.join(referenceDir, 'gold-sphere.link'), 'utf8').trim();
const goldFragment = goldLink.slice(goldLink.indexOf('#'));
for (const [query, expected] of [
       ['preset=no-such-example', /no such example/], ['size=12xfoo', /expected WxH/], ['ui=2', /expected 0/],
       ['colour=red', /names no scene/], ['preset=gold-sphere&colour=red', /colour: unknown key/], ['preset=gold-sphere&material.shininess=-1', /shininess/],
       ['preset=no-such-example&material.shininess=8', /no-such-example/],
       [goldFragment.slice(0, Math.floor(goldFragment.length / 2)), /cut/],
       [goldFragment + goldFragment.slice('#scene='.length), /more than|second|length/],
       ['#scene=z+AAA', /standard base64/], ['#scene=q1234', /unknown format/], ['#scene=', /scene=/],
       ['#scene=jAA%', /%|character/]]) {
  const { page } = await openPage(query);  // waits for drawn frames
  const text = await page.evaluate(() => document.getElementById('message').textContent);
  const visible = await page.evaluate(() => getComputedStyle(document.getElementById('message')).display !== 'none');
  const { colours } = await canvasPixels(page);
  const shown = query.length > 60 ? `${query.slice(0, 40)}… (${query.length} characters)` : query;
  if (!visible || !expected.test(text) || colours < 8) fail(`${shown}: message "${text}" (visible: ${visible}, ${colours} colours)`);
  else console.log(`ok   ${shown}: "${text}" over the default scene`);
  await page.close();
}

{  // the link reader's damaged links, each pasted into the open page's address bar (a new fragment)
  const cases = fs.readFileSync(damagedLinksFile, 'utf8').split('\n').filter((l) => l).map((l) => JSON.parse(l));
  // Opened at the gold sphere's link: a page opened at ?preset= and given a fragment holds both, which
  // the reader refuses as such.
  const { page, errors } = await openEmbedded(`ui=0&size=${kWidth}x${kHeight}${goldFragment}`);
  let refused = 0, repaired = 0, skipped = 0;
  for (const c of cases) {
    // The page gets a fragment: a link's own, or the fragment of a whole address. Text that is no
    // address of the page (an empty link, another parameter) cannot be pasted as one.
    const at = c.link.indexOf('#');
    if (at < 0 || !(c.link.startsWith('#') || c.link.startsWith('http'))) {
      skipped += 1;
      console.log(`--   ${c.what}: not a fragment of the page's address; the link reader's test covers it`);
      continue;
    }
    const hash = c.link.slice(at);
    // The URL standard removes tabs and line breaks from an address: the browser repairs such a link,
    // which then opens (its scene is named "g").
    const repairs = /[\t\n\r]/.test(hash);
    const result = await page.evaluate(async (hash, repairs) => {
      const before = shadelabPage.messages.length;
      location.hash = hash;
      const deadline = performance.now() + 20000;
      const done = () => (repairs ? document.title.startsWith('g ') : shadelabPage.messages.length > before);
      while (performance.now() < deadline && !done()) await new Promise((r) => setTimeout(r, 50));
      return { message: shadelabPage.messages.slice(before).join(' | '), title: document.title };
    }, hash, repairs);
    const { colours } = await canvasPixels(page);
    const shown = c.what;
    // A space reaches the page as %20, which the reader decodes and names with the scene data's own
    // position rather than the link's.
    if (repairs) {
      repaired += 1;
      if (result.message || !result.title.startsWith('g ') || colours < 8) fail(`${shown}: the browser repairs it, yet: "${result.message}" (${colours} colours)`);
      else console.log(`ok   ${shown}: the address drops the line break, and the link opens (${result.title})`);
    } else if (!(hash.includes(' ') ? /holds no whitespace/.test(result.message) : result.message.includes(c.fault)) || colours < 8) {
      fail(`${shown}: message "${result.message.slice(0, 300)}" (expected …${c.fault}…; ${colours} colours)`);
    } else {
      refused += 1;
      console.log(`ok   ${shown}: "${result.message.slice(0, 160)}" over the drawn scene`);
    }
  }
  console.log(`damaged links in the page: ${refused} refused with the reader's fault, ${repaired} repaired by the browser, ` +
              `${skipped} not a page address (of ${cases.length})`);
  if (refused < 50) fail(`only ${refused} damaged links were refused in the page (at least 50)`);
  if (errors.length) fail(`damaged links: console errors: ${errors.join(' | ')}`);
  await page.close();
}

await browser.close();
console.log(failures ? `web_test: ${failures} FAILED` : 'web_test: all passed');
process.exit(failures ? 1 : 0);
