// Pure helpers of the browser client, tested without a browser: node --test client_units.test.mjs
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';

import { wsUrl } from '../../web-client/js/connection.js';
import { RAMPS, aggregateEvents, laneHoverText, plotBackground, rampColor, rampGradientCss } from '../../web-client/js/synopbond.js';
import { moveItem } from '../../web-client/js/strands.js';
import { INTERACTIVE_RESOLUTION, formatSpeed, frameReadout, renderNote } from '../../web-client/js/controls.js';
import { BASE_KEY, ELEMENT_KEY, typeKeysAt } from '../../web-client/js/type_keys.js';
import { CountsByFrame, STATUSES } from '../../web-client/js/status_key.js';
import { PALETTES, PALETTE_KEYS, STATUS_KEYS, validateServerMessage } from '../../web-client/js/protocol.js';
import { VIDEO_DEFAULTS, tourFromView, videoProgressText, videoSize } from '../../web-client/js/recorder.js';

test('wsUrl is relative to the page and carries dataset and session', () => {
  assert.equal(wsUrl('http://127.0.0.1:8080/?dataset=old&session=x', 'duplex20-melt', 'demo'),
    'ws://127.0.0.1:8080/ws?dataset=duplex20-melt&session=demo');
  assert.equal(wsUrl('https://lab.example.org/synopset/index.html#top', 'a b', 's&1'),
    'wss://lab.example.org/synopset/ws?dataset=a+b&session=s%261');
  assert.equal(wsUrl('http://h/', 'd', ''), 'ws://h/ws?dataset=d');
});

/** CIE L* (D65) of a CSS "rgb(r,g,b)" string. */
function lightness(css) {
  const lin = (v) => { const c = v / 255; return c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4; };
  const [r, g, b] = css.match(/\d+/g).map(Number).map(lin);
  const y = 0.2126729 * r + 0.7151522 * g + 0.072175 * b;
  return y > 216 / 24389 ? 116 * Math.cbrt(y) - 16 : (24389 / 27) * y;
}

test('rampColor: in both palettes L* falls monotonically from the plot background (0) to a deep green (1), and clamps', () => {
  assert.deepEqual(Object.keys(RAMPS).sort(), [...PALETTES].sort());
  for (const palette of PALETTES) {
    const at = (f) => rampColor(f, palette);
    assert.equal(at(0), plotBackground(palette));
    assert.equal(at(-1), at(0));
    assert.equal(at(2), at(1));
    for (let i = 0; i < 100; ++i) {
      const f = i / 100;
      assert.ok(lightness(at(f + 0.01)) < lightness(at(f)), `${palette}: L* falls at ${f}`);
    }
    assert.ok(lightness(at(0)) > 95, `${palette}: starts near white`);
    assert.ok(lightness(at(1)) < 30, `${palette}: ends deep`);
    const [r, g, b] = at(1).match(/\d+/g).map(Number);
    assert.ok(g > r && g > b, `${palette}: ends green: ${at(1)}`);
  }
  // The default palette is the default ramp; the two differ (the cvd one leans to its bluish green).
  assert.equal(rampColor(0.5), rampColor(0.5, 'default'));
  assert.notEqual(rampColor(0.3, 'cvd'), rampColor(0.3, 'default'));
  assert.match(rampGradientCss(), /^linear-gradient\(90deg, rgb\(247,252,245\) 0\.0%, .* rgb\(0,68,27\) 100\.0%\)$/);
  assert.match(rampGradientCss('cvd'), /^linear-gradient\(90deg, rgb\(247,252,253\) 0\.0%, .* rgb\(0,68,27\) 100\.0%\)$/);
});

test('laneHoverText: strand name, 1-based frame of the run, bonded / correct / length', () => {
  const lane = { name: 'strand 4', frame: 9, total: 10, length: 20, fraction: 0.9 };
  assert.equal(laneHoverText({ ...lane, counts: { bonded: 18, correct: 17 } }),
    'strand 4 · frame 10 of 10 · bonded 18 / correct 17 / length 20 nt');
  // Before the frame's exact counts arrive: the lane's bonded fraction as drawn.
  assert.equal(laneHoverText({ ...lane, counts: null }), 'strand 4 · frame 10 of 10 · bonded ≈ 18 / correct … / length 20 nt');
  assert.equal(laneHoverText({ ...lane, counts: null, fraction: undefined }),
    'strand 4 · frame 10 of 10 · not analysed yet · length 20 nt');
});

test('typeKeysAt: the base key while level 6 is drawn, the element key while level 7 is', () => {
  const at = (l) => { const k = typeKeysAt(l); return `${k.base ? 'B' : '-'}${k.element ? 'E' : '-'}`; };
  assert.deepEqual([1, 4, 5, 5.001, 5.5, 6, 6.4, 6.999, 7].map(at), ['--', '--', '--', 'B-', 'B-', 'B-', 'BE', 'BE', '-E']);
  // The keys list exactly the colours of a palette message.
  assert.deepEqual(BASE_KEY.map((e) => e.key), PALETTE_KEYS.base);
  assert.deepEqual(ELEMENT_KEY.map((e) => e.key), PALETTE_KEYS.element);
});

test('renderNote says what the server renders: the interactive preset while playing, the full preset when paused', () => {
  assert.equal(renderNote(1, true).text, 'playing · playback 50 %, still 100 %');
  assert.equal(renderNote(1, false).text, 'paused · playback 50 %, still 100 %');
  assert.equal(renderNote(0.75, true).text, 'playing · playback 38 %, still 75 %');
  assert.match(renderNote(0.5, false).title, /Screenshots always use the full preset at 50 %/);
  // The page's number is the renderer's: renderer/src/quality.cpp sets the interactive preset's scale.
  const cpp = readFileSync(new URL('../../renderer/src/quality.cpp', import.meta.url), 'utf8');
  const m = cpp.match(/Quality::interactive\)\s*\{[^}]*resolution_scale\s*=\s*([\d.]+)f/);
  assert.ok(m, 'quality.cpp sets the interactive resolution_scale');
  assert.equal(Number(m[1]), INTERACTIVE_RESOLUTION);
});

test('moveItem reorders without mutating its input', () => {
  const a = [1, 2, 3, 4];
  assert.deepEqual(moveItem(a, 0, 2), [2, 3, 1, 4]);
  assert.deepEqual(moveItem(a, 3, 0), [4, 1, 2, 3]);
  assert.deepEqual(a, [1, 2, 3, 4]);
});

test('formatSpeed keeps the readout short', () => {
  assert.equal(formatSpeed(0.1), '0.1 fps');
  assert.equal(formatSpeed(25), '25 fps');
  assert.equal(formatSpeed(10000), '10,000 fps');
});

test('aggregateEvents bins marks by plot pixels and keeps every event', () => {
  const events = [{ frame: 0, text: 'a' }, { frame: 1, text: 'b' }, { frame: 50, text: 'c' }, { frame: 99, text: 'd' }];
  // 100 frames on 100 px in 8 px bins: frames 0 and 1 share bin 0, 50 is bin 6, 99 is bin 12.
  const bins = aggregateEvents(events, 100, 100, 8);
  assert.deepEqual(bins.map((b) => [b.from, b.to, b.count]), [[0, 1, 2], [50, 50, 1], [99, 99, 1]]);
  assert.equal(bins.reduce((s, b) => s + b.count, 0), events.length);
  // A wide plot separates them all.
  assert.equal(aggregateEvents(events, 100, 10000, 8).length, 4);
  assert.deepEqual(aggregateEvents([], 100, 100), []);
});

test('CountsByFrame keeps the newest counts of each frame until its image is drawn, the newest frames only', () => {
  const k = new CountsByFrame(3);
  const c = (frame, correct) => ({ type: 'counts', frame, correct, single: 0, unbonded: 1, incorrect: 0 });
  // Two frames in flight: the first image drawn still finds its own counts.
  k.add(c(4, 10));
  k.add(c(5, 11));
  assert.equal(k.get(4).correct, 10);
  assert.equal(k.get(5).correct, 11);
  assert.equal(k.get(6), null);
  k.add(c(4, 12)); // frame 4 drawn again: its newest counts
  assert.equal(k.get(4).correct, 12);
  k.add(c(6, 13));
  k.add(c(7, 14)); // frame 5 is now the oldest of four: forgotten
  assert.equal(k.get(5), null);
  assert.deepEqual([4, 6, 7].map((f) => k.get(f).correct), [12, 13, 14]);
  // The key lists the four statuses of a `counts` message, in its order.
  assert.deepEqual(STATUSES.map((s) => s.key), STATUS_KEYS.slice(1));
});

test('the frame readout is 1-based, says the total is an estimate while indexing and what a seek waits for', () => {
  const done = { frames: 10, frames_estimated: 10, indexing: false, pending_seek: null };
  assert.equal(frameReadout(9, 900, done), 'frame 10 of 10 · step 900');
  const cold = { frames: 2000, frames_estimated: 370000, indexing: true, pending_seek: null };
  assert.equal(frameReadout(0, 0, cold), 'frame 1 of ~370,000 · step 0 · 2,000 indexed');
  assert.equal(frameReadout(1999, 5, { ...cold, pending_seek: 29999 }),
    'frame 2,000 of ~370,000 · step 5 · 2,000 indexed · waiting for frame 30,000');
  assert.equal(frameReadout(0, undefined, null), 'frame 1 of – · step –');
});

const viewState = (extra = {}) => ({ frame: 10, frames: 400, speed: 30, level: 4.5, auto_camera: true,
  camera: { yaw: 0, pitch: 0, zoom: 1 }, ...extra });

test('tourFromView: from the frame on screen to the end at the playback speed, level and camera', () => {
  const t = tourFromView(viewState({ camera: { yaw: -30.1234, pitch: 15, zoom: 1.5 } }), { width: 1000, height: 500 });
  assert.deepEqual(t, {
    width: 1000, height: 500, fps: 30, quality: 23, auto_camera: true,
    segments: [{ from: 10, to: 400, speed: 30, level: 4.5, camera: [{ t: 0, yaw: -30.123, pitch: 15, zoom: 1.5 }] }],
  });
  // The automatic camera untouched: no keyframes; auto camera off is said.
  const still = tourFromView(viewState({ auto_camera: false }), { width: 640, height: 360 });
  assert.equal(still.segments[0].camera, undefined);
  assert.equal(still.auto_camera, false);
});

test('tourFromView: the last frame is held, a long range is cut at the longest video, sizes fit the bounds', () => {
  assert.deepEqual(tourFromView(viewState({ frame: 399 }), { width: 640, height: 360 }).segments[0],
    { from: 399, duration_s: 2, level: 4.5 });
  const slow = tourFromView(viewState({ frame: 0, frames: 100000, speed: 2 }), { width: 640, height: 360 });
  assert.equal(slow.segments[0].to, 2 * VIDEO_DEFAULTS.max_duration_s);
  assert.equal((slow.segments[0].to - slow.segments[0].from) / slow.segments[0].speed, VIDEO_DEFAULTS.max_duration_s);
  // A 4K view: scaled to fit 1280 x 720, sides even; a small bound from /api/limits wins.
  assert.deepEqual(videoSize(3840, 2000), { width: 1280, height: 666 });
  assert.deepEqual(videoSize(641, 361), { width: 640, height: 360 });
  const small = tourFromView(viewState(), { width: 1920, height: 1080 }, { ...VIDEO_DEFAULTS, max_width: 800, max_height: 600 });
  assert.deepEqual([small.width, small.height], [800, 450]);
});

test('video progress: messages of stage video validate, the dialog text says the state and time left', () => {
  const p = { type: 'progress', stage: 'video', done: 30, total: 120, per_second: 6, eta_s: 15, job: 'ab12', state: 'rendering' };
  assert.doesNotThrow(() => validateServerMessage(p));
  assert.throws(() => validateServerMessage({ ...p, state: 'paused' }));
  assert.throws(() => validateServerMessage({ ...p, job: undefined }));
  assert.equal(videoProgressText(p), '30 / 120 frames · 6.0 frames/s · 15 s left');
  assert.equal(videoProgressText({ ...p, eta_s: 150 }), '30 / 120 frames · 6.0 frames/s · 2.5 min left');
  assert.equal(videoProgressText({ ...p, done: 120, state: 'done' }), '120 / 120 frames · done');
  assert.equal(videoProgressText({ ...p, state: 'failed', error: 'no renderer' }), 'failed: no renderer');
});
