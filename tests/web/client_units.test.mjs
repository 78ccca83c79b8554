// Pure helpers of the browser client, tested without a browser: node --test client_units.test.mjs
import { test } from 'node:test';
import assert from 'node:assert/strict';

import { wsUrl } from '../../web-client/js/connection.js';
import { rampColor } from '../../web-client/js/synopbond.js';
import { moveItem } from '../../web-client/js/strands.js';
import { formatSpeed } from '../../web-client/js/controls.js';

test('wsUrl is relative to the page and carries dataset and session', () => {
  assert.equal(wsUrl('http://127.0.0.1:8080/?dataset=old&session=x', 'duplex20-melt', 'demo'),
    'ws://127.0.0.1:8080/ws?dataset=duplex20-melt&session=demo');
  assert.equal(wsUrl('https://lab.example.org/synopset/index.html#top', 'a b', 's&1'),
    'wss://lab.example.org/synopset/ws?dataset=a+b&session=s%261');
  assert.equal(wsUrl('http://h/', 'd', ''), 'ws://h/ws?dataset=d');
});

test('rampColor runs from the background (0) to the brightest green (1) and clamps', () => {
  assert.equal(rampColor(0), 'rgb(26,34,46)');
  assert.equal(rampColor(1), 'rgb(200,255,223)');
  assert.equal(rampColor(-1), rampColor(0));
  assert.equal(rampColor(2), rampColor(1));
  const lum = (c) => c.match(/\d+/g).map(Number).reduce((a, b) => a + b, 0);
  for (let i = 0; i < 10; ++i) { const f = i / 10; assert.ok(lum(rampColor(f)) < lum(rampColor(f + 0.1)), `monotone at ${f}`); }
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
