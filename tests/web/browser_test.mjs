// SPDX-License-Identifier: BSD-3-Clause
// Browser test of the report and replay pages: runs `sinew report-example` into the build
// tree, opens both pages from file:// URLs in Debian's headless Chromium (playwright-core), and fails
// on any console error (or three.js warning), page error or network request that is not a file (all are blocked), on blank
// plots or a blank 3-D view, when play does not advance the time read-out, or when moving the slider
// changes neither the time nor the picture. Screenshots go to --screenshots. Exit 77 (ctest skip)
// only when /usr/bin/chromium is absent.
//   node browser_test.mjs --sinew PATH --web WEB_DIR --out DIR --screenshots DIR [--command demo]
// --command names the sinew subcommand that writes the pages (report-example by default; `demo`
// for the main job's report and replay; `wbc` for the x-y chart of `sinew wbc com-shift`; `trot` for
// the quadruped's report: gait diagram, forces, the x-y chart of the base path and footholds).
import { execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';

const CHROMIUM = '/usr/bin/chromium';
const args = Object.fromEntries(process.argv.slice(2).reduce((acc, a, i, all) => {
  if (a.startsWith('--')) acc.push([a.slice(2), all[i + 1]]);
  return acc;
}, []));
for (const k of ['sinew', 'web', 'out', 'screenshots'])
  if (!args[k]) { console.error(`browser_test: missing --${k}`); process.exit(2); }
if (!existsSync(CHROMIUM)) {
  console.log(`browser_test: SKIPPED, ${CHROMIUM} is absent (Debian packages chromium and chromium-driver)`);
  process.exit(77);
}

let failures = 0;
const check = (ok, what) => {
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
  if (!ok) failures++;
};

// Fills the output directory with report.html and replay.html.
const command = args.command || 'report-example';
const extra = { demo: ['--seed', '1', '--quiet'], wbc: ['com-shift', '--duration', '2', '--quiet'],
  trot: ['--speed', '0.8,0,0.3', '--duration', '3', '--quiet'] };
execFileSync(args.sinew, [command, '--out', args.out, ...(extra[command] || [])],
  { stdio: 'inherit' });
mkdirSync(args.screenshots, { recursive: true });

const require = createRequire(join(resolve(args.web), 'package.json'));
const { chromium } = require('playwright-core');
const browser = await chromium.launch({
  executablePath: CHROMIUM,
  headless: true,
  // WebGL without a GPU: SwiftShader through ANGLE (Debian's chromium needs it asked for explicitly)
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking',
    '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
});
const context = await browser.newContext({ viewport: { width: 1200, height: 900 } });
const errors = [], offline = [];
const local = (url) => /^(file|data|blob|about):/.test(url);
await context.route('**/*', (route) => {
  const url = route.request().url();
  if (local(url)) return route.continue();
  offline.push(url);
  return route.abort();
});

async function open(name) {
  // the file itself: no src or href pointing anywhere (the network guard sees only what is fetched)
  const html = readFileSync(join(args.out, name), 'utf8');
  const external = html.match(/\b(src|href)\s*=\s*["']?\s*(https?:)?\/\//gi);
  check(!external, `${name}: no external src or href${external ? ` (found ${external.join(', ')})` : ''}`);
  const page = await context.newPage();
  // errors, and three.js's warnings (a misused API): Chromium's own GL driver notes are not counted
  page.on('console', (m) => {
    if (m.type() === 'error' || (m.type() === 'warning' && m.text().startsWith('THREE.')))
      errors.push(`${name}: console ${m.type()}: ${m.text()}`);
  });
  page.on('pageerror', (e) => errors.push(`${name}: page error: ${e.message}`));
  page.on('request', (r) => { if (!local(r.url())) offline.push(r.url()); });
  await page.goto(pathToFileURL(join(resolve(args.out), name)).href);
  return page;
}

// Pixels of a canvas (drawn over white) that differ from the background (its top-left pixel) by more
// than 24 in a channel, or with `match` (a list of [r, g, b]), that are within 40 of one of them.
// cells: a coarse signature (sums over 16 x 16 cells) to compare two renderings.
const pixelsJs = ({ sel, match }) => {
  const src = document.querySelector(sel);
  const c = document.createElement('canvas');
  c.width = src.width, c.height = src.height;
  const ctx = c.getContext('2d');
  ctx.fillStyle = '#fff';
  ctx.fillRect(0, 0, c.width, c.height);
  ctx.drawImage(src, 0, 0);
  const d = ctx.getImageData(0, 0, c.width, c.height).data;
  const refs = match ?? [[d[0], d[1], d[2]]];
  let count = 0;
  const cells = new Array(256).fill(0);
  for (let y = 0; y < c.height; y++) for (let x = 0; x < c.width; x++) {
    const i = 4 * (y * c.width + x);
    const dist = Math.min(...refs.map((r) => Math.max(Math.abs(d[i] - r[0]), Math.abs(d[i + 1] - r[1]), Math.abs(d[i + 2] - r[2]))));
    if (match ? dist <= 40 : dist > 24) count++;
    cells[16 * Math.floor((16 * y) / c.height) + Math.floor((16 * x) / c.width)] += d[i] + d[i + 1] + d[i + 2];
  }
  return { count, total: c.width * c.height, cells };
};

// two animation frames: what the last input changed has been rendered
const rendered = (page) => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));

// Runs one part of the test; an exception (a timeout, a missing element) is a failure, not a crash.
async function section(name, fn) {
  try {
    await fn();
  } catch (e) {
    check(false, `${name}: ${e.message.split('\n')[0]}`);
  }
}

// the guard itself: a request to the network is blocked and recorded
await section('network guard', async () => {
  const page = await context.newPage();
  await page.evaluate(() => fetch('http://sinew.invalid/x').catch(() => {}));
  check(offline.length > 0, 'a network request from a page is caught by the guard');
  offline.length = 0;
  await page.close();
});

// report
await section('report', async () => {
  const page = await open('report.html');
  await page.waitForFunction(() => window.sinewReport && window.sinewReport.ready, null, { timeout: 20000 });
  const n = await page.evaluate(() => document.querySelectorAll('.sinew-plot canvas').length);
  const plots = await page.evaluate(() => document.querySelectorAll('.sinew-plot').length);
  check(n >= 3 && n === plots, `report: a canvas in each of the ${plots} plots (found ${n}, at least 3)`);
  // series are drawn in the palette colours of web/src/common.js, the first six here
  const colours = ['#4e79a7', '#f28e2b', '#e15759', '#76b7b2', '#59a14f', '#edc948']
    .map((h) => [1, 3, 5].map((k) => parseInt(h.slice(k, k + 2), 16)));
  await page.evaluate(() => document.querySelectorAll('.sinew-plot canvas').forEach((c, k) => { c.id = `sinew-test-${k}`; }));
  for (let i = 0; i < n; i++) {
    const p = await page.evaluate(pixelsJs, { sel: `#sinew-test-${i}`, match: colours });
    check(p.count > 1500, `report: plot ${i + 1} has its series drawn (${p.count} pixels of their colours)`);
  }
  if (command === 'wbc') {  // the x-y chart: the two soles and their polygon closed, the CoM and ZMP paths
    const xy = await page.evaluate(() => {
      const svg = document.querySelector('.sinew-xy svg');
      if (!svg) return null;
      const long = (e) => e.getAttribute('points').trim().split(/\s+/).length;
      return { polygons: svg.querySelectorAll('polygon').length,
        paths: Array.from(svg.querySelectorAll('polyline')).map(long) };
    });
    check(xy !== null && xy.polygons === 3, `report: x-y chart with the soles and the support polygon (${JSON.stringify(xy)})`);
    check(xy !== null && xy.paths.length === 2 && Math.min(...xy.paths) > 100,
      `report: x-y chart with the CoM and ZMP paths (points: ${xy && xy.paths.join(', ')})`);
  }
  if (command === 'trot') {  // the x-y chart: the base path and the four legs' footholds
    const xy = await page.evaluate(() => {
      const svg = document.querySelector('.sinew-xy svg');
      if (!svg) return null;
      return Array.from(svg.querySelectorAll('polyline')).map((e) => e.getAttribute('points').trim().split(/\s+/).length);
    });
    check(xy !== null && xy.length === 5 && xy[0] > 300 && Math.min(...xy.slice(1)) >= 5,
      `report: x-y chart with the base path and four legs' footholds (points: ${xy && xy.join(', ')})`);
  }
  const rows = await page.evaluate(() => document.querySelectorAll('.sinew-summary tr').length);
  check(rows > 0, `report: summary table (${rows} rows)`);
  await page.screenshot({ path: join(args.screenshots, 'report.png'), fullPage: true });
  await page.close();
});

// replay
await section('replay', async () => {
  const page = await open('replay.html');
  await page.waitForFunction(() => window.sinewReplay && window.sinewReplay.ready, null, { timeout: 20000 });
  await rendered(page);
  const view = '#sinew-view canvas';
  const readout = () => page.evaluate(() => Number(/t = ([\d.]+)/.exec(document.querySelector('#sinew-time').textContent)[1]));
  const p0 = await page.evaluate(pixelsJs, { sel: view });
  check(p0.count > 0.01 * p0.total, `replay: 3-D view drawn (${p0.count} of ${p0.total} pixels not background)`);
  await page.screenshot({ path: join(args.screenshots, 'replay-start.png') });
  const t0 = await readout();
  await page.click('#sinew-play');
  const advanced = await page.waitForFunction((t) => window.sinewReplay.time() > t + 0.05, t0, { timeout: 20000 })
    .then(() => true, () => false);
  const t1 = await readout();
  check(advanced && t1 > t0, `replay: play advances the time read-out (${t0} s -> ${t1} s)`);
  if ((await page.textContent('#sinew-play')) === 'Pause') await page.click('#sinew-play');
  await rendered(page);
  // move the slider: a click at 80 % of its width (10 % if the time is already past the middle;
  // the arm is still in the hold phase and settled after the step, so the picture differs)
  const box = await page.locator('#sinew-slider').boundingBox();
  const before = await page.evaluate(pixelsJs, { sel: view });
  const tb = await readout();
  const end = await page.evaluate(() => Number(document.querySelector('#sinew-slider').max));
  await page.mouse.click(box.x + (tb < 0.5 * end ? 0.8 : 0.1) * box.width, box.y + box.height / 2);
  await rendered(page);
  const ta = await readout();
  const after = await page.evaluate(pixelsJs, { sel: view });
  const changed = after.cells.filter((v, i) => Math.abs(v - before.cells[i]) > 0.002 * v).length;
  check(Math.abs(ta - tb) > 0.1, `replay: the slider moves the time (${tb} s -> ${ta} s)`);
  check(changed > 0, `replay: the slider changes the picture (${changed} of 256 cells)`);
  await page.screenshot({ path: join(args.screenshots, 'replay-slider.png') });
  await page.close();
});

await browser.close();
for (const e of errors) check(false, e);
for (const u of offline) check(false, `network request attempted: ${u}`);
check(errors.length === 0 && offline.length === 0, 'no console errors, page errors or network requests');
console.log(failures ? `browser_test: ${failures} failed` : 'browser_test: all passed');
process.exit(failures ? 1 : 0);
