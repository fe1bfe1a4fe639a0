// interact_test.mjs — the whole explorer in headless Chromium, driven with real mouse and keys:
//   node tests/web/interact_test.mjs SITE_URL WORK_DIR SCREENSHOT_DIR
//   - a drag on the shininess slider changes the highlight; Ctrl+Z gives the first picture back,
//     Ctrl+Shift+Z the dragged one;
//   - Save (Ctrl+S, Enter) offers the scene as a download; Open of that file (the page's Open button)
//     draws exactly the same picture; WORK_DIR/downloaded.json and WORK_DIR/page-viewport.png are left
//     for run.sh to render with the desktop shadelab-render and compare;
//   - 300 random keys, clicks and drags raise no unhandled exception, and the page still draws;
//   - screenshots of the page: SCREENSHOT_DIR/web-default.png (the default scene with its panel),
//     web-material-chart.png, web-probe.png.
import fs from 'node:fs';
import path from 'node:path';
import { launchBrowser, settle, layout } from './page_helpers.mjs';

const [site, work, shots] = process.argv.slice(2);
const kW = 1280, kH = 720;
const browser = await launchBrowser(['--force-device-scale-factor=1', `--window-size=${kW},${kH}`]);
let failures = 0;
const fail = (m) => { failures += 1; console.log(`FAIL ${m}`); };
const ok = (m) => console.log(`ok   ${m}`);

async function open(query) {
  const page = await browser.newPage();
  await page.setViewport({ width: kW, height: kH });
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(`${site}/?${query}`);
  await settle(page);
  return { page, errors };
}

// A key pressed with modifiers and held until the explorer has drawn a frame with it down, as a
// person's key press lasts a frame or more; a press and release between two frames of a busy page
// would be seen only as far as the explorer's key deferral goes.
async function chord(page, modifiers, key) {
  for (const m of modifiers) await page.keyboard.down(m);
  const before = await page.evaluate(() => shadelabPage.framesDrawn);
  await page.keyboard.down(key);
  await page.waitForFunction((n) => shadelabPage.framesDrawn > n, { timeout: 30000 }, before);
  await page.keyboard.up(key);
  for (const m of [...modifiers].reverse()) await page.keyboard.up(m);
}

// A digest of the viewport's pixels (x, y, w, h in CSS pixels = device pixels here).
async function viewportPixels(page, rect) {
  return page.evaluate((r) => {
    const c = document.getElementById('canvas');
    const g = document.createElement('canvas');
    g.width = Math.floor(r[2]); g.height = Math.floor(r[3]);
    const x = g.getContext('2d');
    x.drawImage(c, -Math.floor(r[0]), -Math.floor(r[1]));
    const d = x.getImageData(0, 0, g.width, g.height).data;
    let h = 2166136261;
    for (let i = 0; i < d.length; ++i) h = Math.imul(h ^ d[i], 16777619) >>> 0;
    return { hash: h, png: g.toDataURL('image/png') };
  }, rect);
}

{  // the slider, undo and redo; Save, download, Open
  // ui=1: the explorer on the default scene (the bare address is the start page, start_page_test.mjs).
  const { page, errors } = await open('ui=1');
  await page.screenshot({ path: path.join(shots, 'web-default.png') });
  let rects = await layout(page);
  const view = rects.viewport, slider = rects.shininess;
  if (!view || !slider) throw new Error('the layout file names no viewport or shininess slider');
  // Light markers off (L, a view setting, not an edit), as the desktop render that the round trip
  // compares with has none.
  await page.mouse.move(view[0] + view[2] / 2, view[1] + view[3] / 2);
  await page.keyboard.press('KeyL');
  await settle(page);
  const first = await viewportPixels(page, view);
  const y = slider[1] + slider[3] / 2, x0 = slider[0] + slider[2] * 0.5;
  await page.mouse.move(x0, y);
  await page.mouse.down();
  for (let i = 1; i <= 10; ++i) await page.mouse.move(x0 - i * 12, y);
  await page.mouse.up();
  await settle(page);
  const dragged = await viewportPixels(page, view);
  if (dragged.hash === first.hash) fail('dragging the shininess slider did not change the picture');
  else ok('a drag on the shininess slider changes the highlight');
  await page.mouse.move(view[0] + view[2] / 2, view[1] + view[3] / 2);  // off the panel
  await chord(page, ['Control'], 'KeyZ');
  await settle(page);
  const undone = await viewportPixels(page, view);
  if (undone.hash !== first.hash) fail('Ctrl+Z did not give the first picture back'); else ok('Ctrl+Z: the first picture');
  await chord(page, ['Control', 'Shift'], 'KeyZ');
  await settle(page);
  const redone = await viewportPixels(page, view);
  if (redone.hash !== dragged.hash) fail('Ctrl+Shift+Z did not give the dragged picture back');
  else ok('Ctrl+Shift+Z: the dragged picture');

  // Save: untitled, so Save As proposes the presets folder; Enter accepts; the page offers a download.
  await chord(page, ['Control'], 'KeyS');
  await settle(page);
  if (!(await layout(page))['save_as.path']) throw new Error('Ctrl+S opened no Save As dialog');
  await chord(page, [], 'Enter');
  await page.waitForFunction(() => shadelabPage.downloads.length > 0, { timeout: 30000 });
  const download = await page.evaluate(() => shadelabPage.downloads[0]);
  fs.writeFileSync(path.join(work, 'downloaded.json'), download.text);
  fs.writeFileSync(path.join(work, 'page-viewport.png'), Buffer.from(redone.png.split(',')[1], 'base64'));
  fs.writeFileSync(path.join(work, 'viewport-size.txt'), `${Math.floor(view[2])}x${Math.floor(view[3])}\n`);
  ok(`Save offered ${download.name} (${download.text.length} bytes) as a download`);

  // Open it again in a fresh page, through the Open button: the same picture, exactly.
  const again = await open('ui=1');
  const drawn = await again.page.evaluate(() => shadelabPage.framesDrawn);
  await (await again.page.$('#file')).uploadFile(path.join(work, 'downloaded.json'));
  // The opened preset names the window (the page's title) and draws new frames.
  await again.page.waitForFunction((n) => document.title.includes('downloaded.json') && shadelabPage.framesDrawn > n,
                                   { timeout: 30000 }, drawn);
  await settle(again.page);
  const reopened = await viewportPixels(again.page, (await layout(again.page)).viewport);
  if (reopened.hash !== redone.hash) fail('the opened download does not draw the saved picture');
  else ok('Open of the downloaded preset draws exactly the saved picture');
  if (again.errors.length) fail(`reopen: console errors: ${again.errors.join(' | ')}`);
  await again.page.close();

  // 300 random keys, clicks and drags.
  let seed = 12345;
  const random = () => ((seed = (Math.imul(seed, 1103515245) + 12345) >>> 0) / 4294967296);
  const keys = ['KeyB', 'KeyE', 'Digit1', 'Digit2', 'Digit3', 'Digit4', 'Digit7', 'BracketLeft', 'BracketRight',
                'KeyV', 'KeyH', 'Tab', 'Escape', 'KeyW', 'KeyN', 'Digit8', 'Digit9', 'Minus', 'KeyA', 'KeyL'];
  for (let i = 0; i < 300; ++i) {
    const kind = random();
    const x = random() * kW, y = random() * kH;
    if (kind < 0.4) {
      await page.keyboard.press(keys[Math.floor(random() * keys.length)]);
    } else if (kind < 0.7) {
      await page.mouse.click(x, y);
    } else {
      await page.mouse.move(x, y); await page.mouse.down();
      await page.mouse.move(x + (random() - 0.5) * 300, y + (random() - 0.5) * 300, { steps: 3 });
      await page.mouse.up();
    }
  }
  await page.keyboard.press('Escape');
  const before = await page.evaluate(() => shadelabPage.framesDrawn);
  await page.mouse.move(view[0] + 10, view[1] + 10);
  await page.mouse.move(view[0] + 60, view[1] + 60);
  await page.waitForFunction((n) => shadelabPage.framesDrawn > n, { timeout: 30000 }, before);
  const unhandled = await page.evaluate(() => shadelabPage.errors);
  if (unhandled.length) fail(`random input: unhandled: ${unhandled.join(' | ')}`);
  else ok('300 random keys, clicks and drags: no unhandled exception, and the page still draws');
  await page.close();
}

{  // screenshots: the material chart, and the probe
  const chart = await open('preset=material-chart');
  await chart.page.screenshot({ path: path.join(shots, 'web-material-chart.png') });
  await chart.page.close();
  const probe = await open('preset=gold-sphere');
  const view = (await layout(probe.page)).viewport;
  await probe.page.mouse.move(view[0] + view[2] / 2, view[1] + view[3] / 2);
  await probe.page.keyboard.press('KeyV');  // the vector probe tool: the next click probes
  await settle(probe.page);
  // A click clear of the probe window, held until the explorer has drawn a frame with it down.
  await probe.page.mouse.move(view[0] + view[2] * 0.6, view[1] + view[3] * 0.3);
  const before = await probe.page.evaluate(() => shadelabPage.framesDrawn);
  await probe.page.mouse.down();
  await probe.page.waitForFunction((n) => shadelabPage.framesDrawn > n, { timeout: 30000 }, before);
  await probe.page.mouse.up();
  await settle(probe.page);
  await probe.page.screenshot({ path: path.join(shots, 'web-probe.png') });
  if (probe.errors.length) fail(`probe: console errors: ${probe.errors.join(' | ')}`);
  await probe.page.close();
  ok(`screenshots in ${shots}`);
}

await browser.close();
console.log(failures ? `interact_test: ${failures} FAILED` : 'interact_test: all passed');
process.exit(failures ? 1 : 0);
