// start_page_test.mjs — the site's start page in headless Chromium:
//   node tests/web/start_page_test.mjs SITE_URL SCREENSHOT_DIR
//   - the bare address shows the start page, which links every step of examples/lecture/lecture.json,
//     every challenge of examples/challenges/challenges.json and every example (read here from the
//     files, not from the page's own list), with no console error, and the explorer has not started;
//   - every thumbnail loads, is not blank (two colours at least) and has its alt text;
//   - Tab reaches the links; the page reads at 390 and 768 px wide without scrolling sideways;
//   - "Open the explorer" shows the explorer on the default scene without loading the page again;
//   - a step, a challenge and an example followed from the start page, then every step's and every
//     challenge's link, open the explorer in that state (the Lecture or Challenge window in the
//     explorer's layout file, the step's file or the challenge's target in the title), with no
//     console error and no message;
//   - lecture=0, lecture=99, one past the last step, lecture=two and challenge=nope name the valid steps or the known challenges over a
//     drawn default scene;
//   - screenshots: SCREENSHOT_DIR/web-start-page.png (1280x720), web-start-page-tablet.png (768x1024).
import { launchBrowser } from './page_helpers.mjs';
import fs from 'node:fs';
import path from 'node:path';

const [site, shots] = process.argv.slice(2);
const lecture = JSON.parse(fs.readFileSync('examples/lecture/lecture.json', 'utf8'));
const challenges = JSON.parse(fs.readFileSync('examples/challenges/challenges.json', 'utf8')).challenges;
const presetName = (file) => JSON.parse(fs.readFileSync(file, 'utf8')).name;
const examples = fs.readdirSync('examples').filter((f) => f.endsWith('.json')).map((f) => f.slice(0, -5)).sort();
const expected = [
  ...lecture.steps.map((s, i) => ({ href: `?lecture=${i + 1}`, file: s.file })),
  ...challenges.map((c) => ({ href: `?challenge=${c.file.slice(0, -5)}`, name: presetName(`examples/challenges/${c.file}`) })),
  ...examples.map((e) => ({ href: `?preset=${e}`, name: presetName(`examples/${e}.json`) })),
];

const browser = await launchBrowser(['--force-device-scale-factor=1', '--window-size=1280,720']);
let failures = 0;
const fail = (m) => { failures += 1; console.log(`FAIL ${m}`); };
const ok = (m) => console.log(`ok   ${m}`);

async function newPage(width, height) {
  const page = await browser.newPage();
  await page.setViewport({ width, height });
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  return { page, errors };
}

// How many colours each element matching SELECTOR (an image or a canvas) shows, and its width; a
// blank picture has one colour.
async function colours(page, selector) {
  return page.evaluate((s) => [...document.querySelectorAll(s)].map((source) => {
    const width = source.naturalWidth ?? source.width, height = source.naturalHeight ?? source.height;
    const found = new Set();
    if (width > 0) {
      const c = Object.assign(document.createElement('canvas'), { width, height });
      const g = c.getContext('2d');
      g.drawImage(source, 0, 0);
      const d = g.getImageData(0, 0, width, height).data;
      for (let i = 0; i < d.length; i += 4) found.add(d[i] << 16 | d[i + 1] << 8 | d[i + 2]);
    }
    return { width, colours: found.size };
  }), selector);
}

// The start page's cards, once its list is in (its links' hrefs and its thumbnails' figures).
async function startPage(page) {
  await page.waitForFunction(() => document.querySelectorAll('#start .start-card').length > 0, { timeout: 30000 });
  await page.waitForFunction(() => [...document.querySelectorAll('#start img')].every((i) => i.complete), { timeout: 30000 });
  const figures = await colours(page, '#start .start-card img');
  const cards = await page.evaluate(() => [...document.querySelectorAll('#start .start-card')].map((a) => {
    const image = a.querySelector('img');
    return { href: a.getAttribute('href'), src: image.getAttribute('src'), alt: image.alt };
  }));
  return cards.map((card, i) => Object.assign(card, figures[i]));
}

// Waits for the explorer's frames, then for CONDITION(layout text, title) to hold.
async function explorerShows(page, condition, arg) {
  await page.waitForFunction(() => window.shadelabPage && shadelabPage.framesDrawn >= 3, { timeout: 60000 });
  await page.waitForFunction((source, a) => {
    let layout = '';
    try { layout = new TextDecoder().decode(Module.FS.readFile('/tmp/shadelab-layout.txt')); } catch (e) { return false; }
    return new Function('layout', 'title', 'arg', source)(layout, document.title, a);
  }, { timeout: 60000, polling: 100 }, condition, arg);
}
const pageMessages = (page) => page.evaluate(() => shadelabPage.messages.concat(shadelabPage.errors));

// How a followed link shows: the window it opens and what the title names.
function stateOf(item) {
  if (item.file) return ['return /^lecture\\.window /m.test(layout) && title.includes(arg);', item.file, 'the Lecture window'];
  if (item.href.startsWith('?challenge=')) return ['return /^challenge\\.window /m.test(layout) && title.includes(arg);', item.name, 'the Challenge window'];
  return ['return /^viewport /m.test(layout) && title.includes(arg);', item.name, 'the example'];
}

async function follow(item, page, errors) {
  const [condition, arg, what] = stateOf(item);
  try {
    await explorerShows(page, condition, arg);
  } catch (e) {
    fail(`${item.href}: ${what} did not show "${arg}" (title "${await page.title()}")`);
    return;
  }
  const messages = await pageMessages(page);
  if (errors.length || messages.length) fail(`${item.href}: console errors or messages: ${errors.concat(messages).join(' | ')}`);
  else ok(`${item.href}: ${what}, "${await page.title()}"`);
}

{  // the start page: every link, every thumbnail, the keyboard, the screenshot, Open the explorer
  const { page, errors } = await newPage(1280, 720);
  await page.goto(`${site}/`);
  const cards = await startPage(page);
  const hrefs = cards.map((c) => c.href);
  const missing = expected.filter((e) => !hrefs.includes(e.href)).map((e) => e.href);
  if (missing.length || cards.length !== expected.length)
    fail(`the start page has ${cards.length} links, expected ${expected.length}; missing: ${missing.join(', ')}`);
  else ok(`the start page links all ${lecture.steps.length} steps, ${challenges.length} challenges and ${examples.length} examples`);
  // A blank picture has one colour; the ambient-only step is a flat disc, two.
  const bad = cards.filter((c) => c.width === 0 || c.colours < 2 || !c.alt);
  if (bad.length) fail(`thumbnails that did not load, are blank or have no alt text: ${bad.map((c) => `${c.src} (${c.width} px, ${c.colours} colours)`).join(', ')}`);
  else ok(`all ${cards.length} thumbnails load, with alt text (${Math.min(...cards.map((c) => c.colours))} to ${Math.max(...cards.map((c) => c.colours))} colours)`);
  const title = await page.$eval('#start h2', (h) => h.textContent);
  if (title !== lecture.title) fail(`the lecture's heading is "${title}", expected "${lecture.title}"`);
  if (await page.evaluate(() => shadelabPage.framesDrawn) !== 0) fail('the explorer drew behind the start page');
  const focused = [];
  for (let i = 0; i < 3; ++i) {
    await page.keyboard.press('Tab');
    focused.push(await page.evaluate(() => `${document.activeElement.tagName}${document.activeElement.getAttribute('href') || ''}`));
  }
  if (!focused.every((f) => f.startsWith('A?'))) fail(`Tab does not move through the links: ${focused.join(', ')}`);
  else ok(`Tab moves through the links: ${focused.join(', ')}`);
  await page.evaluate(() => { document.activeElement.blur(); document.getElementById('start').scrollTo(0, 0); });
  await page.screenshot({ path: path.join(shots, 'web-start-page.png') });
  if (errors.length) fail(`the start page: console errors: ${errors.join(' | ')}`);

  // Open the explorer: the same page (no reload), the explorer on the default scene.
  await page.evaluate(() => { window.notReloaded = true; });
  await page.click('.start-open');
  await explorerShows(page, 'return /^viewport /m.test(layout) && /^shininess /m.test(layout);');
  const same = await page.evaluate(() => window.notReloaded === true && !document.getElementById('start'));
  const messages = await pageMessages(page);
  if (!same || errors.length || messages.length) fail(`Open the explorer: reloaded ${!same}, ${errors.concat(messages).join(' | ')}`);
  else ok(`Open the explorer shows the explorer without a reload ("${await page.title()}")`);
  await page.close();
}

for (const [width, height, shot] of [[768, 1024, 'web-start-page-tablet.png'], [390, 844, null]]) {
  const { page } = await newPage(width, height);
  await page.goto(`${site}/`);
  await startPage(page);
  const wide = await page.evaluate(() => {
    const start = document.getElementById('start');
    return { scroll: start.scrollWidth, client: start.clientWidth,
             columns: getComputedStyle(document.querySelector('.start-small')).gridTemplateColumns.split(' ').length };
  });
  if (wide.scroll > wide.client) fail(`${width} px: the start page scrolls sideways (${wide.scroll} > ${wide.client})`);
  else ok(`${width} px: no sideways scrolling, ${wide.columns} columns of examples`);
  if (shot) await page.screenshot({ path: path.join(shots, shot) });
  await page.close();
}

// A step, a challenge and an example followed from the start page by a click.
for (const item of [expected[2], expected[lecture.steps.length], expected[expected.length - 1]]) {
  const { page, errors } = await newPage(1280, 720);
  await page.goto(`${site}/`);
  await startPage(page);
  await Promise.all([page.waitForNavigation(), page.click(`.start-card[href="${item.href}"]`)]);
  await follow(item, page, errors);
  await page.close();
}
// Every step's and every challenge's link.
for (const item of expected.slice(0, lecture.steps.length + challenges.length)) {
  const { page, errors } = await newPage(1280, 720);
  await page.goto(`${site}/${item.href}`);
  await follow(item, page, errors);
  await page.close();
}

// Bad steps and challenges: the message names what is valid, over a drawn default scene.
const steps = lecture.steps.length;
for (const [query, pattern] of [['lecture=0', `give 1 to ${steps}`], [`lecture=${steps + 1}`, `give 1 to ${steps}`],
                                ['lecture=99', `give 1 to ${steps}`], ['lecture=two', `give 1 to ${steps}`],
                                ['challenge=nope', `the challenges: ${challenges.map((c) => c.file.slice(0, -5)).join(', ')}`]]) {
  const { page } = await newPage(1280, 720);
  await page.goto(`${site}/?${query}`);
  await explorerShows(page, 'return /^viewport /m.test(layout);');
  const shown = await page.evaluate(() => {
    const box = document.getElementById('message');
    return { text: box.textContent, visible: getComputedStyle(box).display !== 'none', title: document.title };
  });
  shown.colours = (await colours(page, '#canvas'))[0].colours;
  if (!shown.visible || !shown.text.includes(pattern) || shown.colours < 8 || !shown.title.startsWith('Default scene'))
    fail(`${query}: message "${shown.text}" (visible: ${shown.visible}, ${shown.colours} colours, "${shown.title}")`);
  else ok(`${query}: "${shown.text}" over the default scene`);
  await page.close();
}

await browser.close();
console.log(failures ? `start_page_test: ${failures} FAILED` : 'start_page_test: all passed');
process.exit(failures ? 1 : 0);
