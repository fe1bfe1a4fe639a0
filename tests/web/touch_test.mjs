// touch_test.mjs — the explorer on an emulated tablet (768x1024 CSS pixels at devicePixelRatio 2, a
// touch screen), driven with touch events only, through puppeteer's CDP session (app/web/touch.js):
//   node tests/web/touch_test.mjs SITE_URL SCREENSHOT_DIR
//   - the page reads the finger as a coarse pointer and the UI scale follows devicePixelRatio;
//   - one finger dragged across the viewport orbits: the camera's direction changes, its distance
//     to the target does not;
//   - two fingers spread apart zoom in by the steps the pinch makes (0.9 per step), pinched together
//     zoom out;
//   - a tap on the blue cube and one on the green knot select them;
//   - a long press on the viewport opens its context menu, and a tap on an entry carries it out; a long
//     press on the shininess slider opens the slider's own menu;
//   - a one-finger drag on the shininess slider changes the shininess (the panel works by touch);
//   - the mouse wheel zooms by 100 CSS pixels of deltaY per step (glfw_compat.h: wheelSteps);
//   - SCREENSHOT_DIR/web-tablet.png: the explorer on the tablet with its panel; web-tablet-menu.png:
//     the viewport's menu after a long press.
// The scene is read back through Copy link (the context menu's), decoded here as docs/links.md says.
import fs from 'node:fs';
import path from 'node:path';
import zlib from 'node:zlib';
import { launchBrowser, settle, layout, canvasRgba } from './page_helpers.mjs';

const [site, shots] = process.argv.slice(2);
const kCssW = 768, kCssH = 1024, kRatio = 2;
const kLongPressMs = 500;  // touch.js
const browser = await launchBrowser([`--window-size=${kCssW},${kCssH}`]);
let failures = 0;
const fail = (m) => { failures += 1; console.log(`FAIL ${m}`); };
const check = (ok, m) => (ok ? console.log(`ok   ${m}`) : fail(m));

// A link's scene: '#scene=' + format letter + base64url of LEB128 lengths and the JSON (j) or a zlib
// stream of it (z).
function sceneOfLink(link) {
  const payload = decodeURIComponent(link.slice(link.indexOf('#scene=') + '#scene='.length));
  const bytes = Buffer.from(payload.slice(1), 'base64url');
  let at = 0;
  const leb = () => { let v = 0, shift = 0, b; do { b = bytes[at++]; v += (b & 127) * 2 ** shift; shift += 7; } while (b & 128); return v; };
  const n = leb();
  if (payload[0] === 'j') return JSON.parse(bytes.subarray(at, at + n).toString('utf8'));
  leb();  // the JSON's length
  return JSON.parse(zlib.inflateSync(bytes.subarray(at, at + n)).toString('utf8'));
}
const sub = (a, b) => a.map((v, i) => v - b[i]);
const norm = (a) => Math.hypot(...a);

const page = await browser.newPage();
await page.setViewport({ width: kCssW, height: kCssH, deviceScaleFactor: kRatio, hasTouch: true, isMobile: true });
const errors = [];
page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
page.on('pageerror', (e) => errors.push(String(e)));
await page.goto(`${site}/?preset=spot-floor-objects`);
await settle(page);
// Window units (canvas pixels) to the CSS pixels touches are given in.
const css = (x, y) => [x / kRatio, y / kRatio];
const centreOf = (r) => css(r[0] + r[2] / 2, r[1] + r[3] / 2);

async function waitForLayout(predicate, what) {
  for (let i = 0; i < 100; ++i) {
    const rects = await layout(page);
    if (predicate(rects)) return rects;
    await new Promise((r) => setTimeout(r, 100));
  }
  throw new Error(`the layout file never showed ${what}`);
}
// Touch events through puppeteer's CDP session, stamped with the times a finger would give them (in
// seconds): a tap lifts 60 ms after it lands however late a busy page takes the events, so touch.js's
// own timing (a long press is a hold of kLongPressMs) sees what the finger did, not the page's load.
const cdp = await page.createCDPSession();
async function touchEvent(type, points, timestamp) {
  await cdp.send('Input.dispatchTouchEvent', { type, timestamp, touchPoints: points.map(([x, y], id) => ({ x, y, id })) });
}
async function tap(x, y) {
  const t = Date.now() / 1000;
  await touchEvent('touchStart', [[x, y]], t);
  await touchEvent('touchEnd', [], t + 0.06);
}
async function longPress(x, y) {
  const t = Date.now() / 1000;
  await touchEvent('touchStart', [[x, y]], t);
  await new Promise((r) => setTimeout(r, kLongPressMs + 300));
  await touchEvent('touchEnd', [], t + (kLongPressMs + 300) / 1000);
  await settle(page);
}
// The scene now: Copy link from the viewport's context menu, opened by a long press at (x, y).
async function currentScene(x, y) {
  await page.evaluate(() => { shadelabPage.copiedLink = null; });
  await longPress(x, y);
  const rects = await waitForLayout((r) => r['viewport_menu.copy_link'], 'the context menu');
  await tap(...centreOf(rects['viewport_menu.copy_link']));
  try {
    await page.waitForFunction(() => shadelabPage.copiedLink, { timeout: 30000 });
  } catch (error) {
    await page.screenshot({ path: path.join(shots, 'web-tablet-failed.png') });
    throw new Error(`Copy link from the context menu gave no link (screenshot: web-tablet-failed.png): ${error.message}`);
  }
  await settle(page);
  return sceneOfLink(await page.evaluate(() => shadelabPage.copiedLink));
}
// A finger moved from `from` to `to` in `steps` moves 16 ms apart; then lifted.
async function drag(from, to, steps = 12) {
  const t = Date.now() / 1000;
  await touchEvent('touchStart', [from], t);
  for (let i = 1; i <= steps; ++i)
    await touchEvent('touchMove', [[from[0] + (to[0] - from[0]) * i / steps, from[1] + (to[1] - from[1]) * i / steps]], t + 0.016 * i);
  await touchEvent('touchEnd', [], t + 0.016 * (steps + 1));
  await settle(page);
}
// Two fingers landing together `fromGap` CSS pixels apart on a horizontal line through `centre`,
// moved to `toGap` apart, and lifted.
async function pinch(centre, fromGap, toGap, steps = 10) {
  const at = (gap) => [[centre[0] - gap / 2, centre[1]], [centre[0] + gap / 2, centre[1]]];
  const t = Date.now() / 1000;
  await touchEvent('touchStart', at(fromGap), t);
  for (let i = 1; i <= steps; ++i) await touchEvent('touchMove', at(fromGap + (toGap - fromGap) * i / steps), t + 0.016 * i);
  await touchEvent('touchEnd', [], t + 0.016 * (steps + 1));
  await settle(page);
}

const coarse = await page.evaluate(() => matchMedia('(pointer: coarse)').matches);
let rects = await layout(page);
const view = rects.viewport;
check(coarse, `the emulated tablet's pointer is coarse (the page passes --touch)`);
// The UI scale follows devicePixelRatio: ImGui's text line is twice its desktop height (DejaVu Sans
// at 15 px: 17 px at scale 1).
check(rects.text_height && rects.text_height[0] >= 30, `text line ${rects.text_height} window units at devicePixelRatio ${kRatio}`);
await page.screenshot({ path: path.join(shots, 'web-tablet.png') });
const middle = css(view[0] + view[2] * 0.5, view[1] + view[3] * 0.35);
// Where Copy link's menu is opened: the viewport's top left corner, clear of the objects.
const menuCorner = css(view[0] + 40, view[1] + 40);
// The centroid of the canvas pixels `match(r, g, b)` accepts, in CSS pixels, within the viewport
// (every second pixel of every second row).
async function colourCentre(match) {
  const { width, data } = await canvasRgba(page);
  let sx = 0, sy = 0, n = 0;
  for (let y = Math.ceil(view[1]); y < view[1] + view[3]; y += 2)
    for (let x = Math.ceil(view[0]); x < view[0] + view[2]; x += 2) {
      const i = 4 * (y * width + x);
      if (match(data[i], data[i + 1], data[i + 2])) { sx += x; sy += y; n += 1; }
    }
  return n ? [sx / n / kRatio, sy / n / kRatio, n] : null;
}
{  // tap to select: the blue cube (object 2) and the green knot (object 4); the red sphere is cut by
   // the narrow viewport's edge
  for (const [name, index, match] of [['cube', 2, (r, g, b) => b > 100 && r < 60 && g < 100],
                                      ['knot', 4, (r, g, b) => g > 80 && r < 60 && b < 80]]) {
    const at = await colourCentre(match);
    if (!at) { fail(`no ${name} pixels found to tap`); continue; }
    await tap(at[0], at[1]);
    await settle(page);
    // The selected object's outline names it (selection.<index>.pane0).
    const selected = Object.keys(await layout(page)).filter((k) => /^selection\.[0-9]+\.pane0$/.test(k)).map((k) => Number(k.split('.')[1]));
    check(selected.length === 1 && selected[0] === index, `a tap on the ${name} at (${at[0].toFixed(0)}, ${at[1].toFixed(0)}) selects object ${selected} (expected ${index})`);
  }
}
const start = await currentScene(...menuCorner);
const startDistance = norm(sub(start.camera.eye, start.camera.target));

{  // orbit
  await drag(middle, [middle[0] + 120, middle[1] + 40]);
  const after = await currentScene(...menuCorner);
  const d = norm(sub(after.camera.eye, after.camera.target));
  const moved = norm(sub(after.camera.eye, start.camera.eye));
  check(moved > 0.5 && Math.abs(d - startDistance) < 1e-3 * startDistance,
        `one finger orbits: the eye moved ${moved.toFixed(3)}, the distance ${startDistance.toFixed(4)} -> ${d.toFixed(4)}`);
  start.camera = after.camera;
}
{  // pinch: 100 -> 200 CSS pixels apart is ln 2 / ln(1/0.9) = 6.6 steps, of which 6 whole ones
  await pinch(middle, 100, 200);
  const zoomedIn = await currentScene(...menuCorner);
  const ratioIn = norm(sub(zoomedIn.camera.eye, zoomedIn.camera.target)) / norm(sub(start.camera.eye, start.camera.target));
  check(Math.abs(ratioIn - 0.9 ** 6) < 1e-3, `two fingers spread 100 -> 200 px: distance x${ratioIn.toFixed(4)} (0.9^6 = ${(0.9 ** 6).toFixed(4)})`);
  await pinch(middle, 200, 100);
  const zoomedOut = await currentScene(...menuCorner);
  const ratioOut = norm(sub(zoomedOut.camera.eye, zoomedOut.camera.target)) / norm(sub(zoomedIn.camera.eye, zoomedIn.camera.target));
  check(ratioOut > 1.5, `two fingers pinched 200 -> 100 px: distance x${ratioOut.toFixed(4)} (zoom out)`);
}

{  // the context menu's entries, tapped: GGX
  await longPress(...middle);
  rects = await waitForLayout((r) => r['viewport_menu.model.ggx'], 'the context menu');
  await settle(page);
  await page.screenshot({ path: path.join(shots, 'web-tablet-menu.png') });
  await tap(...centreOf(rects['viewport_menu.model.ggx']));
  await settle(page);
  const scene = await currentScene(...menuCorner);
  check(scene.model === 'ggx', `long press, then a tap on the menu's GGX: the model is ${scene.model}`);
  start.objects = scene.objects;
}
{  // the panel by touch: a drag on the shininess slider, and a long press on it
  rects = await layout(page);
  const slider = rects.shininess;
  if (!slider) throw new Error('the layout file names no shininess slider');
  const y = slider[1] + slider[3] / 2;
  await drag(css(slider[0] + slider[2] * 0.5, y), css(slider[0] + slider[2] * 0.8, y));
  const scene = await currentScene(...menuCorner);
  const shininessOf = (objects) => objects.map((o) => o.material.shininess).join(', ');
  check(shininessOf(scene.objects) !== shininessOf(start.objects),
        `a drag on the shininess slider: shininess ${shininessOf(start.objects)} -> ${shininessOf(scene.objects)}`);
  await longPress(...css(slider[0] + slider[2] * 0.3, y));
  const menu = await waitForLayout((r) => r['animate.menu_item'], "the slider's context menu");
  check(Boolean(menu['animate.menu_item']), `a long press on the shininess slider opens its menu ("Animate this field...")`);
  await tap(...menuCorner);  // a tap outside closes it, as a click does
  await settle(page);
}
{  // beside touch, the mouse: a wheel event of deltaY CSS pixels is -deltaY / 100 zoom steps (one
   // notch of a mouse is 100 in Chromium at devicePixelRatio 1), as glfw_compat.h's wheelSteps says
  const before = await currentScene(...menuCorner);
  await page.evaluate(() => window.addEventListener('wheel', (e) => { window.__wheelDeltaY = e.deltaY; }, { capture: true }));
  await page.mouse.move(...middle);
  await page.mouse.wheel({ deltaY: -100 });
  await settle(page);
  const deltaY = await page.evaluate(() => window.__wheelDeltaY);
  const after = await currentScene(...menuCorner);
  const ratio = norm(sub(after.camera.eye, after.camera.target)) / norm(sub(before.camera.eye, before.camera.target));
  const expected = 0.9 ** (-deltaY / 100);
  check(Math.abs(ratio - expected) < 1e-3, `a wheel event of deltaY ${deltaY}: distance x${ratio.toFixed(4)} (expected ${expected.toFixed(4)})`);
}
check(errors.length === 0, `no console errors${errors.length ? ': ' + errors.join(' | ') : ''}`);
await browser.close();
console.log(failures ? `touch_test: ${failures} FAILED` : 'touch_test: all passed');
process.exit(failures ? 1 : 0);
