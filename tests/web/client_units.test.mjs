// Pure helpers of the browser client, tested without a browser: node --test client_units.test.mjs
import { test } from 'node:test';
import assert from 'node:assert/strict';

import { wsUrl } from '../../web-client/js/connection.js';
import { PLOT_BACKGROUND, aggregateEvents, rampColor, rampGradientCss } from '../../web-client/js/synopbond.js';
import { moveItem } from '../../web-client/js/strands.js';
import { formatSpeed } from '../../web-client/js/controls.js';
import { CountsByFrame, STATUSES } from '../../web-client/js/status_key.js';
import { STATUS_KEYS } from '../../web-client/js/protocol.js';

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

test('rampColor: L* falls monotonically from the plot background (0) to a deep green (1), and clamps', () => {
  assert.equal(rampColor(0), PLOT_BACKGROUND);
  assert.equal(rampColor(-1), rampColor(0));
  assert.equal(rampColor(2), rampColor(1));
  for (let i = 0; i < 100; ++i) {
    const f = i / 100;
    assert.ok(lightness(rampColor(f + 0.01)) < lightness(rampColor(f)), `L* falls at ${f}`);
  }
  assert.ok(lightness(rampColor(0)) > 95, 'starts near white');
  assert.ok(lightness(rampColor(1)) < 30, 'ends deep');
  const [r, g, b] = rampColor(1).match(/\d+/g).map(Number);
  assert.ok(g > r && g > b, `ends green: ${rampColor(1)}`);
  assert.match(rampGradientCss(), /^linear-gradient\(90deg, rgb\(247,252,245\) 0\.0%, .* rgb\(0,68,27\) 100\.0%\)$/);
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
