// A small stand-in for `synopset serve` that speaks SPEC §5 (for developing the client without the
// C++ server, and for testing client behaviour the real server makes hard to provoke: drops). Images are
// PNGs coloured by level and frame (the browser sniffs the format). Not used by the real e2e test.
// Usage: node mock-server.mjs [--port N] [--frames N]   (prints "listening on PORT")
import { createServer } from 'node:http';
import { readFileSync } from 'node:fs';
import { readFile } from 'node:fs/promises';
import { extname, join, normalize, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import { deflateSync } from 'node:zlib';
import { WebSocketServer } from 'ws';

import { applyLimits, decodeClientText, encodeFrame, ProtocolError } from '../../web-client/js/protocol.js';

const root = join(dirname(fileURLToPath(import.meta.url)), '..', '..', 'web-client');
// The bounds a real server enforces by default; it checks client messages against them, as the server does.
const LIMITS = JSON.parse(readFileSync(join(root, '..', 'protocol', 'fixtures', 'other', 'limits.json'), 'utf8'));
applyLimits(LIMITS);

const args = process.argv.slice(2);
const opt = (name, def) => (args.includes(name) ? Number(args[args.indexOf(name) + 1]) : def);
const PORT = opt('--port', 0);
const FRAMES = opt('--frames', 200);
const STRANDS = [20, 20, 12];
const STRAND_COLOURS = ['#8e6bd1', '#d16ba5', '#3d8fd1']; // identity colours, far from every status colour
// The two palettes: cvd as in the protocol fixture, default with the renderer's standard status colours.
const CVD = JSON.parse(readFileSync(join(dirname(fileURLToPath(import.meta.url)), '..', '..', 'protocol', 'fixtures',
  'palette.json'), 'utf8'));
const PALETTES = {
  cvd: CVD,
  default: { ...CVD, name: 'default', status: { correct: '#29a13d', single: '#a8e38c', unbonded: '#9e9e9e', incorrect: '#db2121' } },
};
const rgbOf = (hex) => [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16));

// ---- PNG ----
const crcTable = Array.from({ length: 256 }, (_, n) => {
  let c = n;
  for (let k = 0; k < 8; ++k) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
  return c >>> 0;
});
function crc32(buf) {
  let c = 0xffffffff;
  for (const b of buf) c = crcTable[(c ^ b) & 0xff] ^ (c >>> 8);
  return (c ^ 0xffffffff) >>> 0;
}
function chunk(type, data) {
  const out = Buffer.alloc(12 + data.length);
  out.writeUInt32BE(data.length, 0);
  out.write(type, 4, 'ascii');
  data.copy(out, 8);
  out.writeUInt32BE(crc32(out.subarray(4, 8 + data.length)), 8 + data.length);
  return out;
}
function png(w, h, pixel) {
  const raw = Buffer.alloc((w * 3 + 1) * h);
  for (let y = 0; y < h; ++y) {
    raw[y * (w * 3 + 1)] = 0;
    for (let x = 0; x < w; ++x) {
      const [r, g, b] = pixel(x, y);
      const o = y * (w * 3 + 1) + 1 + x * 3;
      raw[o] = r; raw[o + 1] = g; raw[o + 2] = b;
    }
  }
  const ihdr = Buffer.alloc(13);
  ihdr.writeUInt32BE(w, 0);
  ihdr.writeUInt32BE(h, 4);
  ihdr[8] = 8; ihdr[9] = 2;
  return Buffer.concat([Buffer.from([137, 80, 78, 71, 13, 10, 26, 10]), chunk('IHDR', ihdr),
    chunk('IDAT', deflateSync(raw, { level: 1 })), chunk('IEND', Buffer.alloc(0))]);
}
function renderImage(s, w, h) {
  const filled = (0.3 + (0.7 * s.frame) / Math.max(1, FRAMES - 1)) * w;
  const hue = (s.level - 1) / 6;
  const first = (s.order ? s.order[0] * 40 : 0) + Math.min(40, s.selected.size) + s.filter.length * 5; // strand order, selection and filter tint it
  const cam = s.cam ?? { x: 0, zoom: 1 };
  const barY = h * 0.5 + ((cam.x % 200) / 200) * h * 0.3; // orbit and pan move the bar
  const half = h * 0.05 * cam.zoom;
  const len = Math.min(w, filled * Math.sqrt(cam.zoom));
  const bar = rgbOf(PALETTES[s.palette].status.correct); // the bonded part, in the session's palette
  return png(w, h, (x, y) => (x < len && y > barY - half && y < barY + half ? bar
    : [20 + hue * 150 + Math.min(60, cam.zoom * 12), 30 + first + (((cam.x % 100) + 100) % 100), 60 + (y / h) * 60]));
}

// ---- sessions ----
const sessions = new Map();
let clientSeq = 0;
function session(name) {
  if (!sessions.has(name)) {
    sessions.set(name, {
      name, clients: new Set(), controller: null, playing: false, frame: 0, speed: 10, level: 1,
      auto_camera: true, auto_level: false, follow: false, between_events: false, timer: null, width: 320, height: 200, palette: 'default',
      selected: new Set(), filter: [],
    });
  }
  return sessions.get(name);
}
function stateOf(s, c) {
  return {
    type: 'state', playing: s.playing, frame: s.frame, step: (s.frame + 1) * 1000, frames: FRAMES, frames_estimated: FRAMES, indexing: false, pending_seek: null, speed: s.speed,
    level: s.level, auto_camera: s.auto_camera, auto_level: s.auto_level, follow: s.follow, between_events: s.between_events,
    selection: selectionOf(s.selected), filter: s.filter,
    role: s.controller === c ? 'control' : 'watch', session: s.name, controller: s.controller?.id ?? '',
  };
}
/** The nucleotides of strand `id` (1-based): strands lie end to end. */
function strandIndices(id) {
  const from = STRANDS.slice(0, id - 1).reduce((a, b) => a + b, 0);
  return Array.from({ length: STRANDS[id - 1] }, (_, k) => from + k);
}
/** state.selection of a set of nucleotide indices, as the server writes it. */
function selectionOf(selected) {
  const sorted = [...selected].sort((a, b) => a - b);
  const runs = [];
  for (const i of sorted) {
    if (runs.length && runs[runs.length - 1][1] === i) runs[runs.length - 1][1] = i + 1;
    else runs.push([i, i + 1]);
  }
  const strands = STRANDS.map((_, k) => k + 1).filter((id) => strandIndices(id).every((i) => selected.has(i)));
  return { count: sorted.length, strands: sorted.length ? strands : [], nucleotides: runs };
}
/** A `select` as the server applies it; an error message for ids or indices it does not have. */
function applySelect(s, m) {
  const total = STRANDS.reduce((a, b) => a + b, 0);
  const bad = (m.strands ?? []).find((id) => id > STRANDS.length) ?? (m.nucleotides ?? []).find((i) => i >= total);
  if (bad !== undefined) return { type: 'error', code: 'bad_selection', message: `select: no strand or nucleotide ${bad}` };
  const named = [...(m.strands ?? []).flatMap(strandIndices), ...(m.nucleotides ?? [])];
  if ((m.mode ?? 'set') === 'set') s.selected = new Set(named);
  else for (const i of named) s.selected[m.mode === 'add' ? 'add' : 'delete'](i);
  return null;
}
function broadcast(s) {
  for (const c of s.clients) {
    c.ws.send(JSON.stringify(stateOf(s, c)));
    sendImage(s, c);
  }
}
/** The status counts of a frame (they add up to the nucleotides of STRANDS), as the server sends them. */
function countsOf(frame) {
  const total = STRANDS.reduce((a, b) => a + b, 0);
  const single = 4;
  const unbonded = Math.round((20 * frame) / Math.max(1, FRAMES - 1));
  const incorrect = frame % 5;
  return { type: 'counts', frame, correct: total - single - unbonded - incorrect, single, unbonded, incorrect };
}
/** frames/{n}/bonds: one status per nucleotide, in the numbers of countsOf. */
function statusesOf(frame) {
  const c = countsOf(frame);
  return ['correct', 'single', 'unbonded', 'incorrect'].flatMap((key) => Array(c[key]).fill(key));
}
function sendImage(s, c) {
  if (c.unacked >= 2) { c.dirty = true; return; }
  c.dirty = false;
  c.unacked += 1;
  const w = s.width;
  const h = s.height;
  c.ws.send(JSON.stringify(countsOf(s.frame))); // right before the image of its frame
  c.ws.send(encodeFrame({ seq: c.seq++, frame: s.frame, step: (s.frame + 1) * 1000, level: s.level, width: w, height: h,
    kind: 0, payload: renderImage(s, w, h) }));
}
function setPlaying(s, on) {
  s.playing = on;
  clearInterval(s.timer);
  if (on) {
    s.timer = setInterval(() => {
      if (s.frame >= FRAMES - 1) { setPlaying(s, false); broadcast(s); return; }
      s.frame += 1;
      broadcast(s);
    }, Math.max(30, 1000 / s.speed));
  }
}
/** Bonded fraction of each strand in column `c` of `columns` (the figure's and REST's numbers). */
const fractionOf = (c, columns, i) => Math.max(0, Math.min(1, 1 - c / columns + i * 0.1));
function synopbond() {
  const columns = 50;
  const ranges = [];
  const bonded = [];
  for (let c = 0; c < columns; ++c) {
    const from = Math.floor((c * FRAMES) / columns);
    ranges.push([from, Math.floor(((c + 1) * FRAMES) / columns)]);
    bonded.push(STRANDS.map((_, i) => fractionOf(c, columns, i)));
  }
  return { type: 'synopbond', frames_total: FRAMES, columns, col_from: 0, col_to: columns, frame_ranges: ranges,
    strand_lengths: STRANDS, bonded };
}
function handle(s, c, m) {
  if (m.type === 'ack') {
    c.unacked = Math.max(0, c.unacked - 1);
    if (c.dirty) sendImage(s, c);
    return;
  }
  if (m.type === 'hello') {
    const before = s.palette;
    if (s.controller === c) {
      s.width = m.width;
      s.height = m.height;
      if (m.palette) s.palette = m.palette;
    }
    c.ws.send(JSON.stringify(stateOf(s, c)));
    // As the server: the palette to this client, to everyone when the controller changed it.
    for (const to of s.palette !== before ? s.clients : [c]) to.ws.send(JSON.stringify(PALETTES[s.palette]));
    if (s.palette !== before) for (const to of s.clients) if (to !== c) sendImage(s, to);
    c.ws.send(JSON.stringify(synopbond()));
    c.ws.send(JSON.stringify({ type: 'events', events: [{ frame: Math.floor(FRAMES / 2), kind: 'detached', strand: 3, text: 'strand 3 detached completely' }] }));
    c.ws.send(JSON.stringify({ type: 'progress', stage: 'bonds', done: FRAMES, total: FRAMES, per_second: 5000, eta_s: 0 }));
    sendImage(s, c);
    return;
  }
  if (m.type === 'take_control' && !s.controller) s.controller = c;
  if (s.controller !== c) {
    c.ws.send(JSON.stringify({ type: 'error', code: 'not_controller', message: `this client watches session ${s.name}` }));
    return;
  }
  switch (m.type) {
    case 'play': s.between_events = m.between_events === true; setPlaying(s, true); break;
    case 'pause': setPlaying(s, false); break;
    case 'seek': s.frame = Math.min(FRAMES - 1, m.frame); break;
    case 'step': s.frame = Math.max(0, Math.min(FRAMES - 1, s.frame + m.delta)); break;
    case 'speed': s.speed = m.frames_per_second; if (s.playing) setPlaying(s, true); break;
    case 'level': s.level = m.target; break;
    case 'auto_camera': s.auto_camera = m.enabled; break;
    case 'auto_level': s.auto_level = m.enabled; break;
    case 'follow': s.follow = m.enabled; break;
    case 'strand_order': s.order = m.order; break;
    case 'select': {
      const refused = applySelect(s, m);
      if (refused) { c.ws.send(JSON.stringify(refused)); return; }
      break;
    }
    case 'filter': s.filter = m.statuses; break;
    case 'camera': {
      s.cam = s.cam ?? { x: 0, zoom: 1 };
      if (m.op === 'orbit' || m.op === 'pan') s.cam.x += m.dx + m.dy;
      if (m.op === 'zoom') s.cam.zoom = Math.min(8, Math.max(0.2, s.cam.zoom * m.factor));
      if (m.op === 'reset') s.cam = { x: 0, zoom: 1 };
      break;
    }
    case 'resize': s.width = m.width; s.height = m.height; break;
    case 'screenshot':
      c.ws.send(encodeFrame({ seq: c.seq++, frame: s.frame, step: 0, level: s.level, width: 64, height: 48,
        kind: m.format === 'png' ? 2 : 1, payload: renderImage(s, 64, 48) }));
      return;
    case 'pick': // anywhere: the fourth nucleotide of strand 1, paired with its design partner
      c.ws.send(JSON.stringify({ type: 'picked', x: m.x, y: m.y, seq: m.seq ?? c.seq - 1, frame: s.frame, step: 0,
        nucleotide: 3, strand: 1, base: 'A', from_5p: 3, status: 'correct', partner: 36, design_partner: 36, e_hb: -0.9 }));
      return;
    default: break;
  }
  broadcast(s);
}

const MIME = { '.html': 'text/html', '.js': 'text/javascript', '.css': 'text/css' };
const server = createServer(async (req, res) => {
  const url = new URL(req.url, 'http://x');
  const json = (code, body) => { res.writeHead(code, { 'content-type': 'application/json' }); res.end(JSON.stringify(body)); };
  if (url.pathname === '/api/health') return json(200, { status: 'ok' });
  if (url.pathname === '/api/limits') return json(200, LIMITS);
  if (url.pathname === '/api/datasets') return json(200, { datasets: [{ id: 'mock', name: 'Mock dataset' }] });
  if (url.pathname === '/api/datasets/mock') return json(200, { id: 'mock', name: 'Mock dataset', frames: FRAMES });
  if (url.pathname === '/api/datasets/mock/strands') {
    return json(200, { strands: STRANDS.map((n, i) => ({ id: i + 1, name: `mock-${i + 1}`, length: n, colour: STRAND_COLOURS[i] })) });
  }
  if (url.pathname === '/api/datasets/mock/synopbond') {
    // Stride-1 rows: per frame, bonded and correct nucleotides per strand (correct: all but one bonded).
    const from = Number(url.searchParams.get('from') ?? 0);
    const to = Math.min(FRAMES, Number(url.searchParams.get('to') ?? FRAMES));
    const frames = [];
    for (let f = from; f < to; ++f) {
      const col = Math.floor((f * 50) / FRAMES);
      const bonded = STRANDS.map((n, i) => Math.round(fractionOf(col, 50, i) * n));
      frames.push({ frame: f, step: (f + 1) * 1000, bonded, correct: bonded.map((b) => Math.max(0, b - 1)) });
    }
    return json(200, { strands: STRANDS.length, strand_lengths: STRANDS, from, to, stride: 1, complete: true, frames });
  }
  const bonds = url.pathname.match(/^\/api\/datasets\/mock\/frames\/(\d+)\/bonds$/);
  if (bonds && Number(bonds[1]) < FRAMES) return json(200, { frame: Number(bonds[1]), status: statusesOf(Number(bonds[1])) });
  if (url.pathname.startsWith('/api/')) return json(404, { error: { code: 'not_found', message: `no dataset or endpoint ${url.pathname}` } });
  const rel = normalize(url.pathname === '/' ? '/index.html' : url.pathname).replace(/^(\.\.[/\\])+/, '');
  try {
    const body = await readFile(join(root, rel));
    res.writeHead(200, { 'content-type': MIME[extname(rel)] || 'application/octet-stream' });
    res.end(body);
  } catch {
    json(404, { error: { code: 'not_found', message: url.pathname } });
  }
});
const wss = new WebSocketServer({ server, path: '/ws' });
wss.on('connection', (ws, req) => {
  const url = new URL(req.url, 'http://x');
  if (url.searchParams.get('dataset') !== 'mock') {
    ws.send(JSON.stringify({ type: 'error', code: 'unknown_dataset', message: `no dataset '${url.searchParams.get('dataset')}'` }));
    ws.close(4404, 'unknown dataset');
    return;
  }
  const s = session(url.searchParams.get('session') || `anon-${clientSeq}`);
  const c = { ws, id: `c${++clientSeq}`, seq: 0, unacked: 0, dirty: false };
  s.clients.add(c);
  if (!s.controller) s.controller = c;
  ws.on('message', (data, isBinary) => {
    if (isBinary) return;
    try {
      handle(s, c, decodeClientText(data.toString()));
    } catch (e) {
      if (!(e instanceof ProtocolError)) throw e;
      ws.send(JSON.stringify({ type: 'error', code: 'bad_message', message: e.message }));
    }
  });
  ws.on('close', () => {
    s.clients.delete(c);
    if (s.controller === c) { s.controller = null; broadcast(s); }
  });
});
server.listen(PORT, '127.0.0.1', () => console.log(`listening on ${server.address().port}`));
