// web-client/js/protocol.js against protocol/fixtures/*.json (shared with the C++ tests) and a
// hand-built binary frame header (SPEC §5). Run: node --test tests/web/protocol.test.mjs
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readdirSync, readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

import * as P from '../../web-client/js/protocol.js';

const root = join(dirname(fileURLToPath(import.meta.url)), '..', '..');
const fixtureDir = join(root, 'protocol', 'fixtures');
// As the page does at start with GET /api/limits (the server serves this file's values).
P.applyLimits(JSON.parse(readFileSync(join(fixtureDir, 'other', 'limits.json'), 'utf8')));

function loadFixtures() {
  return readdirSync(fixtureDir)
    .filter((f) => f.endsWith('.json'))
    .sort()
    .map((f) => ({ file: f, msg: JSON.parse(readFileSync(join(fixtureDir, f), 'utf8')) }));
}

test('protocol/fixtures holds one fixture for every message type of SPEC §5', () => {
  const types = new Set(loadFixtures().map(({ msg }) => msg.type));
  const missing = [...P.CLIENT_TYPES, ...P.SERVER_TYPES].filter((t) => !types.has(t));
  assert.deepEqual(missing, [], `no fixture for: ${missing.join(', ')}`);
});

test('every fixture is a known message and passes validation', () => {
  const fixtures = loadFixtures();
  assert.ok(fixtures.length > 0, 'protocol/fixtures is empty');
  for (const { file, msg } of fixtures) {
    const isClient = P.CLIENT_TYPES.includes(msg.type);
    const isServer = P.SERVER_TYPES.includes(msg.type);
    assert.ok(isClient || isServer, `${file}: unknown type '${msg.type}'`);
    assert.doesNotThrow(() => (isClient ? P.validateClientMessage(msg) : P.validateServerMessage(msg)),
      `${file} fails validation`);
  }
});

test('client fixtures round-trip through encodeClient unchanged', () => {
  for (const { file, msg } of loadFixtures()) {
    if (!P.CLIENT_TYPES.includes(msg.type)) continue;
    const { type, ...fields } = msg;
    assert.deepEqual(JSON.parse(P.encodeClient(type, fields)), msg, file);
  }
});

test('server fixtures decode from their JSON text', () => {
  for (const { file, msg } of loadFixtures()) {
    if (!P.SERVER_TYPES.includes(msg.type)) continue;
    assert.deepEqual(P.decodeServerText(JSON.stringify(msg)), msg, file);
  }
});

test('builders produce the documented field names', () => {
  assert.deepEqual(JSON.parse(P.msg.hello(640, 480, 80)), { type: 'hello', width: 640, height: 480, quality: 80 });
  assert.deepEqual(JSON.parse(P.msg.hello(640, 480, 80, 'cvd')),
    { type: 'hello', width: 640, height: 480, quality: 80, palette: 'cvd' });
  assert.throws(() => P.msg.hello(640, 480, 80, 'protanopia'), P.ProtocolError);
  assert.deepEqual(JSON.parse(P.msg.seek(12)), { type: 'seek', frame: 12 });
  assert.deepEqual(JSON.parse(P.msg.step(-1)), { type: 'step', delta: -1 });
  assert.deepEqual(JSON.parse(P.msg.speed(250)), { type: 'speed', frames_per_second: 250 });
  assert.deepEqual(JSON.parse(P.msg.level(5, 1200, 'smooth')),
    { type: 'level', target: 5, duration_ms: 1200, easing: 'smooth' });
  assert.deepEqual(JSON.parse(P.msg.orbit(3, -4)), { type: 'camera', op: 'orbit', dx: 3, dy: -4 });
  assert.deepEqual(JSON.parse(P.msg.pan(1, 2)), { type: 'camera', op: 'pan', dx: 1, dy: 2 });
  assert.deepEqual(JSON.parse(P.msg.zoom(1.25)), { type: 'camera', op: 'zoom', factor: 1.25 });
  assert.deepEqual(JSON.parse(P.msg.resetCamera()), { type: 'camera', op: 'reset' });
  assert.deepEqual(JSON.parse(P.msg.autoCamera(false)), { type: 'auto_camera', enabled: false });
  assert.deepEqual(JSON.parse(P.msg.autoLevel(true)), { type: 'auto_level', enabled: true });
  assert.deepEqual(JSON.parse(P.msg.follow(true)), { type: 'follow', enabled: true });
  assert.deepEqual(JSON.parse(P.msg.resize(800, 600)), { type: 'resize', width: 800, height: 600 });
  assert.deepEqual(JSON.parse(P.msg.quality(70)), { type: 'quality', jpeg: 70 });
  assert.deepEqual(JSON.parse(P.msg.strandOrder([2, 1, 3])), { type: 'strand_order', order: [2, 1, 3] });
  assert.deepEqual(JSON.parse(P.msg.screenshot('png', 1920, 1080)),
    { type: 'screenshot', format: 'png', width: 1920, height: 1080 });
  assert.deepEqual(JSON.parse(P.msg.takeControl()), { type: 'take_control' });
  assert.deepEqual(JSON.parse(P.msg.giveControl('bob')), { type: 'give_control', to: 'bob' });
  assert.deepEqual(JSON.parse(P.msg.ack(7)), { type: 'ack', seq: 7 });
  assert.deepEqual(JSON.parse(P.msg.play()), { type: 'play' });
  assert.deepEqual(JSON.parse(P.msg.pause()), { type: 'pause' });
});

test('bad client messages are refused with the field named', () => {
  const bad = [
    [() => P.encodeClient('warp'), 'type'],
    [() => P.msg.seek(-1), 'frame'],
    [() => P.msg.seek(1.5), 'frame'],
    [() => P.msg.speed(0.01), 'frames_per_second'],
    [() => P.msg.level(8), 'target'],
    [() => P.msg.level(3, 100, 'bounce'), 'easing'],
    [() => P.encodeClient('camera', { op: 'spin' }), 'op'],
    [() => P.encodeClient('camera', { op: 'orbit', dx: 1 }), 'dy'],
    [() => P.msg.quality(101), 'jpeg'],
    [() => P.msg.strandOrder([1, 1]), 'order'],
    [() => P.msg.strandOrder([0]), 'order'],
    [() => P.msg.screenshot('gif', 10, 10), 'format'],
    [() => P.msg.ack(-1), 'seq'],
  ];
  for (const [fn, field] of bad) {
    assert.throws(fn, (e) => e instanceof P.ProtocolError && e.field === field, `expected error on '${field}'`);
  }
});

test('bad server messages are refused', () => {
  assert.throws(() => P.decodeServerText('{not json'), P.ProtocolError);
  assert.throws(() => P.decodeServerText('[1,2]'), P.ProtocolError);
  assert.throws(() => P.decodeServerText('{"type":"nope"}'), P.ProtocolError);
  assert.throws(() => P.decodeServerText('{"type":"error","code":"x"}'), P.ProtocolError);
  const sb = {
    type: 'synopbond', frames_total: 10, columns: 2, col_from: 0, col_to: 2,
    frame_ranges: [[0, 5], [5, 10]], strand_lengths: [4, 4], bonded: [[0, 1], [0.5, 0.25]],
  };
  assert.doesNotThrow(() => P.validateServerMessage(sb));
  assert.throws(() => P.validateServerMessage({ ...sb, bonded: [[0, 1]] }), P.ProtocolError);
  assert.throws(() => P.validateServerMessage({ ...sb, bonded: [[0, 1], [0.5, 1.5]] }), P.ProtocolError);
  assert.throws(() => P.validateServerMessage({ ...sb, frame_ranges: [[0, 5], [5, 11]] }), P.ProtocolError);
});

test('counts: the fixture decodes, and every field must be an integer >= 0', () => {
  const fx = JSON.parse(readFileSync(join(fixtureDir, 'counts.json'), 'utf8'));
  const m = P.decodeServerText(JSON.stringify(fx));
  assert.deepEqual(Object.keys(m).filter((k) => k !== 'type'), [...P.STATUS_KEYS]);
  for (const key of P.STATUS_KEYS) {
    for (const bad of [-1, 1.5, '3', undefined]) {
      assert.throws(() => P.validateServerMessage({ ...fx, [key]: bad }),
        (e) => e instanceof P.ProtocolError && e.field === key, `${key} = ${bad}`);
    }
  }
});

test('the shared frame_header fixture decodes to its fields', () => {
  const fx = JSON.parse(readFileSync(join(fixtureDir, 'other', 'frame_header.json'), 'utf8'));
  const header = Uint8Array.from(fx.hex.match(/../g).map((h) => parseInt(h, 16)));
  assert.equal(header.length, 40);
  const whole = new Uint8Array(40 + fx.fields.payload_length);
  whole.set(header);
  const f = P.decodeFrame(whole);
  assert.equal(f.seq, fx.fields.sequence);
  assert.equal(f.frame, fx.fields.frame);
  assert.equal(f.step, fx.fields.step);
  assert.equal(f.level * 1000, fx.fields.level_milli);
  assert.equal(f.width, fx.fields.width);
  assert.equal(f.height, fx.fields.height);
  assert.equal(f.payload.length, fx.fields.payload_length);
  assert.equal(f.kind, fx.fields.kind);
  const again = P.encodeFrame({ ...f, level: fx.fields.level_milli / 1000, payload: f.payload });
  assert.deepEqual([...again.subarray(0, 40)], [...header]);
});

test('the shared invalid client messages are refused by the client too', () => {
  const cases = JSON.parse(readFileSync(join(fixtureDir, 'other', 'invalid_client_messages.json'), 'utf8'));
  assert.ok(cases.length > 0);
  for (const { text } of cases) {
    assert.throws(() => P.decodeClientText(text), P.ProtocolError, text);
  }
});

// A header written byte by byte from the table in SPEC §5, independent of encodeFrame.
function handBuiltFrame() {
  const payload = [0xff, 0xd8, 0xff, 0xd9, 0x42];
  const h = [];
  const u16 = (v) => h.push(v & 0xff, (v >>> 8) & 0xff);
  const u32 = (v) => h.push(v & 0xff, (v >>> 8) & 0xff, (v >>> 16) & 0xff, (v >>> 24) & 0xff);
  h.push(0x53, 0x59, 0x4e, 0x46); // "SYNF"
  u16(1); // version
  u16(40); // header length
  u32(0xdeadbeef); // sequence
  u32(123456); // frame index
  u32(0x00000002); // step low word: step = 2^32 * 3 + 2 = 12884901890
  u32(0x00000003); // step high word
  u32(4500); // level 4.5 × 1000
  u16(1280); // width
  u16(720); // height
  u32(payload.length);
  u16(1); // kind: screenshot JPEG
  u16(0); // reserved
  return new Uint8Array([...h, ...payload]);
}

test('decodeFrame reads a hand-built 40-byte little-endian header', () => {
  const bytes = handBuiltFrame();
  assert.equal(bytes.length, 45);
  const f = P.decodeFrame(bytes.buffer);
  assert.equal(f.seq, 0xdeadbeef);
  assert.equal(f.frame, 123456);
  assert.equal(f.step, 12884901890);
  assert.equal(f.level, 4.5);
  assert.equal(f.width, 1280);
  assert.equal(f.height, 720);
  assert.equal(f.kind, P.FrameKind.SCREENSHOT_JPEG);
  assert.deepEqual([...f.payload], [0xff, 0xd8, 0xff, 0xd9, 0x42]);
  assert.equal(P.frameMime(f.kind), 'image/jpeg');
  assert.equal(P.frameMime(P.FrameKind.SCREENSHOT_PNG), 'image/png');
});

test('encodeFrame writes exactly the hand-built bytes', () => {
  const enc = P.encodeFrame({
    seq: 0xdeadbeef, frame: 123456, step: 12884901890, level: 4.5, width: 1280, height: 720, kind: 1,
    payload: new Uint8Array([0xff, 0xd8, 0xff, 0xd9, 0x42]),
  });
  assert.deepEqual([...enc], [...handBuiltFrame()]);
});

test('negative steps and a frame inside a larger buffer decode', () => {
  const enc = P.encodeFrame({ seq: 1, frame: 0, step: -5, level: 1, width: 2, height: 3 });
  const big = new Uint8Array(enc.length + 8);
  big.set(enc, 4);
  const f = P.decodeFrame(big.subarray(4, 4 + enc.length));
  assert.equal(f.step, -5);
  assert.equal(f.level, 1);
  assert.equal(f.payload.length, 0);
});

test('corrupt binary frames are refused with the field named', () => {
  const cases = [
    [(b) => b.subarray(0, 39), 'length'],
    [(b) => { b[0] = 0x58; return b; }, 'magic'],
    [(b) => { b[4] = 2; return b; }, 'version'],
    [(b) => { b[6] = 39; return b; }, 'header_length'],
    [(b) => { b[32] = 9; return b; }, 'payload_length'],
    [(b) => b.subarray(0, 44), 'payload_length'],
    [(b) => { b[36] = 3; return b; }, 'kind'],
  ];
  for (const [mutate, field] of cases) {
    assert.throws(() => P.decodeFrame(mutate(handBuiltFrame())),
      (e) => e instanceof P.ProtocolError && e.field === field, field);
  }
});

test('speed slider is logarithmic over 0.1 .. 1e4 frames/s', () => {
  assert.equal(P.speedFromSlider(0), 0.1);
  assert.equal(P.speedFromSlider(1), 10000);
  assert.equal(P.speedFromSlider(0.4), 10);
  assert.equal(P.speedFromSlider(-3), 0.1);
  for (const fps of [0.1, 1, 25, 1000, 10000]) {
    assert.ok(Math.abs(P.speedFromSlider(P.sliderFromSpeed(fps)) - fps) / fps < 0.01, String(fps));
  }
});

test('level labels name the seven SynoPoints and transitions', () => {
  assert.equal(P.LEVEL_NAMES.length, 7);
  assert.equal(P.levelLabel(1), 'Progress Bar');
  assert.equal(P.levelLabel(7), 'Atomistic');
  assert.equal(P.levelLabel(3.4), 'Schematic-2D → Schematic-3D 40 %');
});

test('the client refuses images over the bounds the server gives it (limits.json), as the server does', () => {
  const limits = JSON.parse(readFileSync(join(fixtureDir, 'other', 'limits.json'), 'utf8'));
  P.applyLimits(limits);
  assert.equal(P.MAX_IMAGE_SIDE, limits.max_image_side);
  assert.equal(P.MAX_IMAGE_PIXELS, limits.max_image_pixels);
  assert.doesNotThrow(() => P.msg.hello(3840, 2160, 80));
  assert.throws(() => P.msg.hello(3841, 2160, 80), P.ProtocolError);
  assert.throws(() => P.msg.hello(limits.max_image_side + 1, 1, 80), P.ProtocolError);
  assert.throws(() => P.msg.resize(limits.max_image_side + 1, 1), P.ProtocolError);
  // A tighter server is obeyed; malformed limits are refused and change nothing.
  P.applyLimits({ ...limits, max_image_side: 1000, max_image_pixels: 500000 });
  assert.throws(() => P.msg.resize(1001, 10), P.ProtocolError);
  assert.throws(() => P.msg.resize(1000, 501), P.ProtocolError);
  assert.doesNotThrow(() => P.msg.resize(1000, 500));
  assert.throws(() => P.applyLimits({ max_image_side: '8192', max_image_pixels: 1 }), P.ProtocolError);
  assert.throws(() => P.applyLimits(null), P.ProtocolError);
  assert.equal(P.MAX_IMAGE_SIDE, 1000);
  P.applyLimits(limits);
});

test('select and filter: builders, the bound of limits.json, and state.selection checked as runs', () => {
  const limits = JSON.parse(readFileSync(join(fixtureDir, 'other', 'limits.json'), 'utf8'));
  assert.equal(P.MAX_SELECT_ITEMS, limits.selection.max_items);
  assert.deepEqual(JSON.parse(P.msg.select({ strands: [2], mode: 'remove' })), { type: 'select', strands: [2], mode: 'remove' });
  assert.deepEqual(JSON.parse(P.msg.filter(['correct', 'single'])), { type: 'filter', statuses: ['correct', 'single'] });
  assert.throws(() => P.msg.filter(['correct', 'correct']), P.ProtocolError);
  assert.throws(() => P.msg.select({ nucleotides: [1, 2], mode: 'toggle' }), P.ProtocolError);
  const many = Array.from({ length: limits.selection.max_items }, (_, i) => i);
  assert.doesNotThrow(() => P.msg.select({ nucleotides: many }));
  assert.throws(() => P.msg.select({ strands: [1], nucleotides: many }), P.ProtocolError);
  const state = JSON.parse(readFileSync(join(fixtureDir, 'state.json'), 'utf8'));
  for (const runs of [[[12, 39], [5, 8]], [[5, 12], [12, 35]], [[5, 8], [12, 40]], [[5, 8, 9], [12, 39]]]) {
    assert.throws(() => P.validateServerMessage({ ...state, selection: { ...state.selection, nucleotides: runs } }),
      P.ProtocolError, JSON.stringify(runs));
  }
  assert.throws(() => P.validateServerMessage({ ...state, filter: ['green'] }), P.ProtocolError);
  const { selection, filter, ...older } = state; // a server before selections
  assert.doesNotThrow(() => P.validateServerMessage(older));
  assert.ok(selection && filter);
});

test('palette messages carry every status, base and element colour as #rrggbb', () => {
  const good = JSON.parse(readFileSync(join(fixtureDir, 'palette.json'), 'utf8'));
  assert.equal(P.decodeServerText(JSON.stringify(good)).status.incorrect, '#d55e00');
  const bad = (edit) => {
    const m = structuredClone(good);
    edit(m);
    assert.throws(() => P.validateServerMessage(m), P.ProtocolError);
  };
  bad((m) => { m.name = 'protanopia'; });
  bad((m) => { m.status.correct = 'green'; });
  bad((m) => { delete m.base.T; });
  bad((m) => { m.element.X = '#000000'; });
});

test('hello.compare and state.compare: the fixtures pass, the builder writes compare, the bounds are limits.json\'s', () => {
  const hello = JSON.parse(readFileSync(join(fixtureDir, 'other', 'hello_compare.json'), 'utf8'));
  const { type, ...fields } = hello;
  assert.deepEqual(JSON.parse(P.encodeClient(type, fields)), hello);
  assert.deepEqual(JSON.parse(P.msg.hello(hello.width, hello.height, hello.quality, undefined, hello.compare)), hello);
  const state = JSON.parse(readFileSync(join(fixtureDir, 'other', 'state_compare.json'), 'utf8'));
  assert.deepEqual(P.decodeServerText(JSON.stringify(state)), state);
  assert.throws(() => P.decodeServerText(JSON.stringify({ ...state, compare: { ...state.compare, clock: 'time' } })), P.ProtocolError);
  assert.throws(() => P.decodeServerText(JSON.stringify({ ...state, compare: { ...state.compare, master_frame: -1 } })), P.ProtocolError);
  const limits = JSON.parse(readFileSync(join(fixtureDir, 'other', 'limits.json'), 'utf8')).compare;
  assert.deepEqual({ ...P.COMPARE_LIMITS }, limits);
  const ids = (n) => [...Array(n).keys()].map((k) => `run${k}`);
  const joinOf = (n, name = 'c') => ({ name, datasets: ids(n), index: 0 });
  assert.doesNotThrow(() => P.msg.hello(64, 64, 80, undefined, joinOf(limits.max_datasets, 'n'.repeat(limits.max_name_length))));
  assert.throws(() => P.msg.hello(64, 64, 80, undefined, joinOf(limits.max_datasets + 1)), P.ProtocolError);
  assert.throws(() => P.msg.hello(64, 64, 80, undefined, joinOf(limits.min_datasets - 1)), P.ProtocolError);
  assert.throws(() => P.msg.hello(64, 64, 80, undefined, joinOf(2, 'n'.repeat(limits.max_name_length + 1))), P.ProtocolError);
});
