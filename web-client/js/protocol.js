// SynopSet WebSocket protocol (SPEC §5): encoding of client → server JSON messages, validation of
// server → client JSON messages, and the 40-byte little-endian binary frame header.
// Pure module: no DOM, no sockets; runs in the browser and in node (tests/web/protocol.test.mjs).

export const FRAME_MAGIC = 'SYNF';
export const FRAME_VERSION = 1;
export const FRAME_HEADER_LENGTH = 40;

/** Binary frame kinds (header offset 36). */
export const FrameKind = Object.freeze({ STREAM_JPEG: 0, SCREENSHOT_JPEG: 1, SCREENSHOT_PNG: 2 });

export const SPEED_MIN = 0.1;
export const SPEED_MAX = 1e4;
export const LEVEL_MIN = 1;
export const LEVEL_MAX = 7;
/**
 * Image bounds of streams and screenshots: the server's, from `GET /api/limits` (the values of
 * protocol/fixtures/other/limits.json), set by applyLimits before the first message. Until then every
 * image size is refused.
 */
export let MAX_IMAGE_SIDE = 0;
export let MAX_IMAGE_PIXELS = 0;
/** A comparison's bounds (limits.json `compare`): datasets in `hello.compare`, length of its name. */
export const COMPARE_LIMITS = { min_datasets: 2, max_datasets: 4, max_name_length: 64 };
/** Strand ids and nucleotide indices one `select` may list together (limits.json selection.max_items). */
export let MAX_SELECT_ITEMS = 0;

/** Takes the bounds the server enforces (the body of /api/limits); throws ProtocolError if malformed. */
export function applyLimits(limits) {
  const where = '/api/limits';
  need(limits !== null && typeof limits === 'object', `${where}: not an object`, '');
  const side = needNum(limits, 'max_image_side', where, { int: true, min: 1 });
  const pixels = needNum(limits, 'max_image_pixels', where, { int: true, min: 1 });
  // Older servers say nothing of selections: the page then sends what the protocol allows in one message.
  need(limits.selection === undefined || (limits.selection !== null && typeof limits.selection === 'object'),
    `${where}: 'selection' is not an object`, 'selection');
  const selectItems = limits.selection === undefined ? 131072
    : needNum(limits.selection, 'max_items', `${where}.selection`, { int: true, min: 1 });
  MAX_IMAGE_SIDE = side;
  MAX_IMAGE_PIXELS = pixels;
  if (limits.compare !== undefined) {
    for (const key of Object.keys(COMPARE_LIMITS))
      COMPARE_LIMITS[key] = needNum(limits.compare, key, `${where}.compare`, { int: true, min: 1 });
  }
  MAX_SELECT_ITEMS = selectItems;
}

/** The seven SynoPoints by level (SPEC §4). */
export const LEVEL_NAMES = Object.freeze([
  'Progress Bar', 'Heatbar Array', 'Schematic-2D', 'Schematic-3D', 'Precise Snakes', 'All-NT', 'Atomistic',
]);

/** Error thrown for malformed messages; `field` names what was wrong. */
export class ProtocolError extends Error {
  constructor(message, field = '') {
    super(message);
    this.name = 'ProtocolError';
    this.field = field;
  }
}

const isNum = (v) => typeof v === 'number' && Number.isFinite(v);
const isInt = (v) => Number.isInteger(v);

function need(cond, msg, field) {
  if (!cond) throw new ProtocolError(msg, field);
}
function needNum(obj, key, where, { int = false, min = -Infinity, max = Infinity } = {}) {
  const v = obj[key];
  need(int ? isInt(v) : isNum(v), `${where}: '${key}' must be ${int ? 'an integer' : 'a number'}`, key);
  need(v >= min && v <= max, `${where}: '${key}' = ${v} is outside [${min}, ${max}]`, key);
  return v;
}
/** An image size: each side in [min, MAX_IMAGE_SIDE], the area at most MAX_IMAGE_PIXELS. */
function needImageSize(obj, where, min) {
  const w = needNum(obj, 'width', where, { int: true, min, max: MAX_IMAGE_SIDE });
  const h = needNum(obj, 'height', where, { int: true, min, max: MAX_IMAGE_SIDE });
  need(w * h <= MAX_IMAGE_PIXELS, `${where}: ${w}x${h} is over ${MAX_IMAGE_PIXELS} pixels`, 'width');
}
function needBool(obj, key, where) {
  need(typeof obj[key] === 'boolean', `${where}: '${key}' must be true or false`, key);
  return obj[key];
}
function needStr(obj, key, where) {
  need(typeof obj[key] === 'string', `${where}: '${key}' must be a string`, key);
  return obj[key];
}
function needOneOf(obj, key, where, values) {
  need(values.includes(obj[key]), `${where}: '${key}' must be one of ${values.join('|')}`, key);
  return obj[key];
}
function needArray(obj, key, where) {
  need(Array.isArray(obj[key]), `${where}: '${key}' must be an array`, key);
  return obj[key];
}

// ---------------------------------------------------------------------------------------------
// Client → server

const CAMERA_OPS = ['orbit', 'zoom', 'pan', 'reset'];
/** How a comparison's views line up (hello.compare.clock, state.compare.clock). */
export const COMPARE_CLOCKS = Object.freeze(['step', 'fraction']);
const NAME = /^[A-Za-z0-9._-]+$/;

/** `hello.compare` {name, datasets, index, clock?}: the bounds of COMPARE_LIMITS, names of [A-Za-z0-9._-]. */
function needCompareJoin(c, w) {
  need(c && typeof c === 'object' && !Array.isArray(c), `${w}: 'compare' must be an object {name, datasets, index}`, 'compare');
  const where = `${w}.compare`;
  const name = needStr(c, 'name', where);
  need(NAME.test(name) && name.length <= COMPARE_LIMITS.max_name_length,
    `${where}: 'name' must be 1 to ${COMPARE_LIMITS.max_name_length} characters of [A-Za-z0-9._-]`, 'compare');
  const ids = needArray(c, 'datasets', where);
  need(ids.length >= COMPARE_LIMITS.min_datasets && ids.length <= COMPARE_LIMITS.max_datasets,
    `${where}: 'datasets' must name ${COMPARE_LIMITS.min_datasets} to ${COMPARE_LIMITS.max_datasets} datasets`, 'compare');
  need(ids.every((id) => typeof id === 'string' && NAME.test(id)) && new Set(ids).size === ids.length,
    `${where}: 'datasets' must be distinct dataset ids`, 'compare');
  needNum(c, 'index', where, { int: true, min: 0, max: ids.length - 1 });
  if (c.clock !== undefined) needOneOf(c, 'clock', where, COMPARE_CLOCKS);
}
const EASINGS = ['linear', 'smooth'];
const SHOT_FORMATS = ['png', 'jpeg'];
const SELECT_MODES = ['set', 'add', 'remove'];
/** A list of the five statuses' names (NUCLEOTIDE_STATUSES), each once. */
function needStatuses(obj, key, where) {
  const list = needArray(obj, key, where);
  need(list.every((v) => NUCLEOTIDE_STATUSES.includes(v)) && new Set(list).size === list.length,
    `${where}: '${key}' must list statuses (${NUCLEOTIDE_STATUSES.join(', ')}) once each`, key);
}
/** Status colour palettes: the default one and the colour-blind-safe one. */
export const PALETTES = Object.freeze(['default', 'cvd']);

/**
 * Validators for every client → server message type; each throws ProtocolError on bad fields.
 * The same table is used to build messages (encode) and to check fixtures.
 */
const CLIENT_CHECKS = {
  hello: (m, w) => {
    needImageSize(m, w, 1);
    needNum(m, 'quality', w, { int: true, min: 1, max: 100 });
    if (m.palette !== undefined) needOneOf(m, 'palette', w, PALETTES);
    if (m.compare !== undefined) needCompareJoin(m.compare, w);
  },
  play: (m, w) => {
    if (m.between_events !== undefined) needBool(m, 'between_events', w);
  },
  pause: () => {},
  seek: (m, w) => needNum(m, 'frame', w, { int: true, min: 0 }),
  step: (m, w) => needNum(m, 'delta', w, { int: true }),
  speed: (m, w) => needNum(m, 'frames_per_second', w, { min: SPEED_MIN }),
  level: (m, w) => {
    needNum(m, 'target', w, { min: LEVEL_MIN, max: LEVEL_MAX });
    needNum(m, 'duration_ms', w, { min: 0 });
    needOneOf(m, 'easing', w, EASINGS);
  },
  camera: (m, w) => {
    const op = needOneOf(m, 'op', w, CAMERA_OPS);
    if (op === 'orbit' || op === 'pan') {
      needNum(m, 'dx', w);
      needNum(m, 'dy', w);
    }
    if (op === 'zoom') needNum(m, 'factor', w, { min: Number.MIN_VALUE });
  },
  auto_camera: (m, w) => needBool(m, 'enabled', w),
  auto_level: (m, w) => needBool(m, 'enabled', w),
  follow: (m, w) => needBool(m, 'enabled', w),
  resize: (m, w) => needImageSize(m, w, 1),
  quality: (m, w) => needNum(m, 'jpeg', w, { int: true, min: 1, max: 100 }),
  strand_order: (m, w) => {
    const order = needArray(m, 'order', w);
    need(order.every((s) => isInt(s) && s >= 1), `${w}: 'order' must list strand ids (integers >= 1)`, 'order');
    need(new Set(order).size === order.length, `${w}: 'order' lists a strand twice`, 'order');
  },
  screenshot: (m, w) => {
    // width/height 0 = the current view size
    needOneOf(m, 'format', w, SHOT_FORMATS);
    needImageSize(m, w, 0);
  },
  take_control: () => {},
  give_control: (m, w) => needStr(m, 'to', w),
  ack: (m, w) => needNum(m, 'seq', w, { int: true, min: 0, max: 0xffffffff }),
  // Image pixels (origin top-left); seq absent = the last image this client was sent.
  pick: (m, w) => {
    needNum(m, 'x', w, { min: 0, max: MAX_IMAGE_SIDE });
    needNum(m, 'y', w, { min: 0, max: MAX_IMAGE_SIDE });
    if (m.seq !== undefined) needNum(m, 'seq', w, { int: true, min: 0, max: 0xffffffff });
  },
  // Strands (1-based ids) and nucleotides (0-based indices) set, added to or removed from the selection.
  select: (m, w) => {
    for (const [key, min] of [['strands', 1], ['nucleotides', 0]]) {
      if (m[key] === undefined) continue;
      need(needArray(m, key, w).every((v) => isInt(v) && v >= min && v <= 0x7fffffff),
        `${w}: '${key}' must list integers >= ${min}`, key);
    }
    need((m.strands?.length ?? 0) + (m.nucleotides?.length ?? 0) <= MAX_SELECT_ITEMS,
      `${w}: more than ${MAX_SELECT_ITEMS} strands and nucleotides`, 'nucleotides');
    if (m.mode !== undefined) needOneOf(m, 'mode', w, SELECT_MODES);
  },
  filter: (m, w) => needStatuses(m, 'statuses', w),
};

/** Names of all client → server message types. */
export const CLIENT_TYPES = Object.freeze(Object.keys(CLIENT_CHECKS));

/** Validates `msg` against one direction's checks; throws ProtocolError. Returns msg. */
function validateWith(checks, side, msg) {
  need(msg && typeof msg === 'object' && !Array.isArray(msg), 'message must be a JSON object', 'type');
  const check = checks[msg.type];
  need(check !== undefined, `unknown ${side} message type '${msg.type}'`, 'type');
  check(msg, msg.type);
  return msg;
}

/** Parses JSON text, then validates it with `validate`; bad JSON is a ProtocolError too. */
function decodeWith(validate, prefix, text) {
  let msg;
  try {
    msg = JSON.parse(text);
  } catch (e) {
    throw new ProtocolError(`${prefix}invalid JSON: ${e.message}`, 'json');
  }
  return validate(msg);
}

/** Throws ProtocolError unless `msg` is a well-formed client → server message. Returns msg. */
export function validateClientMessage(msg) {
  return validateWith(CLIENT_CHECKS, 'client', msg);
}

/** Parses and validates one client text message (what the server receives). Throws ProtocolError. */
export function decodeClientText(text) {
  return decodeWith(validateClientMessage, '', text);
}

/** Builds a client message {type, ...fields}, validates it and returns its JSON text. */
export function encodeClient(type, fields = {}) {
  const msg = { type, ...fields };
  validateClientMessage(msg);
  return JSON.stringify(msg);
}

// Convenience builders; each returns the JSON text to send.
export const msg = Object.freeze({
  /** `palette` ('default' | 'cvd') is left out when undefined: the server's default applies. */
  /** `compare` ({name, datasets, index, clock?}) joins this view to a comparison; left out when undefined. */
  hello: (width, height, quality, palette, compare) =>
    encodeClient('hello', { width, height, quality, ...(palette === undefined ? {} : { palette }), ...(compare === undefined ? {} : { compare }) }),
  /** With `betweenEvents`, the server plays at the set speed near events and 20× faster elsewhere. */
  play: (betweenEvents = false) => encodeClient('play', betweenEvents ? { between_events: true } : {}),
  pause: () => encodeClient('pause'),
  seek: (frame) => encodeClient('seek', { frame }),
  step: (delta) => encodeClient('step', { delta }),
  speed: (fps) => encodeClient('speed', { frames_per_second: fps }),
  level: (target, durationMs = 1000, easing = 'smooth') =>
    encodeClient('level', { target, duration_ms: durationMs, easing }),
  orbit: (dx, dy) => encodeClient('camera', { op: 'orbit', dx, dy }),
  pan: (dx, dy) => encodeClient('camera', { op: 'pan', dx, dy }),
  zoom: (factor) => encodeClient('camera', { op: 'zoom', factor }),
  resetCamera: () => encodeClient('camera', { op: 'reset' }),
  autoCamera: (enabled) => encodeClient('auto_camera', { enabled }),
  autoLevel: (enabled) => encodeClient('auto_level', { enabled }),
  follow: (enabled) => encodeClient('follow', { enabled }),
  resize: (width, height) => encodeClient('resize', { width, height }),
  quality: (jpeg) => encodeClient('quality', { jpeg }),
  strandOrder: (order) => encodeClient('strand_order', { order }),
  screenshot: (format, width, height) => encodeClient('screenshot', { format, width, height }),
  takeControl: () => encodeClient('take_control'),
  giveControl: (to) => encodeClient('give_control', { to }),
  ack: (seq) => encodeClient('ack', { seq }),
  pick: (x, y, seq) => encodeClient('pick', seq === undefined ? { x, y } : { x, y, seq }),
  /** {strands, nucleotides, mode}: 'set' (default), 'add' or 'remove'. */
  select: (fields) => encodeClient('select', fields),
  filter: (statuses) => encodeClient('filter', { statuses }),
});

// ---------------------------------------------------------------------------------------------
// Server → client JSON

const HEX_COLOUR = /^#[0-9a-fA-F]{6}$/;
/** Colours a `palette` message carries, by group. */
export const PALETTE_KEYS = Object.freeze({
  status: ['correct', 'single', 'unbonded', 'incorrect'],
  base: ['A', 'C', 'G', 'T', 'other'],
  element: ['C', 'N', 'O', 'P', 'H', 'other'],
});
/** A nucleotide's five statuses (SPEC §3). */
export const NUCLEOTIDE_STATUSES = Object.freeze(['correct', 'incorrect', 'unbonded', 'single', 'single_bonded']);
/** The fields of a `counts` message: its frame, then the four statuses in legend order. */
export const STATUS_KEYS = Object.freeze(['frame', 'correct', 'single', 'unbonded', 'incorrect']);

/** The states of a server video job (`progress` with stage `video`, GET /api/videos/{job}). */
export const VIDEO_STATES = Object.freeze(['queued', 'rendering', 'done', 'failed', 'cancelled']);

/** state.selection: {count, strands, nucleotides: ascending disjoint runs [from, to) adding up to count}. */
function needSelection(sel, where) {
  need(sel && typeof sel === 'object', `${where} must be an object {count, strands, nucleotides}`, 'selection');
  const count = needNum(sel, 'count', where, { int: true, min: 0 });
  need(needArray(sel, 'strands', where).every((v) => isInt(v) && v >= 1), `${where}: 'strands' must be strand ids`,
    'selection');
  let end = -1;
  let total = 0;
  for (const r of needArray(sel, 'nucleotides', where)) {
    need(Array.isArray(r) && r.length === 2 && isInt(r[0]) && isInt(r[1]) && r[0] > end && r[1] > r[0],
      `${where}: 'nucleotides' must be ascending runs [from, to]`, 'selection');
    total += r[1] - r[0];
    [, end] = r;
  }
  need(total === count, `${where}: 'count' ${count} disagrees with the runs (${total})`, 'selection');
}

const SERVER_CHECKS = {
  state: (m, w) => {
    needBool(m, 'playing', w);
    needNum(m, 'frame', w, { int: true, min: 0 });
    needNum(m, 'step', w, { int: true });
    const frames = needNum(m, 'frames', w, { int: true, min: 0 });
    needNum(m, 'frames_estimated', w, { int: true, min: frames });
    needBool(m, 'indexing', w);
    need(m.pending_seek === null || (isInt(m.pending_seek) && m.pending_seek >= 0),
      `${w}: 'pending_seek' must be a frame or null`, 'pending_seek');
    needNum(m, 'speed', w, { min: 0 });
    needNum(m, 'level', w, { min: LEVEL_MIN, max: LEVEL_MAX });
    needBool(m, 'auto_camera', w);
    if (m.camera !== undefined) {
      need(m.camera && typeof m.camera === 'object', `${w}: 'camera' must be an object {yaw, pitch, zoom}`, 'camera');
      needNum(m.camera, 'yaw', `${w}.camera`);
      needNum(m.camera, 'pitch', `${w}.camera`, { min: -90, max: 90 });
      needNum(m.camera, 'zoom', `${w}.camera`, { min: 0 });
    }
    needBool(m, 'auto_level', w);
    needBool(m, 'follow', w);
    if (m.between_events !== undefined) needBool(m, 'between_events', w);
    if (m.selection !== undefined) needSelection(m.selection, `${w}.selection`);
    if (m.filter !== undefined) needStatuses(m, 'filter', w);
    needOneOf(m, 'role', w, ['control', 'watch']);
    needStr(m, 'session', w);
    need(typeof m.controller === 'string' || m.controller === null, `${w}: 'controller' must be a string`,
      'controller');
    if (m.compare !== undefined && m.compare !== null) {
      const c = m.compare;
      const where = `${w}.compare`;
      need(c && typeof c === 'object', `${where} must be an object`, 'compare');
      needStr(c, 'name', where);
      needArray(c, 'datasets', where);
      needNum(c, 'index', where, { int: true, min: 0, max: Math.max(0, c.datasets.length - 1) });
      needOneOf(c, 'clock', where, COMPARE_CLOCKS);
      needNum(c, 'master_frame', where, { int: true, min: 0 });
      needNum(c, 'master_step', where, { int: true });
    }
  },
  synopbond: (m, w) => {
    const total = needNum(m, 'frames_total', w, { int: true, min: 0 });
    const columns = needNum(m, 'columns', w, { int: true, min: 0 });
    const from = needNum(m, 'col_from', w, { int: true, min: 0, max: columns });
    const to = needNum(m, 'col_to', w, { int: true, min: from, max: columns });
    const lengths = needArray(m, 'strand_lengths', w);
    need(lengths.every((n) => isInt(n) && n >= 0), `${w}: 'strand_lengths' must be integers`, 'strand_lengths');
    const ranges = needArray(m, 'frame_ranges', w);
    const bonded = needArray(m, 'bonded', w);
    need(bonded.length === to - from, `${w}: 'bonded' has ${bonded.length} columns, col_to - col_from = ${to - from}`,
      'bonded');
    need(ranges.length === to - from,
      `${w}: 'frame_ranges' has ${ranges.length} entries, col_to - col_from = ${to - from}`, 'frame_ranges');
    ranges.forEach((r, i) => {
      need(Array.isArray(r) && r.length === 2 && isInt(r[0]) && isInt(r[1]) && r[0] >= 0 && r[0] <= r[1] &&
        r[1] <= total, `${w}: frame_ranges[${i}] must be [from, to] with 0 <= from <= to <= frames_total`,
      'frame_ranges');
    });
    bonded.forEach((col, i) => {
      need(Array.isArray(col) && col.length === lengths.length,
        `${w}: bonded[${i}] must have one fraction per strand (${lengths.length})`, 'bonded');
      need(col.every((f) => isNum(f) && f >= 0 && f <= 1), `${w}: bonded[${i}] fractions must lie in [0, 1]`,
        'bonded');
    });
  },
  progress: (m, w) => {
    needOneOf(m, 'stage', w, ['index', 'bonds', 'video']);
    needNum(m, 'done', w, { min: 0 });
    needNum(m, 'total', w, { min: 0 });
    needNum(m, 'per_second', w, { min: 0 });
    need(isNum(m.eta_s) || m.eta_s === null, `${w}: 'eta_s' must be a number`, 'eta_s');
    if (m.stage !== 'video') return;
    needStr(m, 'job', w);
    needOneOf(m, 'state', w, VIDEO_STATES);
  },
  events: (m, w) => {
    needArray(m, 'events', w).forEach((e, i) => {
      const at = `${w}.events[${i}]`;
      need(e && typeof e === 'object', `${at} must be an object`, 'events');
      needNum(e, 'frame', at, { int: true, min: 0 });
      needStr(e, 'kind', at);
      need(isInt(e.strand) || e.strand === null, `${at}: 'strand' must be an integer`, 'strand');
      needStr(e, 'text', at);
    });
  },
  palette: (m, w) => {
    needOneOf(m, 'name', w, PALETTES);
    for (const [group, keys] of Object.entries(PALETTE_KEYS)) {
      const colours = m[group];
      need(colours && typeof colours === 'object' && !Array.isArray(colours), `${w}: '${group}' must be an object`,
        group);
      const got = Object.keys(colours).sort().join();
      need(got === [...keys].sort().join(), `${w}: '${group}' must have exactly ${keys.join(', ')}`, group);
      for (const k of keys) {
        need(HEX_COLOUR.test(colours[k]), `${w}: '${group}.${k}' must be "#rrggbb"`, group);
      }
    }
  },
  error: (m, w) => {
    needStr(m, 'code', w);
    needStr(m, 'message', w);
  },
  // The status counts of a frame, sent right before its image (incorrect includes single_bonded).
  counts: (m, w) => {
    for (const key of STATUS_KEYS) needNum(m, key, w, { int: true, min: 0 });
  },
  // What an image shows at a pixel; the nucleotide fields are null where no nucleotide is drawn.
  picked: (m, w) => {
    needNum(m, 'x', w, { min: 0 });
    needNum(m, 'y', w, { min: 0 });
    needNum(m, 'seq', w, { int: true, min: 0 });
    needNum(m, 'frame', w, { int: true, min: 0 });
    needNum(m, 'step', w, { int: true });
    for (const key of ['nucleotide', 'strand', 'from_5p', 'partner', 'design_partner']) {
      need(m[key] === null || (isInt(m[key]) && m[key] >= 0), `${w}: '${key}' must be an index or null`, key);
    }
    need(m.base === null || typeof m.base === 'string', `${w}: 'base' must be a string or null`, 'base');
    need(m.status === null || NUCLEOTIDE_STATUSES.includes(m.status), `${w}: 'status' must be a status or null`, 'status');
    need(m.e_hb === null || isNum(m.e_hb), `${w}: 'e_hb' must be a number or null`, 'e_hb');
  },
};

/** Names of all server → client JSON message types. */
export const SERVER_TYPES = Object.freeze(Object.keys(SERVER_CHECKS));

/** Throws ProtocolError unless `msg` is a well-formed server → client JSON message. Returns msg. */
export function validateServerMessage(msg) {
  return validateWith(SERVER_CHECKS, 'server', msg);
}

/** Parses and validates one server text message. Throws ProtocolError (also for bad JSON). */
export function decodeServerText(text) {
  return decodeWith(validateServerMessage, 'server sent ', text);
}

// ---------------------------------------------------------------------------------------------
// Binary frames

/**
 * Decodes a binary frame (ArrayBuffer or a typed-array view). Returns
 * {seq, frame, step, level, width, height, kind, payload (Uint8Array view, no copy)}; `level` is the
 * header's level × 1000 divided back. `step` is a Number (exact below 2^53) . Throws ProtocolError.
 */
export function decodeFrame(data) {
  const bytes = data instanceof ArrayBuffer ? new Uint8Array(data)
    : new Uint8Array(data.buffer, data.byteOffset, data.byteLength);
  need(bytes.byteLength >= FRAME_HEADER_LENGTH,
    `binary frame of ${bytes.byteLength} bytes is shorter than the ${FRAME_HEADER_LENGTH}-byte header`, 'length');
  const dv = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const magic = String.fromCharCode(bytes[0], bytes[1], bytes[2], bytes[3]);
  need(magic === FRAME_MAGIC, `binary frame magic is '${magic}', expected '${FRAME_MAGIC}'`, 'magic');
  const version = dv.getUint16(4, true);
  need(version === FRAME_VERSION, `binary frame version ${version} is not supported (expected ${FRAME_VERSION})`,
    'version');
  const headerLength = dv.getUint16(6, true);
  need(headerLength >= FRAME_HEADER_LENGTH && headerLength <= bytes.byteLength,
    `binary frame header length ${headerLength} is invalid`, 'header_length');
  const payloadLength = dv.getUint32(32, true);
  need(headerLength + payloadLength === bytes.byteLength,
    `binary frame payload length ${payloadLength} disagrees with the message size ${bytes.byteLength}`,
    'payload_length');
  const kind = dv.getUint16(36, true);
  need(kind <= FrameKind.SCREENSHOT_PNG, `binary frame kind ${kind} is unknown`, 'kind');
  return {
    seq: dv.getUint32(8, true),
    frame: dv.getUint32(12, true),
    step: Number(dv.getBigInt64(16, true)),
    level: dv.getUint32(24, true) / 1000,
    width: dv.getUint16(28, true),
    height: dv.getUint16(30, true),
    kind,
    payload: bytes.subarray(headerLength, headerLength + payloadLength),
  };
}

/** Builds a binary frame (header + payload) — the inverse of decodeFrame; used by tests and mocks. */
export function encodeFrame({ seq, frame, step, level, width, height, kind = 0, payload = new Uint8Array(0) }) {
  const out = new Uint8Array(FRAME_HEADER_LENGTH + payload.byteLength);
  const dv = new DataView(out.buffer);
  for (let i = 0; i < 4; ++i) out[i] = FRAME_MAGIC.charCodeAt(i);
  dv.setUint16(4, FRAME_VERSION, true);
  dv.setUint16(6, FRAME_HEADER_LENGTH, true);
  dv.setUint32(8, seq, true);
  dv.setUint32(12, frame, true);
  dv.setBigInt64(16, BigInt(step), true);
  dv.setUint32(24, Math.round(level * 1000), true);
  dv.setUint16(28, width, true);
  dv.setUint16(30, height, true);
  dv.setUint32(32, payload.byteLength, true);
  dv.setUint16(36, kind, true);
  dv.setUint16(38, 0, true);
  out.set(payload, FRAME_HEADER_LENGTH);
  return out;
}

/** MIME type of a binary frame's payload. */
export function frameMime(kind) {
  return kind === FrameKind.SCREENSHOT_PNG ? 'image/png' : 'image/jpeg';
}

// ---------------------------------------------------------------------------------------------
// Pure UI mappings shared by the controls and tested in node

/** Slider position in [0, 1] → playback speed on the log scale SPEED_MIN..SPEED_MAX frames/s. */
export function speedFromSlider(t) {
  const lo = Math.log10(SPEED_MIN);
  const hi = Math.log10(SPEED_MAX);
  const clamped = Math.min(1, Math.max(0, t));
  return Number((10 ** (lo + clamped * (hi - lo))).toPrecision(3));
}

/** Inverse of speedFromSlider (speeds outside the range clamp to the ends). */
export function sliderFromSpeed(fps) {
  const lo = Math.log10(SPEED_MIN);
  const hi = Math.log10(SPEED_MAX);
  const v = Math.log10(Math.min(SPEED_MAX, Math.max(SPEED_MIN, fps)));
  return (v - lo) / (hi - lo);
}

/** Human name of a (possibly fractional) level: "Schematic-2D" or "Schematic-2D → Schematic-3D 40 %". */
export function levelLabel(level) {
  const lo = Math.floor(level);
  const frac = level - lo;
  if (frac < 1e-3 || lo >= LEVEL_MAX) return LEVEL_NAMES[Math.min(LEVEL_MAX, Math.max(LEVEL_MIN, lo)) - 1];
  return `${LEVEL_NAMES[lo - 1]} → ${LEVEL_NAMES[lo]} ${Math.round(frac * 100)} %`;
}
