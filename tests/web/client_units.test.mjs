// Pure helpers of the browser client, tested without a browser: node --test client_units.test.mjs
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';

import { wsUrl } from '../../web-client/js/connection.js';
import { DIFF_ENDS, RAMPS, aggregateEvents, diffColor, laneHoverText, plotBackground, rampColor, rampGradientCss } from '../../web-client/js/synopbond.js';
import { moveItem } from '../../web-client/js/strands.js';
import { INTERACTIVE_RESOLUTION, formatSpeed, frameReadout, renderNote } from '../../web-client/js/controls.js';
import { BASE_KEY, ELEMENT_KEY, typeKeysAt } from '../../web-client/js/type_keys.js';
import { CountsByFrame, STATUSES } from '../../web-client/js/status_key.js';
import { eventAfter, eventBefore, eventLine } from '../../web-client/js/events_nav.js';
import { bucketAt, bucketsFor, cellColor, compareRows, cursorText, eventBucket, milestoneX } from '../../web-client/js/compare.js';
import { imagePixel, pickedLines } from '../../web-client/js/pick.js';
import { clockOf, compareName, masterBucket, seekFrame, viewLabel, viewSession } from '../../web-client/js/lockstep.js';
import { formatIndexFile, parseIndexFile } from '../../web-client/js/index_file.js';
import { FILTER_STATUSES, clickSelection, filterStatuses, indexSelections, selectionIndices, selectionSummary } from '../../web-client/js/selection.js';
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

/** CIELAB (D65) of [r, g, b] in 0..255. */
function cieLab(rgb) {
  const lin = (v) => { const c = v / 255; return c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4; };
  const [r, g, b] = rgb.map(lin);
  const f = (t) => (t > 216 / 24389 ? Math.cbrt(t) : ((24389 / 27) * t + 16) / 116);
  const x = f((0.4124564 * r + 0.3575761 * g + 0.1804375 * b) / 0.95047);
  const y = f(0.2126729 * r + 0.7151522 * g + 0.072175 * b);
  const z = f((0.0193339 * r + 0.119192 * g + 0.9503041 * b) / 1.08883);
  return [116 * y - 16, 500 * (x - y), 200 * (y - z)];
}

/** CIEDE2000 (Sharma, Wu, Dalal 2005), as renderer::ciede2000. */
function ciede2000([L1, a1, b1], [L2, a2, b2]) {
  const rad = Math.PI / 180, p7 = (c) => c ** 7 / (c ** 7 + 25 ** 7);
  const G = 0.5 * (1 - Math.sqrt(p7((Math.hypot(a1, b1) + Math.hypot(a2, b2)) / 2)));
  const C1 = Math.hypot((1 + G) * a1, b1), C2 = Math.hypot((1 + G) * a2, b2);
  const hue = (b, a) => (a === 0 && b === 0 ? 0 : (Math.atan2(b, a) / rad + 360) % 360);
  const h1 = hue(b1, (1 + G) * a1), h2 = hue(b2, (1 + G) * a2);
  let dh = C1 * C2 === 0 ? 0 : h2 - h1;
  dh += dh > 180 ? -360 : dh < -180 ? 360 : 0;
  const dH = 2 * Math.sqrt(C1 * C2) * Math.sin((dh * rad) / 2);
  let hb = h1 + h2;
  if (C1 * C2 !== 0) hb = Math.abs(h1 - h2) <= 180 ? hb / 2 : hb < 360 ? (hb + 360) / 2 : (hb - 360) / 2;
  const T = 1 - 0.17 * Math.cos((hb - 30) * rad) + 0.24 * Math.cos(2 * hb * rad) +
    0.32 * Math.cos((3 * hb + 6) * rad) - 0.2 * Math.cos((4 * hb - 63) * rad);
  const Lb = (L1 + L2) / 2, Cb = (C1 + C2) / 2;
  const Sl = 1 + (0.015 * (Lb - 50) ** 2) / Math.sqrt(20 + (Lb - 50) ** 2), Sc = 1 + 0.045 * Cb, Sh = 1 + 0.015 * Cb * T;
  const Rt = -Math.sin(2 * 30 * Math.exp(-(((hb - 275) / 25) ** 2)) * rad) * 2 * Math.sqrt(p7(Cb));
  const l = (L2 - L1) / Sl, c = (C2 - C1) / Sc, h = dH / Sh;
  return Math.sqrt(l * l + c * c + h * h + Rt * c * h);
}

test('diffColor: the plot background at no difference, and far from every status colour and the cursor', () => {
  // Sharma et al.'s test pairs 1 and 17 check the formula.
  assert.ok(Math.abs(ciede2000([50, 2.6772, -79.7751], [50, 0, -82.7485]) - 2.0425) < 1e-4);
  assert.ok(Math.abs(ciede2000([50, 2.5, 0], [73, 25, -18]) - 27.1492) < 1e-4);
  // The status colours of both palettes as renderer/src/colours.cpp defines them, and the figure's cursor.
  const cpp = readFileSync(new URL('../../renderer/src/colours.cpp', import.meta.url), 'utf8');
  const js = readFileSync(new URL('../../web-client/js/synopbond.js', import.meta.url), 'utf8');
  const hexes = [...['kStandard', 'kCvd'].flatMap((name) => cpp.match(new RegExp(`${name}\\[4\\] = \\{([^}]*)\\}`))[1]
    .match(/0x[0-9a-f]{6}/gi)), js.match(/const CURSOR = '#([0-9a-f]{6})'/i)[1]];
  assert.equal(hexes.length, 9);
  const reserved = hexes.map((h) => parseInt(h.replace('0x', ''), 16)).map((v) => cieLab([v >> 16, (v >> 8) & 255, v & 255]));
  const rgbOf = (css) => css.match(/\d+/g).map(Number);
  for (const palette of PALETTES) {
    assert.equal(diffColor(0, palette), plotBackground(palette));
    assert.equal(diffColor(-2, palette), `rgb(${DIFF_ENDS.fewer.join(',')})`);
    assert.equal(diffColor(2, palette), `rgb(${DIFF_ENDS.more.join(',')})`);
    for (let i = 1; i <= 60; ++i) {
      for (const d of [1 / 3 + (2 / 3) * (i / 60), -(1 / 3 + (2 / 3) * (i / 60))]) {
        const worst = Math.min(...reserved.map((r) => ciede2000(cieLab(rgbOf(diffColor(d, palette))), r)));
        assert.ok(worst >= 20, `${palette}: ${diffColor(d, palette)} at ${d.toFixed(3)} is ${worst.toFixed(1)} from a status colour`);
      }
      // Lightness falls away from no difference on both sides.
      const f = (i - 1) / 60, g = i / 60;
      assert.ok(lightness(diffColor(g, palette)) < lightness(diffColor(f, palette)));
      assert.ok(lightness(diffColor(-g, palette)) < lightness(diffColor(-f, palette)));
    }
  }
  // The two sides are told apart.
  assert.ok(ciede2000(cieLab(DIFF_ENDS.fewer), cieLab(DIFF_ENDS.more)) > 30);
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

test('next and previous event are the nearest events strictly after and before the frame', () => {
  const events = [{ frame: 10 }, { frame: 10 }, { frame: 40 }, { frame: 900 }];
  assert.equal(eventAfter(events, 0).frame, 10);
  assert.equal(eventAfter(events, 10).frame, 40);
  assert.equal(eventAfter(events, 900), null);
  assert.equal(eventBefore(events, 41).frame, 40);
  assert.equal(eventBefore(events, 40).frame, 10);
  assert.equal(eventBefore(events, 10), null);
  assert.equal(eventAfter([], 3), null);
});

test('an event line shows the 1-based frame, the strand and the kind', () => {
  const label = (id) => `strand ${id}`;
  assert.equal(eventLine({ frame: 1200, strand: 3, kind: 'bond_change', text: 'x' }, label), 'frame 1,201 · strand 3 · bond change');
  assert.equal(eventLine({ frame: 0, strand: 0, kind: 'correct_fraction', text: 'x' }, label), 'frame 1 · whole structure · correct fraction');
});

test('the comparison figure: rows per run and difference lanes, cells from the answer, milestones on its clock', () => {
  const answer = {
    clock: 'fraction', clock_from: 0, clock_to: 1,
    runs: [{ dataset: 'hot', first_step: 1000, last_step: 3000, strand_lengths: [10, 20], direction: 'disassembly' },
      { dataset: 'cold', first_step: 0, last_step: 100, strand_lengths: [10, 20], direction: 'flat' }],
    buckets: [{ bonded: [[1, 0.5], null], diff: [null] }, { bonded: [[0.2, 0.4], [0.1, 0.9]], diff: [[-0.1, 0.5]] }],
    milestones: { hot: { 25: 2500, 50: null, 75: 1000 }, cold: { 25: null, 50: null, 75: null } },
  };
  const rows = compareRows(answer);
  assert.deepEqual(rows.map((r) => `${r.kind}:${r.run}:${r.strand ?? '-'}`),
    ['milestones:0:-', 'bonded:0:0', 'bonded:0:1', 'milestones:1:-', 'bonded:1:0', 'bonded:1:1', 'head:1:-', 'diff:1:0', 'diff:1:1']);
  assert.equal(rows[0].label, 'hot · disassembly');
  assert.equal(rows[6].label, 'cold − hot');
  assert.equal(cellColor(answer, rows[2], 0), rampColor(0.5));
  assert.equal(cellColor(answer, rows[4], 0), null); // cold has no frame in bucket 0
  assert.equal(cellColor(answer, rows[5], 1, 'cvd'), rampColor(0.9, 'cvd'));
  assert.equal(cellColor(answer, rows[7], 0), null);
  assert.equal(cellColor(answer, rows[7], 1), diffColor(-0.1));
  assert.equal(cellColor(answer, rows[8], 1), diffColor(0.5));
  assert.equal(cellColor(answer, rows[0], 1), null);
  assert.equal(milestoneX(answer, 0, 2500), 0.75); // by fraction: a quarter before hot's end
  assert.equal(milestoneX({ ...answer, clock: 'step', clock_from: 1000, clock_to: 3000 }, 0, 1500), 0.25);
  // One bucket per pixel, no more than the shortest run's frame gaps; runs not ready yet do not count.
  const list = [{ id: 'hot', frames: 61 }, { id: 'cold', frames: 100 }, { id: 'other', frames: 5 }, { id: 'new' }];
  assert.equal(bucketsFor(800.7, list, ['hot', 'cold']), 60);
  assert.equal(bucketsFor(40, list, ['hot', 'cold']), 40);
  assert.equal(bucketsFor(800, list, ['cold', 'new']), 99);
  assert.equal(bucketsFor(0, list, ['new']), 1);
  // An event's frame lies in the bucket whose frames of its run hold it.
  const framed = { buckets: [{ frames: [[0, 3], null] }, { frames: [[3, 5], [0, 2]] }] };
  assert.deepEqual([0, 2, 3, 4, 5].map((f) => eventBucket(framed, 0, f)), [0, 0, 1, 1, -1]);
  assert.deepEqual([0, 1, 2].map((f) => eventBucket(framed, 1, f)), [1, 1, -1]);
  // The cursor: the bucket under x, and what it reads there.
  assert.deepEqual([10, 100, 150, 199, 200, 400].map((x) => bucketAt(answer, x, 100, 100)), [-1, 0, 1, 1, 1, 1]);
  const timed = { ...answer, buckets: [{ ...answer.buckets[0], clock_from: 0, clock_to: 0.5, frames: [[0, 3], null] },
    { ...answer.buckets[1], clock_from: 0.5, clock_to: 1, frames: [[3, 4], [0, 2]] }] };
  assert.equal(cursorText(timed, 0), '0.0 % – 50.0 % · hot: frames 1–3 · cold: no frame');
  assert.equal(cursorText(timed, 1), '50.0 % – 100.0 % · hot: frame 4 · cold: frames 1–2');
  assert.equal(cursorText({ ...timed, clock: 'step' }, 1), 'step 1 – step 1 · hot: frame 4 · cold: frames 1–2');
});

test('pick: a click maps to the pixel of the fitted image, outside it to nothing', () => {
  // A 200x100 image in a 400x400 canvas: drawn 400x200, 100 canvas pixels from the top.
  assert.deepEqual(imagePixel(0, 100, 400, 400, 200, 100), { x: 0, y: 0 });
  assert.deepEqual(imagePixel(399, 299, 400, 400, 200, 100), { x: 199.5, y: 99.5 });
  assert.equal(imagePixel(10, 50, 400, 400, 200, 100), null);
  assert.equal(imagePixel(10, 300, 400, 400, 200, 100), null);
  assert.deepEqual(imagePixel(5, 7, 640, 360, 640, 360), { x: 5, y: 7 });
});

test('pick: the tooltip names strand, base, 5′ position, status, partner and E_HB, frames 1-based', () => {
  const fx = JSON.parse(readFileSync(new URL('../../protocol/fixtures/picked.json', import.meta.url), 'utf8'));
  const text = pickedLines(fx).join('\n');
  assert.match(text, new RegExp(`strand ${fx.strand} · ${fx.base} · ${fx.from_5p + 1}th from 5′`));
  assert.match(text, new RegExp(`#${fx.nucleotide}\\b`));
  assert.match(text, new RegExp(`frame ${fx.frame + 1}\\b`));
  assert.match(text, new RegExp(`paired with #${fx.partner}, E_HB ${fx.e_hb.toFixed(3)}`));
  assert.match(text, new RegExp(`design partner #${fx.design_partner}`));
  assert.match(text, /incorrect/);
  const none = { ...fx, nucleotide: null, strand: null, base: null, from_5p: null, status: null, partner: null,
    design_partner: null, e_hb: null };
  assert.equal(pickedLines(none), null);
  assert.deepEqual(pickedLines({ ...none, status: 'unbonded' }), [`unbonded part of the bar · frame ${fx.frame + 1}`]);
  assert.match(pickedLines({ ...fx, partner: null, e_hb: null, design_partner: null }).join('\n'),
    /no hydrogen bond\nno design partner/);
});

test('index files (analysis tools -i): blanks of any kind separate 0-based indices; bad entries name their line', () => {
  assert.deepEqual(parseIndexFile('3 1 2\n\n  7\t5 \r\n1\n', 10), [1, 2, 3, 5, 7]);
  assert.deepEqual(parseIndexFile('', 10), []);
  assert.throws(() => parseIndexFile('1 2\n3 x\n', 10), /line 2: 'x' is not a nucleotide index \(0 to 9\)/);
  assert.throws(() => parseIndexFile('1 10', 10), /line 1: '10'/);
  assert.throws(() => parseIndexFile('-1', 10), /line 1: '-1'/);
  assert.throws(() => parseIndexFile('1.5', 10), /'1.5'/);
  assert.equal(formatIndexFile([5, 1, 3, 1]), '1 3 5\n');
  assert.deepEqual(parseIndexFile(formatIndexFile([9, 0, 4]), 10), [0, 4, 9]);
});

test('selection: a click selects the strand drawn there, shift adds or removes it, the background clears', () => {
  const fx = JSON.parse(readFileSync(new URL('../../protocol/fixtures/picked.json', import.meta.url), 'utf8'));
  const none = { count: 0, strands: [], nucleotides: [] };
  const whole = { count: 20, strands: [fx.strand], nucleotides: [[0, 20]] };
  assert.deepEqual(clickSelection(fx, false, whole), { strands: [fx.strand], nucleotides: [], mode: 'set' });
  assert.deepEqual(clickSelection(fx, true, none), { strands: [fx.strand], nucleotides: [], mode: 'add' });
  assert.deepEqual(clickSelection(fx, true, whole), { strands: [fx.strand], nucleotides: [], mode: 'remove' });
  const background = { ...fx, nucleotide: null, strand: null, base: null, from_5p: null, status: null, partner: null,
    design_partner: null, e_hb: null };
  assert.deepEqual(clickSelection(background, false, whole), { strands: [], nucleotides: [], mode: 'set' });
  assert.equal(clickSelection(background, true, whole), null); // shift keeps the selection
  assert.equal(clickSelection(background, false, none), null); // nothing to clear
  assert.equal(clickSelection({ ...background, status: 'correct' }, false, whole), null); // the Progress Bar
});

test('selection: runs expand for export, index files load in chunks, the summary says what is selected', () => {
  assert.deepEqual(selectionIndices({ count: 4, strands: [], nucleotides: [[0, 1], [2, 3], [4, 6]] }), [0, 2, 4, 5]);
  assert.deepEqual(selectionIndices(null), []);
  assert.equal(formatIndexFile(selectionIndices({ count: 3, strands: [], nucleotides: [[7, 10]] })), '7 8 9\n');
  const indices = parseIndexFile('9 3 1 4', 10);
  assert.deepEqual(indexSelections(indices, 3), [
    { strands: [], nucleotides: [1, 3, 4], mode: 'set' }, { strands: [], nucleotides: [9], mode: 'add' }]);
  assert.deepEqual(indexSelections([]), [{ strands: [], nucleotides: [], mode: 'set' }]);
  assert.equal(selectionSummary(null), 'nothing selected');
  assert.equal(selectionSummary({ count: 17, strands: [], nucleotides: [[0, 17]] }), '17 nt selected');
  assert.equal(selectionSummary({ count: 20, strands: [2], nucleotides: [[20, 40]] }), '20 nt selected · strand 2');
  assert.equal(selectionSummary({ count: 1200, strands: [1, 2, 3, 4, 5], nucleotides: [[0, 1200]] }),
    '1,200 nt selected · strands 1, 2, 3 and 2 more');
  assert.deepEqual(filterStatuses(['incorrect', 'correct']), ['correct', 'incorrect']);
  assert.deepEqual(filterStatuses([]), []);
  assert.deepEqual(FILTER_STATUSES, STATUSES.map((s) => s.key));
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

test('lockstep views: the master clock\'s bucket, the frame a click on the figure seeks to, names and labels', () => {
  // Master "hot": steps 1000..3000 over frames 0..20; by step the clock spans its steps.
  const answer = {
    clock: 'step', clock_from: 1000, clock_to: 3000,
    runs: [{ dataset: 'hot', first_step: 1000, last_step: 3000 }, { dataset: 'cold', first_step: 0, last_step: 900 }],
    buckets: [{ clock_from: 1000, clock_to: 1500, frames: [[0, 5], [0, 9]] },
      { clock_from: 1500, clock_to: 2000, frames: [[5, 10], null] },
      { clock_from: 2000, clock_to: 2500, frames: [null, null] },
      { clock_from: 2500, clock_to: 3000, frames: [[15, 21], null] }],
  };
  assert.deepEqual([1000, 1499, 1500, 2999, 3000, 999, 3001].map((s) => masterBucket(answer, s)), [0, 0, 1, 3, 3, -1, -1]);
  // A click seeks to the master's first frame in the bucket, else the nearest bucket's (later first).
  assert.deepEqual([0, 1, 2, 3].map((k) => seekFrame(answer, k)), [0, 5, 15, 15]);
  assert.equal(seekFrame({ ...answer, buckets: [{ frames: [null, [0, 1]] }] }, 0), -1);
  // By fraction the master's step is first turned into the fraction of its run played.
  assert.equal(clockOf('fraction', 2000, 1000, 3000), 0.5);
  assert.equal(clockOf('fraction', 7, 7, 7), 0);
  assert.equal(clockOf('step', 2000, 1000, 3000), 2000);
  const byFraction = { ...answer, clock: 'fraction', clock_from: 0, clock_to: 1,
    buckets: answer.buckets.map((b, k) => ({ ...b, clock_from: k / 4, clock_to: (k + 1) / 4 })) };
  assert.deepEqual([1000, 1600, 2500, 3000].map((s) => masterBucket(byFraction, s)), [0, 1, 3, 3]);
  // Each view has its own shared session; a fresh comparison name is a valid protocol name.
  assert.equal(viewSession('cmp-00ff', 1), 'cmp-00ff-1');
  assert.match(compareName(), /^cmp-[0-9a-f]{8}$/);
  assert.notEqual(compareName(), compareName());
  assert.equal(viewLabel('hot', 0, null, null), 'hot · master');
  assert.equal(viewLabel('cold', 1, 9, 10000), 'cold · in lockstep · frame 10 · step 10000');
});
