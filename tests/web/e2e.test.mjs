// End-to-end tests of the browser client in headless Chromium (Debian's /usr/bin/chromium driven by
// playwright-core) against a real `synopset serve` on a free port (issue 8).
//   SYNOPSET_BINARY=build/synopset SYNOPSET_DATASET=DIR node --test e2e.test.mjs
//   SYNOPSET_E2E_MOCK=1 node --test e2e.test.mjs      (the node stand-in server, for client development)
// Screenshots of each step go to $SYNOPSET_E2E_OUT (default: a temporary directory, printed).
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { spawn } from 'node:child_process';
import { mkdtempSync, mkdirSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';

import { GUTTER_CSS, rampColor } from '../../web-client/js/synopbond.js';
import { freePort, untilWith } from './e2e_support.mjs';

const here = dirname(fileURLToPath(import.meta.url));
const DEADLINE_MS = 60_000; // the machine sometimes runs at half speed: generous deadlines
const CHROMIUM = process.env.SYNOPSET_CHROMIUM || '/usr/bin/chromium';
const FLAGS = ['--no-sandbox', '--disable-gpu', '--disable-quic', '--disable-background-networking',
  '--disable-component-update', '--disable-sync', '--no-first-run'];

let server;
let serverLog = '';
let base;
let datasetId;
let context;
let page;
const tmp = mkdtempSync(join(tmpdir(), 'synopset-e2e-'));
const shots = process.env.SYNOPSET_E2E_OUT || join(tmp, 'shots');
mkdirSync(shots, { recursive: true });

const until = untilWith(DEADLINE_MS, () => serverLog);

async function startServer() {
  const port = await freePort();
  let cmd;
  let args;
  if (process.env.SYNOPSET_E2E_MOCK === '1') {
    cmd = process.execPath;
    args = [join(here, 'mock-server.mjs'), '--port', String(port)];
  } else {
    const bin = process.env.SYNOPSET_BINARY;
    const data = process.env.SYNOPSET_DATASET;
    assert.ok(bin && data, 'set SYNOPSET_BINARY and SYNOPSET_DATASET (or SYNOPSET_E2E_MOCK=1)');
    cmd = bin;
    args = ['serve', data, '--host', '127.0.0.1', '--port', String(port), '--cache-dir', join(tmp, 'cache')];
  }
  server = spawn(cmd, args, { stdio: ['ignore', 'pipe', 'pipe'] });
  const log = (d) => { serverLog += d.toString(); };
  server.stdout.on('data', log);
  server.stderr.on('data', log);
  let exited = null;
  server.on('exit', (code, sig) => { exited = `exited with ${code ?? sig}`; });
  base = `http://127.0.0.1:${port}/`;
  await until('/api/health', async () => {
    if (exited) throw new Error(`server ${exited}`);
    const r = await fetch(`${base}api/health`);
    return r.ok;
  });
  const body = await (await fetch(`${base}api/datasets`)).json();
  const list = Array.isArray(body) ? body : body.datasets;
  assert.ok(Array.isArray(list) && list.length > 0, `/api/datasets lists no dataset: ${JSON.stringify(body)}`);
  datasetId = list[0].id;
}

async function openPage(url) {
  const p = await context.newPage();
  p.on('pageerror', (e) => { p.errors.push(String(e)); });
  p.errors = [];
  p.sent = []; // every JSON message the page sends on its WebSockets
  p.received = []; // and every JSON message it receives
  p.on('websocket', (ws) => {
    ws.on('framesent', (f) => {
      if (typeof f.payload === 'string') p.sent.push(JSON.parse(f.payload));
    });
    ws.on('framereceived', (f) => {
      if (typeof f.payload === 'string') p.received.push(JSON.parse(f.payload));
    });
  });
  await p.goto(url);
  return p;
}

/** Downsampled luminance signature of the view canvas (64 × 36 cells). */
async function signature(p) {
  return p.evaluate(() => {
    const c = document.getElementById('view-canvas');
    const small = document.createElement('canvas');
    small.width = 64;
    small.height = 36;
    const ctx = small.getContext('2d');
    ctx.drawImage(c, 0, 0, 64, 36);
    const d = ctx.getImageData(0, 0, 64, 36).data;
    const out = [];
    for (let i = 0; i < d.length; i += 4) out.push(Math.round(0.299 * d[i] + 0.587 * d[i + 1] + 0.114 * d[i + 2]));
    return out;
  });
}
const meanAbsDiff = (a, b) => a.reduce((s, v, i) => s + Math.abs(v - b[i]), 0) / a.length;
const readoutFrame = (p) => p.$eval('#frame-readout', (el) => Number(el.dataset.frame));

before(async () => {
  await startServer();
  context = await chromium.launchPersistentContext(join(tmp, 'profile'), {
    executablePath: CHROMIUM, headless: true, args: FLAGS, viewport: { width: 1100, height: 760 },
  });
  page = await openPage(`${base}?dataset=${encodeURIComponent(datasetId)}&session=e2e`);
  console.log(`# e2e: server ${base}, dataset ${datasetId}, screenshots in ${shots}`);
});

after(async () => {
  await context?.close().catch(() => {});
  if (server && server.exitCode === null) server.kill('SIGTERM');
  if (!process.env.SYNOPSET_E2E_OUT) rmSync(tmp, { recursive: true, force: true });
});

test('the view shows a non-blank image', async () => {
  await until('a drawn, non-blank frame', async () => {
    const n = await page.evaluate(() => window.synopset?.drawn ?? 0);
    if (n === 0) return false;
    const s = await page.evaluate(() => window.synopset.pixelStats());
    return s.max - s.min > 20 ? s : false;
  });
  // The view's box can still change after the first image (the side panels fill in, the layout
  // settles) and the canvas follows it on the next resize: wait for them to agree, not for a time.
  const sized = async () => {
    const s = await page.evaluate(() => window.synopset.pixelStats());
    const box = await page.$eval('#view', (el) => {
      const r = el.getBoundingClientRect();
      return { w: r.width, h: r.height, dpr: devicePixelRatio };
    });
    return { s, w: Math.round(box.w * box.dpr), h: Math.round(box.h * box.dpr) };
  };
  const { s, w, h } = await until('the canvas to match the view size in device pixels', async () => {
    const r = await sized();
    if (r.s.width === r.w && r.s.height === r.h) return r;
    throw new Error(`canvas ${r.s.width}x${r.s.height}, view ${r.w}x${r.h}`);
  });
  assert.equal(s.width, w, 'canvas matches the view width in device pixels');
  assert.equal(s.height, h, 'canvas matches the view height in device pixels');
  const state = await page.evaluate(() => window.synopset.state);
  assert.equal(state.role, 'control');
  assert.equal(state.session, 'e2e');
  await page.screenshot({ path: join(shots, '1-first-image.png') });
  assert.deepEqual(page.errors, []);
});

test('play advances the frame readout', async () => {
  await page.click('#btn-play'); // not yet known whether playing: the button toggles
  const start = await readoutFrame(page);
  if (!(await page.evaluate(() => window.synopset.state.playing))) {
    await until('state.playing', () => page.evaluate(() => window.synopset.state.playing));
  }
  await until('the readout to advance', async () => (await readoutFrame(page)) > start);
  await page.click('#btn-play');
  await until('pause', async () => !(await page.evaluate(() => window.synopset.state.playing)));
  await page.screenshot({ path: join(shots, '2-after-play.png') });
});

test('a click on the SynopBond figure seeks there', async () => {
  await until('SynopBond data', () => page.evaluate(() => {
    const c = document.getElementById('figure-canvas');
    return c.width > 0 && document.getElementById('figure-body').getBoundingClientRect().width > 0;
  }));
  const frames = await page.evaluate(() => window.synopset.state.frames);
  assert.ok(frames > 2, `dataset has ${frames} frames`);
  const box = await page.$eval('#figure-body', (el) => {
    const r = el.getBoundingClientRect();
    return { x: r.left, y: r.top, w: r.width, h: r.height };
  });
  const gutter = GUTTER_CSS; // lane labels
  // The middle of a frame's slice of the plot: no rounding of pointer coordinates crosses into the next.
  const expected = Math.floor(0.3 * frames);
  const cssX = gutter + ((expected + 0.5) / frames) * (box.w - gutter);
  await page.mouse.click(box.x + cssX, box.y + box.h / 2);
  await until(`state.frame == ${expected}`, () => page.evaluate((f) => window.synopset.state.frame === f, expected));
  await until(`a drawn image of frame ${expected}`, () =>
    page.evaluate((f) => window.synopset.lastFrame?.frame === f, expected));
  assert.equal(await readoutFrame(page), expected);
  // People read 1-based frame numbers, the API stays 0-based.
  assert.match(await page.$eval('#frame-readout', (el) => el.textContent), new RegExp(`^frame ${expected + 1} of ${frames} `));
  await page.screenshot({ path: join(shots, '3-after-seek.png') });
});

test('events: next and previous seek to them, the list shows them 1-based and seeks, play runs between them', async () => {
  const frames = await until('events from the server', () => page.evaluate(() => {
    const e = window.synopset.events;
    return e.length > 0 && e.map((x) => x.frame);
  }));
  const at = () => page.evaluate(() => window.synopset.state.frame);
  const shown = () => page.evaluate(() => window.synopset.lastFrame?.frame);
  const start = await at();
  const after = (f) => frames.find((x) => x > f);
  const before = (f) => [...frames].reverse().find((x) => x < f);
  let want = after(start) ?? frames[0];
  if (after(start) === undefined) {
    await page.click(`#btn-events`);
    await page.click(`.event-item[data-frame="${frames[0]}"]`);
    await page.click(`#btn-events-close`);
  } else {
    await page.click('#btn-event-next');
  }
  await until(`frame ${want} (an event)`, async () => (await at()) === want && (await shown()) === want);
  const next = after(want);
  if (next !== undefined) {
    await page.focus('#view');
    await page.keyboard.press(']');
    await until(`the next event at ${next} after ]`, async () => (await at()) === next && (await shown()) === next);
    await page.keyboard.press('[');
    await until(`back to ${want} after [`, async () => (await at()) === want);
    want = next;
  }
  const prev = before(want);
  if (prev !== undefined) {
    await page.click('#btn-event-prev');
    await until(`the previous event at ${prev}`, async () => (await at()) === prev);
  }
  // The list: one line per event with its 1-based frame; a click goes there.
  await page.click('#btn-events');
  const items = await page.$$eval('.event-item', (els) => els.map((el) => ({ frame: Number(el.dataset.frame), text: el.textContent })));
  assert.equal(items.length, Math.min(frames.length, 5000));
  assert.match(items[0].text, new RegExp(`^frame ${(items[0].frame + 1).toLocaleString('en-US')} · `));
  const pick = items[Math.floor(items.length / 2)].frame;
  await page.click(`.event-item[data-frame="${pick}"]`);
  await until(`frame ${pick} from the list`, async () => (await at()) === pick);
  await page.screenshot({ path: join(shots, '3b-events.png') });
  await page.click('#btn-events-close');
  // Play between events: the server says so in its state.
  await page.check('#between-events');
  await page.click('#btn-play');
  await until('playing between events', () => page.evaluate(() => window.synopset.state.playing && window.synopset.state.between_events));
  await page.click('#btn-play');
  await until('paused', () => page.evaluate(() => !window.synopset.state.playing));
  await page.uncheck('#between-events');
});

/** The status key as shown: its frame and the number of each status row. */
const statusKey = (p) => p.$eval('#status-key', (el) => ({
  frame: el.dataset.frame,
  view: document.getElementById('view').dataset.frame,
  counts: Object.fromEntries([...el.querySelectorAll('.status-row')].map((r) =>
    [r.dataset.status, Number(r.querySelector('.status-count').textContent.replace(/,/g, ''))])),
  swatches: [...el.querySelectorAll('.status-swatch')].map((s) => getComputedStyle(s).backgroundColor),
}));

/** Status counts of a frame from REST (frames/{n}/bonds lists one status per nucleotide). */
async function restCounts(frame) {
  const body = await (await fetch(`${base}api/datasets/${encodeURIComponent(datasetId)}/frames/${frame}/bonds`)).json();
  const c = { correct: 0, single: 0, unbonded: 0, incorrect: 0 };
  for (const s of body.status) c[s === 'single_bonded' ? 'incorrect' : s] += 1;
  return c;
}

test('the status key shows the counts of the frame on screen: they sum to the nucleotides and match REST', async () => {
  const strands = await (await fetch(`${base}api/datasets/${encodeURIComponent(datasetId)}/strands`)).json();
  const nucleotides = strands.strands.reduce((n, s) => n + s.length, 0);
  assert.ok(nucleotides > 0);
  for (const move of [null, '#btn-step-fwd', '#btn-step-fwd']) {
    const before = await page.evaluate(() => window.synopset.lastFrame.frame);
    if (move) await page.click(move);
    const key = await until('the key to show the counts of the image on screen', async () => {
      const k = await statusKey(page);
      const sum = Object.values(k.counts).reduce((a, b) => a + b, 0);
      if (k.frame === '' || k.frame !== k.view || (move && Number(k.frame) === before)) return false;
      return sum === nucleotides ? k : false;
    });
    assert.deepEqual(Object.keys(key.counts), ['correct', 'single', 'unbonded', 'incorrect']);
    assert.deepEqual(key.counts, await restCounts(Number(key.frame)), `frame ${key.frame}`);
    assert.equal(new Set(key.swatches).size, 4, `four distinct status colours: ${key.swatches}`);
  }
  assert.ok(await page.$eval('#status-key', (el) => el.getBoundingClientRect().height > 0), 'the key is visible');
  await page.screenshot({ path: join(shots, '3b-status-key.png') });
});

test('a level click changes the image', async () => {
  const before = await signature(page);
  const level = await page.evaluate(() => window.synopset.state.level);
  const target = Math.round(level) === 2 ? 1 : 2;
  await page.click(`.level-name[data-level="${target}"]`);
  await until(`a drawn image at level ${target}`, () =>
    page.evaluate((t) => Math.abs((window.synopset.lastFrame?.level ?? 0) - t) < 1e-3, target));
  await until('state level', () => page.evaluate((t) => Math.abs(window.synopset.state.level - t) < 1e-3, target));
  await new Promise((r) => setTimeout(r, 300));
  const afterSig = await signature(page);
  const diff = meanAbsDiff(before, afterSig);
  await page.screenshot({ path: join(shots, `4-level-${target}.png`) });
  assert.ok(diff > 2, `image changed too little after the level click (mean |Δ| = ${diff.toFixed(2)})`);
});

test('during a transition the level label and slider show the level of the image on screen', async () => {
  const start = await page.evaluate(() => window.synopset.state.level);
  const target = start < 4 ? 6 : 1;
  await page.click(`.level-name[data-level="${target}"]`); // a smooth transition (LEVEL_TRANSITION_MS)
  let ahead = 0;
  const deadline = Date.now() + 8000;
  while (Date.now() < deadline) {
    const s = await page.evaluate(() => ({
      label: Number(document.getElementById('view-level').dataset.level),
      slider: Number(document.getElementById('level').value),
      view: Number(document.getElementById('view').dataset.level),
      image: window.synopset.lastFrame?.level, state: window.synopset.state.level,
    }));
    assert.equal(s.label, s.image, `label ${s.label} vs image ${s.image}`);
    assert.equal(s.view, s.image, `#view data-level ${s.view} vs image ${s.image}`);
    assert.ok(Math.abs(s.slider - s.image) < 0.011, `slider ${s.slider} vs image ${s.image}`);
    if (Math.abs(s.state - s.image) > 0.05) ahead += 1;
    if (Math.abs(s.image - target) < 1e-3) break;
    await new Promise((r) => setTimeout(r, 40));
  }
  assert.ok(Math.abs((await page.evaluate(() => window.synopset.lastFrame.level)) - target) < 1e-3, 'reached the target');
  if (!process.env.SYNOPSET_E2E_MOCK) assert.ok(ahead > 0, 'the state never ran ahead of the image: no transition was seen');
});

test('the keyboard steers: 1-7, space, arrows, ? overlay', async () => {
  await page.focus('#view');
  await page.keyboard.press('3');
  await until('level 3 from the keyboard', () => page.evaluate(() => Math.abs(window.synopset.state.level - 3) < 1e-3));
  const f0 = await page.evaluate(() => window.synopset.state.frame);
  await page.keyboard.press('ArrowRight');
  await until(`frame ${f0 + 1} after →`, () => page.evaluate((f) => window.synopset.state.frame === f, f0 + 1));
  await page.keyboard.press('ArrowLeft');
  await until(`frame ${f0} after ←`, () => page.evaluate((f) => window.synopset.state.frame === f, f0));
  await page.keyboard.press(' ');
  await until('playing after space', () => page.evaluate(() => window.synopset.state.playing));
  await page.keyboard.press(' ');
  await until('paused after space', () => page.evaluate(() => !window.synopset.state.playing));
  await page.keyboard.press('?');
  assert.equal(await page.$eval('#help', (el) => !el.hidden), true, '? opens the help overlay');
  await page.screenshot({ path: join(shots, '6-help.png') });
  await page.keyboard.press('Escape');
  assert.equal(await page.$eval('#help', (el) => el.hidden), true, 'Esc closes it');
});

test('the screenshot button downloads a full-quality PNG from the server', async () => {
  await page.selectOption('#shot-format', 'png');
  const [download] = await Promise.all([page.waitForEvent('download', { timeout: DEADLINE_MS }),
    page.click('#btn-screenshot')]);
  assert.match(download.suggestedFilename(), /\.png$/);
  const path = join(tmp, 'shot.png');
  await download.saveAs(path);
  const bytes = readFileSync(path);
  assert.deepEqual([...bytes.subarray(0, 8)], [137, 80, 78, 71, 13, 10, 26, 10], 'PNG signature');
  const shot = await page.evaluate(() => window.synopset.lastScreenshot);
  assert.equal(shot.kind, 2);
  assert.equal(shot.bytes, bytes.length);
  assert.equal(bytes.readUInt32BE(16), shot.width, 'PNG width matches the frame header');
});

test('reordering strands changes the heatbar array', async () => {
  await page.keyboard.press('2');
  await until('level 2', () => page.evaluate(() => Math.abs((window.synopset.lastFrame?.level ?? 0) - 2) < 1e-3));
  await new Promise((r) => setTimeout(r, 500));
  const before = await signature(page);
  await page.click('#btn-strands');
  const ids = await page.$$eval('#strand-list li', (li) => li.map((x) => Number(x.dataset.strand)));
  assert.ok(ids.length >= 2, `strand list has ${ids.length} strands`);
  await page.focus('#strand-list li:first-child');
  await page.keyboard.press('Alt+ArrowDown');
  const now = await page.$$eval('#strand-list li', (li) => li.map((x) => Number(x.dataset.strand)));
  assert.deepEqual(now, [ids[1], ids[0], ...ids.slice(2)]);
  await until('a changed image after strand_order', async () => meanAbsDiff(before, await signature(page)) > 1);
  await page.screenshot({ path: join(shots, '7-strand-order.png') });
  await page.click('#btn-strands-close');
});

test('mouse drag orbits, wheel zooms and a touch pinch zooms the camera', async () => {
  await page.keyboard.press('6'); // All-NT: an orbit camera on the simulated structure
  await until('level 6', () => page.evaluate(() => Math.abs((window.synopset.lastFrame?.level ?? 0) - 6) < 1e-3));
  if (!(await page.$eval('#auto-camera', (el) => el.checked))) await page.click('#auto-camera');
  await until('auto camera on', () => page.evaluate(() => window.synopset.state.auto_camera === true));
  const box = await page.$eval('#view', (el) => {
    const r = el.getBoundingClientRect();
    return { x: r.left + r.width / 2, y: r.top + r.height / 2 };
  });
  const changed = async (what, act, op, check) => {
    await new Promise((r) => setTimeout(r, 400));
    const before = await signature(page);
    const mark = page.sent.length;
    await act();
    await until(`the image to change after ${what}`, async () => meanAbsDiff(before, await signature(page)) > 1);
    const cams = page.sent.slice(mark).filter((m) => m.type === 'camera' && m.op === op);
    assert.ok(cams.length > 0 && cams.every(check), `${what} sent camera ${op}: ${JSON.stringify(cams)}`);
  };
  await changed('an orbit drag', async () => {
    await page.mouse.move(box.x, box.y);
    await page.mouse.down();
    for (let i = 1; i <= 10; ++i) await page.mouse.move(box.x + i * 12, box.y + i * 3);
    await page.mouse.up();
  }, 'orbit', (m) => m.dx > 0 && m.dy > 0);
  // Orbit above ran with the auto camera keeping the structure in view; zoom and pan need it off.
  if (await page.$eval('#auto-camera', (el) => el.checked)) await page.click('#auto-camera');
  await until('auto camera off', () => page.evaluate(() => window.synopset.state.auto_camera === false));
  await changed('the wheel', async () => {
    await page.mouse.move(box.x, box.y);
    for (let i = 0; i < 5; ++i) await page.mouse.wheel(0, -120);
  }, 'zoom', (m) => m.factor > 1);
  const cdp = await context.newCDPSession(page);
  // The wheel zoomed in; pinch the fingers together to zoom out (away from any near limit).
  await changed('a pinch', async () => {
    const pts = (d) => [{ x: box.x - d, y: box.y, id: 1 }, { x: box.x + d, y: box.y, id: 2 }];
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: pts(160) });
    for (let d = 150; d >= 30; d -= 10) await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: pts(d) });
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  }, 'zoom', (m) => m.factor < 1);
  await changed('a shift-drag', async () => {
    await page.keyboard.down('Shift');
    await page.mouse.move(box.x, box.y);
    await page.mouse.down();
    for (let i = 1; i <= 6; ++i) await page.mouse.move(box.x - i * 8, box.y);
    await page.mouse.up();
    await page.keyboard.up('Shift');
  }, 'pan', (m) => m.dx < 0);
  await cdp.detach();
  await page.screenshot({ path: join(shots, '7c-camera.png') });
  await page.click('#auto-camera');
  await until('auto camera on', () => page.evaluate(() => window.synopset.state.auto_camera === true));
});

/** Up to 25 places (page coordinates) spread over the view where the canvas shows something other than the background (its corner's colour). */
const drawnSpots = (p) => p.evaluate(() => {
  const c = document.getElementById('view-canvas');
  const r = c.getBoundingClientRect();
  const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
  const at = (x, y) => 4 * (y * c.width + x);
  const bg = [d[at(2, 2)], d[at(2, 2) + 1], d[at(2, 2) + 2]];
  const out = [];
  for (let y = 4; y < c.height - 4; y += Math.max(1, Math.floor(c.height / 60)))
    for (let x = 4; x < c.width - 4; x += Math.max(1, Math.floor(c.width / 80))) {
      const i = at(x, y);
      if (Math.abs(d[i] - bg[0]) + Math.abs(d[i + 1] - bg[1]) + Math.abs(d[i + 2] - bg[2]) <= 90) continue;
      const p = { x: r.left + ((x + 0.5) * r.width) / c.width, y: r.top + ((y + 0.5) * r.height) / c.height };
      if (document.elementFromPoint(p.x, p.y) === c) out.push(p); // not under a key or a label
    }
  const step = Math.max(1, Math.floor(out.length / 25));
  return out.filter((_, k) => k % step === 0).slice(0, 25);
});

test('a click on the view shows what is drawn there: strand, base, status, partner, 1-based frame', async () => {
  await page.keyboard.press('6');
  await until('level 6', () => page.evaluate(() => Math.abs((window.synopset.lastFrame?.level ?? 0) - 6) < 1e-3));
  // Click at up to 25 drawn places until a click lands on a nucleotide.
  const spots = await drawnSpots(page);
  assert.ok(spots.length > 0, 'the view shows nothing but background at level 6');
  let text = null;
  for (let i = 0; i < spots.length && !text; ++i) {
    const mark = page.sent.length, heard = page.received.length;
    const shownBefore = await page.evaluate(() => window.synopset.lastFrame.seq);
    await page.mouse.click(spots[i].x, spots[i].y);
    const picks = await until('the click to send pick', async () => {
      const sent = page.sent.slice(mark).filter((m) => m.type === 'pick');
      return sent.length > 0 ? sent : false;
    });
    // The image on screen when the click came (a newer one may have been drawn since).
    const shownAfter = await page.evaluate(() => window.synopset.lastFrame.seq);
    assert.ok(picks[0].seq >= shownBefore && picks[0].seq <= shownAfter,
      `pick names image ${picks[0].seq}, not one shown around the click (${shownBefore} to ${shownAfter})`);
    // The answer to this pick (or a refusal), however long the render thread takes under load.
    const answer = await until('the answer to the pick', async () => page.received.slice(heard).find((m) =>
      (m.type === 'picked' && m.seq === picks[0].seq) || (m.type === 'error' && /^(no_image|pick_failed)$/.test(m.code))));
    if (answer.type === 'error') continue;
    await new Promise((r) => setTimeout(r, 100));
    const tip = await page.$eval('#tooltip', (el) => (el.hidden ? null : el.textContent));
    if (tip && /strand \d+/.test(tip)) text = tip;
  }
  assert.ok(text, 'no click showed a nucleotide');
  const frame = await page.evaluate(() => window.synopset.lastFrame.frame);
  assert.match(text, new RegExp(`frame ${frame + 1}\\b`));
  assert.match(text, /(correct|incorrect|unbonded|single)/);
  assert.match(text, /(paired with #\d+, E_HB -?\d|no hydrogen bond)/);
  await page.screenshot({ path: join(shots, '7d-pick.png') });
  assert.deepEqual(page.errors, []);
  // The tooltip stays until the next press: clear it so it covers nothing the next tests sample; the
  // clicks selected strands: clear that too.
  await page.evaluate(() => { document.getElementById('tooltip').hidden = true; });
  await page.click('#btn-select-clear');
  await until('nothing selected', () => page.evaluate(() => (window.synopset.selection?.count ?? 0) === 0));
});

test('the view follows the window size and device pixel ratio (resize)', async () => {
  const cdp = await context.newCDPSession(page);
  await cdp.send('Emulation.setDeviceMetricsOverride', { width: 900, height: 640, deviceScaleFactor: 2, mobile: false });
  try {
    const want = await until('the canvas at 2 device pixels per CSS pixel', () => page.evaluate(() => {
      const v = document.getElementById('view').getBoundingClientRect();
      const c = document.getElementById('view-canvas');
      const w = Math.round(v.width * devicePixelRatio);
      const h = Math.round(v.height * devicePixelRatio);
      return devicePixelRatio === 2 && c.width === w && c.height === h ? { w, h } : false;
    }));
    await until(`a streamed frame of ${want.w}×${want.h}`, () => page.evaluate((s) => {
      const f = window.synopset.lastFrame;
      return f && f.width === s.w && f.height === s.h;
    }, want));
    await page.screenshot({ path: join(shots, '7b-dpr2.png') });
  } finally {
    await cdp.send('Emulation.clearDeviceMetricsOverride');
    await cdp.detach();
  }
  await until('the canvas back at 1 device pixel per CSS pixel', () => page.evaluate(() => {
    const v = document.getElementById('view').getBoundingClientRect();
    return document.getElementById('view-canvas').width === Math.round(v.width * devicePixelRatio);
  }));
});

test('a second page opened with the share link shows the same frame index', async () => {
  await page.click('#btn-share');
  const url = await page.$eval('#share-url', (el) => el.value);
  assert.match(url, /[?&]session=e2e(&|$)/);
  assert.match(url, new RegExp(`[?&]dataset=${encodeURIComponent(datasetId)}(&|$)`));
  const viewer = await openPage(url);
  try {
    await until('viewer state', () => viewer.evaluate(() => window.synopset?.state?.role === 'watch'));
    const frame = await page.evaluate(() => window.synopset.state.frame);
    await until(`viewer frame ${frame}`, async () => (await readoutFrame(viewer)) === frame);
    assert.equal(await viewer.$eval('#btn-play', (b) => b.disabled), true, 'viewer cannot steer');
    assert.equal(await viewer.$eval('#watch-banner', (b) => !b.hidden), true, 'viewer is told it watches');
    // The viewer follows the controller.
    await page.click('#btn-step-fwd');
    await until(`viewer frame ${frame + 1}`, async () => (await readoutFrame(viewer)) === frame + 1);
    await until('viewer image', () => viewer.evaluate((f) => window.synopset.lastFrame?.frame === f, frame + 1));
    await viewer.screenshot({ path: join(shots, '5-viewer.png') });
    assert.deepEqual(viewer.errors, []);
  } finally {
    await viewer.close();
  }
});

test('after a dropped connection the client resumes the same session and frame', async () => {
  const before = await page.evaluate(() => window.synopset.state);
  await page.evaluate(() => window.synopset.drop());
  await until('reconnecting status', () => page.$eval('#conn', (el) => el.dataset.state !== 'open'), 10_000);
  await until('reconnected', () => page.$eval('#conn', (el) => el.dataset.state === 'open'));
  await until('state after reconnect', () => page.evaluate((f) => {
    const s = window.synopset.state;
    return s.role === 'control' && s.frame === f;
  }, before.frame));
  const s = await page.evaluate(() => window.synopset.state);
  assert.equal(s.session, before.session);
  assert.equal(s.playing, before.playing);
  assert.ok(Math.abs(s.level - before.level) < 1e-3);
  assert.deepEqual(page.errors, []);
});

test('an unknown dataset gives a readable error and no reconnect loop', async () => {
  const p = await openPage(`${base}?dataset=no-such-dataset-42&session=e2e-missing`);
  try {
    await until('failed status', () => p.$eval('#conn', (el) => el.dataset.state === 'failed'));
    const text = await p.$eval('#view-empty', (el) => (el.hidden ? '' : el.textContent));
    assert.match(text, /no-such-dataset-42|no dataset/i);
    await p.screenshot({ path: join(shots, '8-unknown-dataset.png') });
  } finally {
    await p.close();
  }
});

test('without ?dataset the page says it is loading the list, then offers a chooser with each state', async () => {
  const p = await context.newPage();
  p.errors = [];
  p.on('pageerror', (e) => { p.errors.push(String(e)); });
  let release;
  const held = new Promise((r) => { release = r; });
  await p.route(/\/api\/datasets$/, async (route) => {
    await held; // keep the list pending long enough to see the loading state
    await route.fulfill({ json: { datasets: [
      { id: 'a', name: 'A', ready: true, progress: { phase: 'ready' } },
      { id: 'b', name: 'B', ready: false, progress: { phase: 'indexing', index: { fraction: 0.4 } } },
    ] } });
  });
  try {
    await p.goto(base);
    await until('loading status', () => p.$eval('#conn', (el) => el.dataset.state === 'loading'));
    assert.match(await p.$eval('#conn-text', (el) => el.textContent), /loading datasets/);
    release();
    await until('the chooser', () => p.$('.chooser-card a'));
    const links = await p.$$eval('.chooser-card a', (as) => as.map((a) => a.textContent));
    assert.deepEqual(links, ['a — A', 'b — B · indexing 40 %']);
    assert.equal(await p.$eval('#conn-text', (el) => el.textContent), 'choose a dataset');
    assert.deepEqual(p.errors, []);
  } finally {
    await p.close();
  }
});

// ---- issue 21: keys, swatches, the palette toggle, hover, the truth of the controls ----------------

/** The colour the page shows at CSS point (x, y), read from a real screenshot of the page: [r, g, b]. */
async function pagePixel(p, x, y) {
  const png = await p.screenshot({ clip: { x: Math.floor(x), y: Math.floor(y), width: 1, height: 1 } });
  return p.evaluate(async (b64) => {
    const img = new Image();
    img.src = `data:image/png;base64,${b64}`;
    await img.decode();
    const c = document.createElement('canvas');
    c.width = img.width;
    c.height = img.height;
    const ctx = c.getContext('2d');
    ctx.drawImage(img, 0, 0);
    return Array.from(ctx.getImageData(0, 0, 1, 1).data.slice(0, 3));
  }, png.toString('base64'));
}
/** The page's colour at the centre of each element matching `selector`. */
async function pixelsOf(p, selector) {
  const centres = await p.$$eval(selector, (els) => els.map((el) => {
    const r = el.getBoundingClientRect();
    return { x: r.left + r.width / 2, y: r.top + r.height / 2, w: r.width, h: r.height };
  }));
  const out = [];
  for (const c of centres) {
    assert.ok(c.w > 0 && c.h > 0, `${selector} is visible`);
    out.push(await pagePixel(p, c.x, c.y));
  }
  return out;
}
const hexRgb = (hex) => [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16));
/** Asserts two lists of [r, g, b] agree within 2 per channel (PNG screenshots are exact; allow rounding). */
function sameColours(got, want, what) {
  assert.equal(got.length, want.length, `${what}: ${got.length} colours, expected ${want.length}`);
  got.forEach((c, i) => assert.ok(c.every((v, k) => Math.abs(v - want[i][k]) <= 2),
    `${what}[${i}]: page shows rgb(${c}), expected rgb(${want[i]})`));
}
const imageLevel = (p) => p.evaluate(() => window.synopset.lastFrame?.level ?? 0);
const pressLevel = async (p, level) => {
  await p.focus('#view');
  await p.keyboard.press(String(level));
  // The level animation ends exactly on the target (levels travel in steps of 1/1000: 2.001 is still moving).
  await until(`an image at level ${level}`, async () => Math.abs((await imageLevel(p)) - level) < 1e-6);
};

test('the status key shows the palette message\'s colours, sampled from the page', async () => {
  const colours = await until('a palette message', () => page.evaluate(() => window.synopset.colours));
  await page.screenshot({ path: join(shots, '9-status-key-palette.png') });
  sameColours(await pixelsOf(page, '#status-key .status-swatch'),
    ['correct', 'single', 'unbonded', 'incorrect'].map((k) => hexRgb(colours.status[k])), 'status key');
});

test('base-type and element keys show while levels 6 and 7 are drawn, in the palette message\'s colours', async () => {
  const keys = () => page.evaluate(() => ({
    level: Number(document.getElementById('view').dataset.level),
    base: !document.getElementById('base-key').hidden,
    element: !document.getElementById('element-key').hidden,
  }));
  await pressLevel(page, 4);
  assert.deepEqual(await keys(), { level: 4, base: false, element: false });
  await pressLevel(page, 6);
  assert.deepEqual(await keys(), { level: 6, base: true, element: false });
  const colours = await page.evaluate(() => window.synopset.colours);
  sameColours(await pixelsOf(page, '#base-key .key-swatch'), ['A', 'C', 'G', 'T', 'other'].map((k) => hexRgb(colours.base[k])),
    'base key');
  await page.screenshot({ path: join(shots, '10-base-key.png') });
  // Through the 6 -> 7 transition, each image's keys follow its header's level.
  await page.keyboard.press('7');
  let between = 0;
  const deadline = Date.now() + 8000;
  while (Date.now() < deadline) {
    const k = await keys();
    assert.equal(k.base, k.level < 7 - 1e-6, `base key at level ${k.level}`);
    assert.equal(k.element, k.level > 6 + 1e-6, `element key at level ${k.level}`);
    if (k.level > 6 && k.level < 7) between += 1;
    if (Math.abs(k.level - 7) < 1e-6) break;
    await new Promise((r) => setTimeout(r, 40));
  }
  assert.deepEqual(await keys(), { level: 7, base: false, element: true });
  sameColours(await pixelsOf(page, '#element-key .key-swatch'),
    ['C', 'N', 'O', 'P', 'H', 'other'].map((k) => hexRgb(colours.element[k])), 'element key');
  await page.screenshot({ path: join(shots, '11-element-key.png') });
  if (!process.env.SYNOPSET_E2E_MOCK) assert.ok(between > 0, 'no image between levels 6 and 7 was seen');
  await pressLevel(page, 2);
  assert.deepEqual(await keys(), { level: 2, base: false, element: false });
});

test('strand swatches: the strand list and the SynopBond lane labels show each strand\'s /strands colour', async () => {
  const body = await (await fetch(`${base}api/datasets/${encodeURIComponent(datasetId)}/strands`)).json();
  const colourOf = new Map(body.strands.map((s) => [s.id, s.colour]));
  assert.ok([...colourOf.values()].every((c) => /^#[0-9a-f]{6}$/i.test(c)), 'every strand has a colour');
  // Identity colours never reuse a status colour.
  const status = Object.values((await page.evaluate(() => window.synopset.colours)).status).map((c) => c.toLowerCase());
  assert.ok([...colourOf.values()].every((c) => !status.includes(c.toLowerCase())), 'a strand has a status colour');
  await page.click('#btn-strands');
  try {
    const ids = await page.$$eval('#strand-list li', (li) => li.map((x) => Number(x.dataset.strand)));
    assert.equal(ids.length, colourOf.size);
    sameColours(await pixelsOf(page, '#strand-list .strand-swatch'), ids.map((id) => hexRgb(colourOf.get(id))), 'strand list');
    await page.screenshot({ path: join(shots, '12-strand-swatches.png') });
  } finally {
    await page.click('#btn-strands-close');
  }
  // The lane labels: a chip of each lane's strand colour in the figure's gutter, lanes in the list's order.
  const order = await page.$$eval('#strand-list li', (li) => li.map((x) => Number(x.dataset.strand)));
  const lanes = await page.$eval('#figure-body', (el) => {
    const r = el.getBoundingClientRect();
    return { x: r.left, y: r.top, h: r.height };
  });
  const laneH = (lanes.h - 8) / order.length; // under the event strip (8 CSS px)
  const chips = [];
  for (let i = 0; i < order.length; ++i) chips.push(await pagePixel(page, lanes.x + 4, lanes.y + 8 + (i + 0.5) * laneH));
  sameColours(chips, order.map((id) => hexRgb(colourOf.get(id))), 'lane chips');
});

test('hovering a SynopBond lane shows the strand, the 1-based frame and bonded / correct / length of that frame', async () => {
  const frames = await page.evaluate(() => window.synopset.state.frames);
  const strands = (await (await fetch(`${base}api/datasets/${encodeURIComponent(datasetId)}/strands`)).json()).strands;
  const order = await page.$$eval('#strand-list li', (li) => li.map((x) => Number(x.dataset.strand)));
  const box = await page.$eval('#figure-body', (el) => {
    const r = el.getBoundingClientRect();
    return { x: r.left, y: r.top, w: r.width, h: r.height };
  });
  const frame = Math.floor(0.3 * frames);
  const cssX = GUTTER_CSS + ((frame + 0.5) / frames) * (box.w - GUTTER_CSS); // the middle of the frame's slice
  const laneH = (box.h - 8) / order.length;
  const id = order[0];
  const row = (await (await fetch(`${base}api/datasets/${encodeURIComponent(datasetId)}/synopbond?from=${frame}&to=${frame + 1}`)).json()).frames[0];
  const length = strands.find((s) => s.id === id).length;
  const name = strands.find((s) => s.id === id).name ?? `strand ${id}`;
  await page.mouse.move(box.x + cssX, box.y + 8 + 0.5 * laneH);
  const want = `${name} · frame ${frame + 1} of ${frames} · bonded ${row.bonded[id - 1]} / correct ${row.correct[id - 1]} / length ${length} nt`;
  const tip = () => page.$eval('#tooltip', (el) => (el.hidden ? '' : el.textContent));
  await until(`the tooltip "${want}"`, async () => {
    const text = await tip();
    if (text === want) return true;
    throw new Error(`tooltip "${text}"`);
  });
  await page.screenshot({ path: join(shots, '13-figure-hover.png') });
  // Over the lane label: the strand and its colour.
  await page.mouse.move(box.x + 20, box.y + 8 + 0.5 * laneH);
  const label = await page.$eval('#tooltip', (el) => el.textContent);
  assert.equal(label, `${name} · length ${length} nt · colour ${strands.find((s) => s.id === id).colour}`);
  await page.mouse.move(box.x + box.w / 2, box.y - 40); // off the figure
  await until('the tooltip hidden', () => page.$eval('#tooltip', (el) => el.hidden));
});

test('the SynopBond figure reads the paper\'s way on its pixels: lanes on the green ramp, more bonded frames darker', async () => {
  const frames = await page.evaluate(() => window.synopset.state.frames);
  const order = await page.$$eval('#strand-list li', (li) => li.map((x) => Number(x.dataset.strand)));
  const rows = (await (await fetch(`${base}api/datasets/${encodeURIComponent(datasetId)}/synopbond?from=0&to=${frames}`)).json());
  const id = order[0];
  const fraction = new Map(rows.frames.map((r) => [r.frame, r.bonded[id - 1] / rows.strand_lengths[id - 1]]));
  // Lane 0 across the plot, one sample per 2 % of its width, in device pixels of the figure's canvas.
  const samples = await page.evaluate(({ gutterCss, total }) => {
    const c = document.getElementById('figure-canvas');
    const dpr = devicePixelRatio || 1;
    const gutter = gutterCss * dpr;
    const y = Math.round(10 * dpr);
    const plotW = c.width - gutter;
    const out = [];
    for (let i = 1; i < 50; ++i) {
      const x = Math.round(gutter + (i / 50) * plotW);
      const frame = Math.floor(((x + 0.5 - gutter) / plotW) * total);
      out.push({ frame, rgb: Array.from(c.getContext('2d').getImageData(x, y, 1, 1).data.slice(0, 3)) });
    }
    return out;
  }, { gutterCss: GUTTER_CSS, total: frames });
  const lstar = ([r, g, b]) => {
    const lin = (v) => { const x = v / 255; return x <= 0.04045 ? x / 12.92 : ((x + 0.055) / 1.055) ** 2.4; };
    const yy = 0.2126729 * lin(r) + 0.7151522 * lin(g) + 0.072175 * lin(b);
    return yy > 216 / 24389 ? 116 * Math.cbrt(yy) - 16 : (24389 / 27) * yy;
  };
  // Pixels on the lane's ramp only: not the current-frame line, not an event mark.
  const palette = await page.evaluate(() => window.synopset.colours.name);
  const ramp = Array.from({ length: 101 }, (_, i) => rampColor(i / 100, palette).match(/\d+/g).map(Number));
  const onRamp = (rgb) => ramp.some((c) => c.every((v, k) => Math.abs(v - rgb[k]) <= 4));
  const known = samples.filter((s) => fraction.has(s.frame) && onRamp(s.rgb));
  assert.ok(known.length > 25, `only ${known.length} of ${samples.length} samples are on the ramp`);
  let pairs = 0;
  for (const a of known) {
    for (const b of known) {
      if (fraction.get(a.frame) < fraction.get(b.frame) + 0.3) continue;
      pairs += 1;
      assert.ok(lstar(a.rgb) + 5 < lstar(b.rgb), `frame ${a.frame} (bonded ${fraction.get(a.frame).toFixed(2)}, ` +
        `rgb(${a.rgb})) should be darker than frame ${b.frame} (bonded ${fraction.get(b.frame).toFixed(2)}, rgb(${b.rgb}))`);
    }
  }
  assert.ok(pairs > 0, 'the lane never changed its bonded fraction by 0.3: no direction to see');
  // The colour bar runs the same way: light at 0, dark at 1.
  const bar = await page.$eval('#legend-ramp', (el) => {
    const r = el.getBoundingClientRect();
    return { x0: r.left + 3, x1: r.right - 3, y: r.top + r.height / 2 };
  });
  assert.ok(lstar(await pagePixel(page, bar.x0, bar.y)) > lstar(await pagePixel(page, bar.x1, bar.y)) + 40, 'colour bar');
});

test('the frame readout on the last frame says "frame N of N"', async () => {
  const frames = await page.evaluate(() => window.synopset.state.frames);
  await page.$eval('#scrubber', (el) => {
    el.value = el.max;
    el.dispatchEvent(new Event('input'));
    el.dispatchEvent(new Event('change'));
  });
  await until(`an image of the last frame (${frames - 1})`, () =>
    page.evaluate((f) => window.synopset.lastFrame?.frame === f, frames - 1));
  assert.match(await page.$eval('#frame-readout', (el) => el.textContent), new RegExp(`^frame ${frames} of ${frames} · step `));
  assert.equal(await page.$eval('#scrubber', (el) => el.title), `frame ${frames} of ${frames}`);
  await page.screenshot({ path: join(shots, '14-last-frame.png') });
});

test('auto level holds the level on screen while paused, and resumes its speed bands on play', async () => {
  await pressLevel(page, 2);
  await page.$eval('#scrubber', (el) => {
    el.value = '0';
    el.dispatchEvent(new Event('input'));
    el.dispatchEvent(new Event('change'));
  });
  await until('frame 0', () => page.evaluate(() => window.synopset.lastFrame?.frame === 0));
  if (!(await page.$eval('#auto-level', (el) => el.checked))) await page.click('#auto-level');
  await until('auto level on', () => page.evaluate(() => window.synopset.state.auto_level === true));
  // Paused: well past the auto level's transition time, the picture and the state keep level 2.
  await new Promise((r) => setTimeout(r, 1500));
  assert.equal(await imageLevel(page), 2, 'the image on screen kept its level');
  assert.equal(await page.evaluate(() => window.synopset.state.level), 2, 'the state kept its level');
  assert.equal(await page.$eval('#view-level', (el) => Number(el.dataset.level)), 2, 'the label kept its level');
  if (!process.env.SYNOPSET_E2E_MOCK) {
    // Playing at 30 frames/s: the speed band of level 5 (server/playback auto_level_for_speed).
    await page.$eval('#speed', (el, v) => {
      el.value = String(v);
      el.dispatchEvent(new Event('input'));
      el.dispatchEvent(new Event('change'));
    }, Math.round(1000 * (Math.log10(30) - Math.log10(0.1)) / (Math.log10(10000) - Math.log10(0.1))));
    await until('speed ~30', () => page.evaluate(() => Math.abs(window.synopset.state.speed - 30) < 1));
    await page.click('#btn-play');
    await until('the state level at the speed band (5)', () => page.evaluate(() => window.synopset.state.level === 5));
    await until('an image past level 2', async () => (await imageLevel(page)) > 2.01);
    await until('the end of playback', () => page.evaluate(() => !window.synopset.state.playing), 30_000);
    const held = await page.evaluate(() => window.synopset.state.level);
    await new Promise((r) => setTimeout(r, 1000));
    assert.equal(await page.evaluate(() => window.synopset.state.level), held, 'at the end the level holds');
  }
  await page.click('#auto-level');
  await until('auto level off', () => page.evaluate(() => window.synopset.state.auto_level === false));
});

test('the resolution control says what playback and stills use', async () => {
  const note = () => page.$eval('#render-note', (el) => ({ text: el.textContent, preset: el.dataset.preset }));
  await until('paused', () => page.evaluate(() => !window.synopset.state.playing));
  assert.deepEqual(await note(), { preset: 'full', text: 'paused · playback 50 %, still 100 %' });
  await page.selectOption('#resolution', '0.5');
  assert.deepEqual(await note(), { preset: 'full', text: 'paused · playback 25 %, still 50 %' });
  await page.$eval('#scrubber', (el) => {
    el.value = '0';
    el.dispatchEvent(new Event('input'));
  });
  await page.click('#btn-play');
  await until('playing', () => page.evaluate(() => window.synopset.state.playing));
  assert.deepEqual(await note(), { preset: 'interactive', text: 'playing · playback 25 %, still 50 %' });
  await page.click('#btn-play');
  await until('paused', () => page.evaluate(() => !window.synopset.state.playing));
  await page.selectOption('#resolution', '1');
});

test('the palette toggle recolours the view, the keys and the figure, for watchers too, and is remembered', async () => {
  const start = await page.evaluate(() => window.synopset.colours.name);
  const other = start === 'cvd' ? 'default' : 'cvd';
  await pressLevel(page, 1); // the Progress Bar: status colours fill the picture
  await page.$eval('#scrubber', (el) => {
    el.value = '0'; // early: much of it bonded as designed
    el.dispatchEvent(new Event('input'));
    el.dispatchEvent(new Event('change'));
  });
  await until('frame 0', () => page.evaluate(() => window.synopset.lastFrame?.frame === 0));
  await new Promise((r) => setTimeout(r, 600));
  const oldCorrect = hexRgb((await page.evaluate(() => window.synopset.colours)).status.correct);
  // View pixels (every 4th in each direction) within 12 per channel of a colour.
  const near = (rgb) => page.evaluate((want) => {
    const c = document.getElementById('view-canvas');
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let n = 0;
    for (let y = 0; y < c.height; y += 4) {
      for (let x = 0; x < c.width; x += 4) {
        const i = 4 * (y * c.width + x);
        if (Math.abs(d[i] - want[0]) <= 12 && Math.abs(d[i + 1] - want[1]) <= 12 && Math.abs(d[i + 2] - want[2]) <= 12) n += 1;
      }
    }
    return n;
  }, rgb);
  const oldBefore = await near(oldCorrect);
  assert.ok(oldBefore > 20, `the Progress Bar shows "correct" (${oldCorrect}) in ${oldBefore} samples only`);
  const barBefore = await page.$eval('#legend-ramp', (el) => getComputedStyle(el).backgroundImage);
  const mark = page.sent.length;
  await page.selectOption('#palette', other);
  const hello = page.sent.slice(mark).find((m) => m.type === 'hello');
  assert.ok(hello, 'the toggle sends hello');
  assert.equal(hello.palette, other);
  await until(`a palette message '${other}'`, () => page.evaluate((n) => window.synopset.colours.name === n, other));
  assert.equal(await page.evaluate(() => localStorage.getItem('synopset.palette')), other, 'remembered');
  const colours = await page.evaluate(() => window.synopset.colours);
  // The view: a new picture, its bonded part in the new "correct" colour instead of the old one.
  const newCorrect = hexRgb(colours.status.correct);
  await until('the view in the new palette', async () => {
    const [o, n] = [await near(oldCorrect), await near(newCorrect)];
    if (o < oldBefore / 10 && n > oldBefore / 2) return true;
    throw new Error(`old "correct" in ${o} samples (was ${oldBefore}), new in ${n}`);
  });
  // The keys and the figure's colour bar follow.
  sameColours(await pixelsOf(page, '#status-key .status-swatch'),
    ['correct', 'single', 'unbonded', 'incorrect'].map((k) => hexRgb(colours.status[k])), 'status key');
  assert.notEqual(await page.$eval('#legend-ramp', (el) => getComputedStyle(el).backgroundImage), barBefore, 'colour bar');
  assert.equal(await page.$eval('#palette', (el) => el.value), other);
  await page.screenshot({ path: join(shots, `15-palette-${other}.png`) });
  // A watcher of the session sees the controller's palette, and cannot change it; its hello asked for
  // this browser's remembered choice.
  const viewer = await openPage(page.url());
  try {
    await until('viewer palette', () => viewer.evaluate((n) => window.synopset?.colours?.name === n, other));
    assert.equal(viewer.sent.find((m) => m.type === 'hello').palette, other, 'the remembered palette is asked for');
    assert.equal(await viewer.$eval('#palette', (el) => el.disabled), true, 'a watcher cannot change it');
    assert.equal(await viewer.$eval('#palette', (el) => el.value), other);
  } finally {
    await viewer.close();
  }
  await page.selectOption('#palette', start);
  await until(`the palette back at '${start}'`, () => page.evaluate((n) => window.synopset.colours.name === n, start));
  assert.deepEqual(page.errors, []);
});

test('selection: click and shift-click on the view, the strand list, an index file and its export, the status filter; watchers see it', async () => {
  const strands = (await (await fetch(`${base}api/datasets/${encodeURIComponent(datasetId)}/strands`)).json()).strands;
  const first = strands[0].length; // strand 1: nucleotides 0 .. first - 1 (strands lie end to end)
  const selection = () => page.evaluate(() => window.synopset.selection);
  const sentSince = (mark, type) => page.sent.slice(mark).filter((m) => m.type === type);
  await pressLevel(page, 6);
  await new Promise((r) => setTimeout(r, 500));
  const plain = await signature(page);
  // A click on a nucleotide selects its strand; a shift-click on it removes the strand again.
  const spots = await drawnSpots(page);
  let picked = null;
  let spot = null;
  for (let i = 0; i < spots.length && !picked; ++i) {
    const heard = page.received.length;
    await page.mouse.click(spots[i].x, spots[i].y);
    const answer = await until('the answer to the click', async () => page.received.slice(heard).find((m) =>
      m.type === 'picked' || (m.type === 'error' && /^(no_image|pick_failed)$/.test(m.code))));
    if (answer.type === 'picked' && answer.strand !== null) [picked, spot] = [answer, spots[i]];
  }
  assert.ok(picked, 'no click landed on a strand');
  const chosen = strands.find((x) => x.id === picked.strand);
  await until(`strand ${picked.strand} selected`, async () => {
    const sel = await selection();
    return sel?.count === chosen.length && sel.strands.length === 1 && sel.strands[0] === picked.strand;
  });
  assert.match(await page.$eval('#selection-count', (el) => el.textContent), new RegExp(`^${chosen.length} nt selected · strand ${picked.strand}$`));
  await until('the unselected strands faded', async () => meanAbsDiff(plain, await signature(page)) > 0.5);
  await page.screenshot({ path: join(shots, '16-selected-strand.png') });
  let mark = page.sent.length;
  await page.keyboard.down('Shift');
  await page.mouse.click(spot.x, spot.y);
  await page.keyboard.up('Shift');
  await until('shift-click removes the strand', async () => (await selection())?.count === 0);
  assert.deepEqual(sentSince(mark, 'select').map((m) => m.mode), ['remove']);
  await page.evaluate(() => { document.getElementById('tooltip').hidden = true; });
  // The strand list: tick strand 1.
  await page.click('#btn-strands');
  mark = page.sent.length;
  await page.check('#strand-list input.strand-select[data-strand="1"]');
  await until('strand 1 selected', async () => (await selection())?.count === first);
  assert.deepEqual(sentSince(mark, 'select'), [{ type: 'select', strands: [1], nucleotides: [], mode: 'add' }]);
  assert.deepEqual((await selection()).nucleotides, [[0, first]]);
  await page.click('#btn-strands-close');
  // Export: the selection as an index file.
  const [download] = await Promise.all([page.waitForEvent('download', { timeout: DEADLINE_MS }), page.click('#btn-select-export')]);
  assert.match(download.suggestedFilename(), /selection\.txt$/);
  const saved = join(tmp, 'selection.txt');
  await download.saveAs(saved);
  assert.equal(readFileSync(saved, 'utf8'), `${Array.from({ length: first }, (_, k) => k).join(' ')}\n`);
  // Load an index file (blanks of any kind, 0-based): it becomes the selection.
  mark = page.sent.length;
  await page.setInputFiles('#select-file', { name: 'picked.txt', mimeType: 'text/plain', buffer: Buffer.from('0 2\t4\n5\n') });
  await until('the index file selected', async () => (await selection())?.count === 4);
  assert.deepEqual(sentSince(mark, 'select'), [{ type: 'select', strands: [], nucleotides: [0, 2, 4, 5], mode: 'set' }]);
  assert.deepEqual((await selection()).nucleotides, [[0, 1], [2, 3], [4, 6]]);
  // A bad index file is refused with a message naming its line; the selection stays.
  await page.setInputFiles('#select-file', { name: 'bad.txt', mimeType: 'text/plain', buffer: Buffer.from('1 2\nx\n') });
  await until('a toast about the bad file', () => page.$eval('#toasts', (el) => /bad\.txt: line 2/.test(el.textContent)));
  assert.equal((await selection()).count, 4);
  // The status filter: only correct nucleotides drawn as usual.
  mark = page.sent.length;
  await page.check('#status-filter input[data-status="correct"]');
  await until('state.filter', () => page.evaluate(() => window.synopset.state.filter?.join() === 'correct'));
  assert.deepEqual(sentSince(mark, 'filter'), [{ type: 'filter', statuses: ['correct'] }]);
  await page.screenshot({ path: join(shots, '16-selection-filter.png') });
  // A watcher sees the controller's selection and filter but cannot change them.
  const viewer = await openPage(page.url());
  try {
    await until('the viewer\'s state', () => viewer.evaluate(() => window.synopset?.state?.selection?.count === 4));
    assert.equal(await viewer.$eval('#status-filter input[data-status="correct"]', (el) => el.checked && el.disabled), true);
    assert.equal(await viewer.$eval('#btn-select-clear', (el) => el.disabled), true);
    assert.match(await viewer.$eval('#selection-count', (el) => el.textContent), /^4 nt selected$/);
  } finally {
    await viewer.close();
  }
  await page.uncheck('#status-filter input[data-status="correct"]');
  await page.click('#btn-select-clear');
  await until('no selection and no filter', () => page.evaluate(() =>
    window.synopset.state.selection.count === 0 && window.synopset.state.filter.length === 0));
  assert.deepEqual(page.errors, []);
});

test('Record turns the view into a tour, the server renders it with progress, and the video downloads', {
  skip: process.env.SYNOPSET_E2E_MOCK === '1' ? 'the mock server makes no videos' : false,
}, async () => {
  await pressLevel(page, 4);
  const s = await page.evaluate(() => window.synopset.state);
  await page.click('#btn-record');
  assert.equal(await page.$eval('#record', (el) => el.hidden), false, 'the dialog opens');
  const tour = JSON.parse(await page.$eval('#record-tour', (el) => el.value));
  const seg = tour.segments[0];
  assert.equal(seg.from, s.frame, 'from the frame on screen');
  assert.equal(seg.level, Math.round(s.level * 1000) / 1000, 'at the level of the session');
  assert.equal(tour.auto_camera, s.auto_camera);
  if (seg.to !== undefined) assert.equal(seg.speed, Math.round(s.speed * 1000) / 1000, 'at the playback speed');
  // "Download tour" saves the JSON as it stands in the dialog.
  const [saved] = await Promise.all([page.waitForEvent('download', { timeout: DEADLINE_MS }),
    page.click('#btn-record-save-tour')]);
  assert.match(saved.suggestedFilename(), /tour\.json$/);
  const savedPath = join(tmp, 'tour.json');
  await saved.saveAs(savedPath);
  assert.deepEqual(JSON.parse(readFileSync(savedPath, 'utf8')), tour);
  // A short edit of it keeps the e2e quick: 4 frames at 160x96.
  const from = Math.max(0, Math.min(seg.from, s.frames - 4));
  const short = { ...tour, width: 160, height: 96, segments: [{ ...seg, from, to: from + 4, speed: 30, duration_s: undefined }] };
  await page.fill('#record-tour', JSON.stringify(short));
  const [video] = await Promise.all([page.waitForEvent('download', { timeout: 2 * DEADLINE_MS }),
    page.click('#btn-record-start')]);
  assert.match(video.suggestedFilename(), /\.mp4$/);
  const videoPath = join(tmp, 'record.mp4');
  await video.saveAs(videoPath);
  const bytes = readFileSync(videoPath);
  assert.equal(bytes.subarray(4, 8).toString('latin1'), 'ftyp', 'an MP4 file');
  assert.equal(await page.$eval('#record-progress', (el) => el.dataset.state), 'done');
  assert.match(await page.$eval('#record-status', (el) => el.textContent), /^4 \/ 4 frames · done/);
  const progress = await page.evaluate(() => window.synopset.videoProgress);
  assert.ok(progress > 0, 'the job reported over the WebSocket (progress messages of stage video)');
  await page.screenshot({ path: join(shots, '16-record-done.png') });
  await page.click('#btn-record-close');
  assert.equal(await page.$eval('#record', (el) => el.hidden), true);
  assert.deepEqual(page.errors, []);
});
