// The comparison page (?compare=A,B) in headless Chromium against a real `synopset serve` of two runs:
// the stacked figure shows, cell by cell, the colours of the server's /api/compare answer; the two live
// views play in lockstep, and the figure's one cursor (the master clock) moves both.
//   SYNOPSET_BINARY=build/synopset SYNOPSET_DATASETS=DIR_A:DIR_B node --test compare.test.mjs
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { spawn } from 'node:child_process';
import { mkdtempSync, mkdirSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { basename, join } from 'node:path';
import { chromium } from 'playwright-core';

import { cellColor } from '../../web-client/js/compare.js';
import { masterBucket, seekFrame } from '../../web-client/js/lockstep.js';
import { plotBackground } from '../../web-client/js/synopbond.js';
import { freePort, untilWith } from './e2e_support.mjs';

const DEADLINE_MS = 60_000;
const CHROMIUM = process.env.SYNOPSET_CHROMIUM || '/usr/bin/chromium';
const FLAGS = ['--no-sandbox', '--disable-gpu', '--disable-quic', '--disable-background-networking',
  '--disable-component-update', '--disable-sync', '--no-first-run'];
const tmp = mkdtempSync(join(tmpdir(), 'synopset-compare-'));
const shots = process.env.SYNOPSET_E2E_OUT || join(tmp, 'shots');
mkdirSync(shots, { recursive: true });
const dirs = (process.env.SYNOPSET_DATASETS || '').split(':').filter(Boolean);
const ids = dirs.map((d) => basename(d));
let server;
let serverLog = '';
let base;
let context;

const until = untilWith(DEADLINE_MS, () => serverLog);

before(async () => {
  assert.ok(process.env.SYNOPSET_BINARY && dirs.length === 2, 'set SYNOPSET_BINARY and SYNOPSET_DATASETS=A:B');
  const port = await freePort();
  server = spawn(process.env.SYNOPSET_BINARY, ['serve', ...dirs, '--host', '127.0.0.1', '--port', String(port),
    '--cache-dir', join(tmp, 'cache')], { stdio: ['ignore', 'pipe', 'pipe'] });
  server.stdout.on('data', (d) => { serverLog += d; });
  server.stderr.on('data', (d) => { serverLog += d; });
  base = `http://127.0.0.1:${port}/`;
  await until('/api/health', async () => (await fetch(`${base}api/health`)).ok);
  context = await chromium.launchPersistentContext(join(tmp, 'profile'), {
    executablePath: CHROMIUM, headless: true, args: FLAGS, viewport: { width: 1000, height: 700 }, deviceScaleFactor: 1,
  });
});

after(async () => {
  await context?.close().catch(() => {});
  if (server && server.exitCode === null) server.kill('SIGTERM');
  if (!process.env.SYNOPSET_E2E_OUT) rmSync(tmp, { recursive: true, force: true });
});

test('?compare=A,B draws both runs and the difference lanes in the colours of /api/compare', async () => {
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  // The page asks again while the tables are computed (503 bonds_incomplete), then draws.
  await page.goto(`${base}?compare=${ids.join(',')}&clock=fraction`);
  const shown = await until('the comparison drawn', () => page.evaluate(() => {
    const c = window.synopset?.compare;
    if (c?.error) throw new Error(c.error);
    // Once the master view has drawn, the cursor shows its clock (skipped by the probes below).
    return c?.marks && c.cursor >= 0 ? { url: c.url, marks: c.marks, rows: c.layout.rows, tops: c.layout.tops, rowH: c.layout.rowH, cursor: c.cursor,
      colX: [...Array(c.answer.buckets.length + 1).keys()].map((k) => c.layout.colX(k)) } : null;
  }));
  await page.screenshot({ path: join(shots, 'compare.png') });
  const answer = await (await fetch(shown.url)).json();
  assert.deepEqual(answer.datasets, ids);
  assert.equal(answer.clock, 'fraction');
  const strands = answer.runs[0].strand_lengths.length;
  assert.equal(shown.rows.filter((r) => r.kind === 'bonded').length, 2 * strands);
  assert.equal(shown.rows.filter((r) => r.kind === 'diff').length, strands);
  assert.match(await page.textContent('#dataset-name'), new RegExp(`${ids[0]} vs ${ids[1]}`));
  // Every drawn row, at the middle of a few buckets: the pixel is the cell's colour (the background where
  // the run has no frame), except in the bucket the cursor crosses.
  const n = answer.buckets.length;
  const probes = [];
  shown.rows.forEach((row, i) => {
    if (row.kind !== 'bonded' && row.kind !== 'diff') return;
    for (const k of [0, Math.floor(n / 3), Math.floor((2 * n) / 3), n - 1]) {
      if (shown.colX[k + 1] - shown.colX[k] < 1 || k === shown.cursor) continue;
      probes.push({ x: Math.floor((shown.colX[k] + shown.colX[k + 1] - 1) / 2), y: shown.tops[i] + Math.floor(shown.rowH / 2),
        want: cellColor(answer, row, k), row: `${row.kind} ${row.run} ${row.strand}`, k });
    }
  });
  assert.ok(probes.length > 0);
  const got = await page.evaluate((ps) => {
    const c = document.getElementById('figure-canvas');
    const ctx = c.getContext('2d');
    return ps.map((p) => { const d = ctx.getImageData(p.x, p.y, 1, 1).data; return `rgb(${d[0]},${d[1]},${d[2]})`; });
  }, probes);
  const background = plotBackground();
  probes.forEach((p, i) => assert.equal(got[i], p.want ?? background, `${p.row} bucket ${p.k}`));
  // The two runs differ somewhere, so the difference lanes are not all background.
  assert.ok(probes.some((p, i) => p.row.startsWith('diff') && got[i] !== background));
  // Each run's events that fall on the clock are marked on its strip, in the event colour.
  let marked = 0;
  for (const [r, id] of ids.entries()) {
    const { events } = await (await fetch(`${base}api/datasets/${id}/events`)).json();
    const onClock = events.filter((e) => answer.buckets.some((b) => b.frames[r] && b.frames[r][0] <= e.frame && e.frame < b.frames[r][1]));
    assert.equal(shown.marks[r].length, onClock.length, `${id}: one mark per event`);
    marked += onClock.length;
  }
  assert.ok(marked > 0, 'the runs have events');
  const mark = shown.marks.flat().at(-1);
  const centre = await page.evaluate(({ x, y }) => [...document.getElementById('figure-canvas').getContext('2d').getImageData(x, y, 1, 1).data].slice(0, 3), mark);
  assert.deepEqual(centre, [245, 165, 36]);
  // One cursor: hovering a bucket draws it across both runs' lanes and the difference lanes, and the
  // readout names each run's frames there.
  const k = Math.floor(n / 2);
  const box = await page.locator('#figure-canvas').boundingBox();
  const x = (shown.colX[k] + shown.colX[k + 1]) / 2;
  await page.mouse.move(box.x + x, box.y + shown.tops[1] + 2);
  await until('the cursor', () => page.evaluate(() => window.synopset.compare.cursor >= 0));
  assert.equal(await page.evaluate(() => window.synopset.compare.cursor), k);
  const cx = Math.round(x) - 1;
  const lanes = shown.rows.map((r, i) => i).filter((i) => shown.rows[i].kind !== 'milestones' && shown.rows[i].kind !== 'head');
  const under = await page.evaluate(({ cx, ys }) => ys.map((y) => [...document.getElementById('figure-canvas').getContext('2d').getImageData(cx, y, 1, 1).data].slice(0, 3)),
    { cx, ys: lanes.map((i) => shown.tops[i] + 1) });
  for (const px of under) assert.deepEqual(px, [0x24, 0x46, 0xd8]);
  const readout = await page.textContent('#figure-progress');
  for (const [r, id] of ids.entries()) assert.ok(readout.includes(`${id}: frame`) && readout.includes(`${answer.buckets[k].frames[r][1]}`), readout);
  await page.screenshot({ path: join(shots, 'compare-cursor.png') });
  assert.deepEqual(errors, []);
});

test('?compare of runs that cannot be compared says why', async () => {
  const page = await context.newPage();
  await page.goto(`${base}?compare=${ids[0]},no-such-run`);
  const text = await until('the error', async () => {
    const t = await page.textContent('#figure-progress');
    return t.includes('cannot compare') ? t : null;
  });
  assert.match(text, /no dataset 'no-such-run'/);
});

/** A run's steps per frame, from the frame_steps.txt its directory carries ("frame step" lines). */
function stepsOf(dir) {
  return readFileSync(join(dir, 'frame_steps.txt'), 'utf8').split('\n').filter((l) => /^\d/.test(l))
    .map((l) => Number(l.split(/\s+/)[1]));
}

/** The follower's frame in lockstep with master frame m by fraction: its last frame at or before the same share of its run. */
function byFraction(master, follower, m) {
  const share = (steps, f) => (steps[f] - steps[0]) / (steps.at(-1) - steps[0]);
  let out = 0;
  for (let f = 0; f < follower.length; ++f) if (share(follower, f) <= share(master, m)) out = f;
  return out;
}

test('?compare=A,B shows a live view per run in lockstep; a click or drag on the figure moves the cursor and both views; one Play drives both', async () => {
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(`${base}?compare=${ids.join(',')}&clock=fraction`);
  const views = () => page.evaluate(() => window.synopset.compare.lockstep());
  await until('both views drawn and the figure', () => page.evaluate(() => {
    const c = window.synopset?.compare;
    if (c?.error) throw new Error(c.error);
    return c?.layout && c.lockstep().every((v) => v.drawn > 0);
  }));
  const boxes = await page.locator('.lsview').evaluateAll((els) => els.map((e) => e.getBoundingClientRect().toJSON()));
  assert.equal(boxes.length, 2);
  assert.ok(boxes[1].left >= boxes[0].right - 1 && Math.abs(boxes[1].top - boxes[0].top) < 1, 'side by side');
  const steps = dirs.map(stepsOf);
  const answer = await page.evaluate(() => window.synopset.compare.answer);
  const layout = await page.evaluate(() => {
    const l = window.synopset.compare.layout;
    return { tops: l.tops, rowH: l.rowH, colX: [...Array(window.synopset.compare.answer.buckets.length + 1).keys()].map((k) => l.colX(k)) };
  });
  const box = await page.locator('#figure-canvas').boundingBox();
  const at = (k) => ({ x: box.x + (layout.colX[k] + layout.colX[k + 1]) / 2, y: box.y + layout.tops[1] + layout.rowH / 2 });
  const n = answer.buckets.length;
  /** Both views show the master's frame `m` and the follower's in lockstep, and the states say so. */
  const inLockstep = async (what, m) => {
    const want = byFraction(steps[0], steps[1], m);
    await until(what, async () => {
      const [a, b] = await views();
      return a.frame === m && b.frame === want && b.state?.compare?.master_frame === m && b.state.frame === want;
    });
    return want;
  };
  // A click seeks the comparison to the master's first frame in the bucket clicked.
  const k = Math.floor(n * 0.6);
  await page.mouse.click(at(k).x, at(k).y);
  const m = seekFrame(answer, k);
  assert.ok(m > 0);
  const follower = await inLockstep('the click', m);
  assert.notEqual(follower, m, 'by fraction the runs of 60 and 100 frames show different frames');
  // Away from the figure the one cursor shows the master clock: the bucket of its step, drawn across the lanes.
  await page.mouse.move(box.x + box.width / 2, boxes[0].top + 20);
  await until('the cursor at the master clock', () => page.evaluate((want) => window.synopset.compare.cursor === want,
    masterBucket(answer, steps[0][m])));
  assert.equal(await page.evaluate(() => window.synopset.compare.cursor), k);
  const cx = Math.round((layout.colX[k] + layout.colX[k + 1]) / 2) - 1;
  const px = await page.evaluate(({ cx, y }) => [...document.getElementById('figure-canvas').getContext('2d').getImageData(cx, y, 1, 1).data].slice(0, 3),
    { cx, y: layout.tops[1] + 1 });
  assert.deepEqual(px, [0x24, 0x46, 0xd8]);
  await page.screenshot({ path: join(shots, 'compare-lockstep.png') });
  // A drag seeks as it goes: where it ends, both views follow.
  const k2 = Math.floor(n * 0.25);
  await page.mouse.move(at(k).x, at(k).y);
  await page.mouse.down();
  await page.mouse.move((at(k).x + at(k2).x) / 2, at(k).y, { steps: 4 });
  await page.mouse.move(at(k2).x, at(k2).y, { steps: 4 });
  await page.mouse.up();
  await inLockstep('the drag', seekFrame(answer, k2));
  // One set of controls: Play on the page plays both views (the follower through the master's clock).
  await page.mouse.click(at(0).x, at(0).y);
  await inLockstep('the start', seekFrame(answer, 0));
  await page.evaluate(() => { // 10 frames/s on the speed slider's log scale
    const speed = document.getElementById('speed');
    speed.value = '400';
    speed.dispatchEvent(new Event('input'));
  });
  await page.click('#btn-play');
  await until('both views playing on', async () => {
    const [a, b] = await views();
    return a.frame >= 10 && b.frame >= byFraction(steps[0], steps[1], 10);
  });
  await page.click('#btn-play');
  const paused = await until('paused', async () => {
    const [a] = await views();
    return a.state?.playing === false ? { frame: a.state.frame } : null;
  });
  assert.ok(paused.frame >= 10);
  await inLockstep('the pause', paused.frame);
  assert.deepEqual(errors, []);
});
