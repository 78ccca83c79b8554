// SynopSet browser client: wires the connection, the view, the SynopBond figure and the controls.
// The page URL names the dataset (?dataset=ID) and the session (&session=NAME); without a session a
// fresh name is made and written into the URL so a reload resumes it. A shared link opens the same
// session; the server makes later joiners watchers.
import { FrameKind, PALETTES, applyLimits, frameMime, msg } from './protocol.js';
import { Connection, wsUrl } from './connection.js';
import { View } from './view.js';
import { SynopBondFigure, rampGradientCss } from './synopbond.js';
import { StrandPanel } from './strands.js';
import { Controls } from './controls.js';
import { StatusKey } from './status_key.js';
import { TypeKeys } from './type_keys.js';
import { EventsNav } from './events_nav.js';
import { startCompare } from './compare.js';
import { pickedLines } from './pick.js';
import { SelectionControls } from './selection.js';
import { Recorder, VIDEO_DEFAULTS } from './recorder.js';

const $ = (id) => document.getElementById(id);
const TOAST_MS = 7000;
const PALETTE_STORE = 'synopset.palette'; // localStorage: the palette this browser asks for

function randomSession() {
  const a = new Uint8Array(4);
  crypto.getRandomValues(a);
  return `s-${[...a].map((b) => b.toString(16).padStart(2, '0')).join('')}`;
}

async function fetchJson(path) {
  const res = await fetch(new URL(path, location.href));
  const body = await res.json().catch(() => null);
  if (!res.ok) {
    const err = new Error(body?.error?.message || `${path}: HTTP ${res.status}`);
    err.status = res.status;
    err.code = body?.error?.code || `http_${res.status}`;
    throw err;
  }
  return body;
}

const OXVIEW_ORIGIN = 'https://sim.oxdna.org';

/** oxView's page loading this server's topology and frame `frame` (oxView's `topology` and `configuration` URL parameters). */
function oxviewUrl(pageHref, dataset, frame) {
  const api = new URL(`api/datasets/${encodeURIComponent(dataset)}/`, pageHref);
  const q = new URLSearchParams({ topology: new URL('topology', api).href, configuration: new URL(`frames/${frame}/conf`, api).href });
  return `${OXVIEW_ORIGIN}/?${q}`;
}

class App {
  constructor(dataset, session, palette, videoLimits = VIDEO_DEFAULTS) {
    this.dataset = dataset;
    this.videoLimits = videoLimits; // /api/limits' `video`: the bounds of a tour
    this.palette = palette; // 'default' | 'cvd' | undefined (the server's default), sent in hello
    this.colours = null; // the last `palette` message: status, base and element colours as drawn
    this.strandColours = new Map(); // strand id -> "#rrggbb" (/strands)
    this.session = session;
    this.state = null;
    this.lastOwnState = null; // last state while we controlled: restored after a reconnect if the server lost it
    this.strandOrder = null;
    this.names = new Map();
    this.quality = 80;
    this.drawn = 0;
    this.lastFrame = null;
    this.wasController = sessionStorage.getItem(`synopset.control.${session}`) === '1';
    this.ui();
    this.conn = new Connection(wsUrl(location.href, dataset, session), {
      onOpen: (re) => this.onOpen(re),
      onJson: (m) => this.onJson(m),
      onFrame: (f) => this.onFrame(f),
      onStatus: (s, text) => this.setConn(s, text),
      onProtocolError: (e) => this.toast('protocol', e.message),
    });
    this.conn.start();
    this.loadMeta();
  }

  ui() {
    $('dataset-name').textContent = this.dataset;
    $('session-name').textContent = this.session;
    this.view = new View($('view'), $('view-canvas'), {
      // Watchers see the controller's stream, scaled to their view: only the controller sets the size.
      onResize: (w, h) => {
        if (this.canSteer()) this.send(msg.resize(w, h));
      },
      onDrawn: (f) => this.onDrawn(f),
      onDecodeError: (f, e) => this.toast('image', `frame ${f.frame + 1} could not be decoded: ${e.message}`),
      onCamera: (op, a, b) => this.camera(op, a, b),
      canSteer: () => this.canSteer(),
      onPick: (x, y, cx, cy, shift) => this.pick(x, y, cx, cy, shift),
      onPointerDown: () => this.tooltip(''),
    });
    $('legend-ramp').style.background = rampGradientCss();
    this.statusKey = new StatusKey($('status-key'));
    this.typeKeys = new TypeKeys($('base-key'), $('element-key'));
    $('events-all').addEventListener('change', (e) => this.figure.setShowAllEvents(e.target.checked));
    this.figure = new SynopBondFigure($('figure-body'), $('figure-canvas'), {
      onSeek: (f) => this.send(msg.seek(f)),
      canSteer: () => this.canSteer(),
      tooltip: (text, x, y) => this.tooltip(text, x, y),
      frameCounts: (frame) => this.frameCounts(frame),
    });
    this.eventsNav = new EventsNav({
      seek: (f) => this.send(msg.seek(f)),
      canSteer: () => this.canSteer(),
      frame: () => this.lastFrame?.frame ?? this.state?.frame ?? 0,
      strandLabel: (id) => this.figure.strandLabel(id),
    });
    $('between-events').addEventListener('change', () => {
      if (this.state?.playing && this.canSteer()) this.send(msg.play(this.eventsNav.betweenEvents));
    });
    this.selection = new SelectionControls({
      send: (t) => this.send(t), canSteer: () => this.canSteer(), dataset: this.dataset,
      nucleotides: () => this.figure.lengths.reduce((a, b) => a + b, 0), toast: (c, m) => this.toast(c, m),
    });
    this.strands = new StrandPanel($('strand-list'), (order) => this.setStrandOrder(order),
      (id, on) => this.selection.toggleStrand(id, on));
    this.controls = new Controls({
      play: () => this.send(msg.play(this.eventsNav.betweenEvents)),
      pause: () => this.send(msg.pause()),
      step: (d) => this.send(msg.step(d)),
      seek: (f) => this.send(msg.seek(f)),
      speed: (fps) => this.send(msg.speed(fps)),
      level: (t, ms, easing) => this.send(msg.level(t, ms, easing)),
      autoCamera: (on) => this.send(msg.autoCamera(on)),
      autoLevel: (on) => this.send(msg.autoLevel(on)),
      follow: (on) => this.send(msg.follow(on)),
      quality: (q) => {
        this.quality = q;
        this.send(msg.quality(q));
      },
      resolution: (s) => this.view.setScale(s),
      palette: (name) => this.setPalette(name),
      screenshot: (fmt) => this.screenshot(fmt),
      resetCamera: () => this.send(msg.resetCamera()),
      zoom: (f) => this.view.zoom(f),
      toggleStrands: () => {
        $('strand-panel').hidden = !$('strand-panel').hidden;
      },
      fullscreen: () => this.fullscreen(),
    });
    $('btn-strands-close').addEventListener('click', () => {
      $('strand-panel').hidden = true;
    });
    $('btn-strands-reset').addEventListener('click', () => {
      this.setStrandOrder(this.figure.lengths.map((_, i) => i + 1));
    });
    this.recorder = new Recorder({
      dialog: $('record'), text: $('record-tour'), format: $('record-format'), start: $('btn-record-start'),
      cancel: $('btn-record-cancel'), close: $('btn-record-close'), saveTour: $('btn-record-save-tour'),
      progress: $('record-progress'), fill: $('record-fill'), note: $('record-status'),
    }, {
      state: () => this.state, viewSize: () => this.view.targetSize(), dataset: this.dataset,
      limits: () => this.videoLimits, toast: (code, m, info) => this.toast(code, m, info),
    });
    $('btn-record').addEventListener('click', () => this.recorder.open());
    $('btn-share').addEventListener('click', () => this.share());
    $('btn-take-control').addEventListener('click', () => this.send(msg.takeControl()));
    document.addEventListener('pointerdown', (e) => {
      if (!$('share-pop').contains(e.target) && e.target !== $('btn-share')) $('share-pop').hidden = true;
    });
    $('share-url').value = this.shareUrl();
    $('share-url').dataset.url = this.shareUrl();
  }

  /** "Open in oxView" when the server lets oxView's page read its files (serve --cors-origin). */
  offerOxview(origins) {
    if (!origins.includes(OXVIEW_ORIGIN) && !origins.includes('*')) return;
    const link = $('btn-oxview');
    link.hidden = false;
    const update = () => { link.href = oxviewUrl(location.href, this.dataset, this.lastFrame?.frame ?? 0); };
    update();
    link.addEventListener('pointerdown', update);
    link.addEventListener('focus', update);
  }

  async loadMeta() {
    try {
      const info = await fetchJson(`api/datasets/${encodeURIComponent(this.dataset)}`);
      const name = info?.name || info?.dataset?.name;
      if (name) $('dataset-name').textContent = name === this.dataset ? name : `${name} (${this.dataset})`;
      this.offerOxview(info?.cors_origins ?? []);
    } catch (e) {
      if (e.status === 404) {
        this.conn.refuse(`no dataset '${this.dataset}'`);
        $('view-empty').textContent = `No dataset '${this.dataset}' on this server: ${e.message}`;
        $('view-empty').hidden = false;
        this.toast(e.code, e.message);
        return;
      }
    }
    try {
      const body = await fetchJson(`api/datasets/${encodeURIComponent(this.dataset)}/strands`);
      const list = Array.isArray(body) ? body : body?.strands;
      if (Array.isArray(list)) {
        const names = new Map();
        const colours = new Map();
        list.forEach((s, i) => {
          const id = s.id ?? s.strand ?? i + 1;
          if (s.name) names.set(id, s.name);
          if (typeof s.colour === 'string') colours.set(id, s.colour);
        });
        this.names = names;
        this.strandColours = colours;
        this.figure.setStrands(names, colours);
        this.strands.set(this.figure.lengths, this.strandOrder, names, colours);
      }
    } catch (e) {
      /* names are optional: lanes fall back to "strand N" */
    }
  }

  canSteer() {
    return this.state === null || this.state.role === 'control';
  }

  send(text) {
    if (!this.conn.send(text) && !this.conn.refused && this.conn.opens > 0) {
      this.toast('offline', 'not connected: the change was not sent');
    }
  }

  camera(op, a, b) {
    if (op === 'orbit') this.send(msg.orbit(a, b));
    else if (op === 'pan') this.send(msg.pan(a, b));
    else if (op === 'zoom') this.send(msg.zoom(a));
    else this.send(msg.resetCamera());
  }

  onOpen(reconnect) {
    const { width, height } = this.view.targetSize();
    this.send(msg.hello(width, height, this.quality, this.palette));
    this.resyncPending = reconnect;
    this.stateOnThisConnection = false;
  }

  onJson(m) {
    switch (m.type) {
      case 'state': return this.onState(m);
      case 'synopbond':
        this.figure.update(m);
        this.strands.set(m.strand_lengths, this.strandOrder, this.names, this.strandColours);
        return undefined;
      case 'progress': return this.onProgress(m);
      case 'events':
        this.eventsNav.setEvents(m.events);
        return this.figure.setEvents(m.events);
      case 'counts': return this.statusKey.remember(m);
      case 'palette': return this.onPalette(m);
      case 'picked': return this.onPicked(m);
      case 'error':
        // An error before any state on this connection means the server refused it: stop retrying.
        if (!this.stateOnThisConnection) {
          this.conn.refuse(`refused: ${m.message}`);
          $('view-empty').textContent = `The server refused this view: ${m.message} (${m.code})`;
          $('view-empty').hidden = false;
        }
        return this.toast(m.code, m.message);
      default: return undefined;
    }
  }

  /** The colours the view is drawn with: the keys, the toggle and the figure's ramp follow them. */
  onPalette(m) {
    this.colours = m;
    this.statusKey.setColours(m.status);
    this.typeKeys.setColours(m);
    this.controls.showPalette(m.name);
    this.figure.setPalette(m.name);
    $('legend-ramp').style.background = rampGradientCss(m.name);
  }

  /**
   * The page's palette toggle: remembered in this browser; the controller asks the server for it with
   * a fresh `hello` (the session's palette is its controller's hello choice); the server then sends
   * everyone the new `palette` and the view, keys and figure follow that message.
   */
  setPalette(name) {
    if (!PALETTES.includes(name)) return;
    this.palette = name;
    try {
      localStorage.setItem(PALETTE_STORE, name);
    } catch (e) {
      /* storage refused (private mode): the choice lasts this page */
    }
    if (!this.canSteer()) return;
    const { width, height } = this.view.targetSize();
    this.send(msg.hello(width, height, this.quality, name));
  }

  /** A frame's bonded and correct nucleotides per strand (REST, stride 1), or null when not analysed. */
  async frameCounts(frame) {
    try {
      const body = await fetchJson(`api/datasets/${encodeURIComponent(this.dataset)}/synopbond?from=${frame}&to=${frame + 1}`);
      const row = body?.frames?.find((r) => r.frame === frame);
      return row && Array.isArray(row.bonded) && Array.isArray(row.correct) ? row : null;
    } catch (e) {
      return null;
    }
  }

  onState(s) {
    const first = this.state === null;
    this.state = s;
    this.stateOnThisConnection = true;
    if (s.role === 'control') {
      this.wasController = true;
      sessionStorage.setItem(`synopset.control.${this.session}`, '1');
    }
    if (this.resyncPending) {
      this.resyncPending = false;
      if (this.resync(s)) return;
    }
    if (s.role === 'control') this.lastOwnState = { ...s };
    this.controls.show(s, this.drawn > 0);
    this.eventsNav.showState(s, s.role === 'control');
    this.selection.showState(s, s.role === 'control');
    this.strands.setSelected(s.selection?.strands ?? []);
    this.figure.setFramesTotal(s.frames);
    if (this.drawn === 0) this.figure.setFrame(s.frame);
    this.showRole(s);
    if (first) this.strands.setEnabled(s.role === 'control');
  }

  /**
   * After a reconnect: regain control if we had it, and restore our playback state when the server no
   * longer has it (e.g. it restarted). Returns true when corrective messages were sent.
   */
  resync(s) {
    if (s.role === 'watch' && this.wasController && this.lastOwnState && !s.controller) {
      this.send(msg.takeControl());
    }
    const last = this.lastOwnState;
    if (s.role !== 'control' || !last) return false;
    const lost = s.playing !== last.playing || s.speed !== last.speed || Math.abs(s.level - last.level) > 1e-6 ||
      (!s.playing && s.frame !== last.frame);
    if (!lost) return false;
    if (s.frame !== last.frame) this.send(msg.seek(last.frame));
    if (s.speed !== last.speed && last.speed >= 0.1) this.send(msg.speed(last.speed));
    if (Math.abs(s.level - last.level) > 1e-6) this.send(msg.level(last.level, 0, 'linear'));
    if (s.auto_camera !== last.auto_camera) this.send(msg.autoCamera(last.auto_camera));
    if (s.auto_level !== last.auto_level) this.send(msg.autoLevel(last.auto_level));
    if (this.strandOrder) this.send(msg.strandOrder(this.strandOrder));
    if (s.playing !== last.playing) this.send(last.playing ? msg.play(last.between_events === true) : msg.pause());
    this.toast('info', 'reconnected: playback state restored', true);
    return false;
  }

  showRole(s) {
    const badge = $('session-badge');
    badge.dataset.role = s.role;
    $('session-role').textContent = s.role === 'control' ? 'controlling' : 'watching';
    $('session-name').textContent = s.session;
    const banner = $('watch-banner');
    if (s.role === 'watch') {
      const who = s.controller ? `controlled by client ${s.controller}` : 'nobody controls it now';
      const text = `Watching session “${s.session}” (${who}) — only its controller can steer.`;
      $('watch-text').textContent = text;
      banner.hidden = false;
      this.controls.setSteer(false, 'you are watching; the controller steers this session');
    } else {
      banner.hidden = true;
      this.controls.setSteer(true, '');
    }
    this.strands.setEnabled(s.role === 'control');
    $('figure-body').classList.toggle('disabled', s.role !== 'control');
  }

  onFrame(f) {
    if (f.kind === FrameKind.STREAM_JPEG) {
      this.view.push(f);
      return;
    }
    const ext = f.kind === FrameKind.SCREENSHOT_PNG ? 'png' : 'jpg';
    const url = URL.createObjectURL(new Blob([f.payload], { type: frameMime(f.kind) }));
    const a = document.createElement('a');
    a.href = url;
    a.download = `synopset-${this.dataset}-frame${f.frame}-L${f.level.toFixed(2)}.${ext}`;
    document.body.append(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(url), 10000);
    this.lastScreenshot = { kind: f.kind, width: f.width, height: f.height, bytes: f.payload.length, frame: f.frame };
    this.toast('info', `screenshot saved: ${f.width}×${f.height} ${ext.toUpperCase()}`, true);
  }

  onDrawn(f) {
    this.drawn += 1;
    this.lastFrame = { seq: f.seq, frame: f.frame, step: f.step, level: f.level, width: f.width, height: f.height };
    this.send(msg.ack(f.seq));
    $('view-empty').hidden = true;
    this.controls.showFrame(f.frame, f.step);
    this.controls.showLevel(f.level);
    this.figure.setFrame(f.frame);
    this.statusKey.show(f.frame);
    this.typeKeys.show(f.level);
    // Test hooks: what the image on screen shows (its header's level and frame).
    $('view').dataset.level = String(f.level);
    $('view').dataset.frame = String(f.frame);
  }

  onProgress(p) {
    if (p.stage === 'video') return this.recorder.onProgress(p);
    const el = p.stage === 'index' ? $('progress-index') : $('progress-bonds');
    const pct = p.total > 0 ? Math.min(100, (100 * p.done) / p.total) : 0;
    const done = p.total > 0 && p.done >= p.total;
    // The index counts bytes of the file, the analysis frames.
    const rate = p.per_second <= 0 ? ''
      : p.stage === 'index' ? ` · ${Math.round(p.per_second / 1e6).toLocaleString('en-US')} MB/s`
        : ` · ${Math.round(p.per_second).toLocaleString('en-US')} frames/s`;
    const eta = !done && p.eta_s != null && p.eta_s > 0 ? ` · ${p.eta_s < 60 ? `${p.eta_s.toFixed(1)} s` : `${Math.round(p.eta_s / 60)} min`} left` : '';
    const text = `${Math.floor(pct)} %${rate}${eta}`;
    el.querySelector('.progress-text').textContent = text;
    el.querySelector('.progress-fill').style.width = `${pct}%`;
    el.hidden = done;
    el.dataset.done = String(p.done);
    if (p.stage === 'bonds') $('figure-progress').textContent = done ? '' : `analysis ${text}`;
    return undefined;
  }

  setStrandOrder(order) {
    this.strandOrder = order;
    this.figure.setOrder(order);
    this.strands.set(this.figure.lengths, order, this.names);
    this.send(msg.strandOrder(order));
  }

  screenshot(format) {
    const { width, height } = this.view.targetSize();
    this.send(msg.screenshot(format, width, height));
  }

  shareUrl() {
    const u = new URL(location.href);
    u.search = '';
    u.hash = '';
    u.searchParams.set('dataset', this.dataset);
    u.searchParams.set('session', this.session);
    return u.toString();
  }

  async share() {
    const url = this.shareUrl();
    const pop = $('share-pop');
    $('share-url').value = url;
    pop.hidden = false;
    $('share-url').select();
    try {
      await navigator.clipboard.writeText(url);
      $('share-note').textContent = 'Copied. Anyone opening this link watches this session; only you steer it.';
    } catch (e) {
      $('share-note').textContent = 'Copy the link above (the browser refused clipboard access). Viewers can watch, not steer.';
    }
  }

  fullscreen() {
    if (document.fullscreenElement) document.exitFullscreen();
    else $('view').requestFullscreen?.().catch(() => {});
  }

  setConn(state, text) {
    $('conn').dataset.state = state;
    $('conn-text').textContent = text;
  }

  toast(code, message, info = false) {
    const t = document.createElement('div');
    t.className = info ? 'toast info' : 'toast';
    const b = document.createElement('b');
    b.textContent = info ? '' : code;
    t.append(b, document.createTextNode(message));
    $('toasts').append(t);
    while ($('toasts').children.length > 4) $('toasts').firstChild.remove();
    setTimeout(() => t.remove(), TOAST_MS);
  }

  /** Asks what the image on screen shows at image pixel (x, y); the answer appears at (clientX, clientY). */
  pick(x, y, clientX, clientY, shift = false) {
    if (!this.lastFrame) return;
    this.pickAt = { seq: this.lastFrame.seq, x: clientX, y: clientY, shift };
    this.send(msg.pick(Math.floor(x), Math.floor(y), this.lastFrame.seq));
  }

  onPicked(m) {
    if (!this.pickAt || m.seq !== this.pickAt.seq) return;
    const lines = pickedLines(m);
    this.tooltip(lines ? lines.join('\n') : '', this.pickAt.x, this.pickAt.y);
    this.selection.onPicked(m, this.pickAt.shift); // a click selects what it shows
  }

  tooltip(text, x, y) {
    const tip = $('tooltip');
    tip.hidden = !text;
    if (!text) return;
    tip.textContent = text;
    const w = tip.offsetWidth;
    tip.style.left = `${Math.min(window.innerWidth - w - 8, x + 12)}px`;
    tip.style.top = `${y - 30}px`;
  }
}

/** Without ?dataset, pick the only dataset or show a chooser. */
async function chooseDataset() {
  pageStatus('loading', 'loading datasets…');
  $('view-empty').textContent = 'Loading the list of datasets…';
  try {
    const body = await fetchJson('api/datasets');
    const list = Array.isArray(body) ? body : body?.datasets ?? [];
    if (list.length === 1) return list[0].id;
    pageStatus('idle', list.length === 0 ? 'no datasets' : 'choose a dataset');
    $('view-empty').textContent = '';
    const card = document.createElement('div');
    card.className = 'chooser';
    const inner = document.createElement('div');
    inner.className = 'chooser-card';
    inner.innerHTML = `<h2>Choose a dataset</h2>${list.length === 0 ? '<p>The server has no datasets.</p>' : ''}`;
    for (const d of list) {
      const a = document.createElement('a');
      a.href = `?dataset=${encodeURIComponent(d.id)}`;
      a.textContent = (d.name && d.name !== d.id ? `${d.id} — ${d.name}` : d.id) + datasetPhase(d);
      inner.append(a);
    }
    card.append(inner);
    $('view').append(card);
  } catch (e) {
    pageStatus('failed', 'cannot list datasets');
    $('view-empty').textContent = `Cannot list datasets: ${e.message}`;
  }
  return null;
}

/** The connection badge before any WebSocket exists (loading the dataset list). */
function pageStatus(state, text) {
  $('conn').dataset.state = state;
  $('conn-text').textContent = text;
}

/** " · indexing 40 %", " · failed: …" for a dataset of /api/datasets that is not ready. */
function datasetPhase(d) {
  const p = d.progress;
  if (!p || p.phase === 'ready') return '';
  if (p.phase === 'indexing') return ` · indexing ${Math.round((p.index?.fraction ?? 0) * 100)} %`;
  return ` · ${p.phase}${p.error ? `: ${p.error}` : ''}`;
}

/** ?palette= in the URL, else this browser's last choice; undefined: the server's default. */
function askedPalette(params) {
  let asked = params.get('palette');
  try {
    asked = asked ?? localStorage.getItem(PALETTE_STORE);
  } catch (e) {
    /* storage refused: the server's default */
  }
  return PALETTES.includes(asked) ? asked : undefined;
}

async function start() {
  const params = new URLSearchParams(location.search);
  if (params.get('compare')) {
    startCompare(params.get('compare').split(','), params.get('clock'), askedPalette(params) ?? 'default', $);
    return;
  }
  let dataset = params.get('dataset');
  if (!dataset) dataset = await chooseDataset();
  if (!dataset) return;
  let session = params.get('session');
  if (!session) session = randomSession();
  const u = new URL(location.href);
  u.searchParams.set('dataset', dataset);
  u.searchParams.set('session', session);
  history.replaceState(null, '', u);
  const palette = askedPalette(params);
  // The server's bounds (image size, …) before the first message: the page never asks for more.
  let limits;
  try {
    limits = await fetchJson('/api/limits');
    applyLimits(limits);
  } catch (e) {
    pageStatus('failed', `cannot read the server's limits: ${e.message}`);
    return;
  }
  const app = new App(dataset, session, palette, limits.video ?? VIDEO_DEFAULTS);
  // A small read-only hook for tests and debugging.
  window.synopset = {
    get state() { return app.state; },
    get lastFrame() { return app.lastFrame; },
    get drawn() { return app.drawn; },
    get lastScreenshot() { return app.lastScreenshot; },
    get colours() { return app.colours; },
    get events() { return app.eventsNav.events; },
    get selection() { return app.state?.selection ?? null; },
    get videoProgress() { return app.recorder.messages; },
    pixelStats: () => app.view.pixelStats(),
    shareUrl: () => app.shareUrl(),
    drop: () => app.conn.drop(),
  };
}

start();
